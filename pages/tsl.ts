// TSL harness: one scene (a wall plane seen at an angle, a directional and an ambient
// light) drawn three ways: wallMaterial on WebGLRenderer (the reference), and
// wallNodeMaterial on WebGPURenderer's WebGPU backend and on its WebGL2 fallback. Each is
// drawn into a render target and read back (headless Chromium on SwiftShader loses its
// WebGPU instance once a WebGPU canvas is presented), and compiled shaders are counted.
import * as THREE from 'three';
import * as GPU from 'three/webgpu';
import { bakeWallTextures as bakeOnWebGL, wallMaterial, wallShaderMaterial, wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';
import { bakeWallTextures, bakeWallTexturesAsync, wallBrick, wallNodeMaterial, wallNodeViewMaterial, type WallView } from 'stochastic-wall/tsl';
import { uniform, uv, vec3 } from 'three/tsl';
import { createTileableWall, createWall, door, openingsTable, presets, windowOpening, type Wall } from 'stochastic-wall';
import { packShading, shadingOption } from '../src/core/shading.js';
import { flipRows } from './rows.js';
import { HOLED, holeScene, SIDE, type HoleShadow } from './shadows.js';
import { blocks, channelDifference } from './pictures.js';

/** A picture's size in pixels. */
type Size = { w: number; h: number };
/** The compared pictures' size. */
const SIZE: Size = { w: 96, h: 64 };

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

function scene(material: THREE.Material, size: Size): { scene: THREE.Scene; camera: THREE.PerspectiveCamera } {
  const s = new THREE.Scene();
  s.background = new THREE.Color(0x1b1a19);
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(4, 4), material);
  plane.rotation.x = -1.0;
  s.add(plane);
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1, 2);
  s.add(light, new THREE.AmbientLight(0xffffff, 0.5));
  const camera = new THREE.PerspectiveCamera(50, size.w / size.h, 0.1, 20);
  camera.position.set(0, 0.4, 2.2);
  camera.lookAt(0, 0, 0);
  return { scene: s, camera };
}

/** Rows from the bottom, RGBA bytes, sRGB. */
type Picture = Uint8Array;

/** wallMaterial on WebGLRenderer: the canvas read back (rows from the bottom). */
function webgl(options: WallMaterialOptions, size: Size): Picture {
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(size.w, size.h);
  const { scene: s, camera } = scene(wallMaterial(options), size);
  renderer.render(s, camera);
  const px = readCanvas(renderer, size.w, size.h);
  renderer.dispose();
  return px;
}

/** w x h pixels (from the bottom-left) of a WebGLRenderer's canvas. */
function readCanvas(renderer: THREE.WebGLRenderer, w: number, h: number): Picture {
  const gl = renderer.getContext();
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

const renderers: Partial<Record<'webgpu' | 'webgl2', GPU.WebGPURenderer>> = {};

/** A WebGPURenderer of one backend, made once (it draws into render targets of their own size). */
async function gpuRenderer(backend: 'webgpu' | 'webgl2'): Promise<GPU.WebGPURenderer> {
  let r = renderers[backend];
  if (!r) {
    r = new GPU.WebGPURenderer({ antialias: false, forceWebGL: backend === 'webgl2' });
    r.setPixelRatio(1);
    r.setSize(SIZE.w, SIZE.h);
    await r.init();
    renderers[backend] = r;
  }
  return r;
}

/** Draws material's scene with r into an sRGB render target of `size` and reads it back, rows from the bottom. */
async function drawInto(r: GPU.WebGPURenderer, material: THREE.Material, size: Size): Promise<Picture> {
  const { scene: s, camera } = scene(material, size);
  return drawScene(r, s, camera, size);
}

/** Draws s with r into an sRGB render target of `size` and reads it back, rows from the bottom. */
async function drawScene(r: GPU.WebGPURenderer, s: THREE.Scene, camera: THREE.Camera, { w, h }: Size): Promise<Picture> {
  const target = new GPU.RenderTarget(w, h, { colorSpace: THREE.SRGBColorSpace });
  r.setRenderTarget(target);
  r.render(s, camera);
  r.setRenderTarget(null);
  const px = new Uint8Array((await r.readRenderTargetPixelsAsync(target, 0, 0, w, h)) as Uint8Array);
  target.dispose();
  // WebGPU textures count rows from the top, GL's from the bottom.
  return isWebGPU(r) ? flipRows(px, w, h) : px;
}

/** Whether r draws with its WebGPU backend (not the WebGL2 fallback). */
const isWebGPU = (r: GPU.WebGPURenderer) => (r.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;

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
  const reference = webgl(options, SIZE);
  const r = await gpuRenderer(backend);
  return compare(reference, await drawInto(r, wallNodeMaterial(options), SIZE));
}

/** The game scenes: a mesh (and its camera) for each of the mappings and instances the three.js tests use. */
const GAME_SCENES = {
  // A box from (1, 1, 1): three faces of a world or triplanar mapping.
  box: () => new THREE.BoxGeometry(1.4, 1.4, 1.4),
  // The same box turned, scaled and moved (gameScene places it): mapping 'box'.
  turned: () => new THREE.BoxGeometry(1.4, 1.4, 1.4),
  // A column turned half round, its period's ends meeting mid-view: mapping 'cylinder'.
  column: () => new THREE.CylinderGeometry(0.8, 0.8, 1.8, 64, 1, true),
  // Two instances side by side, with wallInstanceOrigin for the 'uv' mapping.
  instances: () => {
    const g = new THREE.PlaneGeometry(1, 2);
    g.setAttribute('wallInstanceOrigin', new THREE.InstancedBufferAttribute(new Float32Array([0, 0, 1000, -77]), 2));
    return g;
  },
  // A plane and a box in one BatchedMesh, each placed and turned (batchingMatrix).
  batched: () => new THREE.BoxGeometry(0.7, 0.7, 0.7),
  // A sphere: every blend of triplanar's three projections.
  sphere: () => new THREE.SphereGeometry(0.95, 32, 16),
  // A 6 x 1.5 plane (scale [24, 6]: square cells).
  long: () => new THREE.PlaneGeometry(6, 1.5),
} as const;

/** The base classes by name: three's for WebGLRenderer, the node material twin for WebGPURenderer. */
const BASES = { lambert: [THREE.MeshLambertMaterial, GPU.MeshLambertNodeMaterial], physical: [THREE.MeshPhysicalMaterial, GPU.MeshPhysicalNodeMaterial], phong: [THREE.MeshPhongMaterial, GPU.MeshPhongNodeMaterial] } as const;

function gameScene(kind: keyof typeof GAME_SCENES, material: THREE.Material): { scene: THREE.Scene; camera: THREE.Camera } {
  const s = new THREE.Scene();
  s.background = new THREE.Color(0x1b1a19);
  const geometry = GAME_SCENES[kind]();
  let mesh: THREE.Mesh;
  if (kind === 'instances') {
    const m = new THREE.InstancedMesh(geometry, material, 2);
    m.setMatrixAt(0, new THREE.Matrix4().makeTranslation(-0.5, 0, 0));
    m.setMatrixAt(1, new THREE.Matrix4().makeTranslation(0.5, 0, 0));
    mesh = m;
  } else if (kind === 'batched') {
    const b = new THREE.BatchedMesh(2, 1000, 1000, material);
    b.setMatrixAt(b.addInstance(b.addGeometry(new THREE.PlaneGeometry(0.9, 1.2))), new THREE.Matrix4().makeTranslation(-0.6, 0.1, 0));
    b.setMatrixAt(b.addInstance(b.addGeometry(geometry)), new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(0.5, 0.6, 0)).setPosition(0.6, -0.1, 0));
    mesh = b as unknown as THREE.Mesh;
  } else mesh = new THREE.Mesh(geometry, material);
  if (kind === 'column') mesh.rotation.y = Math.PI;
  if (kind === 'turned') {
    mesh.rotation.set(0.4, 0.7, 0.2);
    mesh.scale.set(1.1, 0.7, 0.9);
    mesh.position.set(0.1, -0.05, 0.05);
  }
  s.add(mesh);
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1.5, 2);
  s.add(light, new THREE.AmbientLight(0xffffff, 0.5));
  const half = kind === 'long' ? [3, 0.75] : kind === 'box' || kind === 'turned' ? [1.2, 0.8] : [1.5, 1];
  const camera = new THREE.OrthographicCamera(-half[0]!, half[0]!, half[1]!, -half[1]!, 0.1, 20);
  camera.position.set(...((kind === 'box' || kind === 'turned' ? [5, 5, 5] : [0, 0, 5]) as [number, number, number]));
  camera.lookAt(0, 0, 0);
  return { scene: s, camera };
}

