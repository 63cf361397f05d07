// TSL harness: one scene (a wall plane seen at an angle, a directional and an ambient
// light) drawn three ways: wallMaterial on WebGLRenderer (the reference), and
// wallNodeMaterial on WebGPURenderer's WebGPU backend and on its WebGL2 fallback. Each is
// drawn into a render target and read back (headless Chromium on SwiftShader loses its
// WebGPU instance once a WebGPU canvas is presented), and compiled shaders are counted.
import * as THREE from 'three';
import * as GPU from 'three/webgpu';
import { wallMaterial, type WallMaterialOptions } from 'stochastic-wall/three';
import { wallNodeMaterial, type WallNodeUniforms } from 'stochastic-wall/tsl';
import { packShading, shadingOption } from '../../src/core/shading.js';

const W = 96, H = 64;

// Compiled shaders, counted where each API makes one.
const compiled = { wgsl: 0, glsl: 0 };
const createShaderModule = GPUDevice.prototype.createShaderModule;
GPUDevice.prototype.createShaderModule = function (this: GPUDevice, d: GPUShaderModuleDescriptor) {
  compiled.wgsl++;
  return createShaderModule.call(this, d);
};
const compileShader = WebGL2RenderingContext.prototype.compileShader;
WebGL2RenderingContext.prototype.compileShader = function (this: WebGL2RenderingContext, s: WebGLShader) {
  compiled.glsl++;
  return compileShader.call(this, s);
};

function scene(material: THREE.Material): { scene: THREE.Scene; camera: THREE.PerspectiveCamera } {
  const s = new THREE.Scene();
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(4, 4), material);
  plane.rotation.x = -1.0;
  s.add(plane);
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1, 2);
  s.add(light, new THREE.AmbientLight(0xffffff, 0.5));
  const camera = new THREE.PerspectiveCamera(50, W / H, 0.1, 20);
  camera.position.set(0, 0.4, 2.2);
  camera.lookAt(0, 0, 0);
  return { scene: s, camera };
}

/** Rows from the bottom, RGBA bytes, sRGB. */
type Picture = Uint8Array;

/** wallMaterial on WebGLRenderer: the canvas read back (rows from the bottom). */
function webgl(options: WallMaterialOptions): Picture {
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(W, H);
  const { scene: s, camera } = scene(wallMaterial(options));
  renderer.render(s, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(W * H * 4);
  gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
  renderer.dispose();
  return px;
}

const renderers: Partial<Record<'webgpu' | 'webgl2', GPU.WebGPURenderer>> = {};

/** A WebGPURenderer of one backend, made once. */
async function gpuRenderer(backend: 'webgpu' | 'webgl2'): Promise<GPU.WebGPURenderer> {
  let r = renderers[backend];
  if (!r) {
    r = new GPU.WebGPURenderer({ antialias: false, forceWebGL: backend === 'webgl2' });
    r.setPixelRatio(1);
    r.setSize(W, H);
    await r.init();
    renderers[backend] = r;
  }
  return r;
}

/** Draws material's scene with r into an sRGB render target and reads it back, rows from the bottom. */
async function drawInto(r: GPU.WebGPURenderer, material: THREE.Material): Promise<Picture> {
  const target = new GPU.RenderTarget(W, H, { colorSpace: THREE.SRGBColorSpace });
  const { scene: s, camera } = scene(material);
  r.setRenderTarget(target);
  r.render(s, camera);
  r.setRenderTarget(null);
  const px = new Uint8Array((await r.readRenderTargetPixelsAsync(target, 0, 0, W, H)) as Uint8Array);
  target.dispose();
  // WebGPU textures count rows from the top, GL's from the bottom.
  if ((r.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend) flipRows(px);
  return px;
}

function flipRows(px: Uint8Array): void {
  const row = W * 4, tmp = new Uint8Array(row);
  for (let y = 0; y < H / 2; y++) {
    const a = y * row, b = (H - 1 - y) * row;
    tmp.set(px.subarray(a, a + row));
    px.copyWithin(a, b, b + row);
    px.set(tmp, b);
  }
}

const luminance = (px: Picture, k: number) => 0.2126 * px[k]! + 0.7152 * px[k + 1]! + 0.0722 * px[k + 2]!;

/** How two pictures differ: mean luminance (0-255) of each, the difference of the means, the mean absolute difference per pixel. */
function compare(a: Picture, b: Picture): { meanA: number; meanB: number; meanDifference: number; pixelDifference: number } {
  let la = 0, lb = 0, d = 0;
  for (let k = 0; k < a.length; k += 4) {
    const x = luminance(a, k), y = luminance(b, k);
    la += x;
    lb += y;
    d += Math.abs(x - y);
  }
  const n = a.length / 4;
  return { meanA: la / n, meanB: lb / n, meanDifference: Math.abs(la - lb) / n, pixelDifference: d / n };
}

/** wallNodeMaterial on `backend` against wallMaterial on WebGLRenderer, the same options and scene. */
async function against(backend: 'webgpu' | 'webgl2', options: WallMaterialOptions) {
  const reference = webgl(options);
  const r = await gpuRenderer(backend);
  return compare(reference, await drawInto(r, wallNodeMaterial(options)));
}

/**
 * Shaders compiled by a first draw, then by draws after uniform changes (seed, colours,
 * maxLine of the same kind, scale, origin, a shading field of the same features), then
 * by a material whose features differ (which must compile: the count is live).
 */
async function programs(backend: 'webgpu' | 'webgl2') {
  const r = await gpuRenderer(backend);
  const count = () => (backend === 'webgpu' ? compiled.wgsl : compiled.glsl);
  const material = wallNodeMaterial({ seed: 1, colors: 4, maxLine: 5, scale: 6 });
  let before = count();
  const first = await drawInto(r, material);
  const firstDraw = count() - before;
  const u = material.userData.wall as WallNodeUniforms;
  before = count();
  u.params.value.set(99, 7, 8);
  u.scale.value = 9;
  u.origin.value.set(1000, -2000);
  const shading = packShading(shadingOption({ mortarWidth: 0.12, palette: [{ color: [0.7, 0.3, 0.2], weight: 1 }, { color: [0.3, 0.4, 0.6], weight: 1 }] }));
  u.shading.forEach((s, k) => s.value.fromArray(shading, 4 * k));
  const changed = await drawInto(r, material);
  const afterUniforms = count() - before;
  before = count();
  await drawInto(r, wallNodeMaterial({ seed: 1, shading: 'magma' }));
  const newFeatures = count() - before;
  return { firstDraw, afterUniforms, newFeatures, pictureChanged: compare(first, changed).pixelDifference };
}

/** Messages the console shows for wallMaterial and wallShaderMaterial under WebGPURenderer. */
async function mismatch(): Promise<string[]> {
  const said: string[] = [];
  const error = console.error;
  console.error = (...a: unknown[]) => void said.push(a.map(String).join(' '));
  try {
    const r = await gpuRenderer('webgpu');
    const m = wallMaterial({ seed: 2 });
    await drawInto(r, m);
    await drawInto(r, m);
    const { wallShaderMaterial } = await import('stochastic-wall/three');
    await drawInto(r, wallShaderMaterial({ seed: 2 }));
  } finally {
    console.error = error;
  }
  return said.filter((s) => s.includes('stochastic-wall'));
}

Object.assign(window, { tslTest: { against, programs, mismatch, ready: true } });
