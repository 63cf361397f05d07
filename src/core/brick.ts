/**
 * Brick queries. Every tile holds two T-junctions and exactly one of them is the
 * bottom-left corner of a brick (the up-stub of a horizontal tile, the right stub of a
 * vertical one), so bricks and cells are in one-to-one correspondence: a brick is named
 * by the cell holding its bottom-left corner. Each cell is crossed by exactly one
 * vertical mortar segment at any height and one horizontal segment at any abscissa,
 * and a brick spans at most 2 x 2 cells, so a query needs the point's cell and one
 * neighbour on each axis: at most three solved blocks.
 */
import { hash, unitFloat, type HashKey } from './hash.js';
import { colourOffset } from './colour.js';
import { solveBlock, BLOCK_SLOTS, V_SLOT, type TilingParams } from './tiling.js';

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

/** What a brick query depends on: the tiling, the key of brick values, colour offsets. */
export interface BrickParams extends TilingParams {
  readonly brickKey: HashKey;
  /** colourOffset(c, colors) for each colour c. */
  readonly offsets: Float64Array;
}

const e = new Int32Array(3 * BLOCK_SLOTS);

/** x offset of the vertical segment crossing height fy in cell (col, row) of the block at e[o]. */
function lineX(off: Float64Array, o: number, col: number, row: number, fy: number): number {
  const bottom = e[o + 2 * row + col]!;
  const top = e[o + 2 * row + 2 + col]!;
  const left = e[o + V_SLOT + 2 * col + row]!;
  return bottom === top || fy < off[left]! ? off[bottom]! : off[top]!;
}

/** y offset of the horizontal segment crossing abscissa fx in cell (col, row) of the block at e[o]. */
function lineY(off: Float64Array, o: number, col: number, row: number, fx: number): number {
  const left = e[o + V_SLOT + 2 * col + row]!;
  const right = e[o + V_SLOT + 2 * col + 2 + row]!;
  const bottom = e[o + 2 * row + col]!;
  return left === right || fx < off[bottom]! ? off[left]! : off[right]!;
}

/** Brick-query parameters for a tiling and a brick key. */
export function brickParams(t: TilingParams, brickKey: HashKey): BrickParams {
  return { ...t, brickKey, offsets: Float64Array.from({ length: t.colors }, (_, c) => colourOffset(c, t.colors)) };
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
  const off = t.offsets;
  const i = Math.floor(x) | 0, j = Math.floor(y) | 0;
  const fx = x - i, fy = y - j;
  const bx = i >> 1, by = j >> 1;
  const col = i - 2 * bx, row = j - 2 * by;
  solveBlock(t, bx, by, e, 0);

  // Walk left or right along y to the next vertical segment.
  const xc = lineX(off, 0, col, row, fy);
  const right = fx >= xc;
  let side = right ? col + 1 : col - 1;
  let o = 0;
  if (side < 0 || side > 1) {
    solveBlock(t, bx + (right ? 1 : -1), by, e, BLOCK_SLOTS);
    side = right ? 0 : 1;
    o = BLOCK_SLOTS;
  }
  const xn = lineX(off, o, side, row, fy);
  const x0 = right ? i + xc : i - 1 + xn;
  const x1 = right ? i + 1 + xn : i + xc;

  // Walk down or up along x to the next horizontal segment.
  const yc = lineY(off, 0, col, row, fx);
  const up = fy >= yc;
  let level = up ? row + 1 : row - 1;
  o = 0;
  if (level < 0 || level > 1) {
    solveBlock(t, bx, by + (up ? 1 : -1), e, 2 * BLOCK_SLOTS);
    level = up ? 0 : 1;
    o = 2 * BLOCK_SLOTS;
  }
  const yn = lineY(off, o, col, level, fx);
  const y0 = up ? j + yc : j - 1 + yn;
  const y1 = up ? j + 1 + yn : j + yc;

  const ci = right ? i : i - 1;
  const cj = up ? j : j - 1;
  const dx0 = x - x0, dx1 = x1 - x, dy0 = y - y0, dy1 = y1 - y;
  const distance = Math.min(Math.min(dx0, dx1), Math.min(dy0, dy1));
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
