// Conformance harness: renders the GLSL library into float targets and compares it,
// in the page, with the TypeScript core (the same modules the npm package ships).
import * as twgl from 'twgl.js';
import { createWall, door, presets, windowOpening } from '../src/index.js';
import { DAPPING_KINDS, dappingKind } from '../src/core/dapping.js';
import { glslMaxLine } from '../src/library/constants.js';
import { chunks as CHUNKS } from '../src/glsl.js';
import { drawFloat as drawFloatIn } from './float.js';
import { compareBricks, compareTiles, type BrickCase, type TileCase } from './reference.js';
import { resolveIncludes } from '../src/library/include.js';
import { fragmentSource, compileProgram } from '../src/render/programs.js';
import { buildLibrary, buildShaderToy, shaderToySnippet } from '../src/library/shadertoy.js';
import { createWallRenderer, VIEWS, type WallRenderer } from '../src/render/renderer.js';

const canvas = document.querySelector<HTMLCanvasElement>('#gl')!;
const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true })!;
if (!gl) throw new Error('no WebGL2');
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');

const TILE_MAIN = `precision highp float;
precision highp int;
#include <tiling>
uniform vec2 u_origin;
uniform vec3 u_params;
out vec4 outColor;
void main() {
  outColor = wallTile(u_origin + floor(gl_FragCoord.xy), WallParams(u_params.x, u_params.y, u_params.z));
}`;

const BRICK_MAIN = `precision highp float;
precision highp int;
#include <brick>
uniform vec2 u_origin;
uniform vec2 u_offset;
uniform float u_scale;
uniform vec3 u_params;
uniform int u_pass;
out vec4 outColor;
void main() {
  vec2 local = u_offset + gl_FragCoord.xy * u_scale;
  WallBrick k = wallBrickAt(u_origin, local, WallParams(u_params.x, u_params.y, u_params.z));
  outColor = u_pass == 0 ? k.rect : vec4(k.cell, k.random, k.distance);
}`;

const tileProgram = compileProgram(gl, fragmentSource(TILE_MAIN));
// The same, specialised per dapping kind as the renderer compiles it (WALL_DAPPING_KIND).
const tileProgramsByKind = DAPPING_KINDS.map((_, kind) => compileProgram(gl, fragmentSource(TILE_MAIN, { WALL_DAPPING_KIND: kind })));
const brickProgram = compileProgram(gl, fragmentSource(BRICK_MAIN));
const vao = gl.createVertexArray();

/** Draws `p` with `uniforms` into a size x size RGBA32F target and reads it back. */
function drawFloat(p: twgl.ProgramInfo, uniforms: Record<string, unknown>, size: number): Float32Array {
  return drawFloatIn(gl, vao, p, uniforms, size, size);
}

/** wallTile for size x size cells against the core: cells that differ (all four edges compared). */
function tiles(c: TileCase): { total: number; mismatches: number; first: string } {
  return compareTiles(c, drawFloat(c.specialised ? tileProgramsByKind[dappingKind(c.maxLine)]! : tileProgram, { u_origin: c.origin, u_params: [c.seed, c.colors, glslMaxLine(c.maxLine)] }, c.size));
}

/** wallBrickAt at pixel centres against brickAt: identity, random and rectangle per pixel. */
function bricks(c: BrickCase): { total: number; mismatches: number; worstDistance: number; first: string } {
  const u = { u_origin: c.origin, u_offset: c.offset, u_scale: c.scale, u_params: [c.seed, c.colors, glslMaxLine(c.maxLine)] };
  return compareBricks(c, drawFloat(brickProgram, { ...u, u_pass: 0 }, c.size), drawFloat(brickProgram, { ...u, u_pass: 1 }, c.size));
}

function pixelsOf(target: HTMLCanvasElement): Uint8Array {
  const g = target.getContext('webgl2')!;
  const out = new Uint8Array(target.width * target.height * 4);
  g.readPixels(0, 0, target.width, target.height, g.RGBA, g.UNSIGNED_BYTE, out);
  return out;
}

