/**
 * A tileable wall (docs/BASELINES.md): Appendix A's NPD (NP without a limit) for a
 * width x height period, with the procedural wall's queries on the whole plane. Its
 * solved grid feeds the same brick code through the blocks it is read in (2 x 2 cells,
 * as the procedural solve gives them), so that every query of the core's wall answers
 * here too, periodic: tile(i + width, j) = tile(i, j + height) = tile(i, j).
 */
import { wallFrom, wallOptions, type Wall, type WallOptions } from '../core/wall.js';
import { createBlocks } from '../core/blocks.js';
import { brickParams } from '../core/brick.js';
import { dappingFor } from '../core/dapping.js';
import { hashKey } from '../core/hash.js';
import { checkInteger, checkOptions, formatValue } from '../core/check.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../core/slots.js';
import { nonProcedural } from './appendixA.js';
import { H, V, type EdgeGrid } from './grid.js';

/** Options of `createTileableWall`: the period in cells and the wall's own options. */
export interface TileableWallOptions extends WallOptions {
  /** Cells across one period: an even integer in [max(4, maxLine + 2), 4096]. */
  width: number;
  /** Cells up one period: as width. */
  height: number;
}

/** A wall that repeats every width x height cells; `blocks`: its 12 colours per 2 x 2 block, row by row (what the renderer uploads). */
export interface TileableWall extends Wall {
  readonly width: number;
  readonly height: number;
  readonly blocks: Int8Array;
}

/** Largest period side. */
export const PERIOD_MAX = 4096;

/** The smallest side for maxLine: every row needs two vertical tiles and every column two horizontal ones (Appendix A), even. */
export function periodMin(maxLine: number): number {
  return maxLine === Infinity || maxLine >= PERIOD_MAX ? 4 : Math.max(4, maxLine + 2 + ((maxLine + 2) & 1));
}

/** `value` when it is a period side createTileableWall takes for maxLine; else a RangeError saying why. */
export function checkSide(name: string, value: unknown, maxLine: number): number {
  const lo = periodMin(maxLine);
  if (typeof value !== 'number' || !Number.isInteger(value) || value % 2 !== 0 || value < lo || value > PERIOD_MAX) {
    throw new RangeError(`${name} must be an even integer in [${lo}, ${PERIOD_MAX}] for maxLine ${maxLine} (even: the wall is read in 2 x 2 blocks; at least max(4, maxLine + 2): every row needs two vertical tiles and every column two horizontal ones to close onto itself), got ${formatValue(value)}`);
  }
  return value;
}

/** The 12 slots of every block of a periodic grid, block row by block row. */
function blockSlots(g: EdgeGrid): Int8Array {
  const bw = g.width / 2, bh = g.height / 2;
  const out = new Int8Array(bw * bh * BLOCK_SLOTS);
  for (let by = 0; by < bh; by++) for (let bx = 0; bx < bw; bx++) {
    const o = (by * bw + bx) * BLOCK_SLOTS;
    // Row 2 of the last block row is the grid's top edge (= row 0) and column 2 of the last block column its right edge (= column 0).
    for (let r = 0; r < 3; r++) for (let c = 0; c < 2; c++) out[o + hSlot(c, r)] = H(g, 2 * bx + c, 2 * by + r);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 2; r++) out[o + vSlot(c, r)] = V(g, 2 * bx + c, 2 * by + r);
  }
  return out;
}

/** Creates a tileable wall; throws RangeError naming the option, its range and why, on bad input. */
export function createTileableWall(options: TileableWallOptions): TileableWall {
  const o = checkOptions('createTileableWall', options, ['width', 'height', 'seed', 'colors', 'maxLine'], 'an options object { width, height, seed, colors, maxLine }');
  const { seed, colors, maxLine } = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const width = checkSide('width', o.width, maxLine), height = checkSide('height', o.height, maxLine);
  return wallOfGrid(nonProcedural(width, height, colors, maxLine, seed), seed, maxLine);
}

/**
 * The wall of any periodic grid of even sides (a baseline's, for its tests; NPD's for
 * createTileableWall): the core's queries over its blocks, its brick values those of
 * `seed`, `maxLine` reported as given.
 */
export function wallOfGrid(g: EdgeGrid, seed: number, maxLine: number): TileableWall {
  const { width, height, colors } = g;
  const slots = blockSlots(g);
  const bw = width / 2, bh = height / 2;
  const solve = (bx: number, by: number, e: Int8Array, at: number) => {
    const k = ((((by % bh) + bh) % bh) * bw + (((bx % bw) + bw) % bw)) * BLOCK_SLOTS;
    for (let n = 0; n < BLOCK_SLOTS; n++) e[at + n] = slots[k + n]!;
  };
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) }, { solve });
  return { ...wallFrom(seed, colors, maxLine, brickParams(blocks, seed, [width, height])), width, height, blocks: slots };
}

