// WGSL conformance harness: compute shaders around stochastic-wall/wgsl's library write
// tiles and bricks to a storage buffer, read back as f32 and compared with the core
// (reference.ts), as conformance.ts does for the GLSL.
import { library, withConstants, withOpenings, withTileable } from '../src/wgsl.js';
import { createTileableWall, createWall, door, openingsTable, windowOpening, type OpeningOptions } from '../src/index.js';
import { DAPPING_KINDS, dappingKind } from '../src/core/dapping.js';
import { glslMaxLine } from '../src/library/constants.js';
import { compareBricks, compareTiles, type BrickCase, type TileCase } from './reference.js';
import { packShading, presets, type PresetName } from '../src/core/shading.js';
import { createWallRenderer, VIEWS, type WallRenderer, type WallView } from '../src/render/renderer.js';
import { compileProgram, fragmentSource } from '../src/render/programs.js';
import { drawFloat } from './float.js';

// One uniform block for every kernel: origin, offset, scale and size, the params.
const UNIFORMS = `
struct Case { origin: vec2f, offset: vec2f, params: vec3f, scale: f32, size: u32 }
@group(0) @binding(0) var<uniform> c: Case;
@group(0) @binding(1) var<storage, read_write> out: array<vec4f>;
`;

const TILE_MAIN = `${UNIFORMS}
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= c.size || id.y >= c.size) { return; }
  out[id.y * c.size + id.x] = wallTile(c.origin + vec2f(id.xy), WallParams(c.params.x, c.params.y, c.params.z));
}`;

/** A kernel writing wallBrickAt's rect per pixel centre, then `second` (a vec4f of k). */
const brickMain = (second: string) => `${UNIFORMS}
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= c.size || id.y >= c.size) { return; }
  let local = c.offset + (vec2f(id.xy) + 0.5) * c.scale;
  let k = wallBrickAt(c.origin, local, WallParams(c.params.x, c.params.y, c.params.z));
  let i = id.y * c.size + id.x;
  out[i] = k.rect;
  out[c.size * c.size + i] = ${second};
}`;
const BRICK_MAIN = brickMain('vec4f(k.cell, k.random, k.distance)');

// A flat view as the renderer draws it (view.glsl): pixel (x, y) counted from the bottom,
// fragment = pixel + u_pixel, wallPixel over it; written as f32 RGBA, rows bottom first.
const VIEW_MAIN = `
struct View { origin: vec2f, offset: vec2f, pixel: vec2f, scale: vec2f, params: vec3f, mode: i32, size: vec2u, samples: i32, pad: i32, shading: array<vec4f, WALL_SHADING_SLOTS> }
@group(0) @binding(0) var<uniform> v: View;
@group(0) @binding(1) var<storage, read_write> out: array<vec4f>;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= v.size.x || id.y >= v.size.y) { return; }
  let w = WallParams(v.params.x, v.params.y, v.params.z);
  let s = wallShadingFromSlots(v.shading);
  out[id.y * v.size.x + id.x] = vec4f(wallPixel(v.mode, v.origin, v.offset, vec2f(id.xy) + v.pixel, v.scale, v.samples, w, s), 1.0);
}`;

// wallViewOver with a footprint given as uniforms (dx, dy in cells), so that the GLSL and
// the WGSL get the same one: its probes along the longer side, as at a grazing angle.
const OVER_WGSL = `
struct Over { origin: vec2f, offset: vec2f, scale: vec2f, dx: vec2f, dy: vec2f, size: vec2u, params: vec3f, mode: i32, samples: i32, shading: array<vec4f, WALL_SHADING_SLOTS> }
@group(0) @binding(0) var<uniform> v: Over;
@group(0) @binding(1) var<storage, read_write> out: array<vec4f>;
@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= v.size.x || id.y >= v.size.y) { return; }
  let local = v.offset + (vec2f(id.xy) + 0.5) * v.scale;
  let w = WallParams(v.params.x, v.params.y, v.params.z);
  out[id.y * v.size.x + id.x] = vec4f(wallViewOver(v.mode, v.origin, local, v.dx, v.dy, v.samples, w, wallShadingFromSlots(v.shading)), 1.0);
}`;
const OVER_GLSL = `precision highp float;
precision highp int;
#include <shading>
uniform vec2 u_origin, u_offset, u_scale, u_dx, u_dy;
uniform vec3 u_params;
uniform int u_mode, u_samples;
uniform vec4 u_shading[WALL_SHADING_SLOTS];
out vec4 outColor;
void main() {
  vec2 local = u_offset + gl_FragCoord.xy * u_scale;
  outColor = vec4(wallViewOver(u_mode, u_origin, local, u_dx, u_dy, u_samples, WallParams(u_params.x, u_params.y, u_params.z), wallShadingFromSlots(u_shading)), 1.0);
}`;

