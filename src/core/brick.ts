/**
 * Brick queries. Every tile holds two T-junctions and exactly one of them is the
 * bottom-left corner of a brick (the up-stub of a horizontal tile, the right stub of a
 * vertical one), so bricks and cells are in one-to-one correspondence: a brick is named
 * by the cell holding its bottom-left corner. Each cell is crossed by exactly one
 * vertical mortar segment at any height and one horizontal segment at any abscissa,
 * and a brick spans at most 2 x 2 cells, so a query needs the point's cell and one
 * neighbour on each axis: at most three solved blocks (blocks.ts keeps them).
 */
import { hash, hashKey, hashRounds, lift, unitFloat, type HashKey } from './hash.js';
import { offsetOf } from './colour.js';
import { below, pick, same } from './bits.js';
import { BLOCK_SLOTS, hSlot, vSlot } from './slots.js';
import { entryOf, maybeGrow, solved, TAG_STRIDE, type Blocks } from './blocks.js';

/** A brick and where a point lies in it. Rectangles are half-open: [x0, x1) x [y0, y1). */
export interface Brick {
  /** Left side, in cell units. */
  x0: number;
  /** Bottom side. */
  y0: number;
  /** Right side. */
  x1: number;
  /** Top side. */
  y1: number;
  /** Column of the cell holding the bottom-left corner. */
  i: number;
  /** Row of the cell holding the bottom-left corner. */
  j: number;
  /** Identity unique across the plane: (i + 2^24) * 2^25 + (j + 2^24), an integer below 2^50. */
  id: number;
  /** Per-brick value in [0, 1), the same hash the shader uses (exact in float32). */
  random: number;
  /** Horizontal position of the point in the brick, in [0, 1]. */
  u: number;
  /** Vertical position of the point in the brick, in [0, 1]. */
  v: number;
  /** Distance from the point to the nearest side of the brick, in cell units, >= 0. */
  distance: number;
  /** -1 for a stone of the wall (whole, or a piece cut from one); k for a part of opening k: its hole, its set stone, or a sliver given to it (kind 'fill'). docs/OPENINGS.md. */
  opening: number;
  /** Which piece of the stone named by (i, j) or of opening k this is, from 0: 0 where nothing is cut. */
  piece: number;
  /** 'stone' (the wall's, or a set stone), 'hole' (no stone: an opening's hole), or 'fill' (mortar: a sliver too thin to be a stone, given to the opening that cut it). */
  kind: BrickKind;
}

/** What a brick is: a stone, a hole, or a fill of mortar (docs/OPENINGS.md). */
export type BrickKind = 'stone' | 'hole' | 'fill';

/** What a brick query depends on: the solved blocks, the keys of brick values, colour offsets. */
export interface BrickParams {
  readonly blocks: Blocks;
  /**
   * Keys of brick values, by the parity of the brick's cell: (j & 1) * 2 + (i & 1). A
   * brick's value hashes its block with one of these keys, so values repeat only
   * after 4093 x 4091 blocks, twice the domain (hashing the cell would repeat after
   * 4093 x 4091 cells, inside it).
   */
  readonly brickKeys: readonly HashKey[];
  /** colourOffset(c, colors) for each colour c. */
  readonly offsets: Float64Array;
  /** [-Infinity, ...offsets, Infinity, Infinity], for lineRank. */
  readonly ranks: Float64Array;
  /** A tileable wall's period in cells (width, height): a brick's value is that of its cell modulo it; null for the procedural wall. */
  readonly period: readonly [number, number] | null;
}

/**
 * How many of the lines crossing cell i (at i + offset(c), rounded to a double once,
 * for each colour c) lie at or before x, for x in [i, i + 1). A line at that position
 * p leaves x on its right exactly when p <= x: brickAt reports the very same sums
 * i + offset as the brick's sides, so its half-open rectangle contains x by
 * construction (docs/ALGORITHM.md). The estimate k = floor((x - i) * (colors + 1)) is
 * at most one off (the lines are 1/(colors + 1) apart, rounding moves them by less than
 * 2^-29), and one comparison on each side makes it exact; afterwards a query compares
 * small integers only, without branches (bits.ts). `ranks` is [-Infinity, ...offsets,
 * Infinity, Infinity]: k + 1 stays in it when the estimate rounds up to colors + 1.
 */
