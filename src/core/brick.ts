/**
 * Brick queries. Every tile holds two T-junctions and exactly one of them is the
 * bottom-left corner of a brick (the up-stub of a horizontal tile, the right stub of a
 * vertical one), so bricks and cells are in one-to-one correspondence: a brick is named
 * by the cell holding its bottom-left corner. Each cell is crossed by exactly one
 * vertical mortar segment at any height and one horizontal segment at any abscissa,
 * and a brick spans at most 2 x 2 cells, so a query needs the point's cell and one
 * neighbour on each axis: at most three solved blocks (blocks.ts keeps them).
 */
import { hash, hashKey, unitFloat, type HashKey } from './hash.js';
import { offsetOf } from './colour.js';
import { below, pick, same } from './bits.js';
import { BLOCK_SLOTS, hSlot, vSlot } from './slots.js';
import { maybeGrow, solved, type Blocks } from './blocks.js';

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
}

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

/** The value of the brick of cell (i, j): its block hashed with the key of its parity (taken modulo the period of a tileable wall, which is even). */
function brickRandom(t: BrickParams, i: number, j: number): number {
  const p = t.period;
  if (p) {
    i = ((i % p[0]) + p[0]) % p[0];
    j = ((j % p[1]) + p[1]) % p[1];
  }
  return unitFloat(hash(i >> 1, j >> 1, t.brickKeys[((j & 1) << 1) | (i & 1)]!));
}

/**
 * Writes to `out` the brick named by cell (i, j), whose bottom-left corner lies in it
 * (the up-stub of a horizontal tile, the right stub of a vertical one), and returns
 * it, with u, v and distance those of the corner (0). The corner lies on its lines, at
 * rank colour + 1 in its cell, so the far sides are those brickAt finds there: the
 * vertical segment of cell i + 1 at the corner's height, the horizontal one of cell
 * j + 1 at its abscissa. `o`, `ox`, `oy`: where e holds the solved blocks of cells
 * (i, j), (i + 1, j) and (i, j + 1).
 */
function brickFrom(t: BrickParams, e: Int8Array, o: number, ox: number, oy: number, i: number, j: number, out: Brick): Brick {
  const off = t.offsets;
  const col = i & 1, row = j & 1;
  const bottom = e[o + hSlot(col, row)]!, top = e[o + hSlot(col, row + 1)]!;
  const vertical = same(bottom, top);
  const cx = pick(vertical, bottom, top), cy = pick(vertical, e[o + vSlot(col + 1, row)]!, e[o + vSlot(col, row)]!);
  out.x0 = i + off[cx]!;
  out.y0 = j + off[cy]!;
  out.x1 = i + 1 + off[lineX(e, ox, 1 - col, row, cy + 1)]!;
  out.y1 = j + 1 + off[lineY(e, oy, col, 1 - row, cx + 1)]!;
  out.i = i;
  out.j = j;
  out.id = (i + 16777216) * 33554432 + (j + 16777216);
  out.random = brickRandom(t, i, j);
  out.u = 0;
  out.v = 0;
  out.distance = 0;
  return out;
}

/** The brick named by cell (i, j) (brickFrom), its blocks read through the wall's table. */
export function brickOfCell(t: BrickParams, i: number, j: number, out: Brick): Brick {
  const blocks = t.blocks;
  maybeGrow(blocks);
  const bx = i >> 1, by = j >> 1;
  const o = solved(blocks, bx, by);
  // A table holds at least 4 x 4 blocks, so these lookups never evict o or each other.
  const ox = i & 1 ? solved(blocks, bx + 1, by) : o;
  const oy = j & 1 ? solved(blocks, bx, by + 1) : o;
  return brickFrom(t, blocks.edges, o, ox, oy, i, j, out);
}

/**
 * Every brick that meets [x0, x1) x [y0, y1), once each, bottom row first: the bricks
 * whose corner cell lies in [floor(x0) - 1, ceil(x1) - 1] x [floor(y0) - 1, ceil(y1) - 1]
 * (a brick spans at most 2 x 2 cells) and whose rectangle overlaps. It solves each block
 * once, into two strips of one block row each (the row and the one above it), without
 * the wall's table. The caller checks the domain and the size.
 */
export function bricksIn(t: BrickParams, x0: number, y0: number, x1: number, y1: number): Brick[] {
  const out: Brick[] = [];
  if (!(x0 < x1 && y0 < y1)) return out; // an empty rectangle meets nothing
  const i0 = Math.floor(x0) - 1, i1 = Math.ceil(x1) - 1, j0 = Math.floor(y0) - 1, j1 = Math.ceil(y1) - 1;
  const bx0 = i0 >> 1, blocks = (i1 >> 1) + 2 - bx0; // with the right neighbours of the last column
  const strip = blocks * BLOCK_SLOTS;
  const e = new Int8Array(2 * strip);
  const solve = t.blocks.solve;
  const solveRow = (by: number) => {
    for (let k = 0; k < blocks; k++) solve(bx0 + k, by, e, (by & 1) * strip + k * BLOCK_SLOTS);
  };
  solveRow(j0 >> 1);
  let b = emptyBrick();
  for (let by = j0 >> 1; by <= j1 >> 1; by++) {
    solveRow(by + 1);
    const here = (by & 1) * strip, above = ((by + 1) & 1) * strip;
    for (let j = Math.max(j0, 2 * by); j <= Math.min(j1, 2 * by + 1); j++) {
      for (let i = i0; i <= i1; i++) {
        const o = here + ((i >> 1) - bx0) * BLOCK_SLOTS;
        brickFrom(t, e, o, i & 1 ? o + BLOCK_SLOTS : o, j & 1 ? o - here + above : o, i, j, b);
        if (b.x0 < x1 && x0 < b.x1 && b.y0 < y1 && y0 < b.y1) {
          out.push(b);
          b = emptyBrick();
        }
      }
    }
  }
  return out;
}

/** A brick record with every field set, for `brickAt` to fill. */
export function emptyBrick(): Brick {
  return { x0: 0.5, y0: 0.5, x1: 0.5, y1: 0.5, i: 0, j: 0, id: 0.5, random: 0.5, u: 0.5, v: 0.5, distance: 0.5 };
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
  // other column of this block, or in the next block when walking out of it (the only
  // branch left: it saves a solve).
  const cx = lineX(e, o, col, row, ky);
  const right = below(cx, kx);
  const ox = col === right ? solved(blocks, bx + 2 * right - 1, by) : o;
  const nx = lineX(e, ox, 1 - col, row, ky);
  const x0 = i - 1 + right + off[pick(right, cx, nx)]!;
  const x1 = i + right + off[pick(right, nx, cx)]!;

  // Walk down or up along x to the next horizontal segment.
  const cy = lineY(e, o, col, row, kx);
  const up = below(cy, ky);
  const oy = row === up ? solved(blocks, bx, by + 2 * up - 1) : o;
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
  out.random = brickRandom(t, ci, cj);
  out.u = Math.min(1, Math.max(0, dx0 / (x1 - x0)));
  out.v = Math.min(1, Math.max(0, dy0 / (y1 - y0)));
  out.distance = distance > 0 ? distance : 0;
  return out;
}
