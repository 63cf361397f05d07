// A three.js ground seen from eye height (issue 16): wallMaterial on a plane, 4 cells per
// metre, the camera 1.7 m up. Each frame is compared with the truth, the same frame drawn
// at 4 x 4 the resolution and box-filtered, in bands of distance along the pixel's ray,
// and the camera moved 1/7 cell forward: how much the far band changes, against how
// much the truth changes. ?renderer=webgpu draws the same with wallNodeMaterial on
// three's WebGPURenderer (its WebGPU backend, WGSL): the look's filter tests, held to the
// WGSL too.
import * as THREE from 'three';
import * as GPU from 'three/webgpu';
import { wallMaterial, type WallMaterialOptions } from '../src/three.js';
import { wallNodeMaterial } from '../src/tsl.js';
import { flipRows } from './rows.js';

/** Cell heights per metre, the eye's height (m), the plane's side (m), the truth's supersampling per axis. */
const CELLS = 4, EYE = 1.7, SIDE = 1000, TRUTH = 4;
/** The bands of distance (m) the error is measured in. */
const BANDS: [number, number][] = [[8, 30], [30, 150]];

const onWebGPU = new URLSearchParams(location.search).get('renderer') === 'webgpu';
const canvas = document.createElement('canvas');
document.body.append(canvas);
const renderer = onWebGPU ? null : new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer?.setPixelRatio(1);
const gpu = onWebGPU ? new GPU.WebGPURenderer({ antialias: false }) : null;
await gpu?.init();
if (gpu && !(gpu.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend) throw new Error('WebGPURenderer fell back to WebGL2: no WebGPU here');

/** The camera at eye height, yawed 25 degrees from the wall's rows and pitched 8 degrees down, `forward` metres along its heading. */
function eye(w: number, h: number, forward: number): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(50, w / h, 0.1, 2 * SIDE);
  const yaw = (25 * Math.PI) / 180;
  camera.position.set(3.3 - Math.sin(yaw) * forward, EYE, 2.1 - Math.cos(yaw) * forward);
  camera.rotation.set((-8 * Math.PI) / 180, yaw, 0, 'YXZ');
  camera.updateMatrixWorld();
  return camera;
}

/** The scene: the ground with `options`, a sun and a sky light. */
function scene(options: WallMaterialOptions): { scene: THREE.Scene; dispose(): void } {
  const s = new THREE.Scene();
  s.background = new THREE.Color(0x9bb4cc);
  // In 5 m squares: SwiftShader interpolates the UVs of a two-triangle kilometre with an
  // error of about half a pixel near the camera (measured), which would read as filter error.
  const geometry = new THREE.PlaneGeometry(SIDE, SIDE, 200, 200);
  geometry.rotateX(-Math.PI / 2);
  const o = { scale: CELLS * SIDE, seed: 11, ...options };
  const material = onWebGPU ? wallNodeMaterial(o) : wallMaterial(o);
  s.add(new THREE.Mesh(geometry, material));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(-3, 4, 2);
  s.add(sun, new THREE.HemisphereLight(0xdfe8f0, 0x6b5a48, 0.9));
  return { scene: s, dispose: () => (geometry.dispose(), material.dispose()) };
}

/** The frame of `options` at w x h, the camera `forward` metres on: RGBA8, bottom row first. */
async function draw(options: WallMaterialOptions, w: number, h: number, forward: number): Promise<Uint8Array> {
  const { scene: s, dispose } = scene(options);
  const out = new Uint8Array(w * h * 4);
  if (gpu) {
    // Into a render target (a WebGPU canvas cannot be shown headless: docs/WGSL.md), rows from the top.
    const target = new GPU.RenderTarget(w, h, { colorSpace: THREE.SRGBColorSpace });
    gpu.setRenderTarget(target);
    gpu.render(s, eye(w, h, forward));
    gpu.setRenderTarget(null);
    out.set(flipRows((await gpu.readRenderTargetPixelsAsync(target, 0, 0, w, h)) as Uint8Array, w, h));
    target.dispose();
  } else {
    renderer!.setSize(w, h, false);
    renderer!.render(s, eye(w, h, forward));
    const gl = renderer!.getContext();
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
  }
  dispose();
  return out;
}

/** The mean of each channel of an RGBA8 picture of (w n) x (h n) pixels over each n x n block: w x h RGBA, 0 to 255. */
function box(p: Uint8Array, w: number, h: number, n: number): Float64Array {
  const out = new Float64Array(w * h * 4);
  for (let y = 0; y < h * n; y++) for (let x = 0; x < w * n; x++) for (let i = 0; i < 4; i++) {
    out[4 * (Math.floor(y / n) * w + Math.floor(x / n)) + i]! += p[4 * (y * w * n + x) + i]! / (n * n);
  }
  return out;
}

/** Rec. 709 luminance (0 to 255) of each pixel of an RGBA8 picture, box-filtered `n` x `n` down to w x h. */
function luminance(p: Uint8Array, w: number, h: number, n = 1): Float64Array {
  const rgba = box(p, w, h, n);
  return Float64Array.from({ length: w * h }, (_, k) => 0.2126 * rgba[4 * k]! + 0.7152 * rgba[4 * k + 1]! + 0.0722 * rgba[4 * k + 2]!);
}

