// Frame-time bench page: the renderer's programs against 2D Worley F1 noise (3 x 3 search),
// drawn on the same canvas, timed to completion (finish + 1-pixel read back).
import * as twgl from 'twgl.js';
import { FULLSCREEN_VERTEX, fragmentSource, viewFragment } from '../src/render/programs.js';
import { createShading, packShading, presets, shadingFeatures, type Shading } from '../src/core/shading.js';
import { dappingKind } from '../src/core/dapping.js';
import { VIEWS, type WallView } from '../src/library/views.js';
import { createWallRenderer } from '../src/render/renderer.js';
import { createWall, windowOpening, type OpeningOptions } from '../src/index.js';

// Worley F1 with a 3 x 3 search, `samples` per pixel like the wall; `exact` picks the
// wall's own float hash (wallHash), otherwise a cheap uint hash (PCG 2D).
const worley = (exact: boolean) => `precision highp float;
precision highp int;
#include <hash>
#include <shading>
uniform vec2 u_offset;
uniform float u_scale;
out vec4 outColor;
uvec2 pcg2d(uvec2 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * 1664525u; v.y += v.x * 1664525u;
  v = v ^ (v >> 16u);
  v.x += v.y * 1664525u; v.y += v.x * 1664525u;
  return v ^ (v >> 16u);
}
// The feature point of cell c + (x, y), given the input lanes of c (the exact hash
// reduces the centre cell once and shifts lanes, as the wall's solves do).
vec2 feature(vec2 c, vec4 lanes, float x, float y) {
  ${exact
    ? 'vec4 l = vec4(wallShift(lanes.x, x, WALL_P), wallShift(lanes.y, x, WALL_Q), wallShift(lanes.z, y, WALL_P), wallShift(lanes.w, y, WALL_Q));\n  return wallHashLanes(l, vec2(1.0, 2.0)) / vec2(WALL_P, WALL_Q);'
    : 'return vec2(pcg2d(uvec2(ivec2(c + vec2(x, y)) + 32768))) * (1.0 / 4294967296.0);'}
}
float f1(vec2 p) {
  vec2 c = floor(p);
  vec4 lanes = ${exact ? 'wallLanes(c)' : 'vec4(0.0)'};
  float d = 8.0;
  for (int y = -1; y <= 1; y++) for (int x = -1; x <= 1; x++) {
    vec2 n = c + vec2(x, y);
    d = min(d, length(n + feature(c, lanes, float(x), float(y)) - p));
  }
  return d;
}
void main() {
#if WALL_SAMPLES == 1
  outColor = vec4(vec3(f1(u_offset + (floor(gl_FragCoord.xy) + 0.5) * u_scale)), 1.0);
#else
  float sum = 0.0;
  for (int s = 0; s < WALL_SAMPLES; s++) {
    sum += f1(u_offset + (floor(gl_FragCoord.xy) + wallSampleOffset(s)) * u_scale);
  }
  outColor = vec4(vec3(sum / float(WALL_SAMPLES)), 1.0);
#endif
}`;

const canvas = document.querySelector<HTMLCanvasElement>('#gl')!;

function timeFrames(draw: () => void, gl: WebGL2RenderingContext, frames: number): number {
  const px = new Uint8Array(4);
  draw();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); // warm-up, compile
  const times: number[] = [];
  for (let k = 0; k < frames; k++) {
    const t0 = performance.now();
    draw();
    gl.finish();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    times.push(performance.now() - t0);
  }
  return times.sort((a, b) => a - b)[Math.floor(times.length / 2)]!;
}

/** Median frame times (ms) of Worley F1 with the wall's exact hash and with a uint hash. */
function worleyMs(width: number, height: number, samples: number, frames: number): { exact: number; uint: number } {
  const target = document.createElement('canvas');
  target.width = width;
  target.height = height;
  const gl = target.getContext('webgl2')!;
  const refs: number[] = [];
  for (const exact of [true, false]) {
    const p = twgl.createProgramInfo(gl, [FULLSCREEN_VERTEX, fragmentSource(worley(exact), { WALL_SAMPLES: samples })]);
    const vao = gl.createVertexArray();
    refs.push(timeFrames(() => {
      gl.viewport(0, 0, width, height);
      gl.useProgram(p.program);
      gl.bindVertexArray(vao);
      twgl.setUniforms(p, { u_offset: [100, -40], u_scale: 1 / 32 });
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }, gl, frames));
    gl.deleteProgram(p.program);
  }
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return { exact: refs[0]!, uint: refs[1]! };
}

Object.assign(window, { frameBench: { worleyMs } });