const adapter = await navigator.gpu?.requestAdapter();
if (!adapter) throw new Error('no WebGPU adapter');
const device = await adapter.requestDevice();

/** A compute pipeline of library + main, its overrides set; throws with the compiler's messages, line-numbered. */
async function pipeline(main: string, constants: Record<string, number> = {}): Promise<GPUComputePipeline> {
  const code = `${library}\n${main}`;
  const module = device.createShaderModule({ code });
  const info = await module.getCompilationInfo();
  const errors = info.messages.filter((m) => m.type === 'error');
  if (errors.length) {
    const lines = code.split('\n');
    throw new Error(errors.map((m) => `${m.lineNum}: ${lines[m.lineNum - 1]}\n^^^ ${m.message}`).join('\n'));
  }
  return device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main', constants } });
}

const tilePipeline = await pipeline(TILE_MAIN);
// The same, specialised per dapping kind by the override WALL_DAPPING_KIND.
const tilePipelinesByKind = await Promise.all(DAPPING_KINDS.map((_, kind) => pipeline(TILE_MAIN, { WALL_DAPPING_KIND: kind })));
const brickPipeline = await pipeline(BRICK_MAIN);
// Made on first use: compiling the whole look (WGSL and GLSL) takes SwiftShader tens of
// seconds, which the tile and brick tests need not wait for.
const once = <T>(make: () => T): (() => T) => {
  let made: T | undefined;
  return () => (made ??= make());
};
const overPipeline = once(() => pipeline(OVER_WGSL));
const gl = document.createElement('canvas').getContext('webgl2')!;
gl.getExtension('EXT_color_buffer_float');
const overProgram = once(() => compileProgram(gl, fragmentSource(OVER_GLSL)));
const vao = gl.createVertexArray();
const viewPipelines = { true: once(() => pipeline(VIEW_MAIN)), false: once(() => pipeline(VIEW_MAIN, { WALL_ANTIALIAS: 0 })) };

/** The uniform block of TILE_MAIN and BRICK_MAIN for case c. */
function caseUniforms(c: { origin: [number, number]; offset?: [number, number]; scale?: number; size: number; seed: number; colors: number; maxLine: number }): ArrayBuffer {
  const u = new ArrayBuffer(48);
  new Float32Array(u).set([c.origin[0], c.origin[1], c.offset?.[0] ?? 0, c.offset?.[1] ?? 0, c.seed, c.colors, glslMaxLine(c.maxLine), c.scale ?? 1]);
  new Uint32Array(u, 32, 1)[0] = c.size;
  return u;
}