function digest(p: Uint8Array): { distinct: number; sum: number } {
  const seen = new Set<number>();
  let sum = 0;
  for (let k = 0; k < p.length; k += 4) {
    seen.add((p[k]! << 16) | (p[k + 1]! << 8) | p[k + 2]!);
    sum = (sum * 31 + p[k]! + 3 * p[k + 1]! + 7 * p[k + 2]!) % 1000000007;
  }
  return { distinct: seen.size, sum };
}

/** Every view renders without GL error, is not constant, and renders the same twice. */
function views(samples: number): Record<string, { distinct: number; sum: number; again: number; error: number }> {
  const out: Record<string, { distinct: number; sum: number; again: number; error: number }> = {};
  for (const view of VIEWS) {
    const c = document.createElement('canvas');
    c.width = 96;
    c.height = 64;
    const r = createWallRenderer(c, { seed: 3, view, samples });
    r.render({ x: 10.3, y: -4.7, scale: 9 });
    const a = digest(pixelsOf(c));
    r.render({ x: 10.3, y: -4.7, scale: 9 });
    const b = digest(pixelsOf(c));
    out[view] = { ...a, again: b.sum, error: c.getContext('webgl2')!.getError() };
    r.dispose();
  }
  return out;
}

/**
 * The ShaderToy snippet in a ShaderToy-style wrapper against the renderer, at 4 samples:
 * in the 'bricks' view, and shaded with the preset `magma` chosen by the snippet's
 * #define (the generated wallPresetMagma(), all features compiled in) against the
 * renderer's uniforms (packShading, only magma's features compiled in).
 */