Object.assign((window as unknown as { frameBench: object }).frameBench, { ready: true });

/** Median frame time (ms) of any fragment `main` (includes resolved) at width x height. */
function timeShader(main: string, width: number, height: number, frames: number, uniforms: Record<string, unknown> = {}): number {
  canvas.width = width;
  canvas.height = height;
  const gl = canvas.getContext('webgl2')!;
  let log = '';
  const p = twgl.createProgramInfo(gl, [FULLSCREEN_VERTEX, fragmentSource(main)], { errorCallback: (m: string) => (log += m) });
  if (!p) throw new Error(log);
  const vao = gl.createVertexArray();
  const ms = timeFrames(() => {
    gl.viewport(0, 0, width, height);
    gl.useProgram(p.program);
    gl.bindVertexArray(vao);
    twgl.setUniforms(p, uniforms);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }, gl, frames);
  gl.deleteProgram(p.program);
  return ms;
}

Object.assign((window as unknown as { frameBench: object }).frameBench, { timeShader });

/**
 * Median frame time (ms) of the renderer's own program for a view, a shading (its
 * features compiled in, as the renderer does) and samples, with the
 * shared-structure loop or the per-sample reference; camera { x: 100.25, y: -40.5, scale: 32 }.
 */
function timeView(o: { width: number; height: number; samples: number; frames: number; view?: WallView; shading?: Partial<Shading>; preset?: keyof typeof presets; perSample?: boolean; antialias?: boolean }): number {
  const s = createShading(o.shading ?? {}, presets[o.preset ?? 'castle']);
  const main = viewFragment({ view: VIEWS.indexOf(o.view ?? 'shaded'), dappingKind: dappingKind(2), samples: o.samples, features: shadingFeatures(s), perSample: o.perSample ?? false, antialias: o.antialias ?? true });
  const px = 1 / 32;
  // As the renderer's render() for that camera.
  const uniforms = { u_origin: [100, -41], u_offset: [0.25 - (o.width / 2) * px, 0.5 - (o.height / 2) * px], u_scale: [px / s.aspect, px], u_params: [1, 4, 2], u_shading: packShading(s) };
  return timeShader(main.replace(/^#version 300 es\n/, ''), o.width, o.height, o.frames, uniforms);
}

Object.assign((window as unknown as { frameBench: object }).frameBench, { timeView });

/** The WebGL renderer string (the device the frames ran on). */
function rendererName(): string {
  const gl = document.createElement('canvas').getContext('webgl2')!;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return name;
}

Object.assign((window as unknown as { frameBench: object }).frameBench, { rendererName });

/**
 * Median frame times (ms) of the renderer drawing the shaded castle wall at 32 px a cell
 * with and without `windows` windows in view (a hole, its lintel and sill each: three
 * openings), one renderer each, the two timed in turn `runs` times; and the openings in view.
 */
function timeLaid(o: { width: number; height: number; samples: number; frames: number; windows: number; runs: number }): { none: number[]; laid: number[]; openings: number } {
  const across = Math.ceil(Math.sqrt(o.windows * 1.33)), cellsX = o.width / 32, cellsY = o.height / 32;
  const openings: OpeningOptions[] = [];
  for (let k = 0; k < o.windows; k++) {
    const i = k % across, j = Math.floor(k / across), rows = Math.ceil(o.windows / across);
    openings.push(...windowOpening({ x: -cellsX / 2 + (i + 0.3) * (cellsX / across), y: -cellsY / 2 + (j + 0.3) * (cellsY / rows), width: 0.35 * (cellsX / across), height: 0.35 * (cellsY / rows) }));
  }
  const make = (laid: boolean) => {
    const c = document.createElement('canvas');
    c.width = o.width;
    c.height = o.height;
    const r = createWallRenderer(c, { seed: 1, samples: o.samples, ...(laid ? { openings: createWall({ seed: 1, openings }) } : {}) });
    return { r, gl: c.getContext('webgl2')! };
  };
  const none = make(false), laid = make(true);
  const camera = { x: 0.25, y: 0.5, scale: 32 };
  const times = { none: [] as number[], laid: [] as number[] };
  for (let run = 0; run < o.runs; run++) {
    times.none.push(timeFrames(() => none.r.render(camera), none.gl, o.frames));
    times.laid.push(timeFrames(() => laid.r.render(camera), laid.gl, o.frames));
  }
  none.r.dispose();
  laid.r.dispose();
  return { ...times, openings: openings.length };
}

Object.assign((window as unknown as { frameBench: object }).frameBench, { timeLaid });
