/**
 * The proof on screen (docs/PLAYGROUND.md): the lengths of the straight mortar lines of
 * a region, as the paper's Fig. 22 counts them. A vertical tile carries a vertical line
 * through its cell (its bottom and top colours are equal, eq. 1), so a run of k vertical
 * tiles up a column is a vertical line k cells long; horizontal lines are runs of
 * horizontal tiles along a row. Dapping (§4.3) bounds both by maxLine.
 */
import { CELL_LIMIT, type Wall } from '../core/wall.js';

/** A region of cells: [i0, i0 + width) x [j0, j0 + height). */
export interface CellRegion {
  i0: number;
  j0: number;
  width: number;
  height: number;
}

/** Line lengths of a region: count[k] lines of k cells (count[0] unused). */
export interface LineCounts {
  /** The region counted (the one asked for, cut to the domain and to MAX_SIDE). */
  region: CellRegion;
  vertical: number[];
  horizontal: number[];
  /** The longest line seen. */
  longest: number;
  /** Lines longer than the margin: seen cut at the margin's end, counted at the length seen (a lower bound). */
  cut: number;
}

/** Largest side of the region counted; a bigger one is cut to its central MAX_SIDE cells. */
export const MAX_SIDE = 768;
/**
 * How far past the region a line is followed: every line that meets the region is
 * measured whole when it is at most this long, as every line is for maxLine <= 16.
 */
export const MARGIN = 32;

/** The region cut to the domain of `tile` (with the margin) and to MAX_SIDE cells a side, about its centre. */
export function countedRegion(r: CellRegion): CellRegion {
  const lo = -CELL_LIMIT + MARGIN, hi = CELL_LIMIT - MARGIN - 1;
  const axis = (start: number, size: number): [number, number] => {
    const s = Math.min(size, MAX_SIDE);
    let a = Math.floor(start + (size - s) / 2);
    a = Math.max(lo, Math.min(hi - s + 1, a));
    return [a, s];
  };
  const [i0, width] = axis(r.i0, r.width), [j0, height] = axis(r.j0, r.height);
  return { i0, j0, width, height };
}

/** Every vertical line crossing a column of the region and every horizontal line crossing a row of it, by length. */
export function countLines(wall: Wall, asked: CellRegion): LineCounts {
  const region = countedRegion(asked);
  const { i0, j0, width, height } = region;
  const W = width + 2 * MARGIN, H = height + 2 * MARGIN, a = i0 - MARGIN, b = j0 - MARGIN;
  // Bottom edge colours, one row more than the cells; a tile is vertical (1) when its
  // bottom and top colours are equal, else horizontal (0).
  const h = new Uint8Array(W * (H + 1));
  for (let y = 0; y <= H; y++) for (let x = 0; x < W; x++) h[y * W + x] = wall.h(a + x, b + y);
  const vertical = new Uint8Array(W * H);
  for (let k = 0; k < W * H; k++) vertical[k] = h[k] === h[k + W] ? 1 : 0;
  const out: LineCounts = { region, vertical: [0], horizontal: [0], longest: 0, cut: 0 };
  const add = (counts: number[], n: number, cut: boolean) => {
    while (counts.length <= n) counts.push(0);
    counts[n]!++;
    out.longest = Math.max(out.longest, n);
    if (cut) out.cut++;
  };
  // Runs of `want` along a line of `len` cells starting at the margin; counted when they meet [MARGIN, MARGIN + inside).
  const scan = (len: number, inside: number, at: (k: number) => number, want: number, counts: number[]) => {
    let start = -1;
    for (let k = 0; k <= len; k++) {
      const on = k < len && at(k) === want;
      if (on && start < 0) start = k;
      if (!on && start >= 0) {
        if (k > MARGIN && start < MARGIN + inside) add(counts, k - start, start === 0 || k === len);
        start = -1;
      }
    }
  };
  for (let x = MARGIN; x < MARGIN + width; x++) scan(H, height, (y) => vertical[y * W + x]!, 1, out.vertical);
  for (let y = MARGIN; y < MARGIN + height; y++) scan(W, width, (x) => vertical[y * W + x]!, 0, out.horizontal);
  return out;
}
