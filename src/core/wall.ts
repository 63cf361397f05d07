/**
 * The public wall: options checked once, then pure queries (a wall's table of solved
 * blocks, blocks.ts, makes repeated ones fast and never changes an answer).
 */
import { hashKey, MAX_SEED } from './hash.js';
import { dappingFor } from './dapping.js';
import { createBlocks, edgeH, edgeV } from './blocks.js';
import { brickAt, brickColumns, brickOf, brickOfCell, brickParams, emptyBrick, scanBricks, type Brick, type BrickColumns, type BrickParams } from './brick.js';
import { checkBelow, checkInteger, checkOptions, formatValue } from './check.js';
import { buildTable, type OpeningsTable } from './table.js';
import { checkMinPiece, checkOpenings, laidAt, layOpenings, MIN_PIECE, settle, type WallAt, partBrick, partsNear, pieceBrick, piecesOf, type Laid, type Opening, type OpeningOptions } from './opening.js';

/** Options of `createWall`; every field is optional, and undefined means its default. */
export interface WallOptions {
  /** Integer in [0, 2^20]; default 0. */
  seed?: number | undefined;
  /** Edge colours, an integer in [3, 64]; default 4. More colours, more brick sizes. */
  colors?: number | undefined;
  /** Longest run of same-orientation tiles: an integer in [1, 2^20], or Infinity (no limit, §4.2); default 2. */
  maxLine?: number | undefined;
}

/** Options of `createWall`: the wall's, and the openings its stones are laid around (docs/OPENINGS.md). */
export interface CreateWallOptions extends WallOptions {
  /** Rectangles in cell units (|.| < 2^23, x0 < x1, y0 < y1), at most 2^16, each laid over the ones before it: kind 'hole' (default) or 'stone'. */
  openings?: readonly OpeningOptions[] | undefined;
  /** The thinnest piece a cut leaves, in cell heights, a number in [0, 1]; default 0.3. A thinner one joins a piece beside it or becomes mortar (a fill). */
  minPiece?: number | undefined;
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
  /** The brick containing point (x, y) in cell units; finite |x|, |y| < 2^23: a piece of a stone, an opening's hole or stone, or a fill (`kind`). */
  brickAt(x: number, y: number): Brick;
  /** As brickAt, but fills and returns `out` (no allocation: for hot loops). */
  brickInto(x: number, y: number, out: Brick): Brick;
  /** Every brick that meets [x0, x1) x [y0, y1) (finite, |.| < 2^23, at most 2^20 cells), once each, bottom row first (then the openings' parts that meet it); u, v, distance are those of its corner (0). */
  bricksIn(x0: number, y0: number, x1: number, y1: number): Brick[];
  /** The bricks of bricksIn, in its order, passed one by one to `visit` in one reused record (copy what you keep); returns how many. */
  forEachBrickIn(x0: number, y0: number, x1: number, y1: number, visit: (brick: Brick) => void): number;
  /** The bricks of bricksIn, in its order, as columns of typed arrays: no object per brick. */
  brickArraysIn(x0: number, y0: number, x1: number, y1: number): BrickArrays;
  /** The brick named by cell (i, j), whose bottom-left corner lies in it (one per cell); integers in [-2^23 - 1, 2^23 - 1], every cell brickAt can name. Where openings cut it, its first piece; where they cover it whole, the opening's part over its corner. */
  brick(i: number, j: number): Brick;
  /** The openings the wall is laid around, as laid (kind filled in; sides within a few doubles of a mortar line or of each other made one, docs/OPENINGS.md), frozen; empty for none. */
  readonly openings: readonly Opening[];
  /** The thinnest piece a cut leaves, in cell heights. */
  readonly minPiece: number;
}

