// The scene of the hole-shadow tests (e2e/games.spec.ts on WebGLRenderer, e2e/tsl.spec.ts on
// WebGPURenderer): a 4 x 4 m wall (x in [-2, 2], on the ground at z = 0, facing +z) laid
// around a 1 x 2.5 m hole at its middle, casting its shadow on a white ground, seen from
// above. Under a directional light from (0, 6, 6) a point h up the hole lights the ground
// at z = -h; under a point light at (0, 6, 4) the hole's middle lights z = -1.05.
import * as THREE from 'three';
import { createWall } from 'stochastic-wall';

/** The wall laid around the hole (seed 5). */
export const HOLED = createWall({ seed: 5, openings: [{ x0: -0.5, y0: 0, x1: 0.5, y1: 2.5, kind: 'hole' }] });
/** The picture's side in pixels. */
export const SIDE = 96;

/** What the ground's red is at the hole's patch of light, in the wall's shadow and in the open. */
export interface HoleShadow {
  hole: number;
  wall: number;
  open: number;
}

/** The scene around `wall` (a mesh of the wall's 4 x 4 plane material) on `ground` (a white lit material), the camera above, and how to read a picture of it (rows from the bottom). */
export function holeScene(wallMaterial: THREE.Material, ground: THREE.Material, kind: 'directional' | 'point') {
  const scene = new THREE.Scene();
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(12, 12), ground);
  floor.rotation.x = -Math.PI / 2;
  floor.receiveShadow = true;
  // A plane facing the light casts a shadow from both sides only (three draws a single-sided one's back).
  wallMaterial.shadowSide = THREE.DoubleSide;
  const wall = new THREE.Mesh(new THREE.PlaneGeometry(4, 4), wallMaterial);
  wall.position.set(0, 2, 0);
  wall.castShadow = true;
  const light = kind === 'directional' ? new THREE.DirectionalLight(0xffffff, 2) : new THREE.PointLight(0xffffff, 60, 0, 2);
  light.position.set(0, 6, kind === 'directional' ? 6 : 4);
  light.castShadow = true;
  light.shadow.mapSize.set(512, 512);
  Object.assign(light.shadow.camera, kind === 'directional' ? { left: -6, right: 6, top: 6, bottom: -6, near: 0.5, far: 20 } : { near: 0.5, far: 20 });
  light.shadow.camera.updateProjectionMatrix();
  scene.add(floor, wall, light, new THREE.AmbientLight(0xffffff, 0.2));
  const camera = new THREE.OrthographicCamera(-4, 4, 4, -4, 1, 20);
  camera.position.set(0, 10, -2);
  camera.up.set(0, 0, -1);
  camera.lookAt(0, 0, -2);
  camera.updateMatrixWorld();
  const red = (px: Uint8Array, x: number, z: number) => {
    const p = new THREE.Vector3(x, 0, z).project(camera);
    return px[4 * (Math.floor(((p.y + 1) / 2) * SIDE) * SIDE + Math.floor(((p.x + 1) / 2) * SIDE))]!;
  };
  const z = kind === 'directional' ? -1.25 : -1.05;
  const read = (px: Uint8Array): HoleShadow => ({ hole: red(px, 0, z), wall: red(px, kind === 'directional' ? 1.25 : 1.58, z), open: red(px, 3.5, z) });
  return { scene, wall, light, camera, read };
}
