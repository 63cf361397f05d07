/**
 * Openings: rectangles of the wall (doors, windows, set stones) that its stones are
 * laid around. They are laid in order, each over the ones before it, into disjoint
 * parts; a spatial index (a hash grid of 8 x 8 cell squares) finds the parts near a
 * brick; a brick that meets some is cut into pieces (cut.ts). docs/OPENINGS.md.
 */
import { hash, hashKey, hashNext, unitFloat } from './hash.js';
import { checkBelow, checkNumber, checkOptions, formatValue, isArray, ownElements } from './check.js';
import { cutPieces, joints, type Cutter, type Joint, type Piece, type Rect, type Round, type Surroundings } from './cut.js';
import type { Brick, BrickKind } from './brick.js';

/** An opening as createWall takes it: a rectangle in cell units, x0 < x1 and y0 < y1, |.| < 2^23. */
export interface OpeningOptions {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  /** 'hole' (default: no stone in it) or 'stone' (one stone: a lintel, a sill, a quoin, a plaque). */
  kind?: 'hole' | 'stone' | undefined;
}

/** An opening as a wall holds it (wall.openings), frozen. */
export interface Opening {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
  readonly kind: 'hole' | 'stone';
}

/** Most openings one wall takes. */
export const MAX_OPENINGS = 2 ** 16;
/** Largest minPiece, in cell heights. */
export const MAX_MIN_PIECE = 1;
/** Default minPiece: about a third of a cell, the thinnest stone a mason would cut. */
export const MIN_PIECE = 0.3;

/** A part of an opening left visible by the ones laid over it: its rectangle, its opening, its piece, its value. */
interface Part extends Cutter {
  readonly piece: number;
  random: number;
}

/** A piece of a cut stone, with its value. */
type LaidPiece = Piece & { random: number };

/** A wall's openings, laid: the parts, their index, and minPiece. */
export interface Laid {
  readonly openings: readonly Opening[];
  readonly parts: readonly Part[];
  readonly least: number;
  readonly index: Index;
  /** Pieces of the bricks cut lately, by brick id (cleared when full). */
  readonly cuts: Map<number, LaidPiece[]>;
  /** The joints of the neighbours asked lately, by brick corner and round (cleared when full): a cut asks each several times. */
  readonly asked: Map<string, readonly Joint[]>;
}

/** Side of an index square, in cells: a brick (at most 2 x 2 cells) meets at most 2 x 2 squares. */
const SQUARE = 8;
/** A part over more squares than this is kept in a list checked whole (a huge opening would fill the grid). */
const WIDE = 1024;
/** Bricks whose pieces a wall keeps before it starts again: about every brick a street of 10,000 openings cuts (some 20 MB). */
const KEPT_CUTS = 2 ** 18;

/** A hash grid of the parts: squares keyed by their integer coordinates, open addressing. */
interface Index {
  readonly mask: number;
  /** Per slot: the square's coordinates (gx, gy), and where its parts start and end in `items`; gx = NONE for an empty slot. */
  readonly gx: Int32Array;
  readonly gy: Int32Array;
  readonly start: Int32Array;
  readonly end: Int32Array;
  readonly items: Int32Array;
  readonly wide: Int32Array;
  /** The query each part was last seen by (to give each once). */
  readonly seen: Uint32Array;
  query: number;
}

const NONE = -(2 ** 31);

function slotOf(gx: number, gy: number, mask: number): number {
  return (Math.imul(gx, 0x9e3779b1) ^ Math.imul(gy, 0x85ebca77)) & mask;
}

