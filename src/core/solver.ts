/**
 * The 2 x 2 base-case solver of Appendix B (paper §4.2).
 *
 * A block's orientation pattern has bit k set when cell k is a vertical tile, with
 * cells numbered 0 bottom-left, 1 bottom-right, 2 top-left, 3 top-right. The case is
 * the paper's four equality bits, most significant first:
 * H(i,j+2)==H(i,j), H(i+1,j)==H(i+1,j+2), V(i,j+1)==V(i+2,j+1), V(i,j)==V(i+2,j).
 * Instead of copying the printed table we derive it from the tile rules (eq. 1, 2):
 * a column of two vertical tiles needs equal outer H edges, a mixed column needs
 * different ones, two horizontal tiles always fit (their shared edge avoids both);
 * rows likewise with V edges and the roles swapped. tests/solver.test.ts checks that
 * this gives exactly the alternatives printed in Appendix B, in every case.
 */
import { quotient } from './hash.js';
import { avoid, avoidChoices } from './colour.js';
import { pick, same } from './bits.js';
import { hSlot, vSlot } from './slots.js';

// The 12 edges of a block (slots.ts): H bottom, middle, top (0 left column, 1 right);
// V left, middle, right (0 bottom row, 1 top).
const HB0 = hSlot(0, 0), HB1 = hSlot(1, 0), HM0 = hSlot(0, 1), HM1 = hSlot(1, 1), HT0 = hSlot(0, 2), HT1 = hSlot(1, 2);
const VL0 = vSlot(0, 0), VL1 = vSlot(0, 1), VM0 = vSlot(1, 0), VM1 = vSlot(1, 1), VR0 = vSlot(2, 0), VR1 = vSlot(2, 1);

/** Bit of cell k (0 BL, 1 BR, 2 TL, 3 TR) in an orientation pattern: set = vertical. */
export const BL = 1;
/** Bottom-right cell bit. */
export const BR = 2;
/** Top-left cell bit. */
export const TL = 4;
/** Top-right cell bit. */
export const TR = 8;

function columnFits(bottomVertical: boolean, topVertical: boolean, equal: boolean): boolean {
  if (bottomVertical && topVertical) return equal;
  if (bottomVertical !== topVertical) return !equal;
  return true;
}

function rowFits(leftVertical: boolean, rightVertical: boolean, equal: boolean): boolean {
  if (!leftVertical && !rightVertical) return equal;
  if (leftVertical !== rightVertical) return !equal;
  return true;
}

function alternativesOf(c: number): number[] {
  const out: number[] = [];
  for (let pattern = 0; pattern < 16; pattern++) {
    const v = (bit: number) => (pattern & bit) !== 0;
    if (
      columnFits(v(BL), v(TL), (c & 8) !== 0) &&
      columnFits(v(BR), v(TR), (c & 4) !== 0) &&
      rowFits(v(TL), v(TR), (c & 2) !== 0) &&
      rowFits(v(BL), v(BR), (c & 1) !== 0)
    ) out.push(pattern);
  }
  return out;
}

/** For each case, the orientation patterns that tile it, in increasing order (1 to 3 each). */
export const ALTERNATIVES: readonly (readonly number[])[] = /* @__PURE__ */ Object.freeze(Array.from({ length: 16 }, (_, c) => Object.freeze(alternativesOf(c))));

/**
 * The case in [0, 16) of the block whose edges lie at e[o ..] (slots.ts): its four equality bits in the paper's order (left column, right column, top row,
 * bottom row), without branches (bits.ts), since the equalities are random.
 */
export function caseOf(e: Int8Array, o: number): number {
  return (same(e[o + HT0]!, e[o + HB0]!) << 3) | (same(e[o + HB1]!, e[o + HT1]!) << 2) | (same(e[o + VL1]!, e[o + VR1]!) << 1) | same(e[o + VL0]!, e[o + VR0]!);
}

/** PICK[6 * case + r] = ALTERNATIVES[case][r mod count]: one lookup, no division. */
const PICK = Int8Array.from({ length: 96 }, (_, k) => {
  const alts = ALTERNATIVES[Math.floor(k / 6)]!;
  return alts[(k % 6) % alts.length]!;
});

/** The alternative of `kase` picked by solver word w3 (w3 mod 6 is uniform over 1, 2 or 3 choices). */
export function choosePattern(kase: number, w3: number): number {
  return PICK[6 * kase + (w3 % 6)]!;
}

/**
 * Writes the four inner edges of the block at e[o ..] for orientation `pattern`: a
 * vertical tile copies the H edge across it, a horizontal one the V edge, and an
 * edge between two tiles that copy nothing avoids both outer edges (h_d2 / v_d2),
 * with digits of solver word w3 (A for the bottom and left inner edges, B for the
 * others: no alternative uses two d2 of the same group).
 */
export function solveInner(nc: number, e: Int8Array, o: number, pattern: number, w3: number): void {
  const hB0 = e[o + HB0]!, hB1 = e[o + HB1]!, hT0 = e[o + HT0]!, hT1 = e[o + HT1]!;
  const vL0 = e[o + VL0]!, vL1 = e[o + VL1]!, vR0 = e[o + VR0]!, vR1 = e[o + VR1]!;
  // floor(w3 / 6): exact in float64 (hash.glsl corrects its float32 estimate instead).
  const rA = (w3 / 6) | 0;
  const rB = rA >> 6;
  // Branches, unlike the rest of the query: a between() costs more than a mispredicted
  // branch, and most patterns need one or two of the four (measured).
  e[o + HM0] = pattern & BL ? hB0 : pattern & TL ? hT0 : between(nc, rA, hB0, hT0);
  e[o + HM1] = pattern & BR ? hB1 : pattern & TR ? hT1 : between(nc, rB, hB1, hT1);
  e[o + VM0] = !(pattern & BL) ? vL0 : !(pattern & BR) ? vR0 : between(nc, rA, vL0, vR0);
  e[o + VM1] = !(pattern & TL) ? vL1 : !(pattern & TR) ? vR1 : between(nc, rB, vL1, vR1);
}

/**
 * The inner edges of a checkerboard block (case 0000, Fig. 15), as solveInner gives
 * them: each copies the outer edge across its vertical or horizontal tile. `vertical`:
 * the bottom-left tile is vertical (CHECKERBOARD_VERTICAL), else horizontal.
 */
export function solveCheckerboard(e: Int8Array, o: number, vertical: boolean): void {
  const v = vertical ? 1 : 0;
  e[o + HM0] = pick(v, e[o + HB0]!, e[o + HT0]!);
  e[o + HM1] = pick(v, e[o + HT1]!, e[o + HB1]!);
  e[o + VM0] = pick(v, e[o + VR0]!, e[o + VL0]!);
  e[o + VM1] = pick(v, e[o + VL1]!, e[o + VR1]!);
}

/** The colour of an inner edge that must differ from both outer edges c1, c2. */
function between(nc: number, r: number, c1: number, c2: number): number {
  const m = avoidChoices(nc, c1, c2);
  return avoid(r - quotient(r, m) * m, c1, c2);
}

/** The checkerboard with a vertical bottom-left tile: case 0000's first alternative (Fig. 15). */
export const CHECKERBOARD_VERTICAL = BL | TR;
/** The checkerboard with a horizontal bottom-left tile (Fig. 15). */
export const CHECKERBOARD_HORIZONTAL = BR | TL;
