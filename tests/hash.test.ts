// The hash: exact in float32 (the GLSL steps, simulated), seeded, long period, and
// statistically uniform where the tiling uses it.
import { describe, expect, it } from 'vitest';
import { hash, hashNext, hashKey, quotient, unitFloat, P, Q, MAX_SEED } from '../src/core/hash.js';
import { params, solveWindow, chiSquareZ, homogeneityZ } from './helpers.js';

const f = Math.fround;
const LIMIT = 2 ** 24;
let largest = 0;

/** One float32 op: asserts the result is an exact integer below 2^24, as hash.glsl needs. */
function exact(x: number): number {
  const r = f(x);
  if (r !== x || !Number.isInteger(r) || Math.abs(r) >= LIMIT) throw new Error(`inexact float32 step: ${x}`);
  largest = Math.max(largest, Math.abs(r));
  return r;
}

/**
 * t mod m the way hash.glsl computes it: a float32 quotient estimate (here pushed
 * `skew` ULPs off, as a GPU's division may be) and one correction step.
 */
function glslMod(t: number, m: number, skew: number): number {
  const inv = f(f(1 / m) * (1 + skew * 2 ** -23));
  const q = Math.floor(f(t * inv));
  let r = exact(t - exact(m * q));
  if (r < 0) r = exact(r + m);
  if (r >= m) r = exact(r - m);
  return r;
}

function glslHash(x: number, y: number, kA: number, kB: number, skew: number): number {
  let a = glslMod(x, P, skew), b = glslMod(y, Q, skew);
  const xb = glslMod(x, Q, skew), ya = glslMod(y, P, skew);
  b = glslMod(exact(exact(b + exact(a * exact(a + 1))) + kB), Q, skew);
  a = glslMod(exact(exact(a + exact(b * exact(b + 3))) + ya), P, skew);
  b = glslMod(exact(exact(b + exact(a * exact(a + 5))) + xb), Q, skew);
  a = glslMod(exact(exact(a + exact(b * exact(b + 7))) + kA), P, skew);
  return a * Q + b;
}

function glslNext(w: number, skew: number): number {
  let a = Math.floor(w / Q), b = w - a * Q;
  b = glslMod(exact(b + exact(a * exact(a + 2))), Q, skew);
  a = glslMod(exact(a + exact(b * exact(b + 9))), P, skew);
  return a * Q + b;
}

describe('hash', () => {
  it('is the same as its float32 (GLSL) steps, every step exact, even with a skewed quotient', () => {
    const edge = [0, 1, -1, P, -P, Q, -Q, P * Q, -P * Q, 2 ** 22, -(2 ** 22), 2 ** 23 - 1, -(2 ** 23)];
    const xs = [...edge];
    for (let n = 0; n < 300; n++) xs.push(Math.round((Math.sin(n * 12.9898) * 0.5) * 2 ** 24));
    for (const seed of [0, 1, 4092, MAX_SEED]) {
      const k = hashKey(seed, seed & 1);
      for (const x of xs) for (const y of edge.concat(xs.slice(0, 40))) {
        const w = hash(x, y, k);
        for (const skew of [0, 4, -4]) {
          expect(glslHash(x, y, k.a, k.b, skew)).toBe(w);
          expect(glslNext(w, skew)).toBe(hashNext(w));
        }
      }
    }
    // The round constants were picked to use the headroom below 2^24 without crossing it.
    const worst = (P - 1) * (P - 1 + 5) + 2 * (Q - 1) + Q;
    expect(worst).toBeLessThan(LIMIT);
    expect(largest).toBeLessThan(LIMIT);
  });

  it('reaches the worst-case sums exactly at the lane extremes', () => {
    for (let a = P - 8; a < P; a++) for (let b = Q - 8; b < Q; b++) {
      expect(glslNext(a * Q + b, 4)).toBe(hashNext(a * Q + b));
    }
  });

  it('computes quotients exactly for every word and digit modulus', () => {
    for (const m of [2, 3, 4, 5, 6, 7, 62, 63, 64, 4091]) {
      for (let t = 0; t < P * Q; t += t < 20000 || t > P * Q - 20000 ? 1 : 997) {
        if (quotient(t, m) !== Math.floor(t / m)) expect.fail(`quotient(${t}, ${m})`);
      }
    }
  });

  it('has no period shorter than 2^20 cells along either axis', () => {
    const key = hashKey(3, 0);
    const L = 12;
    const row = Array.from({ length: L }, (_, x) => hash(x, 5, key));
    const col = Array.from({ length: L }, (_, y) => hash(5, y, key));
    // Blocks are 2 cells wide: every shift d < 2^19 blocks, both axes.
    for (let d = 1; d < 2 ** 19; d++) {
      let sameRow = true, sameCol = true;
      for (let x = 0; x < L && (sameRow || sameCol); x++) {
        if (sameRow && hash(x + d, 5, key) !== row[x]) sameRow = false;
        if (sameCol && hash(5, x + d, key) !== col[x]) sameCol = false;
      }
      if (sameRow || sameCol) expect.fail(`period ${d}`);
    }
  });

  it('gives unit floats in [0, 1) exact in float32', () => {
    for (const w of [0, 1, P * Q - 1, 123456, 9999999]) {
      const u = unitFloat(w);
      expect(u).toBeGreaterThanOrEqual(0);
      expect(u).toBeLessThan(1);
      expect(f(u)).toBe(u);
    }
  });

  it('keeps seeds and domains apart', () => {
    const keys = new Set<string>();
    for (let s = 0; s <= MAX_SEED; s += 4099) for (const d of [0, 1, 2, 3, 4]) {
      const k = hashKey(s, d);
      keys.add(`${k.a},${k.b}`);
    }
    expect(keys.size).toBe(5 * (Math.floor(MAX_SEED / 4099) + 1));
  });
});

