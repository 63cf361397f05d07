// The paper's baselines (src/baselines, docs/BASELINES.md): the dappled tiling of [7],
// the sequential tiling of [2], Appendix A (NP / NPD), and the tileable wall (the
// procedural construction closed onto a torus, torus.ts).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createTileableWall, PERIOD_MAX } from '../src/index.js';
import { wallOfGrid } from '../src/tileable/wall.js';
import { torusBlocks } from '../src/tileable/torus.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../src/core/slots.js';
import { countViolations, dapple } from '../src/baselines/dappled.js';
import { sequentialTiling, randomBorder } from '../src/baselines/sequential.js';
import { colourLine, nonProcedural, randomOrientations } from '../src/baselines/appendixA.js';
import { H, V, lineRuns, orientations } from '../src/tileable/grid.js';
import { createRandom } from '../src/tileable/random.js';
import { checkPartition } from './helpers.js';

describe('the dappled tiling of [7]', () => {
  it('leaves no run over the limits, plain, for every limit >= 2 (property test)', () => {
    fc.assert(fc.property(fc.integer({ min: 2, max: 40 }), fc.integer({ min: 2, max: 40 }), fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 }), fc.integer(), (w, h, lh, lv, seed) => {
      const d = dapple(randomOrientations(w, h, createRandom(seed)), w, h, { horizontal: lh, vertical: lv }, false);
      expect(d.violations).toBe(0);
      const r = lineRuns(d.grid, w, h, false);
      expect(Math.max(0, ...r.horizontal)).toBeLessThanOrEqual(lh);
      expect(Math.max(0, ...r.vertical)).toBeLessThanOrEqual(lv);
    }), { numRuns: 400 });
  });

  it('counts its violations as the runs say, plain and cyclic, and fails where docs/BASELINES.md says', () => {
    const rate = (limit: number, cyclic: boolean) => {
      let bad = 0;
      for (let s = 0; s < 100; s++) {
        const d = dapple(randomOrientations(40, 40, createRandom(s)), 40, 40, { horizontal: limit, vertical: limit }, cyclic);
        const r = lineRuns(d.grid, 40, 40, cyclic);
        const over = r.horizontal.some((n) => n > limit) || r.vertical.some((n) => n > limit);
        expect(d.violations > 0).toBe(over);
        bad += +over;
      }
      return bad;
    };
    expect(rate(1, false)).toBeGreaterThan(50); // limit 1 is beyond it
    expect(rate(2, false)).toBe(0);
    expect(rate(2, true)).toBeGreaterThan(5); // the torus with limit 2 fails often
    expect(rate(6, true)).toBe(0);
    expect(countViolations([0, 0, 0, 1], 4, 1, { horizontal: 3, vertical: 9 }, false)).toBe(0);
    expect(countViolations([0, 0, 1, 0], 4, 1, { horizontal: 2, vertical: 9 }, true)).toBe(1);
  });
});

describe('the sequential tiling of [2]', () => {
  it('tiles any border with valid tiles, periodic or not, for 3 to 10 colours', () => {
    for (const colors of [3, 4, 5, 10]) for (const [w, h] of [[2, 2], [3, 2], [2, 5], [7, 9], [40, 30]]) for (const periodic of [false, true]) for (let s = 0; s < 20; s++) {
      const r = createRandom(s * 31 + colors);
      const border = randomBorder(w!, h!, colors, periodic, r);
      const g = sequentialTiling(w!, h!, colors, border, r);
      expect(orientations(g).every((o) => o >= 0)).toBe(true);
      for (let i = 0; i < w!; i++) expect([H(g, i, 0), H(g, i, h!)]).toEqual([border.bottom[i], border.top[i]]);
      for (let j = 0; j < h!; j++) expect([V(g, 0, j), V(g, w!, j)]).toEqual([border.left[j], border.right[j]]);
    }
  });

  it('draws long lines along its right side, longer with more colours (Fig. 11, 12)', () => {
    const side = (colors: number) => {
      let last = 0, inner = 0;
      for (let s = 0; s < 20; s++) {
        const r = createRandom(s);
        const o = orientations(sequentialTiling(64, 64, colors, randomBorder(64, 64, colors, false, r), r));
        const col = (i: number) => Math.max(...lineRuns(Array.from({ length: 64 }, (_, j) => o[j * 64 + i]!), 1, 64, false).vertical, 0);
        last = Math.max(last, col(63));
        for (let i = 0; i < 63; i++) inner = Math.max(inner, col(i));
      }
      return { last, inner };
    };
    const three = side(3), ten = side(10);
    expect(ten.last).toBeGreaterThan(ten.inner * 1.5);
    expect(ten.last).toBeGreaterThan(three.last);
  });
});