/** Bricks as columns: brick k is [x0[k], x1[k]) x [y0[k], y1[k]), named by cell (i[k], j[k]), with value random[k]; each array holds `count` entries. */
export interface BrickArrays extends BrickColumns {
  readonly count: number;
  /** Brick.opening of each (-1: a stone of the wall); present where the wall has openings. */
  readonly opening?: Int32Array;
  /** Brick.piece of each; present where the wall has openings. */
  readonly piece?: Int32Array;
  /** Brick.kind of each: 0 stone, 1 hole, 2 fill; present where the wall has openings. */
  readonly kind?: Uint8Array;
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
export function checkRegion(what: string, x0: unknown, y0: unknown, x1: unknown, y1: unknown): number {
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

/** The bricks of scanLaid as columns. */
function laidArrays(p: BrickParams, l: Laid, wallAt: WallAt, x0: number, y0: number, x1: number, y1: number): BrickArrays {
  const all: Brick[] = [];
  scanLaid(p, l, wallAt, x0, y0, x1, y1, (b) => all.push({ ...b }));
  return arraysOf(all);
}

/** Bricks of a wall laid around openings as columns, with their opening, piece and kind. */
export function arraysOf(all: readonly Brick[]): BrickArrays {
  const a = brickColumns(all.length), opening = new Int32Array(all.length), piece = new Int32Array(all.length), kind = new Uint8Array(all.length);
  all.forEach((b, k) => {
    a.x0[k] = b.x0;
    a.y0[k] = b.y0;
    a.x1[k] = b.x1;
    a.y1[k] = b.y1;
    a.i[k] = b.i;
    a.j[k] = b.j;
    a.random[k] = b.random;
    opening[k] = b.opening;
    piece[k] = b.piece;
    kind[k] = KINDS.indexOf(b.kind);
  });
  return { count: all.length, ...a, opening, piece, kind };
}

/** BrickArrays' kind codes. */
const KINDS = ['stone', 'hole', 'fill'] as const;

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
  return wallFields(checkOptions('createWall', options, OPTIONS));
}

function wallFields(o: WallOptions): { seed: number; colors: number; maxLine: number } {
  // undefined is the default; null, like any other non-number, is refused.
  const seed = checkInteger('seed', o.seed === undefined ? 0 : o.seed, 0, MAX_SEED);
  const colors = checkInteger('colors', o.colors === undefined ? 4 : o.colors, 3, 64);
  const maxLine = o.maxLine === undefined ? 2 : o.maxLine;
  if (maxLine !== Infinity) checkInteger('maxLine', maxLine, 1, MAX_LINE_LIMIT, ' or Infinity');
  return { seed, colors, maxLine };
}

/** Creates a wall, laid around `openings` if any; throws RangeError naming the option, its range and the value on bad input. */
export function createWall(options?: CreateWallOptions): Wall {
  return wallWithTable(options);
}

/** createWall, its table of solved blocks made 2^tableBits blocks wide from the start (npm run bench compares). */
export function wallWithTable(options: CreateWallOptions | undefined, tableBits?: number): Wall {
  const o = checkOptions('createWall', options, [...OPTIONS, 'openings', 'minPiece']);
  const { seed, colors, maxLine } = wallFields(o);
  const openings = o.openings === undefined ? Object.freeze([]) : checkOpenings(o.openings);
  const minPiece = checkMinPiece(o.minPiece);
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) }, { bits: tableBits });
  const p = brickParams(blocks, seed);
  return wallFrom(seed, colors, maxLine, p, layOpenings(settle(openings, p.offsets), minPiece, seed), minPiece);
}

/** The openings' table of each wall laid around openings, made when first asked for (openingsTableOf). */
const tables = /* @__PURE__ */ new WeakMap<object, () => OpeningsTable>();

/** Makes `make` the openings' table of `wall` (a tileable wall laid around openings, tileable/laid.ts), built when first asked for. */
export function tableOf(wall: Wall, make: () => OpeningsTable): void {
  let table: OpeningsTable | null = null;
  tables.set(wall, () => (table ??= make()));
}

/** The table a shader reads the openings of `wall` from (core/table.ts), made once; null for a wall without openings or not createWall's. */
export function openingsTableOf(wall: unknown): OpeningsTable | null {
  return (typeof wall === 'object' && wall !== null && tables.get(wall)?.()) || null;
}

/** Scratch of the region forms: the parts near one brick. */
const nearby: number[] = [];