/** wallNodeMaterial on `backend` against wallMaterial on WebGLRenderer in a game scene, with `base` (a name of BASES) as both's baseMaterial; and the node material's clone. */
async function againstGame(backend: 'webgpu' | 'webgl2', kind: keyof typeof GAME_SCENES, options: WallMaterialOptions, base?: keyof typeof BASES) {
  const [glBase, nodeBase] = base ? BASES[base] : [undefined, undefined];
  const gl = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  gl.setPixelRatio(1);
  gl.setSize(SIZE.w, SIZE.h);
  const g = gameScene(kind, wallMaterial({ ...options, ...(glBase ? { baseMaterial: glBase as typeof THREE.MeshStandardMaterial } : {}) }));
  gl.render(g.scene, g.camera);
  const reference = readCanvas(gl, SIZE.w, SIZE.h);
  gl.dispose();
  const r = await gpuRenderer(backend);
  const material = wallNodeMaterial({ ...options, ...(nodeBase ? { baseMaterial: nodeBase as typeof GPU.MeshStandardNodeMaterial } : {}) });
  const n = gameScene(kind, material);
  const node = await drawScene(r, n.scene, n.camera, SIZE);
  const clone = material.clone();
  const c = gameScene(kind, clone);
  const cloned = await drawScene(r, c.scene, c.camera, SIZE);
  clone.setWall({ seed: (options.seed ?? 0) + 1 });
  const changed = await drawScene(r, c.scene, c.camera, SIZE);
  const original = await drawScene(r, n.scene, n.camera, SIZE);
  return {
    ...compare(reference, node), type: material.type, clone: compare(node, cloned).pixelDifference, cloneChanged: compare(node, changed).pixelDifference,
    originalAfter: compare(node, original).pixelDifference, ownUniforms: clone.wall.params !== material.wall.params && clone.colorNode !== material.colorNode,
  };
}

/** A 2 x 2 plane filling an orthographic view of `size`, lit by a directional and an ambient light (or the ambient alone). */
function squareScene(material: THREE.Material, ambientOnly: boolean): { scene: THREE.Scene; camera: THREE.Camera } {
  const s = new THREE.Scene();
  s.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1.5, 2);
  s.add(new THREE.AmbientLight(0xffffff, ambientOnly ? 2 : 0.5));
  if (!ambientOnly) s.add(light);
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.z = 5;
  return { scene: s, camera };
}

/** stochastic-wall/tsl's bakeWallTextures on `backend`: a plane dressed with its maps against wallNodeMaterial, one texel per pixel; and the albedo minified 8 times against its block means. */
async function bakedNode(backend: 'webgpu' | 'webgl2', shading: 'castle' | 'magma', ambientOnly: boolean) {
  const r = await gpuRenderer(backend);
  const size = { w: 64, h: 64 };
  const o = { seed: 11, colors: 5, maxLine: 4, shading, origin: [20, -6] as [number, number] };
  const baked = bakeWallTextures(r, { ...o, cells: [8 / presets[shading].aspect, 8], size: 64 });
  const dressed = squareScene(new GPU.MeshStandardNodeMaterial(baked.parameters), ambientOnly), wall = squareScene(wallNodeMaterial({ ...o, scale: 8 }), ambientOnly);
  const walled = await drawScene(r, wall.scene, wall.camera, size);
  const result = channelDifference(await drawScene(r, dressed.scene, dressed.camera, size), walled, 8);
  // Mipmaps: the albedo unlit on 8 x 8 pixels, against the means of its 8 x 8 blocks (as
  // it draws unlit at one texel per pixel: upright, whatever the texture's row order).
  const unlit = squareScene(new GPU.MeshBasicNodeMaterial({ map: baked.albedo }), true);
  const { means, centres } = blocks(await drawScene(r, unlit.scene, unlit.camera, size), 64, 64, 8);
  const minified = await drawScene(r, unlit.scene, unlit.camera, { w: 8, h: 8 });
  baked.dispose();
  // How bright the wall is lit, so that a light that lit nothing cannot pass for a match.
  const lit = walled.reduce((n, v, k) => (k % 4 === 3 ? n : n + v), 0) / (walled.length * 0.75);
  return { ...result, lit, mipAgainstMeans: channelDifference(minified, means, 8).mean, mipAgainstTexels: channelDifference(centres, means, 8).mean };
}