/** Runs `p` with uniforms `u` (and `more` bindings of group 0) over w x h invocations and reads back `vec4s` vec4f. */
async function run(p: GPUComputePipeline, u: ArrayBuffer, w: number, h: number, vec4s: number, more: GPUBindGroupEntry[] = []): Promise<Float32Array> {
  const uniform = device.createBuffer({ size: u.byteLength, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  device.queue.writeBuffer(uniform, 0, u);
  const bytes = vec4s * 16;
  const storage = device.createBuffer({ size: bytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
  const read = device.createBuffer({ size: bytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  const group = device.createBindGroup({ layout: p.getBindGroupLayout(0), entries: [{ binding: 0, resource: { buffer: uniform } }, { binding: 1, resource: { buffer: storage } }, ...more] });
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginComputePass();
  pass.setPipeline(p);
  pass.setBindGroup(0, group);
  pass.dispatchWorkgroups(Math.ceil(w / 8), Math.ceil(h / 8));
  pass.end();
  encoder.copyBufferToBuffer(storage, 0, read, 0, bytes);
  device.queue.submit([encoder.finish()]);
  await read.mapAsync(GPUMapMode.READ);
  const out = new Float32Array(read.getMappedRange().slice(0));
  read.unmap();
  for (const b of [uniform, storage, read]) b.destroy();
  return out;
}

/** wallTile for size x size cells against the core. */
async function tiles(c: TileCase): Promise<{ total: number; mismatches: number; first: string }> {
  return compareTiles(c, await run(c.specialised ? tilePipelinesByKind[dappingKind(c.maxLine)]! : tilePipeline, caseUniforms(c), c.size, c.size, c.size * c.size));
}

/** wallBrickAt at pixel centres against brickAt. */
async function bricks(c: BrickCase): Promise<{ total: number; mismatches: number; worstDistance: number; first: string }> {
  const px = await run(brickPipeline, caseUniforms(c), c.size, c.size, 2 * c.size * c.size);
  const n = 4 * c.size * c.size;
  return compareBricks(c, px.subarray(0, n), px.subarray(n));
}

const renderers = new Map<string, WallRenderer>();

interface ViewCase { preset: PresetName; view: WallView; samples: number; antialias: boolean; width: number; height: number; x: number; y: number; scale: number }

/** wallPixel in WGSL against the GLSL renderer's float picture of the same camera: the largest and the mean channel difference. */
async function views(c: ViewCase): Promise<{ max: number; mean: number; distinct: number }> {
  const options = { seed: 3, colors: 5, maxLine: 4, view: c.view, samples: c.samples, antialias: c.antialias, shading: c.preset };
  // One renderer (one program) per options, whatever the camera: compiling is the cost here.
  const key = JSON.stringify([options, c.width, c.height]);
  let r = renderers.get(key);
  if (!r) {
    const canvas = document.createElement('canvas');
    canvas.width = c.width;
    canvas.height = c.height;
    r = createWallRenderer(canvas, options);
    renderers.set(key, r);
  }
  const glsl = r.renderTileFloat({ x: c.x, y: c.y, scale: c.scale }, { width: c.width, height: c.height, x: 0, y: 0 });
  // The renderer's uniforms (renderer.ts, draw) for a canvas-sized tile at (0, 0).
  const shading = packShading(presets[c.preset]);
  const u = new ArrayBuffer(64 + shading.byteLength);
  const f = new Float32Array(u);
  const ox = Math.floor(c.x), oy = Math.floor(c.y);
  f.set([ox, oy, c.x - ox, c.y - oy, -Math.floor(c.width / 2), -Math.floor(c.height / 2), 1 / (c.scale * presets[c.preset].aspect), 1 / c.scale, options.seed, options.colors, options.maxLine]);
  const i = new Int32Array(u);
  i[11] = VIEWS.indexOf(c.view);
  new Uint32Array(u).set([c.width, c.height], 12);
  i[14] = c.samples;
  f.set(shading, 16);
  return difference(glsl, await run(await viewPipelines[`${c.antialias}`](), u, c.width, c.height, c.width * c.height));
}

/** The largest and the mean difference of two RGBA float pictures' colour channels (in 1/255), and the WGSL one's distinct colours. */
function difference(glsl: Float32Array, wgsl: Float32Array): { max: number; mean: number; distinct: number } {
  let max = 0, sum = 0;
  const seen = new Set<number>();
  for (let k = 0; k < glsl.length; k++) {
    if ((k & 3) === 3) continue;
    const d = Math.abs(glsl[k]! - wgsl[k]!);
    max = Math.max(max, d);
    sum += d;
    if ((k & 3) === 0) seen.add(Math.round(wgsl[k]! * 255) * 65536 + Math.round(wgsl[k + 1]! * 255) * 256 + Math.round(wgsl[k + 2]! * 255));
  }
  return { max: max * 255, mean: (sum / (glsl.length * 0.75)) * 255, distinct: seen.size };
}

interface OverCase { preset: PresetName; view: WallView; samples: number; size: number; origin: [number, number]; offset: [number, number]; scale: number; dx: [number, number]; dy: [number, number] }

/** wallViewOver in WGSL against the same in GLSL, the footprint (dx, dy) given. */
async function over(c: OverCase): Promise<{ max: number; mean: number; distinct: number }> {
  const shading = packShading(presets[c.preset]);
  const params = [3, 5, 4];
  const glsl = drawFloat(gl, vao, overProgram(), { u_origin: c.origin, u_offset: c.offset, u_scale: [c.scale, c.scale], u_dx: c.dx, u_dy: c.dy, u_params: params, u_mode: VIEWS.indexOf(c.view), u_samples: c.samples, u_shading: shading }, c.size, c.size);
  // Over's layout: the scalars to byte 68, the shading from byte 80 (16-aligned).
  const u = new ArrayBuffer(80 + shading.byteLength);
  const f = new Float32Array(u);
  f.set([...c.origin, ...c.offset, c.scale, c.scale, ...c.dx, ...c.dy]);
  new Uint32Array(u).set([c.size, c.size], 10);
  f.set(params, 12);
  new Int32Array(u).set([VIEWS.indexOf(c.view), c.samples], 15);
  f.set(shading, 20);
  return difference(glsl, await run(await overPipeline(), u, c.size, c.size, c.size * c.size));
}

// wallBrickAt of a library made withOpenings: rect, (random, kind) per pixel centre.
const LAID_MAIN = brickMain('vec4f(k.random, k.kind, 0.0, 0.0)');

/**
 * A wall laid around a facade of openings (a door with quoins, a window, a plaque and
 * small overlapping holes and stones) near `origin`, drawn by the WGSL library made
 * withOpenings (its table bound as a texture, its overrides set as pipeline constants or
 * by withConstants; or written in as a constant array): the core's piece at every pixel
 * centre of size x size pixels at `scale` cells each (rect, random and kind).
 */
async function laid(c: { origin: [number, number]; seed: number; colors: number; maxLine: number; size: number; scale: number; form: 'pipeline constants' | 'withConstants' | 'constant array' }): Promise<{ total: number; mismatches: number; holes: number; first: string }> {
  const [x, y] = c.origin, span = c.size * c.scale;
  const openings: OpeningOptions[] = [
    ...door({ x: x + 0.1 * span, y: y + 0.05 * span, width: 0.2 * span, height: 0.55 * span, jambs: true }),
    ...windowOpening({ x: x + 0.55 * span, y: y + 0.4 * span, width: 0.2 * span, height: 0.2 * span }),
    { x0: x + 0.3 * span, y0: y + 0.75 * span, x1: x + 0.7 * span, y1: y + 0.85 * span, kind: 'stone' },
    { x0: x + 0.62 * span, y0: y + 0.1 * span, x1: x + 0.8 * span, y1: y + 0.3 * span },
    { x0: x + 0.7 * span, y0: y + 0.2 * span, x1: x + 0.9 * span, y1: y + 0.33 * span, kind: 'stone' },
    { x0: x + 0.85 * span, y0: y + 0.8 * span, x1: x + 0.87 * span, y1: y + 0.81 * span },
  ];
  const wall = createWall({ seed: c.seed, colors: c.colors, maxLine: c.maxLine, openings });
  const table = openingsTable(wall)!;
  const overrides = { WALL_OPENING_MASK: table.slots - 1, WALL_OPENING_PROBES: table.probes };
  const bound = c.form !== 'constant array';
  const text = withOpenings(library, bound ? { group: 0, binding: 2 } : { table });
  const code = `${c.form === 'withConstants' ? withConstants(text, overrides) : text}\n${LAID_MAIN}`;
  const module = device.createShaderModule({ code });
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length) throw new Error(errors.map((m) => `${m.lineNum}: ${code.split('\n')[m.lineNum - 1]}\n^^^ ${m.message}`).join('\n'));
  const p = await device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main', constants: c.form === 'pipeline constants' ? overrides : {} } });
  const texture = device.createTexture({ size: [table.width, table.height], format: 'rgba32float', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
  device.queue.writeTexture({ texture }, table.data as Float32Array<ArrayBuffer>, { bytesPerRow: table.width * 16 }, [table.width, table.height]);
  const n = c.size * c.size;
  const u = caseUniforms({ ...c, origin: [Math.floor(x), Math.floor(y)], offset: [x - Math.floor(x), y - Math.floor(y)] });
  const px = await run(p, u, c.size, c.size, 2 * n, bound ? [{ binding: 2, resource: texture.createView() }] : []);
  texture.destroy();
  let mismatches = 0, holes = 0, first = '';
  const ox = Math.floor(x), oy = Math.floor(y);
  for (let j = 0; j < c.size; j++) for (let i = 0; i < c.size; i++) {
    const lx = x - ox + (i + 0.5) * c.scale, ly = y - oy + (j + 0.5) * c.scale;
    const b = wall.brickAt(ox + lx, oy + ly), k = 4 * (j * c.size + i);
    holes += +(b.kind === 'hole');
    const kind = { stone: 0, hole: 1, fill: 2 }[b.kind];
    const same = px[4 * n + k] === b.random && px[4 * n + k + 1] === kind && [b.x0 - ox, b.y0 - oy, b.x1 - ox, b.y1 - oy].every((v, m) => Math.abs(px[k + m]! - v) < 1e-3);
    if (!same && !mismatches++) first = `pixel (${i}, ${j}): gpu ${[...px.subarray(k, k + 4)]} ${px[4 * n + k]} ${px[4 * n + k + 1]} cpu ${[b.x0 - ox, b.y0 - oy, b.x1 - ox, b.y1 - oy]} ${b.random} ${b.kind}`;
  }
  return { total: n, mismatches, holes, first };
}

/**
 * A tileable wall (period `width` x `height` cells), laid around a hole and a set stone
 * inside its period or not, drawn by the WGSL library made withTileable (its edge map
 * bound as an rgba8uint texture, or written in as a constant array) and, when laid,
 * withOpenings: the core's brick at every pixel centre of size x size pixels at `scale`
 * cells each from `origin`, several periods across (rect, random and kind).
 */
async function tileable(c: { origin: [number, number]; width: number; height: number; seed: number; colors: number; maxLine: number; size: number; scale: number; bound: boolean; laid: boolean }): Promise<{ total: number; mismatches: number; holes: number; first: string }> {
  const [x, y] = c.origin;
  const openings: OpeningOptions[] = c.laid ? [{ x0: 0.75, y0: 1.5, x1: 2.5, y1: 3.25 }, { x0: 3, y0: 0.5, x1: c.width - 1.5, y1: 1.1, kind: 'stone' }] : [];
  const wall = createTileableWall({ width: c.width, height: c.height, seed: c.seed, colors: c.colors, maxLine: c.maxLine, openings });
  const table = c.laid ? openingsTable(wall) : null;
  const tiled = withTileable(library, c.bound ? { wall, group: 0, binding: 3 } : { wall });
  const code = `${table ? withOpenings(tiled, { table }) : tiled}\n${LAID_MAIN}`;
  const module = device.createShaderModule({ code });
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length) throw new Error(errors.map((m) => `${m.lineNum}: ${code.split('\n')[m.lineNum - 1]?.slice(0, 200)}\n^^^ ${m.message}`).join('\n'));
  const p = await device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main' } });
  const map = device.createTexture({ size: [3 * (c.width / 2), c.height / 2], format: 'rgba8uint', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
  device.queue.writeTexture({ texture: map }, Uint8Array.from(wall.blocks), { bytesPerRow: 4 * 3 * (c.width / 2) }, [3 * (c.width / 2), c.height / 2]);
  const n = c.size * c.size, ox = Math.floor(x), oy = Math.floor(y);
  const u = caseUniforms({ ...c, origin: [ox, oy], offset: [x - ox, y - oy] });
  const px = await run(p, u, c.size, c.size, 2 * n, c.bound ? [{ binding: 3, resource: map.createView() }] : []);
  map.destroy();
  let mismatches = 0, holes = 0, first = '';
  for (let j = 0; j < c.size; j++) for (let i = 0; i < c.size; i++) {
    const b = wall.brickAt(x + (i + 0.5) * c.scale, y + (j + 0.5) * c.scale), k = 4 * (j * c.size + i);
    holes += +(b.kind === 'hole');
    const kind = { stone: 0, hole: 1, fill: 2 }[b.kind];
    const same = px[4 * n + k] === b.random && px[4 * n + k + 1] === kind && [b.x0 - ox, b.y0 - oy, b.x1 - ox, b.y1 - oy].every((v, m) => Math.abs(px[k + m]! - v) < 1e-3);
    if (!same && !mismatches++) first = `pixel (${i}, ${j}): gpu ${[...px.subarray(k, k + 4)]} ${px[4 * n + k]} ${px[4 * n + k + 1]} cpu ${[b.x0 - ox, b.y0 - oy, b.x1 - ox, b.y1 - oy]} ${b.random} ${b.kind}`;
  }
  return { total: n, mismatches, holes, first };
}

Object.assign(window, { wallGpu: { adapter: { vendor: adapter.info.vendor, architecture: adapter.info.architecture }, tiles, bricks, views, over, laid, tileable, ready: true } });
