// Shared helpers of the core tests: a window of the tiling solved block by block.
import { readFileSync } from 'node:fs';
import { expect } from 'vitest';
import { colourOffset, type Brick, type Wall } from '../src/index.js';
import { resolve } from 'node:path';
import { hashKey } from '../src/core/hash.js';
import { dappingFor } from '../src/core/dapping.js';
import { solveBlock, type TilingParams } from '../src/core/tiling.js';
import { ALTERNATIVES } from '../src/core/solver.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../src/core/slots.js';

export function params(seed: number, colors: number, maxLine: number): TilingParams {
  return { colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) };
}

/** Edge colours of cells [i0, i0 + w) x [j0, j0 + h); i0, j0, w, h even. */
export interface Window {
  i0: number; j0: number; w: number; h: number;
  /** H(i0 + x, j0 + y) at y * w + x, y in [0, h] */
  H: Int32Array;
  /** V(i0 + x, j0 + y) at y * (w + 1) + x, x in [0, w] */
  V: Int32Array;
  /** 1 where the tile is vertical, 0 horizontal, -1 invalid; at y * w + x */
  o: Int8Array;
  /** Number of shared edges on which two block solves disagreed. */
  mismatches: number;
}

export function solveWindow(t: TilingParams, i0: number, j0: number, w: number, h: number): Window {
  const H = new Int32Array(w * (h + 1)).fill(-1);
  const V = new Int32Array((w + 1) * h).fill(-1);
  const e = new Int8Array(BLOCK_SLOTS);
  let mismatches = 0;
  const put = (a: Int32Array, k: number, c: number) => {
    if (a[k] !== -1 && a[k] !== c) mismatches++;
    a[k] = c;
  };
  for (let by = 0; by < h / 2; by++) {
    for (let bx = 0; bx < w / 2; bx++) {
      solveBlock(t, (i0 >> 1) + bx, (j0 >> 1) + by, e, 0);
      for (let r = 0; r < 3; r++) for (let c = 0; c < 2; c++) put(H, (2 * by + r) * w + 2 * bx + c, e[hSlot(c, r)]!);
      for (let c = 0; c < 3; c++) for (let r = 0; r < 2; r++) put(V, (2 * by + r) * (w + 1) + 2 * bx + c, e[vSlot(c, r)]!);
    }
  }
  const o = new Int8Array(w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const b = H[y * w + x], tp = H[(y + 1) * w + x], l = V[y * (w + 1) + x], r = V[y * (w + 1) + x + 1];
      const vertical = b === tp && l !== r, horizontal = l === r && b !== tp;
      o[y * w + x] = vertical === horizontal ? -1 : vertical ? 1 : 0;
    }
  }
  return { i0, j0, w, h, H, V, o, mismatches };
}

/** Maximal runs of same-orientation tiles, by orientation and direction, that lie wholly inside the window. */
export function runs(win: Window): { rows: number[][]; cols: number[][]; max: number } {
  const { w, h, o } = win;
  const rows: number[][] = [[], []], cols: number[][] = [[], []];
  let max = 0;
  const scan = (len: number, at: (k: number) => number, out: number[][]) => {
    let start = 0;
    for (let k = 1; k <= len; k++) {
      if (k === len || at(k) !== at(start)) {
        const n = k - start;
        max = Math.max(max, n);
        if (start > 0 && k < len) out[at(start)]!.push(n);
        start = k;
      }
    }
  };
  for (let y = 0; y < h; y++) scan(w, (x) => o[y * w + x]!, rows);
  for (let x = 0; x < w; x++) scan(h, (y) => o[y * w + x]!, cols);
  return { rows, cols, max };
}

/** Histogram of run lengths: counts[n] for n in 1..max. */
export function histogram(lengths: number[]): Record<number, number> {
  const out: Record<number, number> = {};
  for (const n of lengths) out[n] = (out[n] ?? 0) + 1;
  return out;
}

/**
 * Chi-square statistic's z-score (Wilson-Hilferty) for k degrees of freedom: about
 * N(0, 1) under the null; z > 4.5 has probability 3e-6.
 */
export function chiSquareZ(observed: ArrayLike<number>, expected: ArrayLike<number>): number {
  let x = 0, k = -1;
  for (let i = 0; i < observed.length; i++) {
    if (expected[i]! > 0) {
      x += (observed[i]! - expected[i]!) ** 2 / expected[i]!;
      k++;
    }
  }
  const m = 1 - 2 / (9 * k);
  return (Math.cbrt(x / k) - m) / Math.sqrt(2 / (9 * k));
}