/**
 * Bakes on `backend` as a game calls them: the shaders a first bake compiles and a second
 * of the same kind (another seed) compiles; bakeWallTexturesAsync in slices (sliceMs so
 * small every slice shrinks to the least) against bakeWallTextures of the same options,
 * pixels that differ where each map is drawn unlit one texel a pixel and minified 8
 * times (the mipmaps); then what both say once the device (or the context) is lost.
 */
async function bakesKept(backend: 'webgpu' | 'webgl2') {
  const r = await gpuRenderer(backend);
  const count = () => (backend === 'webgpu' ? compiled.wgsl : compiled.glsl);
  const o = { seed: 3, colors: 5, maxLine: 4, cells: [10, 6], size: [80, 48] } as const;
  let before = count();
  const now = bakeWallTextures(r, o);
  const first = count() - before;
  before = count();
  bakeWallTextures(r, { ...o, seed: 4 }).dispose();
  const second = count() - before;
  let slices = 0;
  const sliced = await bakeWallTexturesAsync(r, { ...o, sliceMs: 0.001, onProgress: () => void slices++ });
  const unlit = async (t: THREE.Texture, size: Size) => {
    const { scene, camera } = squareScene(new GPU.MeshBasicNodeMaterial({ map: t }), true);
    return drawScene(r, scene, camera, size);
  };
  const differ: Record<string, number> = {};
  for (const map of ['albedo', 'normal', 'roughness', 'emission'] as const) {
    differ[map] = compare(await unlit(now[map], { w: 80, h: 48 }), await unlit(sliced[map], { w: 80, h: 48 })).pixelDifference;
  }
  differ.minified = compare(await unlit(now.albedo, { w: 10, h: 6 }), await unlit(sliced.albedo, { w: 10, h: 6 })).pixelDifference;
  now.dispose();
  sliced.dispose();
  const backendOf = r.backend as unknown as { device?: GPUDevice; gl?: WebGL2RenderingContext };
  if (backend === 'webgpu') {
    backendOf.device!.destroy();
    await backendOf.device!.lost;
  } else backendOf.gl!.getExtension('WEBGL_lose_context')!.loseContext();
  let lost = 'baked';
  try {
    bakeWallTextures(r, o);
  } catch (e) {
    lost = String(e);
  }
  const lostAsync = await bakeWallTexturesAsync(r, o).then(() => 'baked', (e) => String(e));
  return { first, second, slices, differ, lost, lostAsync };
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
  const first = await drawInto(r, material, SIZE);
  const firstDraw = count() - before;
  const u = material.wall;
  before = count();
  u.params.value.set(99, 7, 8);
  u.scale.value.set(9, 9);
  u.origin.value.set(1000, -2000);
  const look = { mortarWidth: 0.12, palette: [{ color: [0.7, 0.3, 0.2], weight: 1 }, { color: [0.3, 0.4, 0.6], weight: 1 }] } as const;
  const shading = packShading(shadingOption(look));
  u.shading.forEach((s, k) => s.value.fromArray(shading, 4 * k));
  const changed = await drawInto(r, material, SIZE);
  const afterUniforms = count() - before;
  // A material made with those options from the start draws what the changed one draws.
  const fresh = await drawInto(r, wallNodeMaterial({ seed: 99, colors: 7, maxLine: 8, scale: 9, origin: [1000, -2000], shading: look }), SIZE);
  before = count();
  await drawInto(r, wallNodeMaterial({ seed: 1, shading: 'magma' }), SIZE);
  const newFeatures = count() - before;
  return { firstDraw, afterUniforms, newFeatures, pictureChanged: compare(first, changed).pixelDifference, fromScratch: compare(fresh, changed).pixelDifference };
}

/** Messages the console shows for wallMaterial and wallShaderMaterial under WebGPURenderer. */
async function mismatch(): Promise<string[]> {
  const said: string[] = [];
  const error = console.error;
  console.error = (...a: unknown[]) => void said.push(a.map(String).join(' '));
  try {
    const r = await gpuRenderer('webgpu');
    const m = wallMaterial({ seed: 2 });
    await drawInto(r, m, SIZE);
    await drawInto(r, m, SIZE);
    const { wallShaderMaterial } = await import('stochastic-wall/three');
    await drawInto(r, wallShaderMaterial({ seed: 2 }), SIZE);
  } finally {
    console.error = error;
  }
  return said.filter((s) => s.includes('stochastic-wall'));
}

/**
 * Frame times (ms, each from the draw to a 1-pixel read-back that waits for it) of the
 * scene at width x height: wallMaterial on WebGLRenderer and wallNodeMaterial on both
 * backends of WebGPURenderer, `frames` frames each, interleaved, after one to compile.
 */
async function frameMs(options: WallMaterialOptions, width: number, height: number, frames: number): Promise<Record<string, number[]>> {
  const size = { w: width, h: height };
  const gl = new THREE.WebGLRenderer({ antialias: false });
  gl.setPixelRatio(1);
  gl.setSize(width, height);
  const reference = scene(wallMaterial(options), size);
  const gpus = await Promise.all((['webgpu', 'webgl2'] as const).map(async (b) => {
    const r = await gpuRenderer(b);
    return { name: b, r, target: new GPU.RenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace }), ...scene(wallNodeMaterial(options), size) };
  }));
  const out: Record<string, number[]> = { 'three.js WebGLRenderer, wallMaterial (GLSL)': [], 'WebGPURenderer, WebGPU backend, wallNodeMaterial (WGSL)': [], 'WebGPURenderer, WebGL2 backend, wallNodeMaterial (GLSL)': [] };
  const [a, b, c] = Object.values(out) as [number[], number[], number[]];
  for (let f = -1; f < frames; f++) {
    let t = performance.now();
    gl.render(reference.scene, reference.camera);
    readCanvas(gl, 1, 1);
    if (f >= 0) a.push(performance.now() - t);
    for (const [k, g] of gpus.entries()) {
      t = performance.now();
      g.r.setRenderTarget(g.target);
      g.r.render(g.scene, g.camera);
      g.r.setRenderTarget(null);
      await g.r.readRenderTargetPixelsAsync(g.target, 0, 0, 1, 1);
      if (f >= 0) (k === 0 ? b : c).push(performance.now() - t);
    }
  }
  gl.dispose();
  for (const g of gpus) g.target.dispose();
  return out;
}