export function lineRank(ranks: Float64Array, i: number, x: number): number {
  const k = Math.floor((x - i) * (ranks.length - 2)) | 0;
  return k + +(i + ranks[k + 1]! <= x) - +(i + ranks[k]! > x);
}

/** The smaller of a and b, without a branch (exact: one term is x * 1, the other y * 0). */
export function least(a: number, b: number): number {
  const c = +(a < b);
  return a * c + b * (1 - c);
}

/**
 * Colour of the vertical segment crossing cell (col, row) of the block at e[o], at the
 * height of rank ky: the bottom edge's below the left stub, the top edge's above it
 * (a vertical tile has the two equal).
 */
function lineX(e: Int8Array, o: number, col: number, row: number, ky: number): number {
  const bottom = e[o + hSlot(col, row)]!;
  const top = e[o + hSlot(col, row + 1)]!;
  const left = e[o + vSlot(col, row)]!;
  return pick(1 - below(left, ky), bottom, top);
}

/** Colour of the horizontal segment crossing cell (col, row) of the block at e[o], at the abscissa of rank kx (as lineX). */
function lineY(e: Int8Array, o: number, col: number, row: number, kx: number): number {
  const left = e[o + vSlot(col, row)]!;
  const right = e[o + vSlot(col + 1, row)]!;
  const bottom = e[o + hSlot(col, row)]!;
  return pick(1 - below(bottom, kx), left, right);
}

/** Offsets and ranks by colour count: shared by every wall with that many colours. */
const LINES = new Map<number, { offsets: Float64Array; ranks: Float64Array }>();

/** Brick-query parameters for the solved blocks of a wall and its seed. */
export function brickParams(blocks: Blocks, seed: number, period: readonly [number, number] | null = null): BrickParams {
  const nc = blocks.tiling.colors;
  let lines = LINES.get(nc);
  if (!lines) {
    const offsets = Float64Array.from({ length: nc }, (_, c) => offsetOf(c, nc));
    lines = { offsets, ranks: Float64Array.of(-Infinity, ...offsets, Infinity, Infinity) };
    LINES.set(nc, lines);
  }
  return { blocks, brickKeys: [1, 2, 3, 4].map((d) => hashKey(seed, d)), ...lines, period };
}

/** Bricks as columns: brick k is [x0[k], x1[k]) x [y0[k], y1[k]), named by cell (i[k], j[k]), with value random[k]. */
export interface BrickColumns {
  readonly x0: Float64Array;
  readonly y0: Float64Array;
  readonly x1: Float64Array;
  readonly y1: Float64Array;
  readonly i: Int32Array;
  readonly j: Int32Array;
  readonly random: Float64Array;
}

/** Columns for n bricks. */
export function brickColumns(n: number): BrickColumns {
  const f = () => new Float64Array(n);
  return { x0: f(), y0: f(), x1: f(), y1: f(), i: new Int32Array(n), j: new Int32Array(n), random: f() };
}

/** The cell whose value a brick of cell index i takes: i itself, or i modulo a tileable wall's period p (0: none); p is even, so the parity stays. */
function valueCell(i: number, p: number): number {
  return p ? ((i % p) + p) % p : i;
}

/** The value of the brick of cell (i, j): its block hashed with the key of its parity (brickKeys). */
function brickRandom(t: BrickParams, i: number, j: number): number {
  const p = t.period;
  const vi = valueCell(i, p ? p[0] : 0), vj = valueCell(j, p ? p[1] : 0);
  return unitFloat(hash(vi >> 1, vj >> 1, t.brickKeys[((j & 1) << 1) | (i & 1)]!));
}

/**
 * Edge colours of the cells around one row j: h0[k] = H(i, j), h1[k] = H(i, j + 1),
 * v0[k] = V(i, j), v1[k] = V(i, j + 1) for cell i at index k = i - (the row's first cell).
 */
interface EdgeRows {
  readonly h0: Int32Array;
  readonly h1: Int32Array;
  readonly v0: Int32Array;
  readonly v1: Int32Array;
}

