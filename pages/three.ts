// three.js harness: the wall materials on a plane that fills an orthographic view, so
// pixel (px, py) shows uv ((px + 0.5) / size, (py + 0.5) / size), compared with the core.
import * as THREE from 'three';
import { createWall } from 'stochastic-wall';
import { wallMaterial, wallShaderMaterial, wallPoint, type WallMaterialOptions } from 'stochastic-wall/three';

const SIZE = 64;
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(SIZE, SIZE);
document.body.append(renderer.domElement);
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
camera.position.z = 2;

function draw(material: THREE.Material): Uint8Array {
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1, 2);
  scene.add(light, new THREE.AmbientLight(0xffffff, 0.5));
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/** The 'uv' view of wallShaderMaterial against the core's u, v at every pixel centre. */
function uvView(options: WallMaterialOptions): { checked: number; bad: number; first: string } {
  const px = draw(wallShaderMaterial({ ...options, view: 'uv' }));
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  let bad = 0, first = '';
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = wall.brickAt(...wallPoint({ x: (x + 0.5) / SIZE, y: (y + 0.5) / SIZE }, options));
    const k = 4 * (y * SIZE + x);
    if (Math.abs(px[k]! - byte(b.u)) > 1 || Math.abs(px[k + 1]! - byte(b.v)) > 1) {
      if (!bad) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}`;
      bad++;
    }
  }
  return { checked: SIZE * SIZE, bad, first };
}

/**
 * The lit MeshStandardMaterial: mortar pixels (core distance under the mortar width) are
 * darker than stone pixels, and stone pixels of one brick share their hue.
 */
function lit(options: WallMaterialOptions): { mortar: number; stone: number; errors: string } {
  const px = draw(wallMaterial(options));
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  let m = 0, mn = 0, s = 0, sn = 0;
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = wall.brickAt(...wallPoint({ x: (x + 0.5) / SIZE, y: (y + 0.5) / SIZE }, options));
    const k = 4 * (y * SIZE + x), l = px[k]! + px[k + 1]! + px[k + 2]!;
    if (b.distance < 0.01) (m += l), mn++;
    else if (b.distance > 0.25) (s += l), sn++;
  }
  const gl = renderer.getContext();
  return { mortar: m / mn, stone: s / sn, errors: String(gl.getError()) };
}

function badOptions(): string[] {
  return [{ scale: 0 }, { shading: { mortarWidth: 1 } }, { shading: 'marble' }, { origin: [0.5, 0] }, { colours: 4 }, { seed: null }, { antialias: 'no' }, { samples: 0 }, { anisotropy: 17 }, { samples: 2.5 }].map((o) => {
    try {
      wallMaterial(o as never);
      return 'no error';
    } catch (e) {
      return `${(e as Error).name}: ${(e as Error).message}`;
    }
  });
}

/**
 * A wall of many cells per pixel drawn filtered and point-sampled: the share of pixels
 * that differ, and the mean absolute difference between neighbouring pixels of each
 * (point samples alias: neighbours jump between stone and mortar).
 */
function antialiasing(): { differ: number; roughFiltered: number; roughPoint: number } {
  const a = draw(wallMaterial({ seed: 5, scale: 120 })), b = draw(wallMaterial({ seed: 5, scale: 120, antialias: false }));
  let differ = 0, ra = 0, rb = 0;
  for (let k = 0; k < a.length; k += 4) if (a[k] !== b[k]) differ++;
  for (let k = 4; k < a.length; k += 4) (ra += Math.abs(a[k]! - a[k - 4]!)), (rb += Math.abs(b[k]! - b[k - 4]!));
  return { differ: differ / (a.length / 4), roughFiltered: ra / (a.length / 4), roughPoint: rb / (a.length / 4) };
}

Object.assign(window, { threeTest: { uvView, lit, badOptions, antialiasing, ready: true } });