/**
 * What the wall itself costs on each renderer (issue 33's table): the tilted plane of
 * `scene` drawn at width x height with each mapping ('uv' at 6 cells across the plane,
 * 'world' and 'triplanar' at the same density), by wallMaterial on WebGLRenderer and by
 * wallNodeMaterial on WebGPURenderer's two backends, and the same plane drawn with a
 * 256 x 256 mipmapped texture by three's own MeshStandardMaterial (or its node twin): the
 * baseline, whose frame is what three costs without the wall. Frames are interleaved; the
 * first of each (compiling) is kept apart. Frame ms by renderer, then by material.
 */
async function costTable(width: number, height: number, frames: number): Promise<Record<string, Record<string, { first: number; frames: number[] }>>> {
  const size = { w: width, h: height };
  const texels = new Uint8Array(256 * 256 * 4).map((_, k) => (k % 4 === 3 ? 255 : (k * 2654435761) >>> 24));
  const texture = () => {
    const t = new THREE.DataTexture(texels, 256, 256);
    t.colorSpace = THREE.SRGBColorSpace;
    t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.generateMipmaps = true;
    t.minFilter = THREE.LinearMipmapLinearFilter;
    t.needsUpdate = true;
    return t;
  };
  const wall = (mapping: 'uv' | 'world' | 'triplanar') => ({ seed: 3, mapping, scale: mapping === 'uv' ? 6 : 1.5 });
  const kinds = ['texture', 'uv', 'world', 'triplanar'] as const;
  const gl = new THREE.WebGLRenderer({ antialias: false });
  gl.setPixelRatio(1);
  gl.setSize(width, height);
  type Drawer = { name: string; draw(k: (typeof kinds)[number]): Promise<void>; scenes: Record<string, { scene: THREE.Scene; camera: THREE.Camera }> };
  const drawers: Drawer[] = [{
    name: 'WebGLRenderer',
    scenes: Object.fromEntries(kinds.map((k) => [k, scene(k === 'texture' ? new THREE.MeshStandardMaterial({ map: texture() }) : wallMaterial(wall(k)), size)])),
    async draw(k) {
      gl.render(this.scenes[k]!.scene, this.scenes[k]!.camera);
      readCanvas(gl, 1, 1);
    },
  }];
  for (const b of ['webgpu', 'webgl2'] as const) {
    const r = await gpuRenderer(b), target = new GPU.RenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace });
    drawers.push({
      name: `WebGPURenderer, ${b === 'webgpu' ? 'WebGPU' : 'WebGL2'} backend`,
      scenes: Object.fromEntries(kinds.map((k) => [k, scene(k === 'texture' ? new GPU.MeshStandardNodeMaterial({ map: texture() }) : wallNodeMaterial(wall(k)), size)])),
      async draw(k) {
        r.setRenderTarget(target);
        r.render(this.scenes[k]!.scene, this.scenes[k]!.camera);
        r.setRenderTarget(null);
        await r.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
      },
    });
  }
  const out: Record<string, Record<string, { first: number; frames: number[] }>> = {};
  for (const d of drawers) out[d.name] = Object.fromEntries(kinds.map((k) => [k, { first: 0, frames: [] as number[] }]));
  for (let f = -1; f < frames; f++) {
    for (const k of kinds) {
      for (const d of drawers) {
        const t = performance.now();
        await d.draw(k);
        const ms = performance.now() - t, o = out[d.name]![k]!;
        if (f < 0) o.first = ms;
        else o.frames.push(ms);
      }
    }
  }
  gl.dispose();
  return out;
}

/** The fragment shader three builds for wallNodeMaterial(options) on `backend` (for profiling). */
async function nodeShader(backend: 'webgpu' | 'webgl2', options: WallMaterialOptions): Promise<string> {
  const r = await gpuRenderer(backend);
  const { scene: s, camera } = scene(wallNodeMaterial(options), SIZE);
  const mesh = s.children.find((c) => (c as THREE.Mesh).isMesh)!;
  const code = await (r as unknown as { debug: { getShaderAsync(s: THREE.Scene, c: THREE.Camera, o: THREE.Object3D): Promise<{ fragmentShader: string }> } }).debug.getShaderAsync(s, camera, mesh);
  return code.fragmentShader;
}

/** The scene on the three renderers side by side (WebGLRenderer's wallMaterial, then wallNodeMaterial on WebGPU and on WebGL2), a PNG data URL. */
async function picture(options: WallMaterialOptions, width: number, height: number): Promise<string> {
  const size = { w: width, h: height };
  const pictures = [webgl(options, size), ...(await Promise.all((['webgpu', 'webgl2'] as const).map(async (b) => drawInto(await gpuRenderer(b), wallNodeMaterial(options), size))))];
  const canvas = document.createElement('canvas');
  canvas.width = 3 * width + 2 * 4;
  canvas.height = height;
  const g = canvas.getContext('2d')!;
  g.fillStyle = '#1b1a19';
  g.fillRect(0, 0, canvas.width, canvas.height);
  pictures.forEach((px, i) => {
    g.putImageData(new ImageData(new Uint8ClampedArray(flipRows(px, width, height)), width, height), i * (width + 4), 0);
  });
  return canvas.toDataURL('image/png');
}

/**
 * wallNodeViewMaterial on WebGPURenderer's WebGPU backend: six of its views side by side
 * (shaded, bricks, uv, distance, normal, height), each of the same tileable wall (a 12 x
 * 8-cell period) laid around a window, two periods across and up (the window repeats
 * with the period), seen straight on; holes show the page's background. A PNG data URL.
 */
