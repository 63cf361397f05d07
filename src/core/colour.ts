/**
 * Edge colours (paper §3.1): a colour c in [0, colors) on an edge says where a mortar
 * line crosses it, at offset (c + 1) / (colors + 1) along the edge, so no line ever
 * touches a cell corner.
 */
import { below, same } from './bits.js';
import { checkInteger } from './check.js';

/** Offset in (0, 1) along its edge of the line crossing an edge of colour `c`, an integer in [0, colors), for `colors` an integer in [3, 64]; RangeError naming a bad argument. */
export function colourOffset(c: number, colors: number): number {
  checkInteger('colors', colors, 3, 64);
  return offsetOf(checkInteger('c', c, 0, colors - 1), colors);
}

/** colourOffset unchecked, for the core's own tables. */
export function offsetOf(c: number, colors: number): number {
  return (c + 1) / (colors + 1);
}

/** How many colours `avoid(., c1, c2)` can return: colors - |{c1, c2}|. */
export function avoidChoices(colors: number, c1: number, c2: number): number {
  return colors - 2 + same(c1, c2);
}

/**
 * The r-th colour different from both c1 and c2, for r in [0, avoidChoices(...)).
 * This is h_d1 / v_d1 of Appendix B when c1 == c2, and h_d2 / v_d2 when they differ.
 * (The printed v_d2 skips one valid colour when c1 == c2, which Appendix B's table
 * does produce, e.g. case 0111; falling back to d1 keeps the choice uniform.)
 */
export function avoid(r: number, c1: number, c2: number): number {
  // Branch-free (bits.ts): r steps over lo, then over hi when hi !== lo.
  const d = (c1 - c2) & ((c1 - c2) >> 31); // min(c1 - c2, 0)
  const lo = c2 + d, hi = c1 - d;
  r += 1 - below(r, lo);
  return r + ((1 - below(r, hi)) & (1 - same(hi, lo)));
}