describe('every periodic baseline, read by the core\'s brick code', () => {
  it('the periodic sequential tiling and NP give valid, periodic bricks that partition the plane with T-junctions only', () => {
    for (const [name, grid] of [
      ['sequential, periodic', (() => { const r = createRandom(8); return sequentialTiling(20, 14, 5, randomBorder(20, 14, 5, true, r), r); })()],
      ['NP', nonProcedural(20, 14, 5, Infinity, 8)],
      ['NPD, n = 3', nonProcedural(20, 14, 5, 3, 8)],
    ] as const) {
      const wall = wallOfGrid(grid, 8, Infinity);
      for (const [x0, y0] of [[0, 0], [-7.5, 13.25]]) checkPartition(wall, x0!, y0!);
      for (let i = 0; i < 20; i++) for (let j = 0; j < 14; j++) expect(wall.tile(i, j), name).toEqual(wall.tile(i - 20, j + 14));
    }
  });
});

describe('Appendix A', () => {
  it('Algorithm 1 closes every periodic line with 0 or >= 2 changing tiles onto its border colour (exhaustive to 10 tiles)', () => {
    const r = createRandom(1);
    for (let len = 1; len <= 10; len++) for (let mask = 0; mask < 1 << len; mask++) {
      const changes = (k: number) => ((mask >> k) & 1) === 1;
      const count = [...Array(len).keys()].filter(changes).length;
      if (count === 1) {
        expect(() => colourLine(len, changes, 0, 3, r)).toThrow('one changing tile');
        continue;
      }
      for (const c of [0, 2]) {
        const line = colourLine(len, changes, c, 3, r);
        expect(line[0]).toBe(c);
        expect(line[len]).toBe(c);
        for (let k = 0; k < len; k++) expect(line[k + 1] !== line[k]).toBe(changes(k));
      }
    }
  });

  it('NP and NPD are periodic and valid; NPD keeps every line, across the wrap, at most n', () => {
    for (const n of [1, 2, 3, 4, 5, 8, Infinity]) for (const [w, h] of [[4, 4], [8, 6], [16, 16], [64, 40]]) for (let s = 0; s < 10; s++) {
      if (n !== Infinity && (w! < n + 2 || h! < n + 2)) continue;
      const g = nonProcedural(w!, h!, 4, n, s);
      const o = orientations(g);
      expect(o.every((x) => x >= 0)).toBe(true);
      for (let i = 0; i < w!; i++) expect(H(g, i, 0)).toBe(H(g, i, h!));
      for (let j = 0; j < h!; j++) expect(V(g, 0, j)).toBe(V(g, w!, j));
      if (n !== Infinity) expect(lineRuns(o, w!, h!, true).longest).toBeLessThanOrEqual(n);
    }
  });
});

