/**
 * The openings option of the renderer and the materials: a wall createWall laid around
 * openings (docs/OPENINGS.md), checked against the seed, colors and maxLine in force, and
 * the table its shaders read; one reading, so that every consumer refuses the same things
 * with the same words.
 */
import { openingsTableOf, type Wall } from '../core/wall.js';
import type { OpeningsTable } from '../core/table.js';
import { formatValue, isArray } from '../core/check.js';
import { literal } from './constants.js';

/** A wall laid around openings and the table a shader reads them from. */
export interface Laid {
  readonly wall: Wall;
  readonly table: OpeningsTable;
}

/**
 * The laid wall `given` (null, or a wall laid around no openings: none; on a tileable
 * wall, createTileableWall's with its period) for `who` drawing `wall`'s seed, colors
 * and maxLine, with its table; `kept` when it is that wall again. TypeError for what is
 * not a laid wall, RangeError for one of other options or of another period.
 */
export function openingsOption(given: unknown, kept: Laid | null, wall: { seed: number; colors: number; maxLine: number }, tileable: { width: number; height: number } | null, who: string): Laid | null {
  if (given === null || given === undefined) return null;
  const w = given as Wall;
  const table = openingsTableOf(w);
  // A wall of createWall's laid around no openings draws as no openings.
  const none = !table && typeof w === 'object' && typeof w.brickAt === 'function' && isArray(w.openings) && w.openings.length === 0;
  if (!table && !none) throw new TypeError(`openings takes a wall createWall laid around openings (createWall({ seed, colors, maxLine, openings })), or null, got ${formatValue(given)}`);
  if (w.seed !== wall.seed || w.colors !== wall.colors || w.maxLine !== wall.maxLine) {
    throw new RangeError(`openings was laid on a wall of seed ${w.seed}, colors ${w.colors}, maxLine ${w.maxLine}, but ${who} draws seed ${wall.seed}, colors ${wall.colors}, maxLine ${wall.maxLine}: lay it with the same options`);
  }
  if (!table) return null;
  // A tileable wall's openings repeat with it: they are laid by createTileableWall, with its period.
  const period = w as unknown as { width?: unknown; height?: unknown; blocks?: unknown };
  const repeats = period.blocks instanceof Int8Array;
  if (tileable && !(repeats && period.width === tileable.width && period.height === tileable.height)) {
    throw new RangeError(`openings on a tileable wall of ${tileable.width} x ${tileable.height} cells repeat with it: lay them with createTileableWall({ width: ${tileable.width}, height: ${tileable.height}, seed, colors, maxLine, openings }) and pass that wall as openings (and as tileable)`);
  }
  if (!tileable && repeats) throw new RangeError(`openings was laid on a tileable wall (${formatValue(period.width)} x ${formatValue(period.height)} cells), but ${who} draws the unbounded one: pass that wall as tileable too`);
  return kept?.wall === w ? kept : { wall: w, table };
}

/** The #defines of a program drawing `laid`: WALL_OPENINGS and WALL_OPENING_PROBES (the table's longest probe); none without. */
export function openingsDefines(laid: Laid | null): Record<string, number> {
  return laid ? { WALL_OPENINGS: 1, WALL_OPENING_PROBES: laid.table.probes } : {};
}

/** The texels of `table` in use, each written by `texel` from its four float32 literals (exact), joined for a constant array. */
export function tableTexels(table: OpeningsTable, texel: (values: string) => string): string {
  const out: string[] = [];
  for (let k = 0; k < table.texels; k++) out.push(texel([...table.data.subarray(4 * k, 4 * k + 4)].map(literal).join(', ')));
  return out.join(',\n');
}

/**
 * The GLSL that draws `laid` from a constant array rather than a texture (ShaderToy,
 * three's node materials on WebGL2): WALL_OPENINGS and its probes, the mask, and the
 * table's texels in use as WALL_OPENINGS_DATA, which brick.glsl's wallOpeningTexel reads.
 */
export function openingsGlsl(table: OpeningsTable): string {
  return `#define WALL_OPENINGS 1
#define WALL_OPENING_PROBES ${table.probes}
#define wallOpeningMask ${table.slots - 1}
#define WALL_OPENINGS_DATA wallOpeningsData
const vec4 wallOpeningsData[${table.texels}] = vec4[${table.texels}](
${tableTexels(table, (v) => `vec4(${v})`)});`;
}

/** Most texels a table written into a shader as a constant array may have (about 100 to 200 openings of a facade's kind): 64 KB, the largest private array ANGLE (Chromium's WebGL) compiles; measured, 3,636 texels compile, 4,138 are refused (docs/OPENINGS.md). */
export const CONSTANT_TABLE_MAX = 4096;

/** `table` when it fits in a shader as a constant array (for `who`, which binds no texture); RangeError saying what to use instead. */
export function constantTable(table: OpeningsTable | null, who: string): OpeningsTable | null {
  if (table && table.texels > CONSTANT_TABLE_MAX) throw new RangeError(`openings: the table of this wall is ${table.texels} texels, and ${who} writes it into the shader, which takes at most ${CONSTANT_TABLE_MAX}: draw fewer openings per wall, or use the renderer or stochastic-wall/three, which read it from a texture`);
  return table;
}
