/**
 * The public wall: options checked once, then pure queries (a wall's table of solved
 * blocks, blocks.ts, makes repeated ones fast and never changes an answer).
 */
import { hashKey, MAX_SEED } from './hash.js';
import { dappingFor } from './dapping.js';
import { createBlocks, edgeH, edgeV } from './blocks.js';
import { brickAt, brickColumns, brickOf, brickOfCell, brickParams, emptyBrick, scanBricks, type Brick, type BrickColumns, type BrickParams } from './brick.js';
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
  /** The bricks of bricksIn, in its order, passed one by one to `visit` in one reused record (copy what you keep); returns how many. */
  forEachBrickIn(x0: number, y0: number, x1: number, y1: number, visit: (brick: Brick) => void): number;
  /** The bricks of bricksIn, in its order, as columns of typed arrays: no object per brick. */
  brickArraysIn(x0: number, y0: number, x1: number, y1: number): BrickArrays;
  /** The brick named by cell (i, j), whose bottom-left corner lies in it (one per cell); integers in [-2^23 - 1, 2^23 - 1], every cell brickAt can name. */
  brick(i: number, j: number): Brick;
}

/** Bricks as columns: brick k is [x0[k], x1[k]) x [y0[k], y1[k]), named by cell (i[k], j[k]), with value random[k]; each array holds `count` entries. */
export interface BrickArrays extends BrickColumns {
  readonly count: number;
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

/** How many cells [x0, x1) x [y0, y1) meets, each bound checked; RangeError when it is not a region or meets more than REGION_CELLS. */
function checkRegion(what: string, x0: unknown, y0: unknown, x1: unknown, y1: unknown): number {
  const a = checkPoint('x0', x0), b = checkPoint('y0', y0), c = checkPoint('x1', x1), d = checkPoint('y1', y1);
  if (c < a || d < b) throw new RangeError(`${what} needs x0 <= x1 and y0 <= y1, got [${a}, ${c}) x [${b}, ${d})`);
  // An empty region (x0 == x1 or y0 == y1) meets no cell.
  const w = Math.ceil(c) - Math.floor(a), h = Math.ceil(d) - Math.floor(b);
  const cells = a < c && b < d ? w * h : 0;
  if (cells > REGION_CELLS) throw new RangeError(`${what} takes a region of at most 2^20 cells, got ${cells} (${w} x ${h}): split it`);
  return cells;
}

/** bricksIn's bricks as typed arrays, sized for the candidates (a brick per cell of the region grown by one on each axis). */
function brickArrays(p: BrickParams, x0: number, y0: number, x1: number, y1: number, cells: number): BrickArrays {
  const a = brickColumns(cells ? (Math.ceil(x1) - Math.floor(x0) + 1) * (Math.ceil(y1) - Math.floor(y0) + 1) : 0);
  const columns = Object.keys(a) as (keyof BrickColumns)[];
  let k = 0;
  const count = scanBricks(p, x0, y0, x1, y1, (c, n) => {
    for (const name of columns) a[name].set(c[name].subarray(0, n), k);
    k += n;
  });
  const cut = Object.fromEntries(columns.map((name) => [name, a[name].subarray(0, count)])) as unknown as BrickColumns;
  return { count, ...cut };
}

/**
 * brickAt into a caller's `out`, an object: a frozen one is refused (strict code throws
 * at the first write, so nothing is written), and a write its setters or Proxy traps
 * refuse is a TypeError naming it. Object.isFrozen is asked only then, off the hot path.
 */
function fill(p: BrickParams, x: number, y: number, out: Brick): Brick {
  if (typeof out !== 'object' || out === null) throw new TypeError(`out must be a writable Brick object to fill (not frozen), got ${formatValue(out)}`);
  try {
    return brickAt(p, x, y, out);
  } catch (e) {
    let frozen = true;
    try {
      frozen = Object.isFrozen(out);
    } catch {
      // A revoked Proxy: nothing can be written to it.
    }
    if (frozen) throw new TypeError('out must be a writable Brick object to fill (not frozen), got a frozen or revoked object');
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
      return fill(p, checkPoint('x', x), checkPoint('y', y), out);
    },
    brick(i, j) {
      checkInteger('i', i, BRICK_LO, BRICK_HI);
      checkInteger('j', j, BRICK_LO, BRICK_HI);
      return brickOfCell(p, i, j, emptyBrick());
    },
    bricksIn(x0, y0, x1, y1) {
      checkRegion('bricksIn', x0, y0, x1, y1);
      const out: Brick[] = [];
      scanBricks(p, x0, y0, x1, y1, (c, n) => {
        for (let k = 0; k < n; k++) out.push(brickOf(c, k, emptyBrick()));
      });
      return out;
    },
    forEachBrickIn(x0, y0, x1, y1, visit) {
      checkRegion('forEachBrickIn', x0, y0, x1, y1);
      if (typeof visit !== 'function') throw new TypeError(`visit must be a function, got ${formatValue(visit)}`);
      const b = emptyBrick();
      try {
        return scanBricks(p, x0, y0, x1, y1, (c, n) => {
          for (let k = 0; k < n; k++) visit(brickOf(c, k, b));
        });
      } catch (e) {
        // The record is lent and written again for the next brick: a visitor that froze it broke that.
        if (Object.isFrozen(b)) throw new TypeError('forEachBrickIn: visit froze the brick record it is lent, which is reused for the next brick: keep a copy instead ({ ...brick })', { cause: e });
        throw e;
      }
    },
    brickArraysIn(x0, y0, x1, y1) {
      return brickArrays(p, x0, y0, x1, y1, checkRegion('brickArraysIn', x0, y0, x1, y1));
    },
  };
}
