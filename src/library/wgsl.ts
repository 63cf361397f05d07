// stochastic-wall/wgsl: the WGSL library as strings, built from shaders/*.wgsl (the WGSL
// twins of the GLSL chunks: the same functions, names and steps; docs/WGSL.md) and from
// the chunk <constants>, generated from the TypeScript definitions both languages share.
// The commented files are stochastic-wall/shaders/*.wgsl.
import brickText from '../../shaders/brick.wgsl?raw';
import colourText from '../../shaders/colour.wgsl?raw';
import dappingText from '../../shaders/dapping.wgsl?raw';
import hashText from '../../shaders/hash.wgsl?raw';
import paramsText from '../../shaders/params.wgsl?raw';
import shadingText from '../../shaders/shading.wgsl?raw';
import solverText from '../../shaders/solver.wgsl?raw';
import surfaceText from '../../shaders/surface.wgsl?raw';
import tilingText from '../../shaders/tiling.wgsl?raw';
import { withGeneratedWgsl } from './constants.js';
import { shippedWgsl } from './selects.js';
import { buildWgslLibrary, fixOverrides } from './include.js';
import { checkInteger, checkOptions } from '../core/check.js';
import { checkPeriod, edgeConstants } from '../tileable/option.js';
import type { Period } from '../tileable/period.js';
import type { OpeningsTable } from '../core/table.js';
import { constantTable, tableTexels } from './openings.js';

/** The chunks as shaders/*.wgsl write them (WGSL's built-in min, max and clamp), the generated <constants> included: what `chunks` is made from, and the bench's comparison (pages/wgsl-cost.ts). */
export const builtInChunks: Readonly<Record<string, string>> = /* @__PURE__ */ withGeneratedWgsl({ brick: brickText, colour: colourText, dapping: dappingText, hash: hashText, params: paramsText, shading: shadingText, solver: solverText, surface: surfaceText, tiling: tilingText }, { comments: false });

/** Every WGSL chunk by name (`#include <name>` in the raw files), the generated <constants> included; min, max and clamp written as selects (library/selects.ts). */
export const chunks: Readonly<Record<string, string>> = /* @__PURE__ */ shippedWgsl(builtInChunks);

/** The whole WGSL library, self-contained (no includes, no entry point, no bindings): WallParams, wallTile, wallBrick, wallBrickAt, WallShading and the presets, the surface, wallLit, the views, wallPixel and wallSurfaceOver; paste it in front of your own module. */
export const library: string = /* @__PURE__ */ buildWgslLibrary(chunks);

/**
 * WGSL text (the library) with some of its overrides (WALL_DAPPING_KIND, WALL_FEATURES,
 * WALL_ANTIALIAS, WALL_ANISOTROPY, WALL_STAMPS, WALL_SCRATCHES) fixed as constants, for a
 * host that sets no pipeline constants; throws naming an unknown override or a bad value.
 */
export const withConstants: (wgsl: string, values: Readonly<Record<string, number | boolean>>) => string = fixOverrides;

/** What the library draws with no tileable wall (comments stripped): its period, its edge map's texel, the cell naming a brick, the solver's head. */
const OWN_BLOCKS = 'const wallEdgeBlocks = vec2f(1.0, 1.0);';
const NO_EDGE_TEXEL = 'fn wallEdgeTexel(at: vec2i) -> vec4u {\n  return vec4u(0u);\n}';
const OWN_CELL = 'fn wallNamed(cell: vec2f) -> vec2f {\n  return cell;\n}';
const SOLVER = 'fn wallSolveBlock(b: vec2f, t: WallTiling) -> WallBlock {\n';
/** wallNamed on a tileable wall: the cell modulo the period, as brick.glsl's under WALL_EDGE_MAP. */
const PERIOD_CELL = 'fn wallNamed(cell: vec2f) -> vec2f {\n  return vec2f(wallMod(cell.x, 2.0 * wallEdgeBlocks.x), wallMod(cell.y, 2.0 * wallEdgeBlocks.y));\n}';

/**
 * WGSL text (the library) that draws the tileable wall `wall` (createTileableWall's,
 * docs/WGSL.md): every block's colours read from its edge map, the bricks and openings
 * named by the cell modulo the period, as the GLSL library under WALL_EDGE_MAP. The map
 * is a `texture_2d<u32>` (rgba8uint, edgeMapData's bytes) that the host binds at
 * `{ group, binding }` (integers in [0, 1023]), or, without them, written into the text
 * as a constant array (periods of at most EDGE_CONSTANT_MAX blocks). Apply it before
 * withOpenings. The host draws the wall's own seed, colors and maxLine.
 */