/** Edge rows for n cells. */
function edgeRows(n: number): EdgeRows {
  return { h0: new Int32Array(n), h1: new Int32Array(n), v0: new Int32Array(n), v1: new Int32Array(n) };
}

/**
 * Copies the edges of cells (i, j) .. (i + n - 1, j) into rows r at 0 .. n - 1, from
 * solved blocks side by side in e: the block of cell i at o, the next ones BLOCK_SLOTS
 * further each, and the block above each at `up` from it.
 */
function copyRows(e: Int8Array, o: number, up: number, i: number, j: number, n: number, r: EdgeRows): void {
  const row = j & 1, first = i >> 1;
  for (let k = 0; k < n; k++) {
    const ok = o + (((i + k) >> 1) - first) * BLOCK_SLOTS, col = (i + k) & 1;
    r.h0[k] = e[ok + hSlot(col, row)]!;
    r.h1[k] = e[ok + hSlot(col, row + 1)]!;
    r.v0[k] = e[ok + vSlot(col, row)]!;
    r.v1[k] = e[ok + (row ? up + vSlot(col, 0) : vSlot(col, 1))]!;
  }
}

/**
 * brickRandom of cell (i, j), kept in the table beside its block when the table holds
 * that block (values are exact in float32: unitFloat), so a warm query hashes nothing.
 */
function keptRandom(t: BrickParams, i: number, j: number): number {
  const b = t.blocks, bx = i >> 1, by = j >> 1, k = entryOf(b, bx, by);
  if (b.tags[TAG_STRIDE * k] !== bx || b.tags[TAG_STRIDE * k + 1] !== by) return brickRandom(t, i, j);
  const at = TAG_STRIDE * k + 2 + (((j & 1) << 1) | (i & 1));
  const v = b.values[at]!;
  return v >= 0 ? v : (b.values[at] = brickRandom(t, i, j));
}

/**
 * Writes to c at n the rectangle and cell of the brick named by cell (i, j), whose
 * bottom-left corner lies in it (the up-stub of a horizontal tile, the right stub of a
 * vertical one), from edge rows r with cell i at k, i + 1 at k + 1; not its value. The
 * corner lies on its lines, at rank colour + 1 in its cell, so the far sides are those
 * brickAt finds there (lineX, lineY): the vertical segment of cell i + 1 at the
 * corner's height, the horizontal one of cell j + 1 at its abscissa.
 */
function brickFrom(off: Float64Array, r: EdgeRows, k: number, i: number, j: number, c: BrickColumns, n: number): void {
  const bottom = r.h0[k]!, top = r.h1[k]!, left = r.v0[k]!, next = r.v0[k + 1]!;
  const vertical = same(bottom, top);
  const cx = pick(vertical, bottom, top), cy = pick(vertical, next, left);
  // lineX(cell i + 1, rank cy + 1) and lineY(cell j + 1, rank cx + 1), on the rows.
  const right = pick(below(cy, next), r.h0[k + 1]!, r.h1[k + 1]!);
  const up = pick(below(cx, top), r.v1[k]!, r.v1[k + 1]!);
  c.x0[n] = i + off[cx]!;
  c.y0[n] = j + off[cy]!;
  c.x1[n] = i + 1 + off[right]!;
  c.y1[n] = j + 1 + off[up]!;
  c.i[n] = i;
  c.j[n] = j;
}

/** Writes brick k of c to `out`, with u, v and distance those of its corner (0). */
export function brickOf(c: BrickColumns, k: number, out: Brick): Brick {
  const i = c.i[k]!, j = c.j[k]!;
  out.x0 = c.x0[k]!;
  out.y0 = c.y0[k]!;
  out.x1 = c.x1[k]!;
  out.y1 = c.y1[k]!;
  out.i = i;
  out.j = j;
  out.id = (i + 16777216) * 33554432 + (j + 16777216);
  out.random = c.random[k]!;
  out.u = 0;
  out.v = 0;
  out.distance = 0;
  out.opening = -1;
  out.piece = 0;
  out.kind = 'stone';
  return out;
}

/** Scratch of brickOfCell: queries never nest. */
const one = /* @__PURE__ */ brickColumns(1), pair = /* @__PURE__ */ edgeRows(2);

