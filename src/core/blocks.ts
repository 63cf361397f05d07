/**
 * Solved blocks, kept by position. A brick query solves its own block and, half the
 * time on each axis, a neighbour (brick.ts): two solves on average, most of its cost.
 * Queries near each other (a rendered window, a game world around the player, the
 * paper's Table 2 setup of random points in 100 x 100 cells) solve the same blocks
 * again and again, so each wall keeps the last block solved at every position modulo
 * side x side blocks: a direct-mapped table where a hit costs two compares. Beside each
 * block it keeps the values of its four cells' bricks once asked for (a hash each), so
 * a warm query hashes nothing. It starts at 4 x 4 blocks (under 1 KB) and doubles its
 * side, up to 64 x 64 (144 KB: 12 colours, 2 tags and 4 float32 values per block; any
 * 124 x 124-cell window with its neighbours), each time it has missed more than twice
 * its entries since it last grew: a wall costs what its queries use. Results cannot
 * depend on it, since a block's colours and values are pure functions of its position
 * (tests/blocks.test.ts compares). Region scans (bricksIn) solve their blocks apart,
 * row by row (`rows`), and leave the table alone.
 */
import { createRowSolver, solveBlock, type RowSolver, type TilingParams } from './tiling.js';
import { BLOCK_SLOTS, hSlot, vSlot } from './slots.js';

/** Side of a new table and of the largest, as powers of two (4 and 64 blocks). */
const MIN_BITS = 2, MAX_BITS = 6;
/** No block has this bx (|bx| < 2^23): the tag of an empty entry. */
const EMPTY = 2 ** 30;
/** Words per entry in tags and values: two tags, four values. */
export const TAG_STRIDE = 6;

/** Writes the 12 colours of block (bx, by) to e[o], in the slot layout of slots.ts. */
export type BlockSolver = (bx: number, by: number, e: Int8Array, o: number) => void;

/** A wall's tiling and its table of solved blocks. */
export interface Blocks {
  readonly tiling: TilingParams;
  /** Where a block's colours come from: the procedural solve, or a tileable wall's grid. */
  readonly solve: BlockSolver;
  /** A solver of the blocks bx0 .. bx0 + count - 1 of consecutive rows, for scans (bricksIn): the procedural one shares hashes between rows. */
  readonly rows: (bx0: number, count: number) => RowSolver;
  /** 12 colours per entry, in the slot layout of tiling.ts. */
  edges: Int8Array;
  /**
   * Per entry, TAG_STRIDE words of one buffer: bx and by of the block it holds (tags, at
   * TAG_STRIDE * k), then the values of the bricks of its four cells by parity (values,
   * float32 at TAG_STRIDE * k + 2 + parity; brick.ts keeps them), -1 until asked for. A
   * query then reads a block's tags and its brick's value from one cache line.
   */
  tags: Int32Array;
  values: Float32Array;
  /** log2 of the side; the side minus one (a mask). */
  bits: number;
  mask: number;
  /** Misses since the table last grew, and how many make it grow. */
  misses: number;
  limit: number;
}

/** Allocates an empty table of side 2^bits. */
function allocate(b: Blocks, bits: number): void {
  const entries = 1 << (2 * bits);
  b.edges = new Int8Array(BLOCK_SLOTS * entries);
  const words = new ArrayBuffer(4 * TAG_STRIDE * entries);
  b.tags = new Int32Array(words).fill(EMPTY);
  b.values = new Float32Array(words);
  for (let k = 0; k < entries; k++) b.values.fill(-1, TAG_STRIDE * k + 2, TAG_STRIDE * k + 6);
  b.bits = bits;
  b.mask = (1 << bits) - 1;
  b.misses = 0;
  b.limit = 2 * entries;
}

/**
 * An empty table for `tiling`, of side 2^bits blocks (default 4; it grows from there),
 * filled by `solve` (default: the procedural solve of tiling.ts).
 */
export function createBlocks(tiling: TilingParams, options: { bits?: number | undefined; solve?: BlockSolver } = {}): Blocks {
  const solve = options.solve ?? ((bx: number, by: number, e: Int8Array, o: number) => solveBlock(tiling, bx, by, e, o));
  const rows = options.solve
    ? (bx0: number, count: number): RowSolver => (by, e, o) => {
        for (let k = 0; k < count; k++) solve(bx0 + k, by, e, o + k * BLOCK_SLOTS);
      }
    : (bx0: number, count: number) => createRowSolver(tiling, bx0, count);
  const b: Blocks = { tiling, solve, rows, edges: new Int8Array(0), tags: new Int32Array(0), values: new Float32Array(0), bits: 0, mask: 0, misses: 0, limit: 0 };
  allocate(b, options.bits ?? MIN_BITS);
  return b;
}

/**
 * Grows the table when it has missed too often. It drops every entry, so call it
 * only where no offset from `solved` is held: at the start of a query.
 */
export function maybeGrow(b: Blocks): void {
  if (b.misses > b.limit) {
    if (b.bits < MAX_BITS) allocate(b, b.bits + 1);
    else b.misses = 0;
  }
}

/** Entry of block (bx, by) in the table: where it is, or would be, kept. */
export function entryOf(b: Blocks, bx: number, by: number): number {
  return ((by & b.mask) << b.bits) | (bx & b.mask);
}

/** Offset in `b.edges` of the 12 colours of block (bx, by), |bx|, |by| < 2^23, solving it on a miss. */
export function solved(b: Blocks, bx: number, by: number): number {
  const k = entryOf(b, bx, by);
  if (b.tags[TAG_STRIDE * k] !== bx || b.tags[TAG_STRIDE * k + 1] !== by) fillEntry(b, bx, by, k);
  return k * BLOCK_SLOTS;
}

/** Solves block (bx, by) into entry k. Apart from solved, so that solved stays small enough for V8 to inline at each of a query's three calls. */
function fillEntry(b: Blocks, bx: number, by: number, k: number): void {
  b.solve(bx, by, b.edges, k * BLOCK_SLOTS);
  const at = TAG_STRIDE * k, v = b.values;
  b.tags[at] = bx;
  b.tags[at + 1] = by;
  v[at + 2] = v[at + 3] = v[at + 4] = v[at + 5] = -1;
  b.misses++;
}

/** H(i, j): colour of the bottom edge of cell (i, j). */
export function edgeH(b: Blocks, i: number, j: number): number {
  maybeGrow(b);
  const bx = i >> 1, by = j >> 1;
  const o = solved(b, bx, by);
  return b.edges[o + hSlot(i - 2 * bx, j - 2 * by)]!;
}

/** V(i, j): colour of the left edge of cell (i, j). */
export function edgeV(b: Blocks, i: number, j: number): number {
  maybeGrow(b);
  const bx = i >> 1, by = j >> 1;
  const o = solved(b, bx, by);
  return b.edges[o + vSlot(i - 2 * bx, j - 2 * by)]!;
}