export function withTileable(wgsl: string, at: { wall: Period; group?: number; binding?: number }): string {
  if (![OWN_BLOCKS, NO_EDGE_TEXEL, OWN_CELL, SOLVER].every((t) => wgsl.includes(t))) throw new Error('withTileable takes the WGSL library (stochastic-wall/wgsl library, once, before withOpenings): this text has no edge map to fill in');
  const o = checkOptions('withTileable', at, ['wall', 'group', 'binding'], 'a { wall, group?, binding? } object');
  const wall = checkPeriod('withTileable wall', o.wall);
  let texel: string;
  if (o.group !== undefined || o.binding !== undefined) {
    const [group, binding] = (['group', 'binding'] as const).map((k) => checkInteger(`withTileable ${k}`, o[k], 0, 1023));
    texel = `@group(${group}) @binding(${binding}) var wallEdgeMap: texture_2d<u32>;\nfn wallEdgeTexel(at: vec2i) -> vec4u {\n  return textureLoad(wallEdgeMap, at, 0);\n}`;
  } else {
    const data = edgeConstants(wall, 'withTileable');
    texel = `const wallEdgeData = array<u32, ${data.length}>(${[...data].map((v) => `${v}u`).join(', ')});\nfn wallEdgeTexel(at: vec2i) -> vec4u {\n  return (vec4u(wallEdgeData[at.y * ${3 * (wall.width / 2)} + at.x]) >> vec4u(0u, 8u, 16u, 24u)) & vec4u(255u);\n}`;
  }
  return wgsl
    .replace(OWN_BLOCKS, `const wallEdgeBlocks = vec2f(${wall.width / 2}.0, ${wall.height / 2}.0);`)
    .replace(NO_EDGE_TEXEL, texel)
    .replace(OWN_CELL, PERIOD_CELL)
    // The solver stays, under another name and unused: a tileable wall's colours are its map's.
    .replace(SOLVER, `fn wallSolveBlock(b: vec2f, t: WallTiling) -> WallBlock {\n  return wallEdgeBlock(b, t);\n}\n\nfn wallSolvedBlock(b: vec2f, t: WallTiling) -> WallBlock {\n`);
}

/** wallOpeningTexel and wallLaid as the library has them (comments stripped): no table, the brick kept. */
const NO_TEXEL = 'fn wallOpeningTexel(k: i32) -> vec4f {\n  return vec4f(0.0);\n}';
const KEEP_BRICK = 'fn wallLaid(k: WallBrick, origin: vec2f, local: vec2f) -> WallBrick {\n  return k;\n}';

/**
 * WGSL text (the library) that draws a wall laid around openings (docs/OPENINGS.md):
 * every brick query looks its brick up in the openings' table (`openingsTable(wall)`,
 * core/table.ts), read from a `texture_2d<f32>` of its RGBA32F texels that the host binds
 * at `{ group, binding }` (integers in [0, 1023]; the overrides WALL_OPENING_MASK, its
 * slots less one, and WALL_OPENING_PROBES, its longest probe, set as pipeline constants
 * or by withConstants), or written into the text as a constant array (`{ table }`: no
 * binding, for a host that binds nothing of its own, as three's node materials).
 */
