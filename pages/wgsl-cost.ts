// What the WGSL costs against the GLSL (npm run bench, bench/wgsl.ts; docs/WGSL.md, "What
// the WGSL costs"): the same fragment kernel drawn over a full-screen triangle by WebGL2
// (the GLSL library) and by WebGPU (the WGSL library as stochastic-wall/wgsl ships it, and
// as its commented files write it, with WGSL's min, max and clamp), frames interleaved,
// each timed from the draw to a 1-pixel read-back.
import { library as shipped } from '../src/wgsl.js';
import { builtInChunks } from '../src/library/wgsl.js';
import { buildWgslLibrary } from '../src/library/include.js';
import { minMaxAsSelects } from '../src/library/selects.js';
import { compileProgram, fragmentSource } from '../src/render/programs.js';
import { packShading, presets } from '../src/core/shading.js';
import * as twgl from 'twgl.js';
import { flipRows } from './rows.js';

/** The library as shaders/*.wgsl write it: WGSL's built-in min, max and clamp. */
const builtIns = buildWgslLibrary(builtInChunks);

/** A kernel: its body in each language, given `local` (cells), `w` (WallParams) and, in WGSL, `k` (uniforms) and `sh` (the shading slots); it sets `o`. */
interface Kernel { glsl: string; wgsl: string }

const SLOTS = packShading(presets.castle).length / 4;
const slotList = Array.from({ length: SLOTS }, (_, i) => `sh[${i}]`).join(', ');
// The shading built from its slots' values, as stochastic-wall/tsl passes them.
const SHADING = `wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotList}))`;
const SURFACE_SUM = (v: string) => `${v}.albedo + ${v}.normal, ${v}.height + ${v}.roughness + ${v}.stone + ${v}.occlusion + ${v}.normalLength + ${v}.emission.x`;

/** 64 steps of `op` on two floats a, b (each a function of the last), in a loop. */
const steps = (glslOp: string, wgslOp = glslOp): Kernel => ({
  glsl: `float a = local.x, b = local.y; for (int i = 0; i < 64; i++) { ${glslOp} } o = vec4(a, b, 0.0, 1.0);`,
  wgsl: `var a = local.x; var b = local.y; for (var i = 0; i < 64; i++) { ${wgslOp} } o = vec4f(a, b, 0.0, 1.0);`,
});

const KERNELS: Record<string, Kernel> = {
  'arithmetic (64 steps)': steps('a = a * 1.0001 + b; b = b * 0.9999 - a * 0.001;'),
  'min and max (64 steps)': steps('a = min(a * 1.0001 + b, 3.0); b = max(b * 0.9999 - a * 0.001, -2.0);'),
  'clamp (64 steps)': steps('a = clamp(a * 1.0001 + b, -5.0, 3.0); b = clamp(b * 0.9999 - a * 0.001, -2.0, 7.0);'),
  'smoothstep (64 steps)': steps('a = smoothstep(0.0, 1.0, a * 1.0001 + b); b = smoothstep(-1.0, 2.0, b * 0.9999 - a * 0.001);'),
  'abs, mix, sqrt (64 steps)': steps('a = sqrt(abs(mix(a, b, 0.3)) + 0.1); b = mix(b, a, 0.6) - 0.1;'),
  'the shading, its uniform array loaded whole': {
    glsl: 'WallShading s = wallShadingFromSlots(u_shading); o = vec4(s.meanTone, s.aspect + s.mortarWidth + local.x);',
    wgsl: 'let s = wallShadingFromSlots(sh); o = vec4f(s.meanTone, s.aspect + s.mortarWidth + local.x);',
  },
  'the shading, from its slots one by one': {
    glsl: 'WallShading s = wallShadingFromSlots(u_shading); o = vec4(s.meanTone, s.aspect + s.mortarWidth + local.x);',
    wgsl: `let s = ${SHADING}; o = vec4f(s.meanTone, s.aspect + s.mortarWidth + local.x);`,
  },
  'wallBrickAt': {
    glsl: 'WallBrick b = wallBrickAt(u_origin, local, w); o = vec4(b.rect.xy * 0.01, b.random, b.distance);',
    wgsl: 'let b = wallBrickAt(k.origin, local, w); o = vec4f(b.rect.xy * 0.01, b.random, b.distance);',
  },
  'wallSurfaceOver, 4 probes (castle)': {
    glsl: `WallSurface q = wallSurfaceOver(u_origin, local, vec2(u_scale.x, 0.0), vec2(0.0, 4.0 * u_scale.y), 1, w, wallShadingFromSlots(u_shading)); o = vec4(${SURFACE_SUM('q')});`,
    wgsl: `let q = wallSurfaceOver(k.origin, local, vec2f(k.scale.x, 0.0), vec2f(0.0, 4.0 * k.scale.y), 1, w, ${SHADING}); o = vec4f(${SURFACE_SUM('q')});`,
  },
};

