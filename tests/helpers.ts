// Shared helpers of the core tests: a window of the tiling solved block by block.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { hashKey } from '../src/core/hash.js';
import { dappingFor } from '../src/core/dapping.js';
import { solveBlock, type TilingParams } from '../src/core/tiling.js';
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

/** README.md's ```ts <tag> code block; throws when it has none. */
export function readmeBlock(tag: string): string {
  const readme = readFileSync(resolve(__dirname, '../README.md'), 'utf8');
  const code = new RegExp('```ts ' + tag + '\\n([\\s\\S]*?)```').exec(readme)?.[1];
  if (!code) throw new Error(`README.md has no \`\`\`ts ${tag} block`);
  return code;
}

/** README.md's ```ts example block, and the output its console.log comments promise. */
export function readmeExample(): { code: string; expected: string[] } {
  const code = readmeBlock('example');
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