export function withOpenings(wgsl: string, at: { group: number; binding: number } | { table: OpeningsTable }): string {
  if (!wgsl.includes(NO_TEXEL) || !wgsl.includes(KEEP_BRICK)) throw new Error('withOpenings takes the WGSL library (stochastic-wall/wgsl library, once): this text has no wallLaid that keeps the brick');
  const lookup = (k: string) => `fn wallLaid(k: WallBrick, origin: vec2f, local: vec2f) -> WallBrick {\n  return wallOpeningLookup(k, origin, local, ${k});\n}`;
  if (typeof at === 'object' && at !== null && 'table' in at) {
    // A tileable wall's table is keyed by the cell modulo its period: the text must name cells so (withTileable), for that period.
    const period = (at.table as Partial<OpeningsTable> | null)?.period ?? null, drawn = /const wallEdgeBlocks = vec2f\((\d+)\.0, (\d+)\.0\);/.exec(wgsl);
    const periodOfText = wgsl.includes(PERIOD_CELL) && drawn ? [2 * Number(drawn[1]), 2 * Number(drawn[2])] : null;
    if (String(period) !== String(periodOfText)) {
      throw new RangeError(`withOpenings: this table is ${period ? `a tileable wall's (${period[0]} x ${period[1]} cells)` : "the unbounded wall's"}, but the text draws ${periodOfText ? `a tileable wall of ${periodOfText[0]} x ${periodOfText[1]} cells` : 'the unbounded wall'}: make it withTileable of the wall the openings were laid on, first`);
    }
    const t = constantTable(at.table, 'withOpenings')!;
    return wgsl
      .replace(NO_TEXEL, `const wallOpeningsData = array<vec4f, ${t.texels}>(${tableTexels(t, (v) => `vec4f(${v})`)});\nfn wallOpeningTexel(k: i32) -> vec4f {\n  return wallOpeningsData[k];\n}`)
      .replace(KEEP_BRICK, lookup(`${t.slots - 1}, ${t.probes}`));
  }
  const [group, binding] = (['group', 'binding'] as const).map((k) => checkInteger(`withOpenings ${k}`, (at as Record<string, unknown> | null)?.[k], 0, 1023));
  return wgsl
    .replace(NO_TEXEL, `@group(${group}) @binding(${binding}) var wallOpenings: texture_2d<f32>;\nfn wallOpeningTexel(k: i32) -> vec4f {\n  return textureLoad(wallOpenings, vec2i(k & 1023, k >> 10), 0);\n}`)
    .replace(KEEP_BRICK, `override WALL_OPENING_MASK: i32 = 1;\noverride WALL_OPENING_PROBES: i32 = 1;\n${lookup('WALL_OPENING_MASK, WALL_OPENING_PROBES')}`);
}

/** Index of the bracket closing the one opened at `open` (`(` or `{`) in `text`. */
function closing(text: string, open: number): number {
  const [a, b] = text[open] === '(' ? ['(', ')'] : ['{', '}'];
  let depth = 0;
  for (let k = open; k < text.length; k++) {
    if (text[k] === a) depth++;
    else if (text[k] === b && --depth === 0) return k;
  }
  throw new Error(`unbalanced ${a} at ${open}`);
}

/**
 * WGSL text with the module-scope binding `name` (a texture a host cannot bind at a group
 * of its own: three's node materials) taken as a parameter instead: its declaration goes,
 * and every function that reads it, or calls one that does (or one of `takers`), takes it
 * as its last parameter, of `type`, and passes it on. Returns the text and every function
 * that now takes it, for the callers written apart (three's wgslFn nodes).
 */
export function threadParameter(wgsl: string, name: string, type: string, takers: ReadonlySet<string> = new Set()): { text: string; takers: Set<string> } {
  const text = wgsl.replace(new RegExp(`^@group\\(\\d+\\) @binding\\(\\d+\\) var ${name}: [^;]+;\\n`, 'm'), '');
  const fns = [...text.matchAll(/\bfn (\w+)\(/g)].map((m) => {
    const open = m.index + m[0].length - 1, shut = closing(text, open), body = text.indexOf('{', shut);
    return { name: m[1]!, open, shut, body, end: closing(text, body) };
  });
  const uses = new RegExp(`\\b${name}\\b`), all = new Set(takers);
  for (let grown = true; grown; ) {
    grown = false;
    for (const f of fns) {
      const body = text.slice(f.body, f.end);
      if (!all.has(f.name) && (uses.test(body) || [...all].some((g) => new RegExp(`\\b${g}\\(`).test(body)))) {
        all.add(f.name);
        grown = true;
      }
    }
  }
  // Insertions from the end, so that every index found stays right.
  const at: [number, string][] = [];
  for (const f of fns) {
    if (all.has(f.name)) at.push([f.shut, `${text.slice(f.open + 1, f.shut).trim() ? ', ' : ''}${name}: ${type}`]);
    for (const m of text.slice(f.body, f.end).matchAll(/\b(\w+)\(/g)) {
      if (!all.has(m[1]!)) continue;
      const open = f.body + m.index + m[0].length - 1, shut = closing(text, open);
      at.push([shut, `${text.slice(open + 1, shut).trim() ? ', ' : ''}${name}`]);
    }
  }
  let out = text;
  for (const [k, insert] of at.sort((a, b) => b[0] - a[0])) out = out.slice(0, k) + insert + out.slice(k);
  return { text: out, takers: all };
}

/** The generated chunk <constants>: view ids, dapping kinds, WALL_NO_LIMIT, WallShading, its layout and the presets. */
export const constants: string = chunks.constants!;
/** The chunk <brick> (shaders/brick.wgsl). */
export const brick: string = brickText;
/** The chunk <colour> (shaders/colour.wgsl). */
export const colour: string = colourText;
/** The chunk <dapping> (shaders/dapping.wgsl). */
export const dapping: string = dappingText;
/** The chunk <hash> (shaders/hash.wgsl). */
export const hash: string = hashText;
/** The chunk <params> (shaders/params.wgsl). */
export const params: string = paramsText;
/** The chunk <shading> (shaders/shading.wgsl). */
export const shading: string = shadingText;
/** The chunk <solver> (shaders/solver.wgsl). */
export const solver: string = solverText;
/** The chunk <surface> (shaders/surface.wgsl). */
export const surface: string = surfaceText;
/** The chunk <tiling> (shaders/tiling.wgsl). */
export const tiling: string = tilingText;