async function viewsPicture(side: number): Promise<string> {
  const r = await gpuRenderer('webgpu');
  const views = ['shaded', 'bricks', 'uv', 'distance', 'normal', 'height'] as const;
  const wall = createTileableWall({ seed: 8, colors: 5, maxLine: 3, width: 12, height: 8, openings: windowOpening({ x: 4, y: 2, width: 2.5, height: 3.2 }) });
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.z = 2;
  const canvas = document.createElement('canvas');
  canvas.width = views.length * (side + 4) - 4;
  canvas.height = side;
  const g = canvas.getContext('2d')!;
  g.fillStyle = '#1b1a19';
  g.fillRect(0, 0, canvas.width, canvas.height);
  for (const [i, view] of views.entries()) {
    const material = wallNodeViewMaterial({ seed: 8, colors: 5, maxLine: 3, scale: [24, 16], origin: [0, 0], tileable: wall, openings: wall, view, shading: 'castle' });
    r.setClearColor(0x1b1a19, 1);
    const px = await drawScene(r, new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2 * (16 / 24)), material)), camera, { w: side, h: side });
    g.putImageData(new ImageData(new Uint8ClampedArray(flipRows(px, side, side)), side, side), i * (side + 4), 0);
  }
  return canvas.toDataURL('image/png');
}

/**
 * README's WebGPU example, run as written (its imports given here), then its scene drawn
 * into a render target at its canvas's size: the backend it chose, the picture's distinct
 * colours and mean luminance. On a page without navigator.gpu it falls back to WebGL2 and
 * shows its canvas; with WebGPU its animation loop is not started, since presenting a
 * WebGPU canvas loses headless SwiftShader's WebGPU instance (docs/WGSL.md).
 */
async function readme(code: string): Promise<{ backend: string; distinct: number; mean: number; frames: number }> {
  let frames = 0;
  class Renderer extends GPU.WebGPURenderer {
    override async setAnimationLoop(loop: ((time: DOMHighResTimeStamp, frame?: XRFrame) => void) | null): Promise<void> {
      if (!navigator.gpu) return super.setAnimationLoop(loop && ((t, f) => (frames++, loop(t, f))));
    }
  }
  const body = `${code.replace(/^import .*$/gm, '')}\nreturn { renderer, scene, camera };`;
  const AsyncFunction = (async () => {}).constructor as new (...args: string[]) => (...a: unknown[]) => Promise<{ renderer: GPU.WebGPURenderer; scene: THREE.Scene; camera: THREE.Camera }>;
  const { renderer, scene: s, camera } = await new AsyncFunction('THREE', 'wallNodeMaterial', body)({ ...GPU, WebGPURenderer: Renderer }, wallNodeMaterial);
  await renderer.init();
  if (!navigator.gpu) await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  const size = renderer.getSize(new THREE.Vector2());
  const px = await drawScene(renderer, s, camera, { w: size.x, h: size.y });
  const seen = new Set<number>();
  let sum = 0;
  for (let k = 0; k < px.length; k += 4) {
    seen.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
    sum += luminance(px, k);
  }
  return { backend: isWebGPU(renderer) ? 'webgpu' : 'webgl2', distinct: seen.size, mean: sum / (px.length / 4), frames };
}

/**
 * wallBrick (the TSL node function) in a node material of our own: a plane filling an
 * orthographic view, each pixel the brick's random value at uv * scale, drawn into a
 * linear render target and compared with the core's brickAt at the pixel's centre
 * (8 bits: within one level). Pixels within 1e-4 cells of a side are not counted: the
 * rasteriser's uv there is not the exact centre.
 */
async function brickNode(backend: 'webgpu' | 'webgl2', c: { seed: number; colors: number; maxLine: number; scale: number; origin: [number, number] }) {
  const r = await gpuRenderer(backend);
  const S = 64;
  const material = new GPU.MeshBasicNodeMaterial();
  const k = wallBrick({ origin: uniform(new THREE.Vector2(...c.origin)), local: uv().mul(c.scale), params: uniform(new THREE.Vector3(c.seed, c.colors, c.maxLine === Infinity ? 0 : c.maxLine)) });
  material.colorNode = vec3((k as unknown as { element(i: number): { z: never } }).element(1).z);
  const s = new THREE.Scene();
  s.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.z = 2;
  const target = new GPU.RenderTarget(S, S);
  r.setRenderTarget(target);
  r.render(s, camera);
  r.setRenderTarget(null);
  const read = new Uint8Array((await r.readRenderTargetPixelsAsync(target, 0, 0, S, S)) as Uint8Array);
  const px = isWebGPU(r) ? flipRows(read, S, S) : read;
  target.dispose();
  const wall = createWall({ seed: c.seed, colors: c.colors, maxLine: c.maxLine });
  let checked = 0, bad = 0, first = '';
  for (let y = 0; y < S; y++) for (let x = 0; x < S; x++) {
    const b = wall.brickAt(c.origin[0] + ((x + 0.5) / S) * c.scale, c.origin[1] + ((y + 0.5) / S) * c.scale);
    if (b.distance < 1e-4) continue;
    checked++;
    const got = px[4 * (y * S + x)]!, want = Math.round(b.random * 255);
    if (Math.abs(got - want) > 1) {
      if (!bad) first = `pixel (${x}, ${y}): got ${got}, want ${want}`;
      bad++;
    }
  }
  return { checked, bad, first };
}

/**
 * A wall laid around a facade (a door with quoins, a window, a plaque, small overlapping
 * holes) in the 8 x 8 cells a 64 x 64 plane shows from `origin`, against the core at
 * every pixel centre: wallBrick's random value in a node material of our own (the core's
 * pieces; kind 1 exactly in the holes), the lit wallNodeMaterial with its holes
 * discarded (the target's clear alpha 0 shows), and the baked albedo's alpha.
 */