function buildIndex(parts: readonly Rect[]): Index {
  const squares = new Map<number, number[]>(), wide: number[] = [];
  parts.forEach((p, k) => {
    const gx0 = Math.floor(p.x0 / SQUARE), gx1 = Math.floor(p.x1 / SQUARE), gy0 = Math.floor(p.y0 / SQUARE), gy1 = Math.floor(p.y1 / SQUARE);
    if ((gx1 - gx0 + 1) * (gy1 - gy0 + 1) > WIDE) return void wide.push(k);
    for (let gy = gy0; gy <= gy1; gy++) {
      for (let gx = gx0; gx <= gx1; gx++) {
        const key = (gx + 2 ** 21) * 2 ** 22 + (gy + 2 ** 21);
        const list = squares.get(key);
        if (list) list.push(k);
        else squares.set(key, [k]);
      }
    }
  });
  let size = 2;
  while (size < 2 * squares.size) size *= 2;
  const mask = size - 1, gx = new Int32Array(size).fill(NONE), gy = new Int32Array(size), start = new Int32Array(size), end = new Int32Array(size);
  const items: number[] = [];
  for (const [key, list] of squares) {
    const x = Math.floor(key / 2 ** 22) - 2 ** 21, y = (key % 2 ** 22) - 2 ** 21;
    let s = slotOf(x, y, mask);
    while (gx[s] !== NONE) s = (s + 1) & mask;
    gx[s] = x;
    gy[s] = y;
    start[s] = items.length;
    items.push(...list);
    end[s] = items.length;
  }
  return { mask, gx, gy, start, end, items: Int32Array.from(items), wide: Int32Array.from(wide), seen: new Uint32Array(parts.length), query: 0 };
}

/**
 * The parts meeting [x0, x1) x [y0, y1) (a brick's rectangle), written to `out` from 0,
 * each once; returns how many. No part near: one probe per square (a brick meets one to
 * four), none found, and the list of wide parts, usually empty.
 */
export function partsNear(l: { readonly index: Index; readonly parts: readonly Rect[] }, x0: number, y0: number, x1: number, y1: number, out: number[]): number {
  const ix = l.index, parts = l.parts, mask = ix.mask, keys = ix.gx;
  const q = (ix.query = (ix.query + 1) >>> 0 || 1);
  let n = 0;
  const gx0 = Math.floor(x0 / SQUARE), gx1 = Math.floor(x1 / SQUARE), gy0 = Math.floor(y0 / SQUARE), gy1 = Math.floor(y1 / SQUARE);
  for (let gy = gy0; gy <= gy1; gy++) {
    for (let gx = gx0; gx <= gx1; gx++) {
      for (let s = slotOf(gx, gy, mask); keys[s] !== NONE; s = (s + 1) & mask) {
        if (keys[s] !== gx || ix.gy[s] !== gy) continue;
        for (let k = ix.start[s]!, end = ix.end[s]!; k < end; k++) {
          const m = ix.items[k]!, p = parts[m]!;
          if (ix.seen[m] !== q && p.x0 < x1 && x0 < p.x1 && p.y0 < y1 && y0 < p.y1) out[n++] = m;
          ix.seen[m] = q;
        }
        break;
      }
    }
  }
  for (let k = 0; k < ix.wide.length; k++) {
    const m = ix.wide[k]!, p = parts[m]!;
    if (p.x0 < x1 && x0 < p.x1 && p.y0 < y1 && y0 < p.y1) out[n++] = m;
  }
  return n;
}

/** The checked openings (RangeError naming `openings[k].x0` and the like), frozen. */
export function checkOpenings(value: unknown): readonly Opening[] {
  let length = -1;
  try {
    length = isArray(value) ? (value as unknown[]).length : -1;
  } catch {
    // ownElements names the trap that threw.
  }
  if (length > MAX_OPENINGS) throw new RangeError(`openings takes at most ${MAX_OPENINGS} rectangles, got ${length}`);
  const list = ownElements('openings', value);
  if (!list) throw new RangeError(`openings must be an array of at most ${MAX_OPENINGS} { x0, y0, x1, y1, kind } rectangles, got ${formatValue(value)}`);
  return Object.freeze(list.map((o, k) => {
    const name = `openings[${k}]`;
    if (typeof o !== 'object' || o === null) throw new TypeError(`${name} must be an { x0, y0, x1, y1, kind } object, got ${formatValue(o)}`);
    const f = checkOptions(name, o as OpeningOptions, ['x0', 'y0', 'x1', 'y1', 'kind'], 'an { x0, y0, x1, y1, kind } object');
    const [x0, y0, x1, y1] = (['x0', 'y0', 'x1', 'y1'] as const).map((c) => checkBelow(`${name}.${c}`, f[c], 2 ** 23));
    if (!(x0! < x1!) || !(y0! < y1!)) throw new RangeError(`${name} must have x0 < x1 and y0 < y1, got [${x0}, ${x1}) x [${y0}, ${y1})`);
    const kind = f.kind === undefined ? 'hole' : f.kind;
    if (kind !== 'hole' && kind !== 'stone') throw new RangeError(`${name}.kind must be 'hole' or 'stone', got ${formatValue(kind)}`);
    return Object.freeze({ x0: x0!, y0: y0!, x1: x1!, y1: y1!, kind });
  }));
}