// castle's compiled features and dapping kind, as wallMaterial and wallNodeMaterial compile them.
const DEFINES = { WALL_FEATURES: 1279, WALL_DAPPING_KIND: 1 };

const glslMain = (body: string) => `precision highp float;
precision highp int;
#include <shading>
uniform vec2 u_origin, u_scale;
uniform vec3 u_params;
uniform vec4 u_shading[WALL_SHADING_SLOTS];
out vec4 outColor;
void main() {
  WallParams w = WallParams(u_params.x, u_params.y, u_params.z);
  vec2 local = gl_FragCoord.xy * u_scale;
  vec4 o;
  ${body}
  outColor = o;
}`;
const wgslMain = (lib: string, body: string) => `${lib}
struct K { origin: vec2f, scale: vec2f, params: vec4f }
@group(0) @binding(0) var<uniform> k: K;
@group(0) @binding(1) var<uniform> sh: array<vec4f, WALL_SHADING_SLOTS>;
@vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f {
  return vec4f(f32((i & 1u) << 2u) - 1.0, f32((i & 2u) << 1u) - 1.0, 0.0, 1.0);
}
@fragment fn fs(@builtin(position) pos: vec4f) -> @location(0) vec4f {
  let w = WallParams(k.params.x, k.params.y, k.params.z);
  let local = pos.xy * k.scale;
  var o: vec4f;
  ${body}
  return o;
}`;

