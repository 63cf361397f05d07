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
import { buildWgslLibrary, fixOverrides } from './include.js';
import { checkInteger } from '../core/check.js';
import type { OpeningsTable } from '../core/table.js';
import { constantTable, tableTexels } from './openings.js';

/** Every WGSL chunk by name (`#include <name>` in the raw files), the generated <constants> included. */
export const chunks: Readonly<Record<string, string>> = /* @__PURE__ */ withGeneratedWgsl({ brick: brickText, colour: colourText, dapping: dappingText, hash: hashText, params: paramsText, shading: shadingText, solver: solverText, surface: surfaceText, tiling: tilingText }, { comments: false });

/** The whole WGSL library, self-contained (no includes, no entry point, no bindings): WallParams, wallTile, wallBrick, wallBrickAt, WallShading and the presets, the surface, wallLit, the views, wallPixel and wallSurfaceOver; paste it in front of your own module. */
export const library: string = /* @__PURE__ */ buildWgslLibrary(chunks);

/**
 * WGSL text (the library) with some of its overrides (WALL_DAPPING_KIND, WALL_FEATURES,
 * WALL_ANTIALIAS, WALL_ANISOTROPY, WALL_STAMPS, WALL_SCRATCHES) fixed as constants, for a
 * host that sets no pipeline constants; throws naming an unknown override or a bad value.
 */
export const withConstants: (wgsl: string, values: Readonly<Record<string, number | boolean>>) => string = fixOverrides;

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
    // The WGSL library has no edge map (no tileable wall), so it cannot reduce a cell modulo a period as brick.glsl does.
    const period = (at.table as Partial<OpeningsTable> | null)?.period;
    if (period) throw new RangeError(`withOpenings: this table is a tileable wall's (${period[0]} x ${period[1]} cells, keyed by the cell modulo its period), which the WGSL library cannot draw: it has no tileable wall; lay the openings with createWall`);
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