/** minPiece checked: a number in [0, 1] cell heights (0: slivers allowed), default MIN_PIECE. */
export function checkMinPiece(value: unknown): number {
  return checkNumber('minPiece', value, MIN_PIECE, (v) => v >= 0 && v <= MAX_MIN_PIECE, `[0, ${MAX_MIN_PIECE}]`);
}

/**
 * The grid openings are laid on, in cells. It makes numbers meant to be equal one (what
 * arithmetic leaves of 1.1 + 0.6 and 1.7), and a side's distance to any cell corner
 * exact in float32 (18 bits below 4 cells), which a shader comparing a point with it in
 * the cell's own coordinates needs to agree with the core.
 */
const GRID = 2 ** 16;
/** How far past a mortar line a side on it moves: 16 grid steps, far below a pixel. */
const NUDGE = 2 ** -12;

/**
 * `openings` as laid on a wall whose mortar lines sit at offsets `offsets` in each cell:
 * every side on the 2^-16 grid (GRID), and one on a mortar line (i + (c + 1) / (colors
 * + 1), the very sums brick.ts makes), or within a grid step of one, moved NUDGE past
 * it. Left a hair apart, near misses would be hairline slivers of stone. A side on a
 * line could put an opening's corner on a corner of the wall's bricks, four stones at a
 * point. The same number moves the same way wherever it is, so openings that touch
 * still touch. docs/OPENINGS.md.
 */
export function settle(openings: readonly Opening[], offsets: Float64Array): readonly Opening[] {
  const n = offsets.length + 1, onGrid = (v: number) => Math.round(v * GRID) / GRID;
  const laid = (given: number) => {
    const v = onGrid(given), i = Math.floor(v), k = Math.round((v - i) * n) - 1;
    for (const c of [k - 1, k, k + 1]) {
      if (c >= 0 && c < offsets.length && Math.abs(v - (i + offsets[c]!)) <= 1 / GRID) return onGrid(i + offsets[c]! + NUDGE);
    }
    return v;
  };
  return Object.freeze(openings.map((o) => Object.freeze({ x0: laid(o.x0), y0: laid(o.y0), x1: laid(o.x1), y1: laid(o.y1), kind: o.kind })));
}

/**
 * The openings laid, last first: each opening's parts are what the ones after it leave
 * of it (cut exactly: no sliver rule between openings), found through an index of the
 * later ones. Null when there are none.
 */
export function layOpenings(openings: readonly Opening[], least: number, seed: number): Laid | null {
  if (openings.length === 0) return null;
  const parts: Part[] = [];
  const laid: Cutter[] = [];
  let index = buildIndex([]);
  const near: number[] = [];
  for (let k = openings.length - 1; k >= 0; k--) {
    const o = openings[k]!;
    // Thinner than the grid (GRID): nothing to lay.
    if (!(o.x0 < o.x1 && o.y0 < o.y1)) continue;
    // Rebuilt as it grows (doubling), so laying n openings costs n log n.
    if (laid.length > 0 && (laid.length & (laid.length - 1)) === 0) index = buildIndex(laid);
    const over = partsNear({ parts: laid, index }, o.x0, o.y0, o.x1, o.y1, near);
    const fresh = laid.slice(index.seen.length).filter((c) => c.x0 < o.x1 && o.x0 < c.x1 && c.y0 < o.y1 && o.y0 < c.y1);
    const cutters = [...near.slice(0, over).map((m) => laid[m]!), ...fresh];
    const pieces = cutters.length ? cutPieces(o, cutters, 0) : [{ x0: o.x0, y0: o.y0, x1: o.x1, y1: o.y1 }];
    pieces.forEach((p, piece) => parts.push({ x0: p.x0, y0: p.y0, x1: p.x1, y1: p.y1, opening: k, piece, random: 0 }));
    laid.push({ x0: o.x0, y0: o.y0, x1: o.x1, y1: o.y1, opening: k });
  }
  const key = hashKey(seed, 5);
  for (const p of parts) p.random = unitFloat(hash(p.opening, p.piece, key));
  return { openings, parts, least, index: buildIndex(parts), cuts: new Map(), asked: new Map() };
}