const device = await (await navigator.gpu.requestAdapter())!.requestDevice();
const canvas = document.createElement('canvas');
const gl = canvas.getContext('webgl2')!;
const vao = gl.createVertexArray();
const slots = packShading(presets.castle);
const groupLayout = device.createBindGroupLayout({ entries: [0, 1].map((binding) => ({ binding, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' as const } })) });
const layout = device.createPipelineLayout({ bindGroupLayouts: [groupLayout] });

async function pipeline(code: string): Promise<GPURenderPipeline> {
  const module = device.createShaderModule({ code });
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length) throw new Error(errors.map((m) => `${m.lineNum}: ${code.split('\n')[m.lineNum - 1]}\n^^^ ${m.message}`).join('\n'));
  return device.createRenderPipelineAsync({ layout, vertex: { module, entryPoint: 'vs' }, fragment: { module, entryPoint: 'fs', targets: [{ format: 'rgba8unorm' }], constants: DEFINES }, primitive: { topology: 'triangle-list' } });
}

/** The wall the kernels draw: its origin, cells per pixel and (seed, colors, maxLine). */
interface View { origin: number[]; scale: number[]; wall: number[] }

/** Draws GLSL `program` over the canvas (w x h) with the view's uniforms. */
function drawGl(program: twgl.ProgramInfo, v: View, w: number, h: number): void {
  gl.viewport(0, 0, w, h);
  gl.useProgram(program.program);
  gl.bindVertexArray(vao);
  twgl.setUniforms(program, { u_origin: v.origin, u_scale: v.scale, u_params: v.wall, u_shading: slots });
  gl.drawArrays(gl.TRIANGLES, 0, 3);
}

/** The WGSL kernels' bind group for view v (K's params.w = `last`) and the shading slots, and what frees its buffers. */
function kernelGroup(v: View, last: number): { group: GPUBindGroup; destroy(): void } {
  const uniforms = device.createBuffer({ size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  const shadingBuffer = device.createBuffer({ size: slots.byteLength, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  device.queue.writeBuffer(uniforms, 0, new Float32Array([...v.origin, ...v.scale, ...v.wall, last]));
  device.queue.writeBuffer(shadingBuffer, 0, new Float32Array(slots));
  const group = device.createBindGroup({ layout: groupLayout, entries: [{ binding: 0, resource: { buffer: uniforms } }, { binding: 1, resource: { buffer: shadingBuffer } }] });
  return { group, destroy: () => [uniforms, shadingBuffer].forEach((b) => b.destroy()) };
}

/** Encodes pipeline p drawing the full-screen triangle into `target` with `group`. */
function encodeDraw(e: GPUCommandEncoder, p: GPURenderPipeline, group: GPUBindGroup, target: GPUTexture): void {
  const pass = e.beginRenderPass({ colorAttachments: [{ view: target.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 0] }] });
  pass.setPipeline(p);
  pass.setBindGroup(0, group);
  pass.draw(3);
  pass.end();
}

/** Each kernel's frame ms (median of `frames`, interleaved) at w x h: GLSL, WGSL as shipped, WGSL with the built-ins. */
async function costs(w: number, h: number, frames: number): Promise<Record<string, { glsl: number; shipped: number; builtIns: number }>> {
  canvas.width = w;
  canvas.height = h;
  const names = Object.keys(KERNELS);
  const programs = names.map((n) => compileProgram(gl, fragmentSource(glslMain(KERNELS[n]!.glsl), DEFINES)));
  // The kernels' own min, max and clamp written as the shipped library writes its own.
  const shippedPipes = await Promise.all(names.map((n) => pipeline(wgslMain(shipped, minMaxAsSelects(KERNELS[n]!.wgsl)))));
  const builtInPipes = await Promise.all(names.map((n) => pipeline(wgslMain(builtIns, KERNELS[n]!.wgsl))));
  const target = device.createTexture({ size: [w, h], format: 'rgba8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
  const read = device.createBuffer({ size: 256, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  const view: View = { origin: [1234, 567], scale: [0.05, 0.05], wall: [3, 5, 4] };
  const bound = kernelGroup(view, 0);
  const pixel = new Uint8Array(4);
  const drawGlsl = (i: number) => {
    drawGl(programs[i]!, view, w, h);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  };
  const drawGpu = async (p: GPURenderPipeline) => {
    const e = device.createCommandEncoder();
    encodeDraw(e, p, bound.group, target);
    e.copyTextureToBuffer({ texture: target }, { buffer: read, bytesPerRow: 256 }, [1, 1]);
    device.queue.submit([e.finish()]);
    await read.mapAsync(GPUMapMode.READ);
    read.unmap();
  };
  const time = async (draw: () => unknown) => {
    const t = performance.now();
    await draw();
    return performance.now() - t;
  };
  const t = names.map(() => ({ glsl: [] as number[], shipped: [] as number[], builtIns: [] as number[] }));
  for (let f = -1; f < frames; f++) {
    for (let i = 0; i < names.length; i++) {
      const g = await time(() => drawGlsl(i)), s = await time(() => drawGpu(shippedPipes[i]!)), b = await time(() => drawGpu(builtInPipes[i]!));
      if (f < 0) continue; // the first frame of each compiles
      t[i]!.glsl.push(g);
      t[i]!.shipped.push(s);
      t[i]!.builtIns.push(b);
    }
  }
  read.destroy();
  bound.destroy();
  target.destroy();
  const median = (a: number[]) => [...a].sort((x, y) => x - y)[a.length >> 1]!;
  return Object.fromEntries(names.map((n, i) => [n, { glsl: median(t[i]!.glsl), shipped: median(t[i]!.shipped), builtIns: median(t[i]!.builtIns) }]));
}

// The shaded wall (wallPixel, castle, 1 sample) as a picture: the view as it would sit
// on a canvas, rows from the top. WGSL counts fragment rows from the top, GLSL from the
// bottom: the WGSL kernel turns its y over (k.params.w holds the height).
const PICTURE: Kernel = {
  glsl: 'o = vec4(wallPixel(0, u_origin, vec2(0.0), floor(gl_FragCoord.xy), u_scale, 1, w, wallShadingFromSlots(u_shading)), 1.0);',
  wgsl: `o = vec4f(wallPixel(0, k.origin, vec2f(0.0), floor(vec2f(pos.x, k.params.w - pos.y)), k.scale, 1, w, ${SHADING}), 1.0);`,
};

/** Draws PICTURE at w x h in GLSL, in the WGSL as shipped and with the built-ins: the three pictures (RGBA8, rows from the top). */
async function pictures(w: number, h: number): Promise<{ glsl: Uint8Array; shipped: Uint8Array; builtIns: Uint8Array }> {
  canvas.width = w;
  canvas.height = h;
  const view: View = { origin: [1234, 567], scale: [1 / 24, 1 / 24], wall: [3, 5, 4] };
  drawGl(compileProgram(gl, fragmentSource(glslMain(PICTURE.glsl), DEFINES)), view, w, h);
  const glsl = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, glsl);
  const bound = kernelGroup(view, h);
  const draw = async (lib: string): Promise<Uint8Array> => {
    const target = device.createTexture({ size: [w, h], format: 'rgba8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
    const row = Math.ceil((w * 4) / 256) * 256;
    const read = device.createBuffer({ size: row * h, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const e = device.createCommandEncoder();
    encodeDraw(e, await pipeline(wgslMain(lib, PICTURE.wgsl)), bound.group, target);
    e.copyTextureToBuffer({ texture: target }, { buffer: read, bytesPerRow: row }, [w, h]);
    device.queue.submit([e.finish()]);
    await read.mapAsync(GPUMapMode.READ);
    const mapped = new Uint8Array(read.getMappedRange());
    const out = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) out.set(mapped.subarray(y * row, y * row + w * 4), y * w * 4);
    read.unmap();
    read.destroy();
    target.destroy();
    return out;
  };
  const shippedPixels = await draw(shipped), builtInPixels = await draw(builtIns);
  bound.destroy();
  return { glsl: flipRows(glsl, w, h), shipped: shippedPixels, builtIns: builtInPixels };
}

/**
 * The gallery's picture (docs/gallery/wgsl-selects.png): the shaded wall in GLSL, in the
 * WGSL as shipped and with the built-ins, then |GLSL - shipped| times 64, side by side;
 * with the largest channel difference of each WGSL picture from the GLSL one (0-255).
 */
async function picture(w: number, h: number): Promise<{ url: string; shipped: number; builtIns: number }> {
  const p = await pictures(w, h);
  const most = (a: Uint8Array) => a.reduce((m, v, k) => ((k & 3) === 3 ? m : Math.max(m, Math.abs(v - p.glsl[k]!))), 0);
  const difference = p.shipped.map((v, k) => ((k & 3) === 3 ? 255 : Math.min(255, 64 * Math.abs(v - p.glsl[k]!))));
  const out = document.createElement('canvas');
  const gap = 4;
  out.width = 4 * w + 3 * gap;
  out.height = h;
  const c = out.getContext('2d')!;
  c.fillStyle = '#fff';
  c.fillRect(0, 0, out.width, out.height);
  [p.glsl, p.shipped, p.builtIns, difference].forEach((px, i) => c.putImageData(new ImageData(new Uint8ClampedArray(px), w, h), i * (w + gap), 0));
  return { url: out.toDataURL('image/png'), shipped: most(p.shipped), builtIns: most(p.builtIns) };
}

Object.assign(window, { wgslCost: { costs, picture, ready: true } });
