/**
 * Brick queries. Every tile holds two T-junctions and exactly one of them is the
 * bottom-left corner of a brick (the up-stub of a horizontal tile, the right stub of a
 * vertical one), so bricks and cells are in one-to-one correspondence: a brick is named
 * by the cell holding its bottom-left corner. Each cell is crossed by exactly one
 * vertical mortar segment at any height and one horizontal segment at any abscissa,
 * and a brick spans at most 2 x 2 cells, so a query needs the point's cell and one
 * neighbour on each axis: at most three solved blocks (blocks.ts keeps them).
 */
import { hash, unitFloat, type HashKey } from './hash.js';
import { colourOffset } from './colour.js';
import { below, pick } from './bits.js';
import { V_SLOT } from './tiling.js';
import { solved, type Blocks } from './blocks.js';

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

/** What a brick query depends on: the solved blocks, the key of brick values, colour offsets. */
export interface BrickParams {
  readonly blocks: Blocks;
  readonly brickKey: HashKey;
  /** colourOffset(c, colors) for each colour c. */
  readonly offsets: Float64Array;
  /** [-Infinity, ...offsets, Infinity, Infinity], for offsetRank. */
  readonly ranks: Float64Array;
}

/**
 * How many colours have their offset at most f, for f in [0, 1): then f < off[c]
 * exactly when c >= rank, so every later comparison of the query is between small
 * integers, and branch-free (bits.ts). The estimate k = floor(f * (colors + 1)) is at
 * most one off (the offsets are 1/(colors + 1) apart, the rounding errors 2^-50), and
 * one comparison on each side, against the very offsets a query compares with, makes
 * it exact. `ranks` is [-Infinity, ...offsets, Infinity, Infinity]: k + 1 stays in it
 * when f * (colors + 1) rounds up to colors + 1.
 */
export function offsetRank(ranks: Float64Array, f: number): number {
  const k = Math.floor(f * (ranks.length - 2)) | 0;
  return k + +(ranks[k + 1]! <= f) - +(ranks[k]! > f);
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
  const bottom = e[o + 2 * row + col]!;
  const top = e[o + 2 * row + 2 + col]!;
  const left = e[o + V_SLOT + 2 * col + row]!;
  return pick(1 - below(left, ky), bottom, top);
}

/** Colour of the horizontal segment crossing cell (col, row) of the block at e[o], at the abscissa of rank kx (as lineX). */
function lineY(e: Int8Array, o: number, col: number, row: number, kx: number): number {
  const left = e[o + V_SLOT + 2 * col + row]!;
  const right = e[o + V_SLOT + 2 * col + 2 + row]!;
  const bottom = e[o + 2 * row + col]!;
  return pick(1 - below(bottom, kx), left, right);
}

/** Brick-query parameters for a tiling and a brick key. */
export function brickParams(blocks: Blocks, brickKey: HashKey): BrickParams {
  const nc = blocks.tiling.colors;
  const offsets = Float64Array.from({ length: nc }, (_, c) => colourOffset(c, nc));
  return { blocks, brickKey, offsets, ranks: Float64Array.of(-Infinity, ...offsets, Infinity, Infinity) };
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
  const off = t.offsets, blocks = t.blocks, e = blocks.edges;
  const i = Math.floor(x) | 0, j = Math.floor(y) | 0;
  const kx = offsetRank(t.ranks, x - i), ky = offsetRank(t.ranks, y - j);
  const bx = i >> 1, by = j >> 1;
  const col = i & 1, row = j & 1;
  const o = solved(blocks, bx, by);

  // Walk left or right along y to the next vertical segment: in the other column of
  // this block, or in the next block when walking out of it (the only branch left:
  // it saves a solve).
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
  out.random = unitFloat(hash(ci, cj, t.brickKey));
  out.u = Math.min(1, Math.max(0, dx0 / (x1 - x0)));
  out.v = Math.min(1, Math.max(0, dy0 / (y1 - y0)));
  out.distance = distance > 0 ? distance : 0;
  return out;
}
