/**
 * One period of a tileable wall (docs/BASELINES.md, "The tileable wall"): the paper's
 * own construction, §4.2 with the dapping of §4.3, closed onto a torus of bw x bh
 * blocks. It always succeeds and takes one pass over the blocks, so any size builds in
 * time linear in its cells (4096 x 4096 in well under a second), where the cyclic
 * dappled tiling of Appendix A fails more often the larger the period.
 *
 * - Checkerboard blocks: the procedural diagonals (bx - by) % P == 0, which cannot close
 *   onto a torus whose sides are not multiples of P, plus blocks spaced evenly in every
 *   cyclic gap wider than P, in each row and then in each column (adding blocks only
 *   narrows gaps, so the column pass keeps the rows' bound). Every row and
 *   every column then meets a checkerboard at least every P blocks, cyclically, which is
 *   what the line bound of §4.3 needs (dapping.ts): a run crosses at most 2P - 2 free
 *   cells plus one tile of each checkerboard, and for odd n every checkerboard is the
 *   one whose bottom-left tile is vertical, so one of those two tiles breaks the run.
 * - Block-boundary edges (the rows j = 2 by and the columns i = 2 bx): random colours,
 *   except that the two opposite outer edges of a checkerboard block must differ (case
 *   0000). Along one cell column the bottom edges of its blocks form a cycle of bh
 *   colours with some neighbours required to differ; 3 colours always colour it, in
 *   order, the last one avoiding both its neighbours.
 * - Inner edges: the 2 x 2 solver (solver.ts), a checkerboard for a checkerboard block.
 *
 * maxLine Infinity takes P = max(bw, bh): at least one checkerboard in every row and
 * column, so no line runs around the torus (an infinite straight line on the plane).
 */
import { dappingFor } from '../core/dapping.js';
import { caseOf, choosePattern, solveCheckerboard, solveInner } from '../core/solver.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../core/slots.js';
import { below, createRandom, type Random } from './random.js';

/** Checkerboard blocks, 1 at by * bw + bx: every cyclic row and column gap at most `period` blocks. */
export function checkerboards(bw: number, bh: number, period: number, random: Random): Uint8Array {
  const c = new Uint8Array(bw * bh);
  if (period <= 1) return c.fill(1);
  const phase = below(random, period);
  for (let by = 0; by < bh; by++) for (let bx = 0; bx < bw; bx++) c[by * bw + bx] = +((bx - by + phase + period * bh) % period === 0);
  closeGaps(c, bw, bh, 1, bw, period);
  closeGaps(c, bh, bw, bw, 1, period);
  return c;
}

/**
 * For each of `lines` lines of `len` blocks (block k of line l at l * across + k * along),
 * adds checkerboards until no cyclic gap between two of them exceeds `period` blocks:
 * one on an empty line, then, in each wider gap g, q - 1 more evenly spaced, q = ceil(g / period).
 */
function closeGaps(c: Uint8Array, len: number, lines: number, along: number, across: number, period: number): void {
  for (let l = 0; l < lines; l++) {
    const at = (k: number) => l * across + (k % len) * along;
    let first = 0;
    while (first < len && !c[at(first)]) first++;
    if (first === len) c[at((first = l % len))] = 1;
    for (let k = first, next = first; k < first + len; k = next) {
      next = k + 1;
      while (next < first + len && !c[at(next)]) next++;
      const g = next - k, q = Math.ceil(g / period);
      for (let t = 1; t < q; t++) c[at(k + Math.round((t * g) / q))] = 1;
    }
  }
}

/**
 * Colours `lines` cycles of `len` block-boundary edges each (edge k of line l at
 * out[k * lines + l]) with `colors` >= 3 colours, edge k differing from edge k + 1
 * (mod len) where differ[k * lines + l]: in order, edge k avoiding edge k - 1 and the
 * last edge also edge 0, uniformly among the colours left.
 */