async function laidNode(backend: 'webgpu' | 'webgl2', c: { seed: number; colors: number; maxLine: number; origin: [number, number] }) {
  const r = await gpuRenderer(backend);
  const S = 64, cells = 8, [ox, oy] = c.origin;
  const wall = createWall({ seed: c.seed, colors: c.colors, maxLine: c.maxLine, openings: [
    ...door({ x: ox + 0.8, y: oy + 0.3, width: 1.6, height: 4, jambs: true }),
    ...windowOpening({ x: ox + 4.6, y: oy + 3.1, width: 1.5, height: 1.6 }),
    { x0: ox + 2.5, y0: oy + 6, x1: ox + 5.5, y1: oy + 6.8, kind: 'stone' },
    { x0: ox + 5, y0: oy + 0.5, x1: ox + 6.4, y1: oy + 2 },
    { x0: ox + 6, y0: oy + 1.2, x1: ox + 7.6, y1: oy + 2.6, kind: 'stone' },
  ] });
  const draw = async (material: THREE.Material) => {
    const s = new THREE.Scene();
    s.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
    s.add(new THREE.AmbientLight(0xffffff, 1));
    const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
    camera.position.z = 2;
    const target = new GPU.RenderTarget(S, S);
    r.setRenderTarget(target);
    r.setClearColor(0x000000, 0);
    r.render(s, camera);
    r.setRenderTarget(null);
    const read = new Uint8Array((await r.readRenderTargetPixelsAsync(target, 0, 0, S, S)) as Uint8Array);
    target.dispose();
    return isWebGPU(r) ? flipRows(read, S, S) : read;
  };
  const out: Record<string, { checked: number; bad: number; holes: number; first: string }> = {};
  const check = (name: string, px: Uint8Array, want: (b: ReturnType<typeof wall.brickAt>, k: number) => string | null, world = false) => {
    let bad = 0, holes = 0, first = '';
    for (let y = 0; y < S; y++) for (let x = 0; x < S; x++) {
      // A castle cell is as wide as it is high: 8 cells over the plane's UVs either way
      // (the plane spans world [-1, 1]^2 facing +z: 'world' at 4 a unit from the centre).
      const at: [number, number] = world ? wallWorldPoint({ x: -1 + (2 * (x + 0.5)) / S, y: -1 + (2 * (y + 0.5)) / S, z: 0 }, { x: 0, y: 0, z: 1 }, { mapping: 'world', scale: 4, origin: [ox + 4, oy + 4] }) : [ox + ((x + 0.5) / S) * cells, oy + ((y + 0.5) / S) * cells];
      const b = wall.brickAt(...at), k = 4 * (y * S + x);
      holes += +(b.kind === 'hole');
      const wrong = want(b, k);
      if (wrong && !bad++) first = `pixel (${x}, ${y}): ${wrong}`;
    }
    out[name] = { checked: S * S, bad, holes, first };
  };
  // The core's pieces: each pixel's random value, its kind in green (0 stone, 1 hole, 2 fill: 0, 127, 255).
  const mine = new GPU.MeshBasicNodeMaterial();
  const k = wallBrick({ origin: uniform(new THREE.Vector2(ox, oy)), local: uv().mul(cells), params: uniform(new THREE.Vector3(c.seed, c.colors, c.maxLine === Infinity ? 0 : c.maxLine)), openings: openingsTable(wall) });
  const col = (i: number) => (k as unknown as { element(i: number): { x: never; z: never } }).element(i);
  mine.colorNode = vec3(col(1).z, (col(3).x as unknown as { mul(v: number): never }).mul(0.5), 0);
  const pieces = await draw(mine);
  check('pieces', pieces, (b, k) => {
    if (b.distance < 1e-4) return null;
    const kind = { stone: 0, hole: 1, fill: 2 }[b.kind];
    return Math.abs(pieces[k]! - Math.round(b.random * 255)) > 1 || Math.abs(pieces[k + 1]! - Math.round(kind * 127.5)) > 1 ? `got ${pieces[k]}, ${pieces[k + 1]}, want ${Math.round(b.random * 255)}, kind ${b.kind}` : null;
  });
  const options = { seed: c.seed, colors: c.colors, maxLine: c.maxLine, origin: c.origin, scale: cells, openings: wall };
  const lit = await draw(wallNodeMaterial(options));
  const alpha = (px: Uint8Array) => (b: ReturnType<typeof wall.brickAt>, k: number) => (b.kind === 'hole' ? (px[k + 3] === 0 ? null : `alpha ${px[k + 3]} in a hole`) : px[k + 3] !== 255 ? `alpha ${px[k + 3]} on stone` : null);
  check('lit', lit, alpha(lit));
  const world = await draw(wallNodeMaterial({ ...options, mapping: 'world', scale: 4, origin: [ox + 4, oy + 4] }));
  check('world', world, alpha(world), true);
  const baked = bakeWallTextures(r, { seed: c.seed, colors: c.colors, maxLine: c.maxLine, origin: c.origin, cells: [cells, cells], size: S, openings: wall });
  const read = new Uint8Array((await r.readRenderTargetPixelsAsync(baked.targets.albedo, 0, 0, S, S)) as Uint8Array);
  // The bake draws its region from the top (tsl/bake.ts): texel rows from the bottom in WebGPU's memory, from the top in GL's.
  const albedo = isWebGPU(r) ? read : flipRows(read, S, S);
  check('baked', albedo, (b, k) => ((b.kind === 'hole') === (albedo[k + 3] === 0) && (albedo[k + 3] === 0 || albedo[k + 3] === 255) ? null : `alpha ${albedo[k + 3]} for ${b.kind}`));
  out.baked!.bad += baked.parameters.alphaTest === 0.5 ? 0 : 1;
  baked.dispose();
  return out;
}

/**
 * A tileable wall (12 x 8 cells a period), plain and laid around a hole and a set stone
 * that repeat with it, seen over 24 x 24 cells from `origin` (three periods across, two
 * up, none of their sides on the plane's): wallBrick's value and kind at every pixel
 * centre against the core's, and wallNodeMaterial's holes (alpha 0 exactly there).
 */