function shadertoy(): { linked: boolean; equal: Record<string, number>; distinct: number; holes: number } {
  const size = 128;
  const equal: Record<string, number> = {};
  let linked = true, distinct = 0, holes = 0;
  // A door, a window and a plaque in the 2 x 4 cells the view shows, one hole smaller than a pixel's reach.
  const laid = createWall({ seed: 0, colors: 4, maxLine: 2, openings: [...door({ x: -0.9, y: -1.9, width: 0.55, height: 2.3, jambs: true }), ...windowOpening({ x: 0.2, y: 0.3, width: 0.6, height: 0.9 }), { x0: -0.6, y0: 1.2, x1: 0.4, y1: 1.7, kind: 'stone' }, { x0: 0.5, y0: -1.2, x1: 0.56, y1: -1.1 }] });
  for (const [view, preset, antialias, openings] of [['BRICKS', 'Castle', 1, null], ['SHADED', 'Magma', 1, null], ['SHADED', 'Magma', 0, null], ['BRICKS', 'Castle', 1, laid], ['SHADED', 'Castle', 1, laid]] as const) {
    const snippet = openings
      ? shaderToySnippet(CHUNKS, { seed: 0, colors: 4, maxLine: 2, view: view === 'BRICKS' ? 'bricks' : 'shaded', samples: 4, shading: presets.castle, preset: 'castle', x: 0, y: 0, scale: 32, openings, holeColor: [0.2, 0.4, 0.6] })
      : buildShaderToy(CHUNKS)
        .replace(/^#define WALL_VIEW WALL_VIEW_SHADED\b/m, `#define WALL_VIEW WALL_VIEW_${view}`)
        .replace(/^#define WALL_PRESET wallPresetCastle\b/m, `#define WALL_PRESET wallPreset${preset}`)
        .replace(/^#define WALL_ANTIALIAS 1\b/m, `#define WALL_ANTIALIAS ${antialias}`);
    const harness = `#version 300 es
precision highp float;
precision highp int;
uniform vec3 iResolution;
uniform float iTime;
uniform vec4 iMouse;
out vec4 shadertoyColor;
${snippet}
void main() { mainImage(shadertoyColor, gl_FragCoord.xy); }`;
    const a = document.createElement('canvas');
    a.width = a.height = size;
    const g = a.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false })!;
    const p = compileProgram(g, harness);
    g.viewport(0, 0, size, size);
    g.useProgram(p.program);
    g.bindVertexArray(g.createVertexArray());
    twgl.setUniforms(p, { iResolution: [size, size, 1], iTime: 0, iMouse: [0, 0, 0, 0] });
    g.drawArrays(g.TRIANGLES, 0, 3);
    const toy = pixelsOf(a);
    linked &&= g.getProgramParameter(p.program, g.LINK_STATUS) === true;
    const b = document.createElement('canvas');
    b.width = b.height = size;
    const r = createWallRenderer(b, { seed: 0, colors: 4, maxLine: 2, view: view === 'BRICKS' ? 'bricks' : 'shaded', shading: preset === 'Castle' ? 'castle' : 'magma', samples: 4, antialias: antialias === 1, openings, holeColor: [0.2, 0.4, 0.6, 1] });
    r.render({ x: 0, y: 0, scale: 32 });
    const lib = pixelsOf(b);
    let worst = 0;
    for (let k = 0; k < lib.length; k++) worst = Math.max(worst, Math.abs(lib[k]! - toy[k]!));
    if (openings) for (let k = 0; k < toy.length; k += 4) holes += +(toy[k] === 51 && toy[k + 1] === 102 && toy[k + 2] === 153);
    equal[`${view.toLowerCase()}${antialias ? '' : ', point-sampled'}${openings ? ', openings' : ''}`] = worst;
    distinct = Math.max(distinct, digest(toy).distinct);
    r.dispose();
  }
  return { linked, equal, distinct, holes };
}

/** The include resolver fails loudly on a missing chunk. */
function missingChunk(): string {
  try {
    resolveIncludes('#include <nope>', CHUNKS);
    return 'no error';
  } catch (e) {
    return (e as Error).message;
  }
}

/**
 * Runs the README's renderer example on a fresh canvas: the digest of the canvas after
 * each render (the example ends by disposing), and what a render after that throws.
 */
function readmeExample(code: string): { frames: { distinct: number; sum: number }[]; afterDispose: string } {
  const frames: { distinct: number; sum: number }[] = [];
  let last: WallRenderer | null = null;
  const create = (canvas: HTMLCanvasElement, options: object) => {
    const r = createWallRenderer(canvas, options);
    const render = r.render.bind(r);
    r.render = (camera) => {
      render(camera);
      frames.push(digest(pixelsOf(canvas)));
    };
    return (last = r);
  };
  // As written, its import given here: its own canvas, appended to the page.
  new Function('createWallRenderer', code.replace(/^import .*$/gm, ''))(create);
  let afterDispose = 'no error';
  try {
    last!.render({ x: 0, y: 0, scale: 32 });
  } catch (e) {
    afterDispose = (e as Error).message;
  }
  for (const c of Array.from(document.body.querySelectorAll('canvas'))) if (c !== gl.canvas) c.remove();
  return { frames, afterDispose };
}

/** README's GLSL example (its import of `library` given here), drawn and compared with the core at pixel centres. */
function readmeGlsl(code: string): { total: number; mismatches: number } {
  const source = new Function('library', `${code.replace(/^import .*$/m, '')}\nreturn fragment;`)(buildLibrary(CHUNKS)) as string;
  const size = 64;
  const px = drawFloat(compileProgram(gl, source), {}, size);
  const wall = createWall({ seed: 7, colors: 4, maxLine: 2 });
  let mismatches = 0;
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    if (px[4 * (y * size + x)] !== wall.brickAt((x + 0.5) / 32, (y + 0.5) / 32).random) mismatches++;
  }
  return { total: size * size, mismatches };
}

/** Bad renderer options throw RangeError naming the option. */
function badOptions(): string[] {
  const c = document.createElement('canvas');
  const out: string[] = [];
  for (const o of [{ samples: 0 }, { samples: 33 }, { view: 'nope' }, { colors: 2 }]) {
    try {
      createWallRenderer(c, o as never);
      out.push('no error');
    } catch (e) {
      out.push(`${(e as Error).name}: ${(e as Error).message}`);
    }
  }
  return out;
}