/** Chi-square z of a table's homogeneity across rows (contingency test). */
export function homogeneityZ(table: number[][]): number {
  const rowSum = table.map((r) => r.reduce((a, b) => a + b, 0));
  const colSum = table[0]!.map((_, c) => table.reduce((a, r) => a + r[c]!, 0));
  const total = rowSum.reduce((a, b) => a + b, 0);
  let x = 0;
  table.forEach((r, i) => r.forEach((v, c) => {
    const e = (rowSum[i]! * colSum[c]!) / total;
    if (e > 0) x += (v - e) ** 2 / e;
  }));
  const k = (table.length - 1) * (colSum.filter((c) => c > 0).length - 1);
  const m = 1 - 2 / (9 * k);
  return (Math.cbrt(x / k) - m) / Math.sqrt(2 / (9 * k));
}

/** README.md's ```ts <tag> (or ```tsx <tag>) code block; throws when it has none. */
export function readmeBlock(tag: string): string {
  const readme = readFileSync(resolve(__dirname, '../README.md'), 'utf8');
  const code = new RegExp('```tsx? ' + tag + '\\n([\\s\\S]*?)```').exec(readme)?.[1];
  if (!code) throw new Error(`README.md has no \`\`\`ts ${tag} block`);
  return code;
}

/** README.md's ```ts <tag> block (default: example), and the output its console.log comments promise. */
export function readmeExample(tag = 'example'): { code: string; expected: string[] } {
  const code = readmeBlock(tag);
  return { code, expected: [...code.matchAll(/console\.log\(.*\); \/\/ (.*)$/gm)].map((m) => m[1]!) };
}

/** The double after f towards +Infinity (Math.nextafter-style, via the bit pattern); f finite. */
export function nextUp(f: number): number {
  if (f === 0) return Number.MIN_VALUE;
  const v = new DataView(new ArrayBuffer(8));
  v.setFloat64(0, f);
  v.setBigUint64(0, v.getBigUint64(0) + (f > 0 ? 1n : -1n));
  return v.getFloat64(0);
}

/** The doubles next to f, below and above; f finite. */
export function neighbours(f: number): [number, number] {
  return [-nextUp(-f), nextUp(f)];
}

export const EPS = 1e-7;

/** The bottom-left brick corner held by cell (i, j): the up-stub of a horizontal tile, the right stub of a vertical one. */
export function cornerOf(wall: Wall, i: number, j: number): [number, number] {
  const t = wall.tile(i, j);
  const off = (c: number) => colourOffset(c, wall.colors);
  return t.orientation === 'horizontal' ? [i + off(t.top), j + off(t.left)] : [i + off(t.bottom), j + off(t.right)];
}

export function checkBrick(wall: Wall, b: Brick, x: number, y: number): void {
  expect(b.x0).toBeLessThanOrEqual(x);
  expect(x).toBeLessThan(b.x1);
  expect(b.y0).toBeLessThanOrEqual(y);
  expect(y).toBeLessThan(b.y1);
  // At most 2 x 2 cells (paper §3.1): the brick meets at most two columns and two rows.
  expect(Math.ceil(b.x1) - Math.floor(b.x0)).toBeLessThanOrEqual(2);
  expect(Math.ceil(b.y1) - Math.floor(b.y0)).toBeLessThanOrEqual(2);
  expect(b.i).toBe(Math.floor(b.x0));
  expect(b.j).toBe(Math.floor(b.y0));
  expect(b.random).toBeGreaterThanOrEqual(0);
  expect(b.random).toBeLessThan(1);
  for (const u of [b.u, b.v]) {
    expect(u).toBeGreaterThanOrEqual(0);
    expect(u).toBeLessThanOrEqual(1);
  }
  expect(b.u).toBeCloseTo((x - b.x0) / (b.x1 - b.x0), 9);
  expect(b.distance).toBeCloseTo(Math.min(x - b.x0, b.x1 - x, y - b.y0, b.y1 - y), 9);
  // Sides sit where the edge colours say (the offset rule): the left side crosses
  // the bottom or the top edge of its cell at the point's height, on that edge's colour.
  const ci = Math.floor(b.x0), rowAtY = Math.floor(y);
  const xs = [wall.h(ci, rowAtY), wall.h(ci, rowAtY + 1)].map((c) => ci + colourOffset(c, wall.colors));
  expect(xs.some((v) => Math.abs(v - b.x0) < 1e-9)).toBe(true);
  const cj = Math.floor(b.y0), colAtX = Math.floor(x);
  const ys = [wall.v(colAtX, cj), wall.v(colAtX + 1, cj)].map((c) => cj + colourOffset(c, wall.colors));
  expect(ys.some((v) => Math.abs(v - b.y0) < 1e-9)).toBe(true);
}