describe('createTileableWall', () => {
  const cases = [
    { width: 16, height: 16, seed: 3, colors: 4, maxLine: 2 },
    { width: 10, height: 24, seed: 9, colors: 7, maxLine: 5 },
    { width: 8, height: 8, seed: 1, colors: 3, maxLine: 1 },
    { width: 12, height: 6, seed: 0, colors: 5, maxLine: Infinity },
  ];
  for (const o of cases) {
    it(`repeats every width x height cells with valid tiles, no line over maxLine across the wrap, and bricks that partition the plane: ${JSON.stringify(o)}`, () => {
      const wall = createTileableWall(o);
      const cells = Array.from({ length: o.width * o.height }, (_, k) => wall.tile(k % o.width, Math.floor(k / o.width)));
      for (const [di, dj] of [[o.width, 0], [0, o.height], [-3 * o.width, 5 * o.height], [2 ** 22 - (2 ** 22 % o.width), 0]]) {
        for (let k = 0; k < cells.length; k += 3) {
          const i = k % o.width, j = Math.floor(k / o.width);
          expect(wall.tile(i + di!, j + dj!)).toEqual(cells[k]);
        }
      }
      for (const t of cells) expect((t.bottom === t.top) !== (t.left === t.right)).toBe(true);
      const runs = lineRuns(cells.map((t) => (t.orientation === 'vertical' ? 1 : 0)), o.width, o.height, true);
      if (o.maxLine !== Infinity) expect(runs.longest).toBeLessThanOrEqual(o.maxLine);
      for (const [x0, y0] of [[0, 0], [o.width - 12.5, -7.25], [-(2 ** 23) + 3, 2 ** 23 - 40]]) checkPartition(wall, x0!, y0!);
      // A brick and its copy one period away: the same rectangle, shifted, and the same value.
      for (const [x, y] of [[0.3, 0.7], [o.width - 0.1, o.height - 0.05], [5.5, 2.25]]) {
        const a = wall.brickAt(x!, y!), b = wall.brickAt(x! + o.width, y! - 2 * o.height);
        // (Its sides are cell + offset in doubles: equal to rounding.)
        [b.x0 - o.width - a.x0, b.y0 + 2 * o.height - a.y0, b.x1 - o.width - a.x1, b.y1 + 2 * o.height - a.y1].forEach((d) => expect(Math.abs(d)).toBeLessThan(1e-12));
        expect([b.i - o.width, b.j + 2 * o.height, b.random]).toEqual([a.i, a.j, a.random]);
        expect(b.id).not.toBe(a.id);
      }
      const region = wall.bricksIn(-3, -3, o.width + 3, o.height + 3);
      expect(region.length).toBeGreaterThan(0);
      for (const b of region) expect(wall.brick(b.i, b.j)).toEqual(b);
    });
  }

  it('is the same wall for the same options, another for another seed', () => {
    const a = createTileableWall({ width: 16, height: 16, seed: 4 }), b = createTileableWall({ width: 16, height: 16, seed: 4 }), c = createTileableWall({ width: 16, height: 16, seed: 5 });
    expect([...a.blocks]).toEqual([...b.blocks]);
    expect([...a.blocks]).not.toEqual([...c.blocks]);
  });

  it('builds every even size for every maxLine: valid tiles, no line over maxLine across the wrap, none around it (torus.ts)', () => {
    // Odd block counts (6, 10, 14, 22, 30, 50: the diagonals cannot close) and periods shorter than maxLine included.
    const sizes = [[4, 4], [6, 4], [4, 6], [6, 10], [14, 22], [16, 16], [30, 8], [64, 50], [4, 200], [200, 4], [98, 102]];
    for (const n of [1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 4095, Infinity]) for (const [w, h] of sizes) for (const seed of [0, 1, 2]) {
      const blocks = torusBlocks(w!, h!, seed, 3 + (seed % 3), n);
      const o = blockOrientations(blocks, w!, h!);
      expect(o.includes(-1), `invalid tile, n ${n}, ${w} x ${h}`).toBe(false);
      const runs = lineRuns(o, w!, h!, true);
      // No row all horizontal and no column all vertical: such a line never ends on the plane.
      expect(runs.horizontal.includes(w!) || runs.vertical.includes(h!), `a line around the torus, n ${n}, ${w} x ${h}`).toBe(false);
      expect(runs.longest, `n ${n}, ${w} x ${h}, seed ${seed}`).toBeLessThanOrEqual(n);
    }
  });

  it('the dapping still decreases the run lengths with a kink at n, as on the plane (Fig. 22)', () => {
    const o = blockOrientations(torusBlocks(256, 256, 7, 4, 4), 256, 256);
    const counts = [0, 0, 0, 0, 0];
    for (const r of lineRuns(o, 256, 256, true).vertical) counts[r]!++;
    expect(counts[1]! > counts[2]! && counts[2]! > counts[3]! && counts[3]! > counts[4]!).toBe(true);
    expect(counts[4]! / counts[3]!).toBeGreaterThan(counts[3]! / counts[2]!);
  });

  it('builds 2048^2 and 4096^2 periods with maxLine 2 and 3 (npm run bench times them), valid across the wrap', () => {
    for (const side of [2048, 4096]) for (const maxLine of [2, 3]) {
      const t0 = performance.now();
      const wall = createTileableWall({ width: side, height: side, maxLine, seed: 11 });
      console.log(`createTileableWall ${side} x ${side}, maxLine ${maxLine}: ${(performance.now() - t0).toFixed(0)} ms`);
      const o = blockOrientations(wall.blocks, side, side);
      expect(o.includes(-1)).toBe(false);
      expect(lineRuns(o, side, side, true).longest).toBeLessThanOrEqual(maxLine);
      checkPartition(wall, side - 6.5, side - 5.5);
    }
  });

  it('refuses sizes it cannot honour, and bad options, with a RangeError saying why', () => {
    expect(() => createTileableWall({ width: 15, height: 16 })).toThrow('width must be an even integer in [4, 4096] (even: the wall is read in 2 x 2 blocks), got 15');
    expect(() => createTileableWall({ width: 16, height: 2, maxLine: 5 })).toThrow('height must be an even integer in [4, 4096]');
    expect(() => createTileableWall({ width: PERIOD_MAX + 2, height: 16 })).toThrow('width must be an even integer in [4, 4096]');
    // Every maxLine takes the same range: 4 x 4 at maxLine 4095 and 2^20 included.
    for (const maxLine of [4095, 4096, 2 ** 20]) expect(createTileableWall({ width: 4, height: 4, maxLine }).width).toBe(4);
    expect(() => createTileableWall({ height: 16 } as never)).toThrow('got undefined');
    expect(() => createTileableWall({ width: 16, height: 16, colors: 2 })).toThrow('colors must be an integer in [3, 64], got 2');
    expect(() => createTileableWall({ width: 16, height: 16, size: 3 } as never)).toThrow('unknown option "size"');
    expect(() => createTileableWall(null as never)).toThrow(TypeError);
    const w = createTileableWall({ width: 8, height: 8 });
    expect(() => w.brickAt(2 ** 23, 0)).toThrow(RangeError);
    expect(() => w.tile(0.5, 0)).toThrow(RangeError);
  });
});

/** The orientation of every cell of a period's blocks (1 vertical, 0 horizontal, -1 no tile of the set), row by row. */
function blockOrientations(blocks: Int8Array, width: number, height: number): Int8Array {
  const o = new Int8Array(width * height);
  for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) {
    const b = ((j >> 1) * (width / 2) + (i >> 1)) * BLOCK_SLOTS, c = i & 1, r = j & 1;
    const vertical = blocks[b + hSlot(c, r)] === blocks[b + hSlot(c, r + 1)], horizontal = blocks[b + vSlot(c, r)] === blocks[b + vSlot(c + 1, r)];
    o[j * width + i] = vertical === horizontal ? -1 : vertical ? 1 : 0;
  }
  return o;
}
