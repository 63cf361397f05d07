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
import { caseOf, choosePattern, solveCheckerboard, solveInner, CHECKERBOARD_VERTICAL } from './solver.js';
import { isCheckerboard, type Dapping } from './dapping.js';
import { pick } from './bits.js';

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
export function freePair(nc: number, word: number, out: Int8Array, o: number): void {
  const q = quotient(word, nc);
  out[o] = word - q * nc;
  out[o + 1] = q - quotient(q, nc) * nc;
}

/**
 * Writes to out[o], out[o + 1] the pair fed by `word`, each edge avoiding its colours
 * in the pairs (lo0, lo1) and (hi0, hi1): h_d1 / v_d1 when they are equal, h_d2 / v_d2
 * otherwise.
 */
export function dappedPair(nc: number, word: number, lo0: number, lo1: number, hi0: number, hi1: number, out: Int8Array, o: number): void {
  const m0 = avoidChoices(nc, lo0, hi0), m1 = avoidChoices(nc, lo1, hi1);
  const q = quotient(word, m0);
  out[o] = avoid(word - q * m0, lo0, hi0);
  out[o + 1] = avoid(q - quotient(q, m1) * m1, lo1, hi1);
}

/**
 * Writes the pair of one axis that dapping may constrain, at `slot`: from `word`,
 * avoiding the colours of the far word `far` and, for n = 1, 2 ('pairs'), those of
 * the free pair at `freeSlot` (avoid is symmetric: which side each lies on is moot).
 */
function axisPair(t: TilingParams, word: number, dapped: boolean, far: number, freeSlot: number, e: Int8Array, slot: number): void {
  const nc = t.colors;
  if (!dapped) {
    freePair(nc, word, e, slot);
    return;
  }
  const q = quotient(far, nc);
  const f0 = far - q * nc, f1 = q - quotient(q, nc) * nc;
  const pairs = t.dapping.kind === 'pairs';
  dappedPair(nc, word, f0, f1, pairs ? e[freeSlot]! : f0, pairs ? e[freeSlot + 1]! : f1, e, slot);
}

/** Hash inputs and outputs of one solve (module scratch: solves never nest). */
const hx = new Int32Array(5), hy = new Int32Array(5), hw = new Int32Array(5);

/** Solves block (bx, by): writes its 12 edge colours to e[o .. o + 12) (slots above). */
export function solveBlock(t: TilingParams, bx: number, by: number, e: Int8Array, o: number): void {
  const nc = t.colors, d = t.dapping, k = t.key;
  // Points hashed: this block (words 1 to 3), the block above (its bottom pair is our
  // top), the block to the right (its left pair is our right side), and the far words
  // of dapping. They are hashed in one loop: independent chains the CPU overlaps, and
  // one call site that V8 inlines (five sites would exceed its inlining budget).
  hx[0] = bx; hy[0] = by;
  hx[1] = bx; hy[1] = by + 1;
  hx[2] = bx + 1; hy[2] = by;
  let n = 3, farYAt = 1, farXAt = 2;

  // Under dapping at most one pair per axis avoids far pairs (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left;
  // own = 1) or the far one (top, right; own = 0). So each axis computes one free pair,
  // the colours of one far word, and the dapped pair from those (as tiling.glsl).
  // own is a bit, not a boolean: rows alternate, so it picks words without branches.
  let ownY = 1, ownX = 1, dapY = false, dapX = false;
  if (d.kind === 'diagonal') {
    // A checkerboard block's pairs avoid the opposite pairs (top, right), owned by free blocks.
    if (isCheckerboard(d, bx, by)) {
      dapY = dapX = true;
    } else {
      if (isCheckerboard(d, bx, by + 1)) {
        ownY = 0;
        dapY = true;
        hx[n] = bx; hy[n] = by + 2;
        farYAt = n++;
      }
      if (isCheckerboard(d, bx + 1, by)) {
        ownX = 0;
        dapX = true;
        hx[n] = bx + 2; hy[n] = by;
        farXAt = n++;
      }
    }
  } else if (d.kind === 'pairs') {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above);
    // one of the two is the free pair. One hash per axis, its offset chosen by parity.
    ownY = by & 1;
    ownX = bx & 1;
    dapY = dapX = true;
    hx[3] = bx; hy[3] = by + 2 - 3 * ownY;
    hx[4] = bx + 2 - 3 * ownX; hy[4] = by;
    farYAt = 3;
    farXAt = 4;
    n = 5;
  }
  for (let q = 0; q < n; q++) hw[q] = hash(hx[q]!, hy[q]!, k);
  const w1 = hw[0]!, top = hw[1]!, right = hashNext(hw[2]!);
  const w2 = hashNext(w1), w3 = hashNext(w2);
  const farY = hw[farYAt]!, farX = farXAt === 2 ? right : hashNext(hw[farXAt]!);
  const freeY = o + 4 * ownY, freeX = o + V_SLOT + 4 * ownX;
  freePair(nc, pick(ownY, top, w1), e, freeY);
  freePair(nc, pick(ownX, right, w2), e, freeX);
  axisPair(t, pick(ownY, w1, top), dapY, farY, freeY, e, o + 4 - 4 * ownY);
  axisPair(t, pick(ownX, w2, right), dapX, farX, freeX, e, o + V_SLOT + 4 - 4 * ownX);
  if (d.kind === 'pairs') {
    // n = 1, 2: every block is a checkerboard (case 0000, whose alternatives are the
    // two checkerboards, picked by w3 mod 2), and its inner edges only copy outer ones.
    solveCheckerboard(e, o, d.fixedType || (w3 & 1) === 1);
    return;
  }
  const pattern = d.fixedType && isCheckerboard(d, bx, by) ? CHECKERBOARD_VERTICAL : choosePattern(caseOf(e, o), w3);
  solveInner(nc, e, o, pattern, w3);
}
