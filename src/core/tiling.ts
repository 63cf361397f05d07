/**
 * Edge colouring of the plane (paper §4.2 and §4.3): each 2 x 2 block (bx, by) owns its
 * two bottom edges and its two left edges; its four inner edges come from the 2 x 2
 * solver. One hash stream per block feeds all it owns: word 1 its bottom pair, word 2
 * its left pair, word 3 its solver choices (`hash.ts`). A solve hashes its points in one
 * loop, without memo, so the independent hash chains overlap on a CPU; blocks.ts keeps
 * solved blocks. shaders/tiling.glsl takes the same steps; its WallTiling is
 * TilingParams here, its wallSolveAxis solveAxis.
 */
import { hash, hashNext, quotient, type HashKey } from './hash.js';
import { avoid, avoidChoices } from './colour.js';
import { caseOf, choosePattern, solveCheckerboard, solveInner, CHECKERBOARD_VERTICAL } from './solver.js';
import { isCheckerboard, type Dapping } from './dapping.js';
import { pick } from './bits.js';
import { BLOCK_SLOTS, hSlot, vSlot } from './slots.js';

/** What the tiling depends on. */
export interface TilingParams {
  readonly colors: number;
  readonly dapping: Dapping;
  readonly key: HashKey;
}


/** word mod m, for word in [0, 2^24) and m in [1, 4096]. */
function digit(word: number, m: number): number {
  return word - quotient(word, m) * m;
}

/**
 * Writes the two outer pairs of one axis of a block: at e[lo], e[lo + 1] the pair fed
 * by word wLo (bottom or left), at e[lo + 4], e[lo + 5] the one fed by wHi (top or
 * right), as slots.ts lays them out; each edge colour is two base-`colors` digits of its word. Under dapping the
 * pair on the `own` side (1: lo, 0: hi) avoids, edge by edge, the colours of the far
 * word and, for n = 1, 2 ('pairs'), those of the other pair, which stays free (h_d1 /
 * v_d1 when the two avoided colours are equal, h_d2 / v_d2 otherwise). As
 * wallSolveAxis in tiling.glsl.
 */
function solveAxis(t: TilingParams, wLo: number, wHi: number, own: number, dapped: boolean, far: number, e: Int8Array, lo: number): void {
  const nc = t.colors;
  const free = pick(own, wHi, wLo), word = pick(own, wLo, wHi);
  const f0 = digit(free, nc), f1 = digit(quotient(free, nc), nc);
  let c0, c1;
  if (dapped) {
    const g0 = digit(far, nc), g1 = digit(quotient(far, nc), nc);
    const pairs = t.dapping.kind === 'pairs';
    const h0 = pairs ? f0 : g0, h1 = pairs ? f1 : g1;
    const m0 = avoidChoices(nc, g0, h0), m1 = avoidChoices(nc, g1, h1);
    const q = quotient(word, m0);
    c0 = avoid(word - q * m0, g0, h0);
    c1 = avoid(digit(q, m1), g1, h1);
  } else {
    c0 = digit(word, nc);
    c1 = digit(quotient(word, nc), nc);
  }
  e[lo] = pick(own, c0, f0);
  e[lo + 1] = pick(own, c1, f1);
  e[lo + 4] = pick(own, f0, c0);
  e[lo + 5] = pick(own, f1, c1);
}

/**
 * Points hashed by one solve, in this order: the block (words 1 to 3), the block above
 * (its bottom pair is our top), the block to the right (its left pair is our right
 * side), the far words of dapping on y, then on x; hw: their hashes (word 1). `plan`:
 * how many points, where the far words are, and which pair of each axis is dapped
 * (PLAN_*). Module scratch: solves never nest.
 */
const hx = new Int32Array(5), hy = new Int32Array(5), hw = new Int32Array(5);
const plan = new Int32Array(7);
const PLAN_POINTS = 0, PLAN_FAR_Y = 1, PLAN_FAR_X = 2, PLAN_OWN_Y = 3, PLAN_OWN_X = 4, PLAN_DAP_Y = 5, PLAN_DAP_X = 6;