/**
 * The bricks of a region scan, as laid: each brick no part meets passed on as it is; a
 * cut one as its pieces that meet the region; then each opening part that meets the
 * region, once. `emit(b)` gets each in one reused record.
 */
function scanLaid(p: BrickParams, l: Laid, wallAt: WallAt, x0: number, y0: number, x1: number, y1: number, emit: (b: Brick) => void): number {
  const b = emptyBrick(), out = emptyBrick();
  let count = 0;
  scanBricks(p, x0, y0, x1, y1, (c, n) => {
    for (let k = 0; k < n; k++) {
      brickOf(c, k, b);
      const m = partsNear(l, b.x0, b.y0, b.x1, b.y1, nearby);
      if (m === 0) {
        emit(b);
        count++;
        continue;
      }
      const pieces = piecesOf(l, b, nearby, m, wallAt);
      for (let q = 0; q < pieces.length; q++) {
        const r = pieces[q]!;
        if (!(r.x0 < x1 && x0 < r.x1 && r.y0 < y1 && y0 < r.y1)) continue;
        emit(pieceBrick(b, pieces, q, r.x0, r.y0, out));
        count++;
      }
    }
  });
  const m = partsNear(l, x0, y0, x1, y1, nearby);
  for (const k of nearby.slice(0, m).sort((a, c) => a - c)) {
    const r = l.parts[k]!;
    emit(partBrick(l, k, r.x0, r.y0, out));
    count++;
  }
  return count;
}

/** The queries of a wall, checked, over brick parameters `p` (the procedural wall's, or a tileable wall's), laid around `laid` (null: no openings). */
export function wallFrom(seed: number, colors: number, maxLine: number, p: BrickParams, laid: Laid | null = null, minPiece = MIN_PIECE): Wall {
  const blocks = p.blocks;
  const scratch = emptyBrick(), wallAt = (x: number, y: number) => brickAt(p, x, y, scratch);
  const wall: Wall = {
    seed,
    colors,
    maxLine,
    openings: laid ? laid.openings : Object.freeze([]),
    minPiece,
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
      const b = brickAt(p, checkPoint('x', x), checkPoint('y', y), emptyBrick());
      return laid ? laidAt(laid, x, y, b, wallAt) : b;
    },
    brickInto(x, y, out) {
      const b = fill(p, checkPoint('x', x), checkPoint('y', y), out);
      return laid ? laidAt(laid, x, y, b, wallAt) : b;
    },
    brick(i, j) {
      checkInteger('i', i, BRICK_LO, BRICK_HI);
      checkInteger('j', j, BRICK_LO, BRICK_HI);
      const b = brickOfCell(p, i, j, emptyBrick());
      const m = laid ? partsNear(laid, b.x0, b.y0, b.x1, b.y1, nearby) : 0;
      if (m === 0) return b;
      const pieces = piecesOf(laid!, b, nearby, m, wallAt);
      if (pieces.length) return pieceBrick(b, pieces, 0, pieces[0]!.x0, pieces[0]!.y0, emptyBrick());
      return laidAt(laid!, b.x0, b.y0, b, wallAt);
    },
    bricksIn(x0, y0, x1, y1) {
      checkRegion('bricksIn', x0, y0, x1, y1);
      const out: Brick[] = [];
      if (laid) {
        scanLaid(p, laid, wallAt, x0, y0, x1, y1, (b) => out.push({ ...b }));
        return out;
      }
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
        if (laid) return scanLaid(p, laid, wallAt, x0, y0, x1, y1, (r) => visit(Object.assign(b, r)));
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
      const cells = checkRegion('brickArraysIn', x0, y0, x1, y1);
      return laid ? laidArrays(p, laid, wallAt, x0, y0, x1, y1) : brickArrays(p, x0, y0, x1, y1, cells);
    },
  };
  if (laid) {
    let table: OpeningsTable | null = null;
    tables.set(wall, () => (table ??= buildTable({ laid: wall, plain: wallFrom(seed, colors, maxLine, p), period: null })));
  }
  return wall;
}
