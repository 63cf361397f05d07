// examples/r3f's scene written with stochastic-wall/three (or, with ?webgpu, /tsl) as
// imperative code, for e2e/r3f.spec.ts to compare with the JSX one: the same numbers
// (examples/r3f/scene.ts), the same brick outlined for the same pointer.
import * as THREE from 'three';
import { WebGPURenderer } from 'three/webgpu';
import { wallMaterial, wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';
import { wallNodeMaterial } from 'stochastic-wall/tsl';
import { BACKGROUND, CAMERA, GROUND, OUTLINE, SKY, SUN, WALL, outlineEdges, wallBricks } from '../examples/r3f/scene.js';
import { picture } from '../examples/picture.js';

const webgpu = new URLSearchParams(location.search).has('webgpu');
const material = (o: WallMaterialOptions) => (webgpu ? wallNodeMaterial(o) : wallMaterial(o)) as unknown as THREE.Material;
const renderer = webgpu ? new WebGPURenderer({ antialias: false }) : new THREE.WebGLRenderer({ antialias: false });
if ('init' in renderer) await renderer.init();
renderer.setSize(innerWidth, innerHeight, false);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(BACKGROUND);
const camera = new THREE.PerspectiveCamera(CAMERA.fov, innerWidth / innerHeight, CAMERA.near, CAMERA.far);
camera.position.set(...CAMERA.position);
camera.lookAt(...CAMERA.target);
camera.updateMatrixWorld();
const sun = new THREE.DirectionalLight(SUN.color, SUN.intensity);
sun.position.set(...SUN.position);
scene.add(sun, new THREE.HemisphereLight(SKY.sky, SKY.ground, SKY.intensity));
const ground = new THREE.Mesh(new THREE.PlaneGeometry(GROUND.size, GROUND.size), material(GROUND.look));
ground.rotation.x = -Math.PI / 2;
const wall = new THREE.Mesh(new THREE.BoxGeometry(...WALL.size), material(WALL.look));
wall.position.set(...WALL.position);
const outline = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: OUTLINE.color }));
outline.visible = false;
scene.add(ground, wall, outline);
scene.updateMatrixWorld();

const bricks = wallBricks();
const ray = new THREE.Raycaster();
/** Outlines the brick under the pointer at (x, y) CSS pixels, as the JSX scene's onPointerMove does; its (i, j), or null off the wall. */
function hover(x: number, y: number): { i: number; j: number } | null {
  ray.setFromCamera(new THREE.Vector2((x / innerWidth) * 2 - 1, 1 - (y / innerHeight) * 2), camera);
  const hit = ray.intersectObject(wall)[0];
  outline.visible = !!hit?.face;
  if (!hit?.face) return null;
  const b = bricks.brickAt(...wallWorldPoint(hit.point, hit.face.normal.clone().transformDirection(wall.matrixWorld), WALL.look));
  outline.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(outlineEdges(b)), 3));
  return { i: b.i, j: b.j };
}
Object.assign(window, { example: { ready: true, webgpu, renderer, scene, camera, hover, picture: (width: number, height: number) => picture(THREE, renderer as THREE.WebGLRenderer, scene, camera, { width, height, samples: 0 }) } });