/** Each pixel's distance (m) along its centre's ray to the ground, Infinity above the horizon. */
function distances(w: number, h: number): Float64Array {
  const camera = eye(w, h, 0), v = new THREE.Vector3(), out = new Float64Array(w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    v.set(((x + 0.5) / w) * 2 - 1, ((y + 0.5) / h) * 2 - 1, 0.5).unproject(camera).sub(camera.position).normalize();
    out[y * w + x] = v.y < 0 ? EYE / -v.y : Infinity;
  }
  return out;
}

/** The mean of f(k) over the pixels k whose distance is in [lo, hi). */
function bandMean(d: Float64Array, [lo, hi]: [number, number], f: (k: number) => number): number {
  let sum = 0, n = 0;
  for (let k = 0; k < d.length; k++) if (d[k]! >= lo && d[k]! < hi) (sum += f(k)), n++;
  return sum / n;
}

/** One measurement of a material's options at w x h. */
export interface GroundErrors {
  /** Mean absolute luminance error (0 to 255) from the truth, per band. */
  error: number[];
  /** Mean luminance difference from the truth, per band (what of the error is a bias). */
  bias: number[];
  /** How much the far band changes when the camera moves 1/7 cell, over how much the truth changes. */
  motion: number;
  /** The pixels in each band. */
  pixels: number[];
}

/**
 * The errors of each of `cases` (material options, 1 sample unless they say) against the
 * truth (the default options, antialiased, at TRUTH x TRUTH the resolution, box-filtered),
 * at w x h.
 */
async function errors(base: WallMaterialOptions, cases: WallMaterialOptions[], w = 320, h = 180, bands = BANDS): Promise<GroundErrors[]> {
  const step = 1 / (7 * CELLS);
  const d = distances(w, h);
  const truth: Float64Array[] = [];
  for (const f of [0, step]) truth.push(luminance(await draw({ ...base, antialias: true }, w * TRUTH, h * TRUTH, f), w, h, TRUTH));
  const change = (a: Float64Array, b: Float64Array) => bandMean(d, BANDS[1]!, (k) => Math.abs(a[k]! - b[k]!));
  const truthMotion = change(truth[0]!, truth[1]!);
  const out: GroundErrors[] = [];
  for (const c of cases) {
    const frames: Float64Array[] = [];
    for (const f of [0, step]) frames.push(luminance(await draw({ ...base, ...c }, w, h, f), w, h));
    out.push({
      error: bands.map((band) => bandMean(d, band, (k) => Math.abs(frames[0]![k]! - truth[0]![k]!))),
      bias: bands.map((band) => bandMean(d, band, (k) => frames[0]![k]! - truth[0]![k]!)),
      motion: change(frames[0]!, frames[1]!) / truthMotion,
      pixels: bands.map(([lo, hi]) => d.filter((v) => v >= lo && v < hi).length),
    });
  }
  return out;
}

/** The frame of each of `cases` and the truth of `base`, at w x h, stacked top to bottom, as a PNG data URL (for looking, not for testing). */
async function picture(base: WallMaterialOptions, cases: WallMaterialOptions[], w = 640, h = 360): Promise<string> {
  const truth = box(await draw({ ...base, antialias: true }, w * TRUTH, h * TRUTH, 0), w, h, TRUTH);
  const frames: Uint8Array[] = [];
  for (const c of cases) frames.push(await draw({ ...base, ...c }, w, h, 0));
  frames.push(new Uint8Array(Uint8ClampedArray.from(truth).buffer));
  const c = document.createElement('canvas');
  c.width = w;
  c.height = frames.length * h;
  const g = c.getContext('2d')!;
  frames.forEach((p, n) => {
    g.putImageData(new ImageData(new Uint8ClampedArray(flipRows(p, w, h)), w, h), 0, n * h);
  });
  return c.toDataURL('image/png');
}

/** The median time (ms) of `frames` frames of `options` at w x h, each waited for by a one-pixel read (after two untimed); WebGLRenderer only (bench/tsl.ts times WebGPU). */
function frameMs(options: WallMaterialOptions, w: number, h: number, frames = 5): number {
  if (!renderer) throw new Error('frameMs times WebGLRenderer: load the page without ?renderer=webgpu');
  const { scene: s, dispose } = scene(options);
  renderer.setSize(w, h, false);
  const camera = eye(w, h, 0), gl = renderer.getContext(), px = new Uint8Array(4), times: number[] = [];
  for (let k = 0; k < frames + 2; k++) {
    const t0 = performance.now();
    renderer.render(s, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    if (k >= 2) times.push(performance.now() - t0);
  }
  dispose();
  return times.sort((a, b) => a - b)[Math.floor(times.length / 2)]!;
}

Object.assign(window, { groundTest: { ready: true, errors, picture, frameMs, BANDS } });
