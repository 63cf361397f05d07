// A lit stone wall on a three.js plane, and the brick under the pointer from the core:
// the GPU draws it, the CPU names it, and both agree.
import * as THREE from 'three';
import { createWall } from 'stochastic-wall';
import { wallMaterial, wallPoint } from 'stochastic-wall/three';

const wallOptions = { seed: 7, colors: 4, maxLine: 3 };
const options = { ...wallOptions, scale: 12 };
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(devicePixelRatio);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
camera.position.set(0.6, -0.5, 2.4);
camera.lookAt(0, 0, 0);
const light = new THREE.DirectionalLight(0xfff2e0, 2.5);
light.position.set(-2, 2, 1.5);
scene.add(light, new THREE.AmbientLight(0xffffff, 0.4));
const plane = new THREE.Mesh(new THREE.PlaneGeometry(3, 2), wallMaterial(options));
scene.add(plane);
// uv spans [0, 1]^2 on the plane: stretch uv.x so that cells stay square.
const uv = plane.geometry.getAttribute('uv');
for (let k = 0; k < uv.count; k++) uv.setX(k, uv.getX(k) * 1.5);

const wall = createWall(wallOptions);
const info = document.querySelector('#info')!;
const ray = new THREE.Raycaster();
addEventListener('pointermove', (e) => {
  ray.setFromCamera(new THREE.Vector2((e.clientX / innerWidth) * 2 - 1, 1 - (e.clientY / innerHeight) * 2), camera);
  const hit = ray.intersectObject(plane)[0];
  if (!hit?.uv) return;
  const b = wall.brickAt(...wallPoint(hit.uv, options));
  info.textContent = `brick (${b.i}, ${b.j})\n${(b.x1 - b.x0).toFixed(2)} x ${(b.y1 - b.y0).toFixed(2)} cells\nrandom ${b.random.toFixed(4)}`;
});

function resize(): void {
  renderer.setSize(innerWidth, innerHeight, false);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
resize();
renderer.setAnimationLoop(() => renderer.render(scene, camera));
Object.assign(window, { example: { renderer, scene, camera, plane, wall, ready: true } });
