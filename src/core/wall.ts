/**
 * The public wall: options checked once, then pure queries (a wall's table of solved
 * blocks, blocks.ts, makes repeated ones fast and never changes an answer).
 */
import { hashKey, MAX_SEED } from './hash.js';
import { dappingFor } from './dapping.js';
import { createBlocks, edgeH, edgeV } from './blocks.js';
import { brickAt, brickOfCell, brickParams, bricksIn, emptyBrick, type Brick, type BrickParams } from './brick.js';
import { checkBelow, checkInteger, checkOptions, formatValue } from './check.js';

/** Options of `createWall`; every field is optional, and undefined means its default. */
export interface WallOptions {
  /** Integer in [0, 2^20]; default 0. */
  seed?: number | undefined;
  /** Edge colours, an integer in [3, 64]; default 4. More colours, more brick sizes. */
  colors?: number | undefined;
  /** Longest run of same-orientation tiles: an integer in [1, 2^20], or Infinity (no limit, §4.2); default 2. */
  maxLine?: number | undefined;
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
  /** Every brick that meets [x0, x1) x [y0, y1) (finite, |.| < 2^23, at most 2^20 cells), once each, bottom row first; u, v, distance are those of its corner (0). */
  bricksIn(x0: number, y0: number, x1: number, y1: number): Brick[];
  /** The brick named by cell (i, j), whose bottom-left corner lies in it (one per cell); integers in [-2^23 - 1, 2^23 - 1], every cell brickAt can name. */
  brick(i: number, j: number): Brick;
}

/** Largest |cell index| accepted by h, v and tile. */
export const CELL_LIMIT = 2 ** 23;
/** Points must satisfy |x|, |y| < COORD_LIMIT. */
export const COORD_LIMIT = 2 ** 23;
/** Largest finite maxLine. */
export const MAX_LINE_LIMIT = 2 ** 20;
/**
 * brick(i, j) takes integers in [-COORD_LIMIT - 1, COORD_LIMIT - 1]: exactly the cells
 * brickAt can name (a point's cell is in [-COORD_LIMIT, COORD_LIMIT - 1], and its
 * brick's corner lies in that cell or the one before it on each axis).
 */
const BRICK_LO = -COORD_LIMIT - 1, BRICK_HI = COORD_LIMIT - 1;
/** Most cells a bricksIn region may meet: its answer is an array, about a brick per cell. */
const REGION_CELLS = 2 ** 20;

const checkCell = (name: string, value: unknown) => checkInteger(name, value, -CELL_LIMIT, CELL_LIMIT);
const checkPoint = (name: string, value: unknown) => checkBelow(name, value, COORD_LIMIT);

/** `out` when brickInto can fill it: an object not frozen (a frozen one is refused before anything is written). */
function checkOut(out: unknown): Brick {
  let frozen = true;
  try {
    frozen = typeof out !== 'object' || out === null || Object.isFrozen(out);
  } catch {
    // A revoked Proxy: nothing can be written to it.
  }
  if (frozen) throw new TypeError(`out must be a writable Brick object to fill (not frozen), got ${out !== null && typeof out === 'object' ? 'a frozen or revoked object' : formatValue(out)}`);
  return out as Brick;
}

/** brickAt into a caller's `out`: a write its setters or Proxy traps refuse is a TypeError naming it. */
function fill(p: BrickParams, x: number, y: number, out: Brick): Brick {
  try {
    return brickAt(p, x, y, out);
  } catch (e) {
    throw new TypeError(`out could not be written: ${e instanceof Error ? e.message : formatValue(e)}`);
  }
}

const OPTIONS = ['seed', 'colors', 'maxLine'] as const;

/** The options in force: each field checked, undefined read as its default; throws RangeError naming the option. */
export function wallOptions(options: WallOptions | undefined): { seed: number; colors: number; maxLine: number } {
  const o = checkOptions('createWall', options, OPTIONS);
  // undefined is the default; null, like any other non-number, is refused.
  const seed = checkInteger('seed', o.seed === undefined ? 0 : o.seed, 0, MAX_SEED);
  const colors = checkInteger('colors', o.colors === undefined ? 4 : o.colors, 3, 64);
  const maxLine = o.maxLine === undefined ? 2 : o.maxLine;
  if (maxLine !== Infinity) checkInteger('maxLine', maxLine, 1, MAX_LINE_LIMIT, ' or Infinity');
  return { seed, colors, maxLine };
}

/** Creates a wall; throws RangeError naming the option, its range and the value on bad input. */
export function createWall(options?: WallOptions): Wall {
  return wallWithTable(options);
}

/** createWall, its table of solved blocks made 2^tableBits blocks wide from the start (npm run bench compares). */
export function wallWithTable(options: WallOptions | undefined, tableBits?: number): Wall {
  const { seed, colors, maxLine } = wallOptions(options);
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) }, { bits: tableBits });
  return wallFrom(seed, colors, maxLine, brickParams(blocks, seed));
}

/** The queries of a wall, checked, over brick parameters `p` (the procedural wall's, or a tileable wall's). */
export function wallFrom(seed: number, colors: number, maxLine: number, p: BrickParams): Wall {
  const blocks = p.blocks;
  return {
    seed,
    colors,
    maxLine,
    h(i, j) {
      return edgeH(blocks, checkCell('i', i), checkCell('j', j));
    },
    v(i, j) {
      return edgeV(blocks, checkCell('i', i), checkCell('j', j));
    },
    tile(i, j) {
      checkCell('i', i);
      checkCell('j', j);
      const bottom = edgeH(blocks, i, j), top = edgeH(blocks, i, j + 1);
      const left = edgeV(blocks, i, j), right = edgeV(blocks, i + 1, j);
      return { bottom, top, left, right, orientation: bottom === top ? 'vertical' : 'horizontal' };
    },
    brickAt(x, y) {
      return brickAt(p, checkPoint('x', x), checkPoint('y', y), emptyBrick());
    },
    brickInto(x, y, out) {
      return fill(p, checkPoint('x', x), checkPoint('y', y), checkOut(out));
    },
    brick(i, j) {
      checkInteger('i', i, BRICK_LO, BRICK_HI);
      checkInteger('j', j, BRICK_LO, BRICK_HI);
      return brickOfCell(p, i, j, emptyBrick());
    },
    bricksIn(x0, y0, x1, y1) {
      checkPoint('x0', x0);
      checkPoint('y0', y0);
      checkPoint('x1', x1);
      checkPoint('y1', y1);
      if (x1 < x0 || y1 < y0) throw new RangeError(`bricksIn needs x0 <= x1 and y0 <= y1, got [${x0}, ${x1}) x [${y0}, ${y1})`);
      // The cells the region meets: an empty region (x0 == x1 or y0 == y1) meets none.
      const cells = x0 < x1 && y0 < y1 ? (Math.ceil(x1) - Math.floor(x0)) * (Math.ceil(y1) - Math.floor(y0)) : 0;
      if (cells > REGION_CELLS) throw new RangeError(`bricksIn takes a region of at most 2^20 cells, got ${cells} (${Math.ceil(x1) - Math.floor(x0)} x ${Math.ceil(y1) - Math.floor(y0)}): split it`);
      return bricksIn(p, x0, y0, x1, y1);
    },
  };
}