/** The pasteable library (dist/stochastic-wall.glsl) in front of a user's own main, against the core. */
function library(): { total: number; mismatches: number } {
  const source = `#version 300 es
precision highp float;
precision highp int;
${buildLibrary(CHUNKS)}
out vec4 color;
void main() {
  WallBrick k = wallBrick(gl_FragCoord.xy * 0.125 - 4.0, WallParams(9.0, 5.0, 3.0));
  color = vec4(k.cell, k.random, 0.0);
}`;
  const size = 64;
  const px = drawFloat(compileProgram(gl, source), {}, size);
  const wall = createWall({ seed: 9, colors: 5, maxLine: 3 });
  let mismatches = 0;
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    const b = wall.brickAt((x + 0.5) * 0.125 - 4, (y + 0.5) * 0.125 - 4);
    const k = 4 * (y * size + x);
    if (px[k] !== b.i || px[k + 1] !== b.j || px[k + 2] !== b.random) mismatches++;
  }
  return { total: size * size, mismatches };
}

/**
 * The raw chunks in an include table that pastes every repeat, as three.js's
 * ShaderChunk does: the include guards keep it compiling. Bricks against the core.
 */
function pastingIncludes(): { pasted: number; total: number; mismatches: number } {
  let pasted = 0;
  const paste = (src: string): string => src.replace(/^[ \t]*#include\s+<([\w-]+)>[ \t]*$/gm, (_, name: string) => {
    pasted++;
    return paste(CHUNKS[name]!);
  });
  const source = `#version 300 es
precision highp float;
precision highp int;
${paste('#include <shading>\n#include <brick>\n#include <tiling>\n#include <hash>')}
out vec4 color;
void main() {
  WallBrick k = wallBrick(gl_FragCoord.xy * 0.25 + vec2(-9.0, 3.0), WallParams(2.0, 6.0, 4.0));
  color = vec4(k.cell, k.random, 0.0);
}`;
  const size = 48;
  const px = drawFloat(compileProgram(gl, source), {}, size);
  const wall = createWall({ seed: 2, colors: 6, maxLine: 4 });
  let mismatches = 0;
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    const b = wall.brickAt((x + 0.5) * 0.25 - 9, (y + 0.5) * 0.25 + 3);
    const k = 4 * (y * size + x);
    if (px[k] !== b.i || px[k + 1] !== b.j || px[k + 2] !== b.random) mismatches++;
  }
  return { pasted, total: size * size, mismatches };
}

/** A shader error: the message, which must number the source lines and mark the bad one. */
function compileError(): string {
  try {
    compileProgram(gl, fragmentSource('precision highp float;\nout vec4 o;\nvoid main() {\n  o = vec4(undefinedThing);\n}\n'));
    return 'no error';
  } catch (e) {
    return (e as Error).message;
  }
}

/** The renderer on a canvas that has no WebGL2 (it holds a 2D context). */
function noWebGL2(): string {
  const c = document.createElement('canvas');
  c.getContext('2d');
  try {
    createWallRenderer(c);
    return 'no error';
  } catch (e) {
    return (e as Error).message;
  }
}

/** Loses and restores the renderer's context: rendering pauses, then gives the same image. */
async function contextLoss(): Promise<{ before: number; lostFlag: boolean; renderWhileLost: string; restoredFlag: boolean; after: number }> {
  const c = document.createElement('canvas');
  c.width = 48;
  c.height = 32;
  const r = createWallRenderer(c, { view: 'bricks' });
  const camera = { x: 3.5, y: 1.25, scale: 8 };
  r.render(camera);
  const before = digest(pixelsOf(c)).sum;
  const ext = c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
  const lost = new Promise((ok) => c.addEventListener('webglcontextlost', ok, { once: true }));
  ext.loseContext();
  await lost;
  // Chrome allows a restore only once the lost event's dispatch has finished.
  await new Promise((ok) => setTimeout(ok, 0));
  let renderWhileLost = 'ok';
  try {
    r.render(camera);
  } catch (e) {
    renderWhileLost = (e as Error).message;
  }
  const lostFlag = r.contextLost;
  const restored = new Promise((ok) => c.addEventListener('webglcontextrestored', ok, { once: true }));
  ext.restoreContext();
  await restored;
  await new Promise((ok) => setTimeout(ok, 0));
  const after = digest(pixelsOf(c)).sum;
  return { before, lostFlag, renderWhileLost, restoredFlag: !r.contextLost, after };
}

Object.assign(window, { wallTest: { tiles, bricks, views, shadertoy, library, pastingIncludes, missingChunk, readmeExample, readmeGlsl, badOptions, compileError, noWebGL2, contextLoss, ready: true } });
