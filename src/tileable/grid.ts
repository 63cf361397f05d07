/**
 * A finite tiling as the baselines build it (docs/BASELINES.md): the edge colours of a
 * W x H grid of cells, and the checks every baseline is held to. H(i, j) is the bottom
 * edge of cell (i, j), j in [0, H] (row H is the top border); V(i, j) its left edge,
 * i in [0, W]. In a periodic grid row H repeats row 0 and column W column 0.
 */

/** Edge colours of a width x height grid. */
export interface EdgeGrid {
  readonly width: number;
  readonly height: number;
  readonly colors: number;
  /** H(i, j) at j * width + i, j in [0, height]. */
  readonly h: Uint8Array;
  /** V(i, j) at j * (width + 1) + i, i in [0, width]. */
  readonly v: Uint8Array;
}

/** An empty grid (every colour 0). */
export function createGrid(width: number, height: number, colors: number): EdgeGrid {
  return { width, height, colors, h: new Uint8Array(width * (height + 1)), v: new Uint8Array((width + 1) * height) };
}

export const H = (g: EdgeGrid, i: number, j: number) => g.h[j * g.width + i]!;
export const V = (g: EdgeGrid, i: number, j: number) => g.v[j * (g.width + 1) + i]!;

/** 1 where cell (i, j) is vertical (bottom = top, left != right), 0 horizontal, -1 where it is no tile of the set (§3.1). */
export function orientation(g: EdgeGrid, i: number, j: number): number {
  const vertical = H(g, i, j) === H(g, i, j + 1), horizontal = V(g, i, j) === V(g, i + 1, j);
  return vertical === horizontal ? -1 : vertical ? 1 : 0;
}

/** The orientations of every cell, row by row (1 vertical, 0 horizontal, -1 invalid). */
export function orientations(g: EdgeGrid): Int8Array {
  const o = new Int8Array(g.width * g.height);
  for (let j = 0; j < g.height; j++) for (let i = 0; i < g.width; i++) o[j * g.width + i] = orientation(g, i, j);
  return o;
}

/** Line lengths: vertical lines (runs of vertical tiles up a column), horizontal ones (along a row). */
export interface Lines {
  vertical: number[];
  horizontal: number[];
  longest: number;
}

/**
 * The runs of an orientation grid: vertical tiles up each column, horizontal tiles along
 * each row; `cyclic`: the runs wrap around (a torus), a full row or column counting as
 * one run of its length.
 */
export function lineRuns(o: ArrayLike<number>, width: number, height: number, cyclic: boolean): Lines {
  const out: Lines = { vertical: [], horizontal: [], longest: 0 };
  const push = (into: number[], run: number) => {
    if (run === 0) return;
    into.push(run);
    out.longest = Math.max(out.longest, run);
  };
  const scan = (len: number, at: (k: number) => number, want: number, into: number[]) => {
    let start = 0;
    if (cyclic) {
      // Start just after the last cell of the other type: no line is cut by the wrap.
      let k = len - 1;
      while (k >= 0 && at(k) === want) k--;
      if (k < 0) return push(into, len);
      start = k + 1;
    }
    let run = 0;
    for (let n = 0; n < len; n++) {
      if (at((start + n) % len) === want) run++;
      else {
        push(into, run);
        run = 0;
      }
    }
    push(into, run);
  };
  for (let i = 0; i < width; i++) scan(height, (j) => o[j * width + i]!, 1, out.vertical);
  for (let j = 0; j < height; j++) scan(width, (i) => o[j * width + i]!, 0, out.horizontal);
  return out;
}
