/**
 * The sequential brick Wang tiling of [2] (Derouet-Jourdan, Kaji, Mizoguchi, MEIS
 * 2015), as docs/BASELINES.md describes it: a W x H grid with its border colours given
 * (or periodic: bottom = top, right = left). Rows are filled from the top, cell by cell,
 * each knowing the edge above and the edge to its left, horizontal or vertical with
 * probability 1/2; the last cell of a row is forced by the right border. The last two
 * rows go by column pairs, which the bottom border constrains, and the final 2 x 2 is
 * solved by enumeration. Nothing bounds a run, and the forced cells make long lines
 * along the right and bottom sides (the paper's Fig. 11 and 12).
 */
import { createGrid, H, V, type EdgeGrid } from '../tileable/grid.js';
import { below, otherColour, type Random } from '../tileable/random.js';

/** Border colours: top and bottom (width each, H edges), left and right (height each, V edges). */
export interface Border {
  top: ArrayLike<number>;
  bottom: ArrayLike<number>;
  left: ArrayLike<number>;
  right: ArrayLike<number>;
}

/** A random border, or a random periodic one (bottom = top, right = left). */
export function randomBorder(width: number, height: number, colors: number, periodic: boolean, random: Random): Border {
  const line = (n: number) => Uint8Array.from({ length: n }, () => below(random, colors));
  const top = line(width), left = line(height);
  return { top, left, bottom: periodic ? top : line(width), right: periodic ? left : line(height) };
}

/** Tiles the grid inside `border` (width, height >= 2, colors >= 3). */
export function sequentialTiling(width: number, height: number, colors: number, border: Border, random: Random): EdgeGrid {
  if (width < 2 || height < 2 || colors < 3) throw new RangeError(`the sequential tiling needs at least 2 x 2 cells and 3 colours, got ${width} x ${height}, ${colors}`);
  const g = createGrid(width, height, colors);
  const setH = (i: number, j: number, c: number) => (g.h[j * width + i] = c);
  const setV = (i: number, j: number, c: number) => (g.v[j * (width + 1) + i] = c);
  for (let i = 0; i < width; i++) {
    setH(i, height, border.top[i]!);
    setH(i, 0, border.bottom[i]!);
  }
  for (let j = 0; j < height; j++) {
    setV(0, j, border.left[j]!);
    setV(width, j, border.right[j]!);
  }
  // Rows from the top down to row 2: a fair coin per cell, the last one forced.
  for (let j = height - 1; j >= 2; j--) {
    for (let i = 0; i < width; i++) {
      const top = H(g, i, j + 1), left = V(g, i, j);
      const vertical = i < width - 1 ? (random() & 1) === 1 : left !== V(g, width, j);
      setH(i, j, vertical ? top : otherColour(random, colors, top));
      if (i < width - 1) setV(i + 1, j, vertical ? otherColour(random, colors, left) : left);
    }
  }
  // Rows 1 and 0 by column pairs: the pair (upper, lower) of orientations must lead from
  // the edge above to the bottom border.
  for (let i = 0; i < width - 2; i++) {
    const top = H(g, i, 2), bottom = H(g, i, 0);
    // 1: vertical. Both vertical keep the colour; one of each changes it once; two horizontals twice.
    const pairs: [number, number][] = top === bottom ? [[1, 1], [0, 0]] : [[1, 0], [0, 1], [0, 0]];
    const [up, low] = pairs[below(random, pairs.length)]!;
    setH(i, 1, up ? top : low ? bottom : otherColour(random, colors, top, bottom));
    setV(i + 1, 1, up ? otherColour(random, colors, V(g, i, 1)) : V(g, i, 1));
    setV(i + 1, 0, low ? otherColour(random, colors, V(g, i, 0)) : V(g, i, 0));
  }
  solveCorner(g, random);
  return g;
}

/** The final 2 x 2 (columns W - 2, W - 1, rows 0, 1): its four inner edges by enumeration, one valid choice at random. */
function solveCorner(g: EdgeGrid, random: Random): void {
  const w = g.width, a = w - 2;
  const outer = [H(g, a, 2), H(g, a + 1, 2), H(g, a, 0), H(g, a + 1, 0), V(g, a, 1), V(g, a, 0), V(g, w, 1), V(g, w, 0)];
  // Colours worth trying: the outer ones and one other (any other behaves the same).
  const fresh = Array.from({ length: g.colors }, (_, c) => c).find((c) => !outer.includes(c));
  const candidates = [...new Set(outer), ...(fresh === undefined ? [] : [fresh])];
  const ok = (b: number, t: number, l: number, r: number) => (b === t) !== (l === r);
  const solutions: number[][] = [];
  for (const m0 of candidates) for (const m1 of candidates) for (const c1 of candidates) for (const c0 of candidates) {
    // m0, m1: H(a, 1), H(a + 1, 1); c1, c0: V(w - 1, 1), V(w - 1, 0).
    if (ok(outer[2]!, m0, outer[5]!, c0) && ok(outer[3]!, m1, c0, outer[7]!) && ok(m0, outer[0]!, outer[4]!, c1) && ok(m1, outer[1]!, c1, outer[6]!)) solutions.push([m0, m1, c1, c0]);
  }
  if (!solutions.length) throw new Error('the sequential tiling found no solution for its last 2 x 2 block');
  const [m0, m1, c1, c0] = solutions[below(random, solutions.length)]!;
  g.h[w + a] = m0!;
  g.h[w + a + 1] = m1!;
  g.v[(w + 1) + w - 1] = c1!;
  g.v[w - 1] = c0!;
}
