/**
 * The slot layout of a solved 2 x 2 block: its 12 edge colours in one run of a typed
 * array, H edges first. H edge (column c, row r), r = 0 bottom, 1 middle, 2 top, is at
 * 2r + c; V edge (column c, row r), c = 0 left, 1 middle, 2 right, at 6 + 2c + r. So
 * each outer pair (bottom, top, left, right) is two adjacent slots, and the opposite
 * pair of an axis sits 4 slots further. Every reader and writer of a solved block
 * goes through these (tiling.glsl keeps the same edges in the named fields of WallBlock).
 */

/** Slots per solved block. */
export const BLOCK_SLOTS = 12;
/** Slot of the first V edge. */
export const V_SLOT = 6;

/** Slot of H edge (col, row) of a block: row 0 bottom, 1 middle, 2 top. */
export function hSlot(col: number, row: number): number {
  return 2 * row + col;
}

/** Slot of V edge (col, row) of a block: col 0 left, 1 middle, 2 right. */
export function vSlot(col: number, row: number): number {
  return V_SLOT + 2 * col + row;
}
