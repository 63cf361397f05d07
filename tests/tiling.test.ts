// The tiling over large windows: valid tiles, consistent shared edges, bounded runs
// (paper §4.3), random access.
import { describe, expect, it } from 'vitest';
import { createWall } from '../src/index.js';
import { params, solveWindow, runs } from './helpers.js';

const SIZE = 512;
// Window origins (even): the origin, negative, near +2^23 and -2^23, a lattice multiple.
const ORIGINS: [number, number][] = [
  [0, 0],
  [-3000, -77 * 2],
  [2 ** 23 - SIZE, 2 ** 23 - SIZE - 2],
  [-(2 ** 23), -(2 ** 23) + 1000],
  [2 * 4093 * 4091 - 256, -2 * 4091],
];
const SEEDS = [0, 7, 2 ** 20];
const LINES = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, Infinity];

describe('tiling windows', () => {
  let k = 0;
  for (const colors of [3, 4, 7, 64]) {
    for (const maxLine of LINES) {
      const [i0, j0] = ORIGINS[k % ORIGINS.length]!;
      const seed = SEEDS[k % SEEDS.length]!;
      k++;
      it(`colors ${colors}, maxLine ${maxLine}, seed ${seed}, window at (${i0}, ${j0})`, () => {
        const win = solveWindow(params(seed, colors, maxLine), i0, j0, SIZE, SIZE);
        expect(win.mismatches).toBe(0);
        expect(win.o.indexOf(-1), 'an invalid tile').toBe(-1);
        for (const c of win.H) if (c < 0 || c >= colors) expect.fail(`colour ${c}`);
        const r = runs(win);
        // With many colours opposite outer edges rarely match, so most blocks are case
        // 0000, whose only solutions are checkerboards: runs stay short by themselves
        // (64 colours: (63/64)^4 = 94 % of blocks). Long runs then need a larger window.
        const longest = colors === 64 ? 5 : 10;
        if (maxLine === Infinity) {
          expect(r.max).toBeGreaterThan(colors === 64 ? longest : 12);
        } else {
          expect(r.max).toBeLessThanOrEqual(maxLine);
          if (maxLine <= longest) {
            const all = [...r.rows[0]!, ...r.rows[1]!, ...r.cols[0]!, ...r.cols[1]!];
            expect(all).toContain(maxLine);
          }
        }
      });
    }
  }
});

describe('random access', () => {
  it('gives each cell the same tile whatever the window or the order', () => {
    for (const maxLine of [2, 3, 6, Infinity]) {
      const wall = createWall({ seed: 99, colors: 5, maxLine });
      const win = solveWindow(params(99, 5, maxLine), -64, 100, 128, 64);
      const cells: [number, number][] = [];
      for (let n = 0; n < 3000; n++) cells.push([Math.floor((n * 7919) % 128), Math.floor((n * 104729) % 64)]);
      for (const [x, y] of cells.reverse()) {
        const t = wall.tile(-64 + x, 100 + y);
        expect(t.bottom).toBe(win.H[y * 128 + x]);
        expect(t.top).toBe(win.H[(y + 1) * 128 + x]);
        expect(t.left).toBe(win.V[y * 129 + x]);
        expect(t.right).toBe(win.V[y * 129 + x + 1]);
        expect(t.orientation).toBe(win.o[y * 128 + x] ? 'vertical' : 'horizontal');
        expect(wall.h(-64 + x, 100 + y)).toBe(t.bottom);
        expect(wall.v(-64 + x, 100 + y)).toBe(t.left);
      }
      // Windows that overlap agree where they overlap, at odd offsets too.
      const other = solveWindow(params(99, 5, maxLine), -30, 90, 64, 64);
      for (let y = 10; y < 64; y++) for (let x = 0; x < 64; x++) {
        expect(other.o[y * 64 + x]).toBe(win.o[(y - 10) * 128 + x + 34]);
      }
    }
  });

  it('depends on the seed', () => {
    const a = solveWindow(params(1, 4, 2), 0, 0, 64, 64), b = solveWindow(params(2, 4, 2), 0, 0, 64, 64);
    let same = 0;
    for (let k = 0; k < a.H.length; k++) if (a.H[k] === b.H[k]) same++;
    expect(same / a.H.length).toBeLessThan(0.35);
  });
});
