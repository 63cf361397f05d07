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

/**
 * Slots of a solved block: H edge (column c, row r) at 2r + c, r = 0 bottom, 1 middle,
 * 2 top; V edge (column c, row r) at V_SLOT + 2c + r, c = 0 left, 1 middle, 2 right.
 */
export const V_SLOT = 6;
/** Slots per solved block. */
export const BLOCK_SLOTS = 12;

/** Writes to out[o], out[o + 1] a free pair: two base-`colors` digits of `word`. */
export function freePair(nc: number, word: number, out: Int32Array, o: number): void {
  const q = quotient(word, nc);
  out[o] = word - q * nc;
  out[o + 1] = q - quotient(q, nc) * nc;
}

/**
 * Writes to out[o], out[o + 1] the pair fed by `word`, each edge avoiding its colours
 * in the pairs (lo0, lo1) and (hi0, hi1): h_d1 / v_d1 when they are equal, h_d2 / v_d2
 * otherwise.
 */
export function dappedPair(nc: number, word: number, lo0: number, lo1: number, hi0: number, hi1: number, out: Int32Array, o: number): void {
  const m0 = avoidChoices(nc, lo0, hi0), m1 = avoidChoices(nc, lo1, hi1);
  const q = quotient(word, m0);
  out[o] = avoid(word - q * m0, lo0, hi0);
  out[o + 1] = avoid(q - quotient(q, m1) * m1, lo1, hi1);
}

/**
 * Writes the pair of one axis that dapping may constrain, at `slot`: from `word`,
 * avoiding the colours of the far word `far` and, for n = 1, 2 ('pairs'), those of
 * the free pair at `freeSlot` (on the side given by `own`).
 */
function axisPair(t: TilingParams, word: number, dapped: boolean, far: number, own: boolean, freeSlot: number, e: Int32Array, slot: number): void {
  const nc = t.colors;
  if (!dapped) {
    freePair(nc, word, e, slot);
    return;
  }
  const q = quotient(far, nc);
  const f0 = far - q * nc, f1 = q - quotient(q, nc) * nc;
  if (t.dapping.kind !== 'pairs') {
    dappedPair(nc, word, f0, f1, f0, f1, e, slot);
  } else if (own) {
    dappedPair(nc, word, f0, f1, e[freeSlot]!, e[freeSlot + 1]!, e, slot);
  } else {
    dappedPair(nc, word, e[freeSlot]!, e[freeSlot + 1]!, f0, f1, e, slot);
  }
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

  // Under dapping at most one pair per axis avoids far pairs (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left)
  // or the far one (top, right). So each axis computes one free pair, the colours of
  // one far word, and the dapped pair from those (as tiling.glsl).
  let ownY = true, ownX = true, dapY = false, dapX = false, farY = 0, farX = 0;
  if (d.kind === 'diagonal') {
    // A checkerboard block's pairs avoid the opposite pairs, owned by free blocks.
    if (isCheckerboard(d, bx, by)) {
      dapY = dapX = true;
      farY = top;
      farX = right;
    } else {
      if (isCheckerboard(d, bx, by + 1)) {
        ownY = false;
        dapY = true;
        farY = hash(bx, by + 2, k);
      }
      if (isCheckerboard(d, bx + 1, by)) {
        ownX = false;
        dapX = true;
        farX = hashNext(hash(bx + 2, by, k));
      }
    }
  } else if (d.kind === 'pairs') {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above);
    // one of the two is the free pair. One hash per axis, its offset chosen by parity.
    ownY = (by & 1) === 1;
    ownX = (bx & 1) === 1;
    dapY = dapX = true;
    farY = hash(bx, by + (ownY ? -1 : 2), k);
    farX = hashNext(hash(bx + (ownX ? -1 : 2), by, k));
  }
  freePair(nc, ownY ? top : w1, e, ownY ? o + 4 : o);
  freePair(nc, ownX ? right : w2, e, ownX ? o + 10 : o + 6);
  axisPair(t, ownY ? w1 : top, dapY, farY, ownY, ownY ? o + 4 : o, e, ownY ? o : o + 4);
  axisPair(t, ownX ? w2 : right, dapX, farX, ownX, ownX ? o + 10 : o + 6, e, ownX ? o + 6 : o + 10);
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
