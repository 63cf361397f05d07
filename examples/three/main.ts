// A small scene a game would have, in three.js (WebGLRenderer): a paved floor and two
// walls in world mapping (the back wall is two meshes that meet with no seam), a box in
// triplanar, instanced pillars (world mapping: each differs), a panel dressed with baked
// maps of a tileable wall, and the colliders of one wall drawn as wireframes. The brick
// under the pointer is named by the core: the GPU draws it, the CPU names it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createWall } from 'stochastic-wall';
import { bakeWallTextures, wallMaterial, wallWorldColliders, wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x9bb4cc);
const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
camera.position.set(4.6, 2.7, 7.4);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 1, 0);
controls.update();
const sun = new THREE.DirectionalLight(0xfff2e0, 2.4);
sun.position.set(3, 6, 4);
scene.add(sun, new THREE.HemisphereLight(0xdfe8f0, 0x6b5a48, 0.8));

// Each world-mapped look, its options kept for picking (wallWorldPoint) and colliders.
const looks = {
  floor: { seed: 3, maxLine: 3, mapping: 'world', scale: 2.5, shading: 'cobblestone' },
  walls: { seed: 7, maxLine: 3, mapping: 'world', scale: 4 },
  pillars: { seed: 11, mapping: 'world', scale: 6, shading: 'ashlar' },
  box: { seed: 5, mapping: 'triplanar', scale: 5, shading: 'flagstone' },
} satisfies Record<string, WallMaterialOptions>;

const floor = new THREE.Mesh(new THREE.PlaneGeometry(12, 12).rotateX(-Math.PI / 2), wallMaterial(looks.floor));
// The back wall from two boxes side by side: one material, cloned (uniforms of its own), no seam where they meet.
const wallMat = wallMaterial(looks.walls);
const back = [-2.5, 0.5].map((x, k) => new THREE.Mesh(new THREE.BoxGeometry(3, 2.4, 0.3).translate(1.5, 1.2, 0), k ? wallMat.clone() : wallMat));
back.forEach((m, k) => m.position.set(k ? 0.5 : -2.5, 0, -2));
const side = new THREE.Mesh(new THREE.BoxGeometry(0.3, 2.4, 4).translate(0, 1.2, 0), wallMat.clone());
side.position.set(-2.65, 0, 0);
const box = new THREE.Mesh(new THREE.BoxGeometry(0.9, 0.9, 0.9), wallMaterial(looks.box));
box.position.set(-0.5, 0.45, 3.1);
box.rotation.y = 0.5;
const pillars = new THREE.InstancedMesh(new THREE.BoxGeometry(0.4, 2.4, 0.4).translate(0, 1.2, 0), wallMaterial(looks.pillars), 3);
[-1.4, 0.9, 3.2].forEach((x, k) => pillars.setMatrixAt(k, new THREE.Matrix4().makeTranslation(x, 0, 1.6)));
scene.add(floor, ...back, side, box, pillars);

// A panel dressed with baked maps: one period of a tileable wall, repeated twice across.
const baked = bakeWallTextures(renderer, { seed: 2, maxLine: 4, shading: 'mosaic', tileable: { width: 8, height: 8 }, size: 256 });
for (const t of [baked.albedo, baked.normal, baked.roughness, baked.emission]) t.repeat.set(2, 1);
const panel = new THREE.Mesh(new THREE.PlaneGeometry(2, 1), new THREE.MeshStandardMaterial(baked.parameters));
panel.position.set(2.6, 1.1, -1.84);
scene.add(panel);

// The colliders of the left back wall's front face, in world space, as wireframes a little in front of it.
const wall = createWall({ seed: looks.walls.seed, maxLine: looks.walls.maxLine });
const colliders = wallWorldColliders(wall, new THREE.Box3().setFromObject(back[0]!), { ...looks.walls, depth: 0.3, gap: 0.01, faces: ['+z'] });
const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1));
const wires = new THREE.Group();
for (const c of colliders) {
  const line = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x40ff90 }));
  line.scale.set(2 * c.halfExtents[0], 2 * c.halfExtents[1], 2 * c.halfExtents[2]);
  line.position.set(c.center[0], c.center[1], c.center[2]);
  wires.add(line);
}
// The boxes reach 0.3 m back into the wall from its face (z = -1.85).
wires.position.set(0, 0, 0.01);
scene.add(wires);
addEventListener('keydown', (e) => e.key === 'c' && (wires.visible = !wires.visible));

// Picking: the brick under the pointer, from the core.
const walls = new Map<THREE.Object3D, { options: WallMaterialOptions; wall: ReturnType<typeof createWall> }>();
for (const [name, meshes] of [['floor', [floor]], ['walls', [...back, side]], ['pillars', [pillars]], ['box', [box]]] as const) {
  const options = looks[name];
  for (const m of meshes) walls.set(m, { options, wall: createWall({ seed: options.seed, maxLine: 'maxLine' in options ? options.maxLine : undefined }) });
}
const info = document.querySelector('#info')!;
const ray = new THREE.Raycaster();
addEventListener('pointermove', (e) => {
  ray.setFromCamera(new THREE.Vector2((e.clientX / innerWidth) * 2 - 1, 1 - (e.clientY / innerHeight) * 2), camera);
  const hit = ray.intersectObjects([...walls.keys()])[0];
  const w = hit && walls.get(hit.object);
  if (!hit?.face || !w) return;
  const normal = hit.face.normal.clone().transformDirection(hit.object.matrixWorld);
  const b = w.wall.brickAt(...wallWorldPoint(hit.point, normal, w.options));
  info.textContent = `brick (${b.i}, ${b.j}) of the ${hit.object === floor ? 'floor' : hit.object === box ? 'box' : hit.object === pillars ? 'pillars' : 'wall'}\n${(b.x1 - b.x0).toFixed(2)} x ${(b.y1 - b.y0).toFixed(2)} cells\nrandom ${b.random.toFixed(4)}\n${colliders.length} colliders (c: show or hide)`;
});

function resize(): void {
  renderer.setSize(innerWidth, innerHeight, false);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
resize();
// Compile every program before the first frame rather than in it (the wall's are large).
await renderer.compileAsync(scene, camera);
renderer.setAnimationLoop(() => renderer.render(scene, camera));
Object.assign(window, { example: { renderer, scene, camera, floor, back, box, pillars, panel, colliders, wall, ready: true } });
