/**
 * Appendix A of the paper, NP and NPD (docs/BASELINES.md): a periodic tiling solved on
 * top of an orientation grid. Rows and columns are independent: along a row a vertical
 * tile changes the colour of the vertical edges and a horizontal one keeps it; up a
 * column a horizontal tile changes the colour of the horizontal edges. Algorithm 1
 * colours one such line from its border colour c back to c: every changing tile takes a
 * colour other than the one before it, the second-to-last one also other than c, the
 * last one c itself. That needs no or at least two changing tiles per line, and 3
 * colours.
 */
import { dapple } from './dappled.js';
import { createGrid, type EdgeGrid } from '../tileable/grid.js';
import { below, createRandom, otherColour, type Random } from '../tileable/random.js';

/**
 * Algorithm 1: the len + 1 edge colours of a periodic line (first = last = c) whose
 * tile k changes the colour where changes(k); throws when exactly one tile changes it.
 */
export function colourLine(len: number, changes: (k: number) => boolean, c: number, colors: number, random: Random): Uint8Array {
  let last = -1, secondToLast = -1;
  for (let k = len - 1; k >= 0 && secondToLast < 0; k--) {
    if (!changes(k)) continue;
    if (last < 0) last = k;
    else secondToLast = k;
  }
  if (last >= 0 && secondToLast < 0) throw new Error('Appendix A: a periodic line with one changing tile cannot close onto its border colour');
  const out = new Uint8Array(len + 1);
  let current = (out[0] = c);
  for (let k = 0; k < len; k++) {
    if (changes(k)) current = k === last ? c : k === secondToLast ? otherColour(random, colors, current, c) : otherColour(random, colors, current);
    out[k + 1] = current;
  }
  return out;
}

/** The periodic edge colours of orientation grid `o` (1 vertical, 0 horizontal), rows then columns, each from a random border colour. */
export function colourGrid(o: Uint8Array, width: number, height: number, colors: number, random: Random): EdgeGrid {
  const g = createGrid(width, height, colors);
  for (let j = 0; j < height; j++) {
    const line = colourLine(width, (i) => o[j * width + i] === 1, below(random, colors), colors, random);
    g.v.set(line, j * (width + 1));
  }
  for (let i = 0; i < width; i++) {
    const line = colourLine(height, (j) => o[j * width + i] === 0, below(random, colors), colors, random);
    for (let j = 0; j <= height; j++) g.h[j * width + i] = line[j]!;
  }
  return g;
}

/**
 * Gives every row two vertical tiles or more and every column two horizontal ones or
 * more (what Appendix A needs), flipping cells whose flip keeps each run within
 * `limit`; false when it cannot.
 */
export function closeLines(o: Uint8Array, width: number, height: number, limit: number, random: Random): boolean {
  const at = (i: number, j: number) => o[j * width + i]!;
  const count = (n: number, at1: (k: number) => number, t: number) => {
    let c = 0;
    for (let k = 0; k < n; k++) c += +(at1(k) === t);
    return c;
  };
  const run = (i: number, j: number, t: number) => {
    // The cyclic run of type t through (i, j) if it were t: along the row (t = 0) or up the column (t = 1).
    const len = t === 0 ? width : height;
    const step = (k: number) => (t === 0 ? at((i + k + len * 2) % width, j) : at(i, (j + k + len * 2) % height));
    let n = 1;
    for (let k = 1; k < len && step(k) === t; k++) n++;
    for (let k = -1; k > -len && n < len && step(k) === t; k--) n++;
    return n;
  };
  for (let pass = 0; pass < 4; pass++) {
    let done = true;
    for (let j = 0; j < height; j++) {
      for (let tries = 0; count(width, (i) => at(i, j), 1) < 2 && tries < 4 * width; tries++) {
        done = false;
        const i = below(random, width);
        if (at(i, j) === 0 && count(height, (y) => at(i, y), 0) > 2 && run(i, j, 1) <= limit) o[j * width + i] = 1;
      }
    }
    for (let i = 0; i < width; i++) {
      for (let tries = 0; count(height, (j) => at(i, j), 0) < 2 && tries < 4 * height; tries++) {
        done = false;
        const j = below(random, height);
        if (at(i, j) === 1 && count(width, (x) => at(x, j), 1) > 2 && run(i, j, 0) <= limit) o[j * width + i] = 0;
      }
    }
    if (done) return true;
  }
  return false;
}

/** A random orientation grid: each cell vertical with probability 1/2. */
export function randomOrientations(width: number, height: number, random: Random): Uint8Array {
  return Uint8Array.from({ length: width * height }, () => random() & 1);
}

/** How many initial grids NPD tries before it gives up (docs/BASELINES.md: the cyclic dapping fails now and then). */
export const ATTEMPTS = 256;

/**
 * The orientation grid of NPD (maxLine finite) or NP (Infinity): the cyclic dappled
 * tiling of a random grid, with every line closed (closeLines), retried from the next
 * random grid until valid; the checkerboard for maxLine 1 (the only grid that has no
 * two horizontal tiles side by side nor two vertical ones stacked).
 */
export function tileableOrientations(width: number, height: number, maxLine: number, random: Random): { grid: Uint8Array; attempts: number } {
  if (maxLine === 1) {
    const phase = random() & 1;
    return { grid: Uint8Array.from({ length: width * height }, (_, k) => ((k % width) + Math.floor(k / width) + phase) & 1), attempts: 1 };
  }
  const limits = { horizontal: maxLine, vertical: maxLine };
  for (let attempt = 1; attempt <= ATTEMPTS; attempt++) {
    const d = dapple(randomOrientations(width, height, random), width, height, limits, true);
    if (d.violations === 0 && closeLines(d.grid, width, height, maxLine, random)) return { grid: d.grid, attempts: attempt };
  }
  throw new Error(`no cyclic dapping of ${width} x ${height} cells for maxLine ${maxLine} in ${ATTEMPTS} attempts`);
}

/** NP / NPD: the periodic tiling of Appendix A for a seed. */
export function nonProcedural(width: number, height: number, colors: number, maxLine: number, seed: number): EdgeGrid {
  const random = createRandom(seed);
  return colourGrid(tileableOrientations(width, height, maxLine, random).grid, width, height, colors, random);
}