async function tileableNode(backend: 'webgpu' | 'webgl2', c: { origin: [number, number] }) {
  const r = await gpuRenderer(backend);
  const S = 96, cells = 24, [ox, oy] = c.origin, w = { seed: 5, colors: 5, maxLine: 3 };
  const plain = createTileableWall({ ...w, width: 12, height: 8 });
  const laid = createTileableWall({ ...w, width: 12, height: 8, openings: [{ x0: 2.25, y0: 1, x1: 4.5, y1: 4.5 }, { x0: 7, y0: 5, x1: 10.5, y1: 5.6, kind: 'stone' }] });
  const draw = async (material: THREE.Material) => {
    const target = new GPU.RenderTarget(S, S);
    r.setRenderTarget(target);
    r.setClearColor(0x000000, 0);
    const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
    camera.position.z = 2;
    r.render(new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material), new THREE.AmbientLight(0xffffff, 1)), camera);
    r.setRenderTarget(null);
    const read = new Uint8Array((await r.readRenderTargetPixelsAsync(target, 0, 0, S, S)) as Uint8Array);
    target.dispose();
    return isWebGPU(r) ? flipRows(read, S, S) : read;
  };
  const out: Record<string, { checked: number; bad: number; holes: number; first: string }> = {};
  const check = (name: string, wall: Wall, px: Uint8Array, want: (b: ReturnType<Wall['brickAt']>, k: number) => string | null) => {
    let checked = 0, bad = 0, holes = 0, first = '';
    for (let y = 0; y < S; y++) for (let x = 0; x < S; x++) {
      const b = wall.brickAt(ox + ((x + 0.5) / S) * cells, oy + ((y + 0.5) / S) * cells);
      if (b.distance < 1e-4) continue;
      checked++;
      holes += +(b.kind === 'hole');
      const wrong = want(b, 4 * (y * S + x));
      if (wrong && !bad++) first = `pixel (${x}, ${y}): ${wrong}`;
    }
    out[name] = { checked, bad, holes, first };
  };
  for (const [name, wall] of [['plain', plain], ['laid', laid]] as const) {
    const mine = new GPU.MeshBasicNodeMaterial();
    const k = wallBrick({ origin: uniform(new THREE.Vector2(ox, oy)), local: uv().mul(cells), params: uniform(new THREE.Vector3(w.seed, w.colors, w.maxLine)), tileable: wall, openings: openingsTable(wall) });
    const col = (i: number) => (k as unknown as { element(i: number): { x: never; z: never } }).element(i);
    mine.colorNode = vec3(col(1).z, (col(3).x as unknown as { mul(v: number): never }).mul(0.5), 0);
    const px = await draw(mine);
    check(name, wall, px, (b, k) => {
      const kind = { stone: 0, hole: 1, fill: 2 }[b.kind];
      return Math.abs(px[k]! - Math.round(b.random * 255)) > 1 || Math.abs(px[k + 1]! - Math.round(kind * 127.5)) > 1 ? `got ${px[k]}, ${px[k + 1]}, want ${Math.round(b.random * 255)}, kind ${b.kind}` : null;
    });
  }
  const lit = await draw(wallNodeMaterial({ ...w, origin: c.origin, scale: cells, tileable: laid, openings: laid }));
  check('lit', laid, lit, (b, k) => (b.kind === 'hole' ? (lit[k + 3] === 0 ? null : `alpha ${lit[k + 3]} in a hole`) : lit[k + 3] !== 255 ? `alpha ${lit[k + 3]} on stone` : null));
  return out;
}

/**
 * wallNodeViewMaterial on `backend` against wallShaderMaterial on WebGLRenderer, view by
 * view: the tilted plane of `scene` (uv mapping, filtered), and a flat 8 x 8-cell square
 * seen straight on (64 x 64 pixels) of a wall laid around a door, in the bricks view.
 * There each pixel away from the joints is checked against the core: one colour a piece,
 * the pieces' colours nearly all different, alpha 0 exactly in the hole.
 */
async function viewsNode(backend: 'webgpu' | 'webgl2', views: readonly WallView[]) {
  const r = await gpuRenderer(backend);
  const gl = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  gl.setPixelRatio(1);
  // The mean channel difference, and the share of pixels off by more than 2 in a channel
  // (on a joint, where the two backends' interpolated uv may put the centre either side).
  const channels = (a: Picture, b: Picture) => {
    let off = 0, sum = 0;
    for (let k = 0; k < a.length; k += 4) {
      const d = [0, 1, 2].map((c) => Math.abs(a[k + c]! - b[k + c]!));
      sum += d[0]! + d[1]! + d[2]!;
      off += +(Math.max(...d) > 2);
    }
    return { off: off / (a.length / 4), mean: sum / ((a.length * 3) / 4) };
  };
  const out: { views: Record<string, { off: number; mean: number; distinct: number }>; bricks: { checked: number; bad: number; holes: number; first: string; pieces: number; colours: number } } = { views: {}, bricks: { checked: 0, bad: 0, holes: 0, first: '', pieces: 0, colours: 0 } };
  const o = { seed: 4, colors: 5, maxLine: 3, shading: 'castle' as const };
  gl.setSize(SIZE.w, SIZE.h);
  for (const view of views) {
    const { scene: s, camera } = scene(wallShaderMaterial({ ...o, view }), SIZE);
    gl.render(s, camera);
    const a = readCanvas(gl, SIZE.w, SIZE.h), b = await drawInto(r, wallNodeViewMaterial({ ...o, view }), SIZE);
    const distinct = new Set<number>();
    for (let k = 0; k < b.length; k += 4) distinct.add((b[k]! << 16) | (b[k + 1]! << 8) | b[k + 2]!);
    out.views[view] = { ...channels(a, b), distinct: distinct.size };
  }
  // The bricks of a laid wall, straight on, near 2^22.
  const S = 64, cells = 8, ox = 2 ** 22 + 3, oy = -(2 ** 22) + 5;
  const wall = createWall({ seed: o.seed, colors: o.colors, maxLine: o.maxLine, openings: door({ x: ox + 2.2, y: oy + 0.4, width: 1.8, height: 3.6, jambs: true }) });
  const flat = (material: THREE.Material) => new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.z = 2;
  const options = { ...o, origin: [ox, oy] as [number, number], scale: cells, openings: wall };
  gl.setSize(S, S);
  gl.setClearColor(0x000000, 0);
  gl.render(flat(wallShaderMaterial({ ...options, view: 'bricks' })), camera);
  const want = readCanvas(gl, S, S);
  r.setClearColor(0x000000, 0);
  const px = await drawScene(r, flat(wallNodeViewMaterial({ ...options, view: 'bricks' })), camera, { w: S, h: S });
  const colourOf = new Map<string, number>();
  const b = out.bricks;
  for (let y = 0; y < S; y++) for (let x = 0; x < S; x++) {
    const brick = wall.brickAt(ox + ((x + 0.5) / S) * cells, oy + ((y + 0.5) / S) * cells), k = 4 * (y * S + x);
    const rgb = (px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!, key = `${brick.id}/${brick.piece}`;
    let wrong: string | null = null;
    if (brick.kind === 'hole') (b.holes++, (wrong = px[k + 3] === 0 ? null : `alpha ${px[k + 3]} in the hole`));
    else if (px[k + 3] !== 255) wrong = `alpha ${px[k + 3]} on ${brick.kind}`;
    else if (brick.distance > 0.05) {
      if (!colourOf.has(key)) colourOf.set(key, rgb);
      if (colourOf.get(key) !== rgb) wrong = `piece ${key} in two colours`;
      else if ([0, 1, 2].some((c) => Math.abs(px[k + c]! - want[k + c]!) > 1)) wrong = `${[...px.subarray(k, k + 3)]} where wallShaderMaterial draws ${[...want.subarray(k, k + 3)]}`;
    } else continue;
    b.checked++;
    if (wrong && !b.bad++) b.first = `pixel (${x}, ${y}): ${wrong}`;
  }
  b.pieces = colourOf.size;
  b.colours = new Set(colourOf.values()).size;
  gl.dispose();
  return out;
}

/** wallNodeMaterial drawn by three's WebGLRenderer: what the render throws. */
function nodeOnWebGL(): string {
  const renderer = new THREE.WebGLRenderer();
  try {
    const scene = new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), wallNodeMaterial({ seed: 2 })));
    renderer.render(scene, new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10).translateZ(2));
    return 'drew';
  } catch (e) {
    return String(e);
  } finally {
    renderer.dispose();
  }
}