/** A piece's value: the stone's own for piece 0, else two more hash rounds on the stone's word moved by the piece (an exact inverse of unitFloat gives the word). */
export function pieceRandom(random: number, piece: number): number {
  if (piece === 0) return random;
  const a = Math.floor(random * 4096), word = a * 4091 + (random * 16777216 - a * 4096);
  return unitFloat(hashNext(hashNext((word + piece) % (4093 * 4091))));
}

/** Writes rectangle r to `out` as a brick seen from (x, y): u, v, distance in it (0 for a corner: x = r.x0, y = r.y0). */
function place(out: Brick, r: Rect, x: number, y: number): void {
  out.x0 = r.x0;
  out.y0 = r.y0;
  out.x1 = r.x1;
  out.y1 = r.y1;
  out.u = (x - r.x0) / (r.x1 - r.x0);
  out.v = (y - r.y0) / (r.y1 - r.y0);
  out.distance = Math.min(x - r.x0, r.x1 - x, y - r.y0, r.y1 - y);
}

/** Writes part k of the openings to `out`, seen from (x, y). */
export function partBrick(l: Laid, k: number, x: number, y: number, out: Brick): Brick {
  const p = l.parts[k]!;
  place(out, p, x, y);
  out.i = Math.floor(p.x0);
  out.j = Math.floor(p.y0);
  out.id = -1 - k;
  out.random = p.random;
  out.opening = p.opening;
  out.piece = p.piece;
  out.kind = l.openings[p.opening]!.kind;
  return out;
}

/** A step across a joint: less than the narrowest brick (2 / 65 cells) and far above the spacing of doubles below 2^23 (2^-29). */
const ACROSS = 2 ** -10;

/** The wall's brick at a point, before openings. */
export type WallAt = (x: number, y: number) => Rect;

/** The point just across the side of b that (x, y) lies on. */
function acrossFrom(b: Rect, x: number, y: number): [number, number] {
  return [x === b.x0 ? x - ACROSS : x === b.x1 ? x + ACROSS : x, y === b.y0 ? y - ACROSS : y === b.y1 ? y + ACROSS : y];
}

/** The parts meeting rectangle r, as cutters. */
function cuttersOf(l: Laid, r: Rect): Cutter[] {
  const m = partsNear(l, r.x0, r.y0, r.x1, r.y1, across);
  return across.slice(0, m).map((k) => l.parts[k]!);
}
const across: number[] = [];

/**
 * What brick `b` of the wall (`wallAt`) knows of its surroundings for its cut (cut.ts):
 * a corner of the wall's bricks just across its side at a point (the brick there starts
 * at it), or an opening part with a corner there or a side through it; the first-round
 * joints of the neighbour across its west or south side, drawn as that neighbour draws
 * them (`naive`: without yielding, as it is asked from inside a neighbour's own check);
 * where the neighbour across its east or north side is stuck, b drawn naively.
 */
