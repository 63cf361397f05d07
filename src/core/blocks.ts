/**
 * Solved blocks, kept by position. A brick query solves its own block and, half the
 * time on each axis, a neighbour (brick.ts): two solves on average, most of its cost.
 * Queries near each other (a rendered window, a game world around the player, the
 * paper's Table 2 setup of random points in 100 x 100 cells) solve the same blocks
 * again and again, so each wall keeps the last block solved at every position modulo
 * 64 x 64 blocks: a direct-mapped table that holds any 128 x 128-cell window, in
 * 80 KB. A hit costs two compares; results cannot depend on it, since a block's
 * colours are a pure function of its position (tests/blocks.test.ts compares).
 */
import { solveBlock, BLOCK_SLOTS, V_SLOT, type TilingParams } from './tiling.js';

/** Side of the table, in blocks (a power of two). */
const SIDE = 64;
/** No block has this bx (|bx| < 2^23): the tag of an empty entry. */
const EMPTY = 2 ** 30;

/** A wall's tiling and its table of solved blocks. */
export interface Blocks {
  readonly tiling: TilingParams;
  /** 12 colours per entry, in the slot layout of tiling.ts. */
  readonly edges: Int8Array;
  /** bx, by of the block each entry holds. */
  readonly tags: Int32Array;
}

/** An empty table for `tiling`. */
export function createBlocks(tiling: TilingParams): Blocks {
  return { tiling, edges: new Int8Array(BLOCK_SLOTS * SIDE * SIDE), tags: new Int32Array(2 * SIDE * SIDE).fill(EMPTY) };
}

/** Offset in `b.edges` of the 12 colours of block (bx, by), |bx|, |by| < 2^23, solving it on a miss. */
export function solved(b: Blocks, bx: number, by: number): number {
  const k = (by & (SIDE - 1)) * SIDE + (bx & (SIDE - 1));
  const tags = b.tags;
  if (tags[2 * k] !== bx || tags[2 * k + 1] !== by) {
    solveBlock(b.tiling, bx, by, b.edges, k * BLOCK_SLOTS);
    tags[2 * k] = bx;
    tags[2 * k + 1] = by;
  }
  return k * BLOCK_SLOTS;
}

/** H(i, j): colour of the bottom edge of cell (i, j). */
export function edgeH(b: Blocks, i: number, j: number): number {
  const bx = i >> 1, by = j >> 1;
  return b.edges[solved(b, bx, by) + 2 * (j - 2 * by) + i - 2 * bx]!;
}

/** V(i, j): colour of the left edge of cell (i, j). */
export function edgeV(b: Blocks, i: number, j: number): number {
  const bx = i >> 1, by = j >> 1;
  return b.edges[solved(b, bx, by) + V_SLOT + 2 * (i - 2 * bx) + j - 2 * by]!;
}