/** The brick named by cell (i, j) (brickFrom), its blocks read through the wall's table. */
export function brickOfCell(t: BrickParams, i: number, j: number, out: Brick): Brick {
  const blocks = t.blocks;
  maybeGrow(blocks);
  const bx = i >> 1, by = j >> 1, col = i & 1, row = j & 1;
  // The blocks of cells (i, j), (i + 1, j) and (i, j + 1): a table holds at least 4 x 4
  // blocks, so these lookups never evict o or each other. A block holds its right V
  // edges, so V(i + 1, j) and V(i + 1, j + 1) come from o and oy.
  const o = solved(blocks, bx, by);
  const ox = col ? solved(blocks, bx + 1, by) : o;
  const oy = row ? solved(blocks, bx, by + 1) : o;
  const e = blocks.edges, r = pair;
  r.h0[0] = e[o + hSlot(col, row)]!;
  r.h1[0] = e[o + hSlot(col, row + 1)]!;
  r.h0[1] = e[ox + hSlot(1 - col, row)]!;
  r.h1[1] = e[ox + hSlot(1 - col, row + 1)]!;
  r.v0[0] = e[o + vSlot(col, row)]!;
  r.v0[1] = e[o + vSlot(col + 1, row)]!;
  r.v1[0] = e[oy + vSlot(col, 1 - row)]!;
  r.v1[1] = e[oy + vSlot(col + 1, 1 - row)]!;
  brickFrom(t.offsets, pair, 0, i, j, one, 0);
  one.random[0] = keptRandom(t, i, j);
  return brickOf(one, 0, out);
}

/**
 * Scans the bricks that meet [x0, x1) x [y0, y1), once each, bottom row first: the
 * bricks whose corner cell lies in [floor(x0) - 1, ceil(x1) - 1] x [floor(y0) - 1,
 * ceil(y1) - 1] (a brick spans at most 2 x 2 cells) and whose rectangle overlaps. Each
 * block is solved once, in row order, into a band of two block rows (the row and the
 * one above it) by the wall's row solver, which shares hashes between rows; not
 * through the random-access table, so the cost per brick does not grow with the
 * region. Per row of cells, the edges are copied into rows (brickFrom reads them at
 * consecutive indices) and the values computed in one loop per column parity, from
 * the residues of each column and of the row (hashRounds), reduced once. After each
 * row, `flush(c, n)` gets its bricks in c at 0 .. n - 1 (c is reused). Returns how
 * many in all. The caller checks the domain and the size.
 */
export function scanBricks(t: BrickParams, x0: number, y0: number, x1: number, y1: number, flush: (c: BrickColumns, n: number) => void): number {
  if (!(x0 < x1 && y0 < y1)) return 0; // an empty rectangle meets nothing
  const i0 = Math.floor(x0) - 1, i1 = Math.ceil(x1) - 1, j0 = Math.floor(y0) - 1, j1 = Math.ceil(y1) - 1;
  const bx0 = i0 >> 1, blocks = ((i1 + 1) >> 1) + 1 - bx0; // through the block of cell i1 + 1
  const strip = blocks * BLOCK_SLOTS, width = i1 - i0 + 1;
  const e = new Int8Array(2 * strip), c = brickColumns(width), r = edgeRows(width + 1);
  const px = t.period ? t.period[0] : 0, py = t.period ? t.period[1] : 0;
  const random = new Float64Array(width), colP = new Int32Array(width), colQ = new Int32Array(width);
  for (let k = 0; k < width; k++) {
    const u = lift(valueCell(i0 + k, px) >> 1);
    colP[k] = u % 4093;
    colQ[k] = u % 4091;
  }
  const keys = t.brickKeys, off = t.offsets;
  const solveRow = t.blocks.rows(bx0, blocks);
  solveRow(j0 >> 1, e, ((j0 >> 1) & 1) * strip);
  let count = 0;
  for (let by = j0 >> 1; by <= j1 >> 1; by++) {
    solveRow(by + 1, e, ((by + 1) & 1) * strip);
    const here = (by & 1) * strip;
    for (let j = Math.max(j0, 2 * by); j <= Math.min(j1, 2 * by + 1); j++) {
      copyRows(e, here, (1 - 2 * (by & 1)) * strip, i0, j, width + 1, r);
      const v = lift(valueCell(j, py) >> 1), rowP = v % 4093, rowQ = v % 4091;
      for (let p = 0; p < 2; p++) {
        const key = keys[((j & 1) << 1) | ((i0 + p) & 1)]!;
        for (let k = p; k < width; k += 2) random[k] = unitFloat(hashRounds(colP[k]!, rowQ, colQ[k]!, rowP, key));
      }
      let n = 0;
      for (let k = 0; k < width; k++) {
        brickFrom(off, r, k, i0 + k, j, c, n);
        c.random[n] = random[k]!;
        // Kept when it overlaps: the next brick overwrites it otherwise.
        n += +(c.x0[n]! < x1) & +(x0 < c.x1[n]!) & +(c.y0[n]! < y1) & +(y0 < c.y1[n]!);
      }
      flush(c, n);
      count += n;
    }
  }
  return count;
}

