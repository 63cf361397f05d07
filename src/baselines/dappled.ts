/**
 * The dappled tiling of [7] (Kaji, Derouet-Jourdan, Ochiai, MEIS 2016), as
 * docs/BASELINES.md describes it: an orientation grid (1 vertical, 0 horizontal) in which
 * no horizontal tile repeats more than `horizontal` times along a row and no vertical
 * tile more than `vertical` times up a column, made from an initial grid by one sweep
 * over the anti-diagonals, flipping a cell that breaks a limit, and repairing the 2 x 2
 * that ends at a cell where both choices would. The cyclic variant makes a torus: the
 * runs that start a row or a column are capped one short of the limit, so that the run
 * ending the row can still close onto them, and the cells that end a row or a column
 * are checked with the wrapped run.
 */

/** The limits: horizontal tiles along rows, vertical tiles up columns (each >= 1). */
export interface DappleLimits {
  horizontal: number;
  vertical: number;
}

/** A dappled grid and the runs over the limits left in it (0 when it is valid). */
export interface Dappled {
  grid: Uint8Array;
  violations: number;
}

/**
 * Dapples `init` (width x height, row by row, 1 vertical, 0 horizontal; not changed);
 * `cyclic`: on the torus.
 */
export function dapple(init: Uint8Array, width: number, height: number, limits: DappleLimits, cyclic: boolean): Dappled {
  const g = Uint8Array.from(init);
  const at = (i: number, j: number) => g[j * width + i]!;
  // The run of type t that cell (i, j) would end, along its row (t = 0) or up its column (t = 1).
  const runBefore = (i: number, j: number, t: number) => {
    let n = 1;
    if (t === 0) while (i - n >= 0 && at(i - n, j) === 0) n++;
    else while (j - n >= 0 && at(i, j - n) === 1) n++;
    return n;
  };
  // The run that starts the row (t = 0) or column (t = 1) of (i, j), when of type t.
  const head = (i: number, j: number, t: number) => {
    let n = 0;
    if (t === 0) while (n < width && at(n, j) === 0) n++;
    else while (n < height && at(i, n) === 1) n++;
    return n;
  };
  const fits = (i: number, j: number, t: number) => {
    const limit = t === 0 ? limits.horizontal : limits.vertical;
    let run = runBefore(i, j, t);
    const k = t === 0 ? i : j, len = t === 0 ? width : height;
    if (cyclic && run === k + 1) return run <= limit - 1; // a run from the start: capped
    if (cyclic && k === len - 1) run += head(i, j, t); // the end closes onto the start
    return run <= limit;
  };
  for (let d = 0; d < width + height - 1; d++) {
    for (let j = Math.max(0, d - width + 1); j <= Math.min(height - 1, d); j++) {
      const i = d - j, t = at(i, j);
      if (fits(i, j, t)) continue;
      if (fits(i, j, 1 - t)) {
        g[j * width + i] = 1 - t;
        continue;
      }
      // Both break a limit, so a full run ends here on each axis (i, j >= 1): take the
      // diagonal predecessor's type and give its two neighbours the other.
      const a = at(i - 1, j - 1);
      g[j * width + i] = a;
      g[j * width + i - 1] = 1 - a;
      g[(j - 1) * width + i] = 1 - a;
    }
  }
  return { grid: g, violations: countViolations(g, width, height, limits, cyclic) };
}

/** Runs over the limits in an orientation grid (on the torus when cyclic). */
export function countViolations(g: ArrayLike<number>, width: number, height: number, limits: DappleLimits, cyclic: boolean): number {
  let bad = 0;
  const line = (len: number, at: (k: number) => number, want: number, limit: number) => {
    // Twice around when cyclic, so that a run across the wrap is seen whole.
    let run = 0, over = false;
    for (let k = 0; k < (cyclic ? 2 * len : len); k++) {
      run = at(k % len) === want ? Math.min(len, run + 1) : 0;
      if (run > limit) over = true;
    }
    if (over) bad++;
  };
  for (let j = 0; j < height; j++) line(width, (i) => g[j * width + i]!, 0, limits.horizontal);
  for (let i = 0; i < width; i++) line(height, (j) => g[j * width + i]!, 1, limits.vertical);
  return bad;
}