describe('hash quality (chi-square, 1024 x 1024 cells)', () => {
  const N = 1024;
  const OFFSETS: [number, number][] = [[0, 0], [-4093 * 6, 4091 * 4], [2 ** 23 - N, -(2 ** 23)], [123456, -654322]];
  for (const colors of [4, 7]) {
    it(`edge colours and neighbour pairs are uniform, ${colors} colours`, () => {
      for (const [i0, j0] of OFFSETS) {
        const win = solveWindow(params(11, colors, Infinity), i0, j0, N, N);
        const single = new Array(colors).fill(0);
        const right = new Array(colors * colors).fill(0);
        const up = new Array(colors * colors).fill(0);
        const vright = new Array(colors * colors).fill(0);
        // Free edges: H on even rows, V on even columns (hash digits, before the solver).
        for (let y = 0; y < N; y += 2) for (let x = 0; x < N - 1; x++) {
          const c = win.H[y * N + x]!;
          single[c]++;
          right[c * colors + win.H[y * N + x + 1]!]++;
          if (y + 2 <= N) up[c * colors + win.H[(y + 2) * N + x]!]++;
        }
        for (let y = 0; y < N - 1; y++) for (let x = 0; x < N; x += 2) {
          vright[win.V[y * (N + 1) + x]! * colors + win.V[y * (N + 1) + x + 2]!]++;
        }
        const total = single.reduce((a, b) => a + b, 0);
        expect(chiSquareZ(single, single.map(() => total / colors))).toBeLessThan(4.5);
        for (const pairs of [right, up, vright]) {
          const n = pairs.reduce((a, b) => a + b, 0);
          expect(chiSquareZ(pairs, pairs.map(() => n / colors ** 2))).toBeLessThan(4.5);
        }
      }
    });
  }

  for (const maxLine of [Infinity, 2, 5]) {
    it(`orientations: half vertical, and the same neighbour statistics at every offset, maxLine ${maxLine}`, () => {
      const table: number[][] = [];
      for (const [i0, j0] of OFFSETS) {
        const win = solveWindow(params(5, 4, maxLine), i0, j0, N, N);
        let vertical = 0;
        const pairs = new Array(8).fill(0);
        for (let y = 0; y < N - 1; y++) for (let x = 0; x < N - 1; x++) {
          const o = win.o[y * N + x]!;
          vertical += o;
          pairs[2 * o + win.o[y * N + x + 1]!]++;
          pairs[4 + 2 * o + win.o[(y + 1) * N + x]!]++;
        }
        const n = (N - 1) * (N - 1);
        expect(chiSquareZ([vertical, n - vertical], [n / 2, n / 2])).toBeLessThan(4.5);
        table.push(pairs);
      }
      expect(homogeneityZ(table)).toBeLessThan(4.5);
    });
  }
});
