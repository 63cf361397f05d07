/**
 * The public wall: options checked once, then pure queries (a wall's table of solved
 * blocks, blocks.ts, makes repeated ones fast and never changes an answer).
 */
import { hashKey, MAX_SEED } from './hash.js';
import { dappingFor } from './dapping.js';
import { colourOffset } from './colour.js';
import { createBlocks, edgeH, edgeV } from './blocks.js';
import { brickAt, brickParams, emptyBrick, type Brick } from './brick.js';

/** Options of `createWall`; every field is optional. */
export interface WallOptions {
  /** Integer in [0, 2^20]; default 0. */
  seed?: number;
  /** Edge colours, an integer in [3, 64]; default 4. More colours, more brick sizes. */
  colors?: number;
  /** Longest run of same-orientation tiles: an integer in [1, 2^20], or Infinity (no limit, §4.2); default 2. */
  maxLine?: number;
}

/** A tile: its four edge colours and its orientation (eq. 1, 2). */
export interface Tile {
  bottom: number;
  top: number;
  left: number;
  right: number;
  orientation: 'horizontal' | 'vertical';
}

/** An unbounded, seeded, random-access wall. */
export interface Wall {
  /** The options in force, defaults filled in. */
  readonly seed: number;
  readonly colors: number;
  readonly maxLine: number;
  /** H(i, j) in [0, colors): colour of the bottom edge of cell (i, j); integers |i|, |j| <= 2^23. */
  h(i: number, j: number): number;
  /** V(i, j) in [0, colors): colour of the left edge of cell (i, j); integers |i|, |j| <= 2^23. */
  v(i: number, j: number): number;
  /** The tile of cell (i, j) = [i, i+1) x [j, j+1); integers |i|, |j| <= 2^23. */
  tile(i: number, j: number): Tile;
  /** The brick containing point (x, y) in cell units; finite |x|, |y| < 2^23. */
  brickAt(x: number, y: number): Brick;
  /** As brickAt, but fills and returns `out` (no allocation: for hot loops). */
  brickInto(x: number, y: number, out: Brick): Brick;
  /** The brick named by cell (i, j), whose bottom-left corner lies in it (one per cell); |i|, |j| < 2^23 - 1. */
  brick(i: number, j: number): Brick;
}

/** Largest |cell index| accepted by h, v and tile. */
export const CELL_LIMIT = 2 ** 23;
/** Points must satisfy |x|, |y| < COORD_LIMIT. */
export const COORD_LIMIT = 2 ** 23;
/** Largest finite maxLine. */
export const MAX_LINE_LIMIT = 2 ** 20;

function checkInteger(name: string, value: unknown, lo: number, hi: number, extra = ''): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < lo || value > hi) {
    throw new RangeError(`${name} must be an integer in [${lo}, ${hi}]${extra}, got ${String(value)}`);
  }
  return value;
}

function checkCell(name: string, value: number): void {
  if (!Number.isInteger(value) || value < -CELL_LIMIT || value > CELL_LIMIT) {
    throw new RangeError(`${name} must be an integer in [-${CELL_LIMIT}, ${CELL_LIMIT}], got ${String(value)}`);
  }
}

function checkCoordinate(name: string, value: number): void {
  if (!(Math.abs(value) < COORD_LIMIT)) {
    throw new RangeError(`${name} must be a finite number in (-${COORD_LIMIT}, ${COORD_LIMIT}), got ${String(value)}`);
  }
}

const KNOWN = new Set(['seed', 'colors', 'maxLine']);

/** Creates a wall (80 KB, its table of solved blocks); throws RangeError naming the option and its range on bad input. */
export function createWall(options: WallOptions = {}): Wall {
  if (typeof options !== 'object' || options === null) {
    throw new TypeError(`createWall takes an options object, got ${String(options)}`);
  }
  for (const k of Object.keys(options)) {
    if (!KNOWN.has(k)) throw new RangeError(`unknown option ${k}: allowed are seed, colors, maxLine`);
  }
  const seed = checkInteger('seed', options.seed ?? 0, 0, MAX_SEED);
  const colors = checkInteger('colors', options.colors ?? 4, 3, 64);
  const maxLine = options.maxLine ?? 2;
  if (maxLine !== Infinity) checkInteger('maxLine', maxLine, 1, MAX_LINE_LIMIT, ' or Infinity');
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) });
  const p = brickParams(blocks, hashKey(seed, 1));

  return {
    seed,
    colors,
    maxLine,
    h(i, j) {
      checkCell('i', i);
      checkCell('j', j);
      return edgeH(blocks, i, j);
    },
    v(i, j) {
      checkCell('i', i);
      checkCell('j', j);
      return edgeV(blocks, i, j);
    },
    tile(i, j) {
      checkCell('i', i);
      checkCell('j', j);
      const bottom = edgeH(blocks, i, j), top = edgeH(blocks, i, j + 1);
      const left = edgeV(blocks, i, j), right = edgeV(blocks, i + 1, j);
      return { bottom, top, left, right, orientation: bottom === top ? 'vertical' : 'horizontal' };
    },
    brickAt(x, y) {
      checkCoordinate('x', x);
      checkCoordinate('y', y);
      return brickAt(p, x, y, emptyBrick());
    },
    brickInto(x, y, out) {
      checkCoordinate('x', x);
      checkCoordinate('y', y);
      return brickAt(p, x, y, out);
    },
    brick(i, j) {
      checkCell('i', i);
      checkCell('j', j);
      // The corner is the up-stub of a horizontal tile, the right stub of a vertical one.
      // Bricks are at least 1/(colors + 1) wide and high, so a point half that far
      // inside the corner lies in the brick, whatever the rounding of i + offset.
      const bottom = edgeH(blocks, i, j), top = edgeH(blocks, i, j + 1), left = edgeV(blocks, i, j), right = edgeV(blocks, i + 1, j);
      const vertical = bottom === top;
      const inset = 0.5 / (colors + 1);
      const x = i + colourOffset(vertical ? bottom : top, colors) + inset;
      const y = j + colourOffset(vertical ? right : left, colors) + inset;
      checkCoordinate('i', x);
      checkCoordinate('j', y);
      return brickAt(p, x, y, emptyBrick());
    },
  };
}