function surroundings(l: Laid, b: Rect, wallAt: WallAt, naive: boolean): Surroundings {
  const neighbour = (x: number, y: number) => {
    const [ox, oy] = acrossFrom(b, x, y), w = wallAt(ox, oy);
    const q = { x0: w.x0, y0: w.y0, x1: w.x1, y1: w.y1 };
    return { q, cutters: cuttersOf(l, q) };
  };
  const cornerAt = (x: number, y: number) => {
    const [ox, oy] = acrossFrom(b, x, y), q = wallAt(ox, oy);
    const vertical = x === b.x0 || x === b.x1;
    if (vertical ? q.y0 === y : q.x0 === x) return true;
    return cuttersOf(l, q).some((p) => (vertical ? (p.y0 === y || p.y1 === y) && p.x0 <= x && x <= p.x1 : (p.x0 === x || p.x1 === x) && p.y0 <= y && y <= p.y1));
  };
  // The neighbour's joints in `round`, as it draws them (`alone`: its surroundings naive), kept.
  const jointsOf = (x: number, y: number, round: Round, alone: boolean) => {
    const { q, cutters } = neighbour(x, y);
    if (cutters.length === 0) return [];
    const key = `${q.x0},${q.y0},${round},${alone}`;
    let js = l.asked.get(key);
    if (!js) {
      if (l.asked.size >= KEPT_CUTS) l.asked.clear();
      js = joints(q, cutters, surroundings(l, q, wallAt, alone), round, l.least);
      l.asked.set(key, js);
    }
    return js;
  };
  const neighbourEnds = (x: number, y: number) => jointsOf(x, y, naive ? 'naive' : 'first', naive).some((j) => j.x1 === x && j.y1 === y);
  const stuckAt = (x: number, y: number) => !naive && jointsOf(x, y, 'stuck', true).some((j) => j.x1 === x && j.y1 === y);
  return { cornerAt, neighbourEnds, stuckAt };
}

/** The pieces of brick `b` (a stone of the wall) cut by parts `near[0 .. n)`, kept by its id; `wallAt` gives the wall's brick at a point, before openings. */
export function piecesOf(l: Laid, b: Brick, near: readonly number[], n: number, wallAt: WallAt): LaidPiece[] {
  let pieces = l.cuts.get(b.id);
  if (!pieces) {
    if (l.cuts.size >= KEPT_CUTS) l.cuts.clear();
    const r = { x0: b.x0, y0: b.y0, x1: b.x1, y1: b.y1 }, random = b.random;
    pieces = cutPieces(r, near.slice(0, n).map((k) => l.parts[k]!), l.least, surroundings(l, r, wallAt, false)).map((p, k) => ({ ...p, random: pieceRandom(random, k) }));
    l.cuts.set(b.id, pieces);
  }
  return pieces;
}

/** Writes piece `k` of stone `b` (whose fields name the stone) over `out`, seen from (x, y). */
export function pieceBrick(b: Brick, pieces: readonly LaidPiece[], k: number, x: number, y: number, out: Brick): Brick {
  const p = pieces[k]!, random = p.random;
  out.i = b.i;
  out.j = b.j;
  out.id = b.id;
  place(out, p, x, y);
  out.random = random;
  out.opening = p.opening;
  out.piece = k;
  out.kind = (p.fill ? 'fill' : 'stone') satisfies BrickKind;
  return out;
}

/** Scratch of `laidAt`: queries never nest. */
const near: number[] = [];

/**
 * `out`, the wall's brick at (x, y) before openings, as laid: the part of an opening
 * there, or the piece of the cut stone there, or the brick itself where no opening is near.
 */
export function laidAt(l: Laid, x: number, y: number, out: Brick, wallAt: WallAt): Brick {
  const n = partsNear(l, out.x0, out.y0, out.x1, out.y1, near);
  if (n === 0) return out;
  for (let k = 0; k < n; k++) {
    const p = l.parts[near[k]!]!;
    if (p.x0 <= x && x < p.x1 && p.y0 <= y && y < p.y1) return partBrick(l, near[k]!, x, y, out);
  }
  const pieces = piecesOf(l, out, near, n, wallAt);
  let k = 0;
  while (k < pieces.length - 1) {
    const p = pieces[k]!;
    if (p.x0 <= x && x < p.x1 && p.y0 <= y && y < p.y1) break;
    k++;
  }
  // pieceBrick reads the stone's fields before it writes any: out may be both.
  return pieceBrick(out, pieces, k, x, y, out);
}