/** Sets hx, hy and plan for block (bx, by): the points its solve hashes (see above). */
function planBlock(d: Dapping, bx: number, by: number): number {
  hx[0] = bx; hy[0] = by;
  hx[1] = bx; hy[1] = by + 1;
  hx[2] = bx + 1; hy[2] = by;
  let n = 3, farYAt = 1, farXAt = 2;

  // Under dapping at most one pair per axis avoids far pairs (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left;
  // own = 1) or the far one (top, right; own = 0). So each axis computes one free pair,
  // the colours of one far word, and the dapped pair from those (as tiling.glsl).
  // own is a bit, not a boolean: rows alternate, so it picks words without branches.
  let ownY = 1, ownX = 1, dapY = 0, dapX = 0;
  if (d.kind === 'diagonal') {
    // A checkerboard block's pairs avoid the opposite pairs (top, right), owned by free
    // blocks; a free block's far pair avoids the one beyond it when that is a checkerboard.
    if (isCheckerboard(d, bx, by)) {
      dapY = dapX = 1;
    } else {
      if (isCheckerboard(d, bx, by + 1)) {
        ownY = 0;
        dapY = 1;
        hx[n] = bx; hy[n] = by + 2;
        farYAt = n++;
      }
      if (isCheckerboard(d, bx + 1, by)) {
        ownX = 0;
        dapX = 1;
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
    dapY = dapX = 1;
    hx[3] = bx; hy[3] = by + 2 - 3 * ownY;
    hx[4] = bx + 2 - 3 * ownX; hy[4] = by;
    farYAt = 3;
    farXAt = 4;
    n = 5;
  }
  plan[PLAN_POINTS] = n;
  plan[PLAN_FAR_Y] = farYAt;
  plan[PLAN_FAR_X] = farXAt;
  plan[PLAN_OWN_Y] = ownY;
  plan[PLAN_OWN_X] = ownX;
  plan[PLAN_DAP_Y] = dapY;
  plan[PLAN_DAP_X] = dapX;
  return n;
}

/**
 * Solves block (bx, by), planned by planBlock, from its words: w1, w2 = hashNext(w1)
 * of the block, word 1 of the block above (top), word 2 of the block to the right
 * (right), word 1 of the far point on y and word 2 of the one on x (the block to the
 * right when the plan has none). Writes its 12 edge colours to e[o .. o + 12).
 */
function solveWords(t: TilingParams, bx: number, by: number, w1: number, w2: number, top: number, right: number, farY: number, farX: number, e: Int8Array, o: number): void {
  const d = t.dapping;
  const w3 = hashNext(w2);
  solveAxis(t, w1, top, plan[PLAN_OWN_Y]!, plan[PLAN_DAP_Y] === 1, farY, e, o + hSlot(0, 0));
  solveAxis(t, w2, right, plan[PLAN_OWN_X]!, plan[PLAN_DAP_X] === 1, farX, e, o + vSlot(0, 0));
  if (d.kind === 'pairs') {
    // n = 1, 2: every block is a checkerboard (case 0000, whose alternatives are the
    // two checkerboards, picked by w3 mod 2), and its inner edges only copy outer ones.
    solveCheckerboard(e, o, d.fixedType || (w3 & 1) === 1);
    return;
  }
  const pattern = d.fixedType && isCheckerboard(d, bx, by) ? CHECKERBOARD_VERTICAL : choosePattern(caseOf(e, o), w3);
  solveInner(t.colors, e, o, pattern, w3);
}

/** Solves block (bx, by): writes its 12 edge colours to e[o .. o + 12) (slots.ts). */
export function solveBlock(t: TilingParams, bx: number, by: number, e: Int8Array, o: number): void {
  const n = planBlock(t.dapping, bx, by), k = t.key;
  // One loop: the chains are independent, so the CPU overlaps them, and the loop is
  // one call site that V8 inlines (five sites would exceed its inlining budget).
  for (let q = 0; q < n; q++) hw[q] = hash(hx[q]!, hy[q]!, k);
  const w1 = hw[0]!, right = hashNext(hw[2]!), farXAt = plan[PLAN_FAR_X]!;
  solveWords(t, bx, by, w1, hashNext(w1), hw[1]!, right, hw[plan[PLAN_FAR_Y]!]!, farXAt === 2 ? right : hashNext(hw[farXAt]!), e, o);
}

/** Solves `count` blocks of one block row, from bx0 on, into e at o, o + 12, ...: called for rows in increasing order. */
export type RowSolver = (by: number, e: Int8Array, o: number) => void;

/**
 * A solver for the blocks bx0 .. bx0 + count - 1 of consecutive block rows (bricksIn's
 * scan). A block's solve hashes points of the rows by - 1 .. by + 2 and the columns
 * bx - 1 .. bx + 2 only (planBlock), and takes word 2 of points of its own row only,
 * so the solver keeps word 1 of four rows of points and word 2 of one, each computed
 * once when the scan first needs it: per block one hash and two hashNext instead of
 * three to five and three or four; the same words, so the same colours as solveBlock.
 */
export function createRowSolver(t: TilingParams, bx0: number, count: number): RowSolver {
  const width = count + 3, x0 = bx0 - 1;
  const words = new Int32Array(4 * width), seconds = new Int32Array(width);
  const held = [NaN, NaN, NaN, NaN]; // the point row each of the four rows holds (by its y & 3)
  const k = t.key;
  return (by, e, o) => {
    for (let y = by - 1; y <= by + 2; y++) {
      const r = y & 3;
      if (held[r] === y) continue;
      held[r] = y;
      for (let x = 0; x < width; x++) words[r * width + x] = hash(x0 + x, y, k);
    }
    const row = (by & 3) * width;
    for (let x = 0; x < width; x++) seconds[x] = hashNext(words[row + x]!);
    for (let b = 0; b < count; b++) {
      const bx = bx0 + b, c = b + 1; // c: the block's column in the rows of points
      planBlock(t.dapping, bx, by);
      const farY = words[(hy[plan[PLAN_FAR_Y]!]! & 3) * width + c]!;
      solveWords(t, bx, by, words[row + c]!, seconds[c]!, words[((by + 1) & 3) * width + c]!, seconds[c + 1]!, farY, seconds[hx[plan[PLAN_FAR_X]!]! - x0]!, e, o + b * BLOCK_SLOTS);
    }
  };
}
