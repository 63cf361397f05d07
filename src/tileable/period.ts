/**
 * A tileable wall's data without its queries (docs/BASELINES.md): the options checked,
 * and the 2 x 2 blocks of one period in the slot layout (torus.ts builds them). The
 * renderer uploads these blocks and needs nothing else, so it does not carry the brick
 * code; createTileableWall (tileable.ts) puts the core's queries over them.
 */
import { wallOptions, type WallOptions } from '../core/wall.js';
import { checkOptions, formatValue } from '../core/check.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../core/slots.js';
import { torusBlocks } from './torus.js';
import { H, V, type EdgeGrid } from './grid.js';

/** Options of `createTileableWall`: the period in cells and the wall's own options. */
export interface TileableWallOptions extends WallOptions {
  /** Cells across one period: an even integer in [4, 4096], for every maxLine. */
  width: number;
  /** Cells up one period: as width. */
  height: number;
}

/** One period of a tileable wall: its options in force and the 12 colours of each 2 x 2 block, block row by block row. */
export interface Period {
  readonly width: number;
  readonly height: number;
  readonly seed: number;
  readonly colors: number;
  readonly maxLine: number;
  readonly blocks: Int8Array;
}

/**
 * How a subpath reads the tileable option: the period for `input` (a { width, height }
 * or a built wall) of the wall in force, or null. Passed in, so that a subpath that
 * cannot draw a tileable wall does not carry the period's solver.
 */
export type TileableOf = (input: unknown, wall: { seed: number; colors: number; maxLine: number }, what: string) => Period | null;

/** Largest period side. */
export const PERIOD_MAX = 4096;
/** Smallest period side: two blocks, so that a block's neighbours on the torus are other blocks. */
export const PERIOD_MIN = 4;

/** True when `p` is the period of these options (the renderer and the playground keep a built one while this holds). */
export function periodIs(p: Period, o: { width: number; height: number; seed: number; colors: number; maxLine: number }): boolean {
  return p.width === o.width && p.height === o.height && p.seed === o.seed && p.colors === o.colors && p.maxLine === o.maxLine;
}

/** `value` when it is a period side createTileableWall takes; else a RangeError saying why. */
export function checkSide(name: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value % 2 !== 0 || value < PERIOD_MIN || value > PERIOD_MAX) {
    throw new RangeError(`${name} must be an even integer in [${PERIOD_MIN}, ${PERIOD_MAX}] (even: the wall is read in 2 x 2 blocks), got ${formatValue(value)}`);
  }
  return value;
}

/** The 12 slots of every block of a periodic grid of even sides, block row by block row. */
export function blockSlots(g: EdgeGrid): Int8Array {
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

/** One period of the tileable wall `options` asks for (torus.ts: it always exists); throws RangeError naming the option and its range. `progress` as torusBlocks. */
export function createPeriod(options: TileableWallOptions, progress?: (done: number) => void): Period {
  const o = checkOptions('createTileableWall', options, ['width', 'height', 'seed', 'colors', 'maxLine'], 'an options object { width, height, seed, colors, maxLine }');
  const { seed, colors, maxLine } = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const width = checkSide('width', o.width), height = checkSide('height', o.height);
  return { width, height, seed, colors, maxLine, blocks: torusBlocks(width, height, seed, colors, maxLine, progress) };
}