/**
 * The bricks of a 24 x 24-cell region from (x0, y0) partition it with T-junctions only,
 * one brick per cell, each where its cell's colours say (tests/brick.test.ts, and the
 * tileable wall's tests).
 */
export function checkPartition(wall: Wall, x0: number, y0: number): void {
  const S = 24, step = 1 / 8;
  const byId = new Map<number, Brick>();
  // A fine grid of points: each lies in its brick; every point of one brick sees the same brick.
  for (let a = 0; a < S / step; a++) for (let b = 0; b < S / step; b++) {
    const x = x0 + (a + 0.37) * step, y = y0 + (b + 0.61) * step;
    const brick = wall.brickAt(x, y);
    const seen = byId.get(brick.id);
    if (seen) {
      if (seen.x0 !== brick.x0 || seen.y1 !== brick.y1 || seen.random !== brick.random || seen.i !== brick.i) {
        expect.fail(`brick ${brick.id} differs between points`);
      }
    } else {
      checkBrick(wall, brick, x, y);
      byId.set(brick.id, brick);
    }
  }
  // Distinct bricks never overlap (rectangles of neighbours in the sample).
  const list = [...byId.values()];
  for (let p = 0; p < list.length; p++) for (let q = p + 1; q < list.length; q++) {
    const A = list[p]!, B = list[q]!;
    const overlap = Math.min(A.x1, B.x1) - Math.max(A.x0, B.x0) > EPS && Math.min(A.y1, B.y1) - Math.max(A.y0, B.y0) > EPS;
    if (overlap) expect.fail(`bricks ${A.id} and ${B.id} overlap`);
  }
  // Every cell holds exactly one bottom-left corner; the brick there is named by it,
  // and exactly three bricks meet at it (a T, never a cross).
  const ci0 = Math.floor(x0) + 2, cj0 = Math.floor(y0) + 2;
  for (let i = ci0; i < ci0 + S - 4; i++) for (let j = cj0; j < cj0 + S - 4; j++) {
    const [cx, cy] = cornerOf(wall, i, j);
    const b = wall.brickAt(cx + EPS, cy + EPS);
    expect([b.i, b.j]).toEqual([i, j]);
    const named = wall.brick(i, j);
    expect([named.id, named.x0, named.y0, named.x1, named.y1]).toEqual([b.id, b.x0, b.y0, b.x1, b.y1]);
    expect(b.x0).toBeCloseTo(cx, 9);
    expect(b.y0).toBeCloseTo(cy, 9);
    const seen = byId.get(b.id);
    if (seen) expect([seen.x0, seen.y0, seen.x1, seen.y1, seen.random]).toEqual([b.x0, b.y0, b.x1, b.y1, b.random]);
    const around = new Set([[-1, -1], [1, -1], [-1, 1], [1, 1]].map(([dx, dy]) => wall.brickAt(cx + dx! * EPS, cy + dy! * EPS).id));
    expect(around.size).toBe(3);
  }
  // Areas: the bricks whose corner lies in a block of cells cover as much as the cells.
  let area = 0;
  const cells = 256;
  for (let i = ci0; i < ci0 + 16; i++) for (let j = cj0; j < cj0 + 16; j++) {
    const [cx, cy] = cornerOf(wall, i, j);
    const b = wall.brickAt(cx + EPS, cy + EPS);
    area += (b.x1 - b.x0) * (b.y1 - b.y0);
  }
  expect(area / cells).toBeGreaterThan(0.8);
  expect(area / cells).toBeLessThan(1.25);
}

/**
 * The shaders' packed Appendix B table (counts 2 bits a case; 8 words, case k at bits
 * 12 (k & 1) of word k >> 1, 4 bits a pattern) read back and compared with ALTERNATIVES.
 */
export function expectAlternatives(counts: number, words: number[]): void {
  expect(words).toHaveLength(8);
  ALTERNATIVES.forEach((alts, k) => {
    expect((counts >>> (2 * k)) & 3, `count of case ${k}`).toBe(alts.length);
    const read = alts.map((_, j) => (words[k >> 1]! >>> (12 * (k & 1) + 4 * j)) & 15);
    expect(read, `patterns of case ${k}`).toEqual([...alts]);
  });
}