/** A brick record with every field set, for `brickAt` to fill. */
export function emptyBrick(): Brick {
  return { x0: 0.5, y0: 0.5, x1: 0.5, y1: 0.5, i: 0, j: 0, id: 0.5, random: 0.5, u: 0.5, v: 0.5, distance: 0.5, opening: -1, piece: 0, kind: 'stone' };
}

/**
 * Writes to `out` the brick containing point (x, y), in cell units, and returns it;
 * the caller checks the domain. Filling a reused record costs no allocation.
 */
export function brickAt(t: BrickParams, x: number, y: number, out: Brick): Brick {
  const off = t.offsets, blocks = t.blocks;
  maybeGrow(blocks);
  const e = blocks.edges;
  const i = Math.floor(x) | 0, j = Math.floor(y) | 0;
  const kx = lineRank(t.ranks, i, x), ky = lineRank(t.ranks, j, y);
  const bx = i >> 1, by = j >> 1;
  const col = i & 1, row = j & 1;
  const o = solved(blocks, bx, by);

  // The sides are the sums i + offset that lineRank compares with (x0 <= x < x1 by
  // construction). Walk left or right along y to the next vertical segment: in the
  // other column of this block, or in the next block when walking out of it. Which one
  // is random, so no branch: the lookup is made either way (of this block again, a
  // hit, when the walk stays in it), cheaper than a mispredicted branch.
  const cx = lineX(e, o, col, row, ky);
  const right = below(cx, kx);
  const ox = solved(blocks, bx + (-same(col, right) & (2 * right - 1)), by);
  const nx = lineX(e, ox, 1 - col, row, ky);
  const x0 = i - 1 + right + off[pick(right, cx, nx)]!;
  const x1 = i + right + off[pick(right, nx, cx)]!;

  // Walk down or up along x to the next horizontal segment.
  const cy = lineY(e, o, col, row, kx);
  const up = below(cy, ky);
  const oy = solved(blocks, bx, by + (-same(row, up) & (2 * up - 1)));
  const ny = lineY(e, oy, col, 1 - row, kx);
  const y0 = j - 1 + up + off[pick(up, cy, ny)]!;
  const y1 = j + up + off[pick(up, ny, cy)]!;

  const ci = i - 1 + right;
  const cj = j - 1 + up;
  const dx0 = x - x0, dx1 = x1 - x, dy0 = y - y0, dy1 = y1 - y;
  const distance = least(least(dx0, dx1), least(dy0, dy1));
  out.x0 = x0;
  out.y0 = y0;
  out.x1 = x1;
  out.y1 = y1;
  out.i = ci;
  out.j = cj;
  out.id = (ci + 16777216) * 33554432 + (cj + 16777216);
  out.random = keptRandom(t, ci, cj);
  // x0 <= x < x1, and rounding is monotone: 0 <= x - x0 <= x1 - x0, so u lies in [0, 1]
  // and the distance is >= 0 (+0 at a side: x - x is +0) with no clamp; v likewise.
  out.u = dx0 / (x1 - x0);
  out.v = dy0 / (y1 - y0);
  out.distance = distance;
  out.opening = -1;
  out.piece = 0;
  out.kind = 'stone';
  return out;
}
