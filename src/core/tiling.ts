/**
 * Edge colouring of the plane (paper §4.2 and §4.3): each 2 x 2 block (bx, by) owns its
 * two bottom edges and its two left edges; its four inner edges come from the 2 x 2
 * solver. One hash stream per block feeds all it owns: word 1 its bottom pair, word 2
 * its left pair, word 3 its solver choices (`hash.ts`). A solve hashes its blocks in
 * straight-line code, without memo, so the independent hash chains overlap on a CPU.
 * shaders/tiling.glsl takes the same steps with the same names; its WallTiling is
 * TilingParams here.
 */
import { hash, hashNext, quotient, type HashKey } from './hash.js';
import { avoid, avoidChoices } from './colour.js';
import { caseOf, choosePattern, solveInner, CHECKERBOARD_VERTICAL } from './solver.js';
import { isCheckerboard, type Dapping } from './dapping.js';

/** What the tiling depends on. */
export interface TilingParams {
  readonly colors: number;
  readonly dapping: Dapping;
  readonly key: HashKey;
}

/** Slots of a solved block: H edge (column c, row r) at 2r + c, r = 0 bottom, 1 middle, 2 top. */
export const H_SLOT = 0;
/** V edge (column c, row r) at 6 + 2c + r, c = 0 left, 1 middle, 2 right. */
export const V_SLOT = 6;
/** Slots per solved block. */
export const BLOCK_SLOTS = 12;

/** No far word: the pair is free (plain hash colours). */
const FREE = -1;

/**
 * Writes to out[o], out[o + 1] the pair of edges fed by `word`. A free pair (lo = FREE)
 * takes two base-`colors` digits of the word. A dapped pair avoids, edge by edge, the
 * colours of the pairs fed by words `lo` and `hi` (the same word for h_d1 / v_d1,
 * the two neighbours across for h_d2 / v_d2).
 */
export function dappedPair(nc: number, word: number, lo: number, hi: number, out: Int32Array, o: number): void {
  if (lo === FREE) {
    const q = quotient(word, nc);
    out[o] = word - q * nc;
    out[o + 1] = q - quotient(q, nc) * nc;
    return;
  }
  const ql = quotient(lo, nc), qh = quotient(hi, nc);
  const lo0 = lo - ql * nc, lo1 = ql - quotient(ql, nc) * nc;
  const hi0 = hi - qh * nc, hi1 = qh - quotient(qh, nc) * nc;
  const m0 = avoidChoices(nc, lo0, hi0), m1 = avoidChoices(nc, lo1, hi1);
  const q = quotient(word, m0);
  out[o] = avoid(word - q * m0, lo0, hi0);
  out[o + 1] = avoid(q - quotient(q, m1) * m1, lo1, hi1);
}

/** Solves block (bx, by): writes its 12 edge colours to e[o .. o + 12) (slots above). */
export function solveBlock(t: TilingParams, bx: number, by: number, e: Int32Array, o: number): void {
  const nc = t.colors, d = t.dapping, k = t.key;
  // Words of this block, of the block above (its bottom pair is our top) and of the
  // block to the right (its left pair is our right side).
  const w1 = hash(bx, by, k);
  const top = hash(bx, by + 1, k);
  const right = hashNext(hash(bx + 1, by, k));
  const w2 = hashNext(w1);
  const w3 = hashNext(w2);

  // Under dapping at most one pair per axis avoids far words (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left)
  // or the far one (top, right). So each axis computes one dapped and one free pair.
  let ownY = true, ownX = true;
  let yLo = FREE, yHi = FREE, xLo = FREE, xHi = FREE;
  if (d.kind === 'diagonal') {
    // A checkerboard block's pairs avoid the opposite pairs, owned by free blocks.
    if (isCheckerboard(d, bx, by)) {
      yLo = yHi = top;
      xLo = xHi = right;
    } else {
      if (isCheckerboard(d, bx, by + 1)) {
        ownY = false;
        yLo = yHi = hash(bx, by + 2, k);
      }
      if (isCheckerboard(d, bx + 1, by)) {
        ownX = false;
        xLo = xHi = hashNext(hash(bx + 2, by, k));
      }
    }
  } else if (d.kind === 'pairs') {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above).
    // One hash per axis, its offset chosen by parity.
    ownY = (by & 1) === 1;
    const farY = hash(bx, by + (ownY ? -1 : 2), k);
    yLo = ownY ? farY : w1;
    yHi = ownY ? top : farY;
    ownX = (bx & 1) === 1;
    const farX = hashNext(hash(bx + (ownX ? -1 : 2), by, k));
    xLo = ownX ? farX : w2;
    xHi = ownX ? right : farX;
  }
  dappedPair(nc, ownY ? w1 : top, yLo, yHi, e, ownY ? o : o + 4);
  dappedPair(nc, ownY ? top : w1, FREE, FREE, e, ownY ? o + 4 : o);
  dappedPair(nc, ownX ? w2 : right, xLo, xHi, e, ownX ? o + 6 : o + 10);
  dappedPair(nc, ownX ? right : w2, FREE, FREE, e, ownX ? o + 10 : o + 6);
  const pattern = d.fixedType && isCheckerboard(d, bx, by) ? CHECKERBOARD_VERTICAL : choosePattern(caseOf(e, o), w3);
  solveInner(nc, e, o, pattern, w3);
}

const scratch = new Int32Array(BLOCK_SLOTS);

/** H(i, j): colour of the bottom edge of cell (i, j). */
export function edgeH(t: TilingParams, i: number, j: number): number {
  const bx = i >> 1, by = j >> 1;
  solveBlock(t, bx, by, scratch, 0);
  return scratch[2 * (j - 2 * by) + i - 2 * bx]!;
}

/** V(i, j): colour of the left edge of cell (i, j). */
export function edgeV(t: TilingParams, i: number, j: number): number {
  const bx = i >> 1, by = j >> 1;
  solveBlock(t, bx, by, scratch, 0);
  return scratch[V_SLOT + 2 * (i - 2 * bx) + j - 2 * by]!;
}
