// A courtyard built, not textured (docs/PATHS.md): a closed path of walls with a gate and
// windows, a round tower of 64 segments at one corner, a paved ground, lit, and balls that
// Rapier rolls through the gate against the walls' stone colliders. The same scene on
// WebGLRenderer (stochastic-wall/three) and, with ?webgpu, on WebGPURenderer
// (stochastic-wall/tsl): one set of options, two engines' classes.
import RAPIER from '@dimforge/rapier3d-compat';
import type * as ThreeNS from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createWallPath, type WallPath } from 'stochastic-wall';
import type { WallMaterialOptions } from 'stochastic-wall/three';
import { picture as drawn } from '../picture.js';

const query = new URLSearchParams(location.search);
const webgpu = query.has('webgpu');
// One engine's classes throughout: three's and its materials, or three/webgpu's and the node materials.
const THREE = (webgpu ? await import('three/webgpu') : await import('three')) as unknown as typeof ThreeNS;
const lib = webgpu ? await import('stochastic-wall/tsl') : await import('stochastic-wall/three');
const material = (o: WallMaterialOptions) => ('wallNodeMaterial' in lib ? lib.wallNodeMaterial(o) : lib.wallMaterial(o)) as unknown as ThreeNS.Material;

const renderer = webgpu ? new (THREE as unknown as typeof import('three/webgpu')).WebGPURenderer({ antialias: true }) : new THREE.WebGLRenderer({ antialias: true });
if ('init' in renderer) await renderer.init();
renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
renderer.shadowMap.enabled = true;
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x9fb8cf);
const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
camera.position.set(-9, 7.5, -21);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 1.5, -4);
controls.update();
const sun = new THREE.DirectionalLight(0xfff0dc, 2.6);
sun.position.set(-14, 18, -10);
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
Object.assign(sun.shadow.camera, { left: -20, right: 20, top: 20, bottom: -20, far: 60 });
scene.add(sun, new THREE.HemisphereLight(0xdfe8f0, 0x6b5a48, 0.9));

// The courtyard: 16 x 12 m, closed, a gate in its first run, windows in the others.
const courtyard = createWallPath([[-8, -6], [8, -6], [8, 6], [-8, 6]], {
  height: 3.2, thickness: 0.6, closed: true, seed: 7, maxLine: 3,
  openings: [
    { at: 8, width: 2.2, top: 2.6, jambs: true },
    { at: 19, width: 0.9, bottom: 1.2, top: 2.3 },
    { at: 25, width: 0.9, bottom: 1.2, top: 2.3 },
    { at: 36, width: 1.2, bottom: 1.1, top: 2.4 },
    { at: 50, width: 0.9, bottom: 1.2, top: 2.3 },
  ],
});
// The tower: a circle of 64 segments round the courtyard's far corner.
const tower = createWallPath(Array.from({ length: 64 }, (_, k) => [8 + 2.4 * Math.cos((2 * Math.PI * k) / 64), 6 - 2.4 * Math.sin((2 * Math.PI * k) / 64)] as [number, number]), {
  height: 6.5, thickness: 0.7, closed: true, seed: 11, shading: 'cobblestone',
});

/** A wall path's mesh: its faces drawn by one material, its top (the coping) by another look of the same stones. */
function built(path: WallPath, top: WallMaterialOptions['shading']): ThreeNS.Mesh {
  const faces = material({ ...path.material });
  const coping = material({ ...path.material, shading: top });
  const mesh = new THREE.Mesh(lib.wallPathGeometry(path) as unknown as ThreeNS.BufferGeometry, [faces, coping, faces, faces]);
  mesh.castShadow = mesh.receiveShadow = true;
  return mesh;
}
const walls = [built(courtyard, 'cobblestone'), built(tower, 'castle')];
const ground = new THREE.Mesh(new THREE.PlaneGeometry(80, 80).rotateX(-Math.PI / 2), material({ seed: 3, maxLine: 3, mapping: 'world', scale: 2.5, shading: 'flagstone' }));
ground.receiveShadow = true;
scene.add(ground, ...walls);

// Physics: every stone of both walls a box, the ground a slab, balls rolled at the gate.
await RAPIER.init();
const world = new RAPIER.World({ x: 0, y: -9.81, z: 0 });
const fixed = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
world.createCollider(RAPIER.ColliderDesc.cuboid(40, 0.5, 40).setTranslation(0, -0.5, 0), fixed);
const colliders = [...lib.wallPathColliders(courtyard), ...lib.wallPathColliders(tower)];
for (const c of colliders) {
  const [x, y, z, w] = c.quaternion;
  world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center).setRotation({ x, y, z, w }), fixed);
}
const ballMesh = new THREE.Mesh(new THREE.SphereGeometry(0.25, 24, 16), new THREE.MeshStandardMaterial({ color: 0xb03a2e, roughness: 0.4 }));
const balls: { body: RAPIER.RigidBody; mesh: ThreeNS.Mesh }[] = [];
/** A ball rolled from outside towards the gate, `aim` metres off its middle. */
function roll(aim: number): void {
  const body = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(aim, 0.25, -14).setLinvel(0, 0, 7).setCcdEnabled(true));
  world.createCollider(RAPIER.ColliderDesc.ball(0.25).setRestitution(0.4), body);
  const mesh = ballMesh.clone();
  mesh.castShadow = true;
  scene.add(mesh);
  balls.push({ body, mesh });
}
const aims = [0, -0.5, 0.6, 3, -4];
let next = 0, clock = 0;

const info = document.querySelector('#info')!;
info.innerHTML = `${webgpu ? 'WebGPURenderer (stochastic-wall/tsl)' : 'WebGLRenderer (stochastic-wall/three)'}: ${colliders.length} stone colliders. <a href="?${webgpu ? '' : 'webgpu'}">${webgpu ? 'WebGL' : 'WebGPU'}</a>`;

function resize(): void {
  renderer.setSize(innerWidth, innerHeight, false);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
resize();

/** One physics step of 1/60 s, a ball rolled every two seconds (five in all). */
function step(): void {
  if (next < aims.length && clock >= next * 2) roll(aims[next++]!);
  world.step();
  clock += 1 / 60;
  for (const b of balls) {
    const t = b.body.translation(), r = b.body.rotation();
    b.mesh.position.set(t.x, t.y, t.z);
    b.mesh.quaternion.set(r.x, r.y, r.z, r.w);
  }
}
// Compile every program before the first frame rather than in it (the walls' are large).
await renderer.compileAsync(scene, camera);
// ?still: no frame loop, the page's caller steps and draws (a CPU rasteriser takes seconds a frame).
if (!query.has('still')) {
  renderer.setAnimationLoop(() => {
    step();
    renderer.render(scene, camera);
  });
}
/** The scene as the camera sees it at `width` x `height`, a PNG data URL (the tests' and the gallery's picture). */
const picture = (width: number, height: number) => drawn(THREE, renderer as ThreeNS.WebGLRenderer, scene, camera, { width, height, samples: webgpu ? 1 : 4 });
Object.assign(window, { example: { picture,  renderer, scene, camera, courtyard, tower, walls, ground, colliders, balls, world, roll, step, webgpu, ready: true } });