/**
 * The hole-shadow scene (pages/shadows.ts) on WebGPURenderer under the directional light:
 * the ground's red on a plain wall and on the wall laid around the hole. The node
 * material's holes are its maskNode, which three's shadow pass applies too.
 */
async function holeShadowsNode(backend: 'webgpu' | 'webgl2') {
  const r = await gpuRenderer(backend);
  r.shadowMap.enabled = true;
  r.shadowMap.type = THREE.BasicShadowMap;
  const out: Record<string, HoleShadow> = {};
  for (const openings of [null, HOLED]) {
    const material = wallNodeMaterial({ openings, seed: 5, scale: 4, origin: [-2, 0] });
    const { scene, light, camera, read } = holeScene(material, new GPU.MeshLambertNodeMaterial({ color: 0xffffff }), 'directional');
    out[openings ? 'laid' : 'plain'] = read(await drawScene(r, scene, camera, { w: SIDE, h: SIDE }));
    material.dispose();
    light.shadow.map?.dispose();
  }
  r.shadowMap.enabled = false;
  return out;
}

/**
 * The two bakes of the same options, stochastic-wall/three's on a WebGLRenderer and
 * stochastic-wall/tsl's on WebGPURenderer (`backend`), each texture drawn unlit at one
 * texel a pixel (as it samples, rows from the bottom): how far apart their albedo, normal
 * and occlusion-roughness bytes are, and each texture's anisotropy and wrapping, for
 * every `wrap`. Then each bake's albedo on a plane that samples it twice across
 * (repeat 2): its right half against its left half, as the wrap says (the same, mirrored,
 * or the last column).
 */
async function bakeParity(backend: 'webgpu' | 'webgl2', tileable: boolean) {
  const r = await gpuRenderer(backend);
  const gl = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  gl.setPixelRatio(1);
  // A tileable wall's bake is its one period: the edge map drawn by each library.
  const S = 32, wall = { seed: 6, colors: 5, maxLine: 3 };
  const o = { ...wall, size: S, ...(tileable ? { tileable: createTileableWall({ ...wall, width: 4, height: 6 }) } : { cells: [4, 4] as [number, number] }) };
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.z = 5;
  const onGL = (t: THREE.Texture, w: number) => {
    gl.setSize(w, S);
    const scene = new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.MeshBasicMaterial({ map: t })));
    gl.render(scene, camera);
    return readCanvas(gl, w, S);
  };
  const onGPU = (t: THREE.Texture, w: number) => drawScene(r, new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new GPU.MeshBasicNodeMaterial({ map: t }))), camera, { w, h: S });
  const out: { maps: Record<string, { worst: number; share: number }>; textures: Record<string, string>; halves: Record<string, number> } = { maps: {}, textures: {}, halves: {} };
  for (const wrap of ['clamp', 'repeat', 'mirror'] as const) {
    const a = bakeOnWebGL(gl, { ...o, wrap }), b = bakeWallTextures(r, { ...o, wrap });
    for (const map of ['albedo', 'normal', 'roughness'] as const) {
      const [ta, tb] = [a[map], b[map]];
      out.textures[`${wrap} ${map}`] = `${ta.anisotropy}/${ta.wrapS}/${ta.wrapT} ${tb.anisotropy}/${tb.wrapS}/${tb.wrapT}`;
      if (wrap !== 'clamp') continue;
      const pa = onGL(ta, S), pb = await onGPU(tb, S);
      let worst = 0, differ = 0;
      for (let k = 0; k < pa.length; k++) {
        if (k % 4 === 3) continue;
        const d = Math.abs(pa[k]! - pb[k]!);
        worst = Math.max(worst, d);
        differ += +(d > 0);
      }
      out.maps[map] = { worst, share: differ / ((pa.length * 3) / 4) };
    }
    // Twice across: 2S pixels, the texture's two copies side by side.
    for (const [who, t, draw] of [['three', a.albedo, onGL], ['tsl', b.albedo, onGPU]] as const) {
      t.repeat.set(2, 1);
      const px = await draw(t as never, 2 * S);
      t.repeat.set(1, 1);
      let bad = 0;
      for (let y = 0; y < S; y++) {
        for (let x = 0; x < S; x++) {
          const right = 4 * (y * 2 * S + S + x), left = 4 * (y * 2 * S + (wrap === 'repeat' ? x : wrap === 'mirror' ? S - 1 - x : S - 1));
          for (let c = 0; c < 3; c++) bad = Math.max(bad, Math.abs(px[right + c]! - px[left + c]!));
        }
      }
      out.halves[`${who} ${wrap}`] = bad;
    }
    a.dispose();
    b.dispose();
  }
  gl.dispose();
  return out;
}

Object.assign(window, { tslTest: { viewsPicture, nodeShader, costTable, nodeOnWebGL, laidNode, tileableNode, viewsNode, holeShadowsNode, bakeParity, bakedNode, bakesKept, againstGame, against, programs, mismatch, frameMs, picture, readme, brickNode, ready: true } });