function colourCycles(out: Uint8Array, differ: Uint8Array, lines: number, len: number, colors: number, random: Random): void {
  for (let l = 0; l < lines; l++) out[l] = ((random() >>> 8) * colors) >> 24;
  for (let k = 1; k < len; k++) {
    const last = k === len - 1;
    for (let l = 0; l < lines; l++) {
      const at = k * lines + l;
      const a = differ[at - lines] ? out[at - lines]! : -1;
      const b = last && differ[at] ? out[l]! : -1;
      out[at] = avoidBoth(random() >>> 8, colors, a, b);
    }
  }
}

/** A colour in [0, colors) other than a and b (-1: none), from a random 24-bit word (floor(word * m / 2^24): integer arithmetic). */
function avoidBoth(word: number, colors: number, a: number, b: number): number {
  const lo = a < b ? a : b, hi = a < b ? b : a;
  const excluded = +(hi >= 0) + +(lo >= 0 && lo !== hi);
  let c = (word * (colors - excluded)) >> 24;
  if (lo >= 0 && c >= lo) c++;
  if (hi >= 0 && hi !== lo && c >= hi) c++;
  return c;
}

/**
 * The 12 slots (slots.ts) of every block of a width x height period, block row by block
 * row, for `seed`, `colors` and `maxLine`; width and height even and >= 4. `progress`
 * hears the share done, in [0, 1], every 64 block rows (the playground's worker).
 */
export function torusBlocks(width: number, height: number, seed: number, colors: number, maxLine: number, progress?: (done: number) => void): Int8Array {
  const bw = width / 2, bh = height / 2;
  const random = createRandom(seed);
  const dapping = dappingFor(maxLine);
  const period = maxLine === Infinity ? Math.max(bw, bh) : dapping.period;
  const cb = checkerboards(bw, bh, period, random);
  const hb = new Uint8Array(bh * width), vb = new Uint8Array(bw * height);
  // A checkerboard block makes its bottom and top edges differ (hb: block row by's
  // bottom edges, one line per cell column i), and its left and right ones (vb: block
  // column bx's left edges, one line per cell row j).
  const differ = new Uint8Array(Math.max(bh * width, bw * height));
  for (let by = 0; by < bh; by++) for (let i = 0; i < width; i++) differ[by * width + i] = cb[by * bw + (i >> 1)]!;
  colourCycles(hb, differ, width, bh, colors, random);
  for (let bx = 0; bx < bw; bx++) for (let j = 0; j < height; j++) differ[bx * height + j] = cb[(j >> 1) * bw + bx]!;
  colourCycles(vb, differ, height, bw, colors, random);
  const e = new Int8Array(bw * bh * BLOCK_SLOTS);
  const HB = hSlot(0, 0), HT = hSlot(0, 2), VL = vSlot(0, 0), VR = vSlot(2, 0);
  for (let by = 0; by < bh; by++) {
    // The edges took about a third of the time, the blocks the rest.
    if (progress && by % 64 === 0) progress(1 / 3 + (2 / 3) * (by / bh));
    const bottom = by * width, top = ((by + 1) % bh) * width;
    for (let bx = 0; bx < bw; bx++) {
      const o = (by * bw + bx) * BLOCK_SLOTS, left = bx * height + 2 * by, right = ((bx + 1) % bw) * height + 2 * by;
      // Each outer pair is two adjacent slots (slots.ts).
      e[o + HB] = hb[bottom + 2 * bx]!;
      e[o + HB + 1] = hb[bottom + 2 * bx + 1]!;
      e[o + HT] = hb[top + 2 * bx]!;
      e[o + HT + 1] = hb[top + 2 * bx + 1]!;
      e[o + VL] = vb[left]!;
      e[o + VL + 1] = vb[left + 1]!;
      e[o + VR] = vb[right]!;
      e[o + VR + 1] = vb[right + 1]!;
      const word = random() >>> 8; // 24 bits, as the hash's words (solveInner's digits)
      if (cb[by * bw + bx]) solveCheckerboard(e, o, dapping.fixedType || (word & 1) === 1);
      else solveInner(colors, e, o, choosePattern(caseOf(e, o), word), word);
    }
  }
  return e;
}
