// Containment: brickAt(x, y) returns a brick with x0 <= x < x1 and y0 <= y < y1 for
// every finite point of its domain, on mortar lines and one ulp either side of them
// included (docs/ALGORITHM.md, "Which side of a line a point lies on").
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall, colourOffset, COORD_LIMIT, type Wall } from '../src/index.js';
import { neighbours } from './helpers.js';

/** Points of xs x ys outside the brick brickAt gives them, with the first one described. */
function outside(wall: Wall, xs: readonly number[], ys: readonly number[]): { count: number; total: number; first: string } {
  let count = 0, first = '';
  for (const y of ys) {
    for (const x of xs) {
      const b = wall.brickAt(x, y);
      if (!(b.x0 <= x && x < b.x1 && b.y0 <= y && y < b.y1)) {
        if (!count) first = `(${x}, ${y}) in [${b.x0}, ${b.x1}) x [${b.y0}, ${b.y1})`;
        count++;
      }
    }
  }
  return { count, total: xs.length * ys.length, first };
}

/** k / d for k in [lo, hi): a decimal grid of step 1/d, as a user would write its points. */
const grid = (lo: number, hi: number, d: number) => Array.from({ length: hi - lo }, (_, k) => (lo + k) / d);

/**
 * Around cells [c0, c0 + n): every line position a user might compute for each colour
 * (the core's i + offset, and the correctly rounded (i*(colors+1) + c+1)/(colors+1)),
 * each with its two neighbouring doubles.
 */
function linePositions(c0: number, n: number, colors: number): number[] {
  const out: number[] = [];
  for (let i = c0; i < c0 + n; i++) {
    for (let c = 0; c < colors; c++) {
      for (const p of [i + colourOffset(c, colors), (i * (colors + 1) + c + 1) / (colors + 1)]) out.push(p, ...neighbours(p));
    }
    out.push(i, ...neighbours(i));
  }
  return out.filter((p) => Math.abs(p) < COORD_LIMIT);
}

const WALLS = [
  { seed: 7, colors: 4, maxLine: 2 },
  { seed: 1, colors: 3, maxLine: Infinity },
  { seed: 99, colors: 5, maxLine: 3 },
  { seed: 2 ** 20, colors: 9, maxLine: 10 },
  { seed: 12, colors: 64, maxLine: 1 },
];
const ORIGINS = [0, -1000, 2 ** 22 + 3, -(2 ** 23) + 30];

describe('every brick contains its point', () => {
  it('the issue example: brickAt(1.2, 0.5) of seed 7', () => {
    const b = createWall({ seed: 7 }).brickAt(1.2, 0.5);
    expect(b.x0 <= 1.2 && 1.2 < b.x1).toBe(true);
  });

  for (const opts of WALLS) {
    it(`decimal grids of steps 1/3, 1/5, 1/10, 1/20, 1/4: ${JSON.stringify(opts)}`, () => {
      const wall = createWall(opts);
      for (const o of ORIGINS) {
        for (const d of [3, 5, 10, 20, 4]) {
          const xs = grid(-60, 60, d).map((v) => v + o), ys = grid(-60, 60, d).map((v) => v - o);
          const r = outside(wall, xs, ys);
          expect(r.first, `step 1/${d} at ${o}`).toBe('');
        }
      }
    });

    it(`on every line's position and its two float neighbours: ${JSON.stringify(opts)}`, () => {
      const wall = createWall(opts);
      const n = opts.colors > 10 ? 2 : 4;
      for (const o of ORIGINS) {
        const lx = linePositions(o, n, opts.colors), ly = linePositions(-o - n, n, opts.colors);
        const mid = grid(0, 8 * n, 8).map((v) => v + 1 / 16);
        for (const [xs, ys] of [[lx, mid.map((v) => v - o - n)], [mid.map((v) => v + o), ly], [lx, ly]] as const) {
          const r = outside(wall, xs, ys);
          expect(r.first, `near origin ${o}`).toBe('');
        }
      }
    });
  }

  it('at the brick sides the wall reports, and one ulp inside and outside them (property test)', () => {
    const wall = createWall({ seed: 5, colors: 6, maxLine: 4 });
    const coord = fc.double({ min: -COORD_LIMIT + 2, max: COORD_LIMIT - 2, noNaN: true });
    fc.assert(
      fc.property(coord, coord, (x, y) => {
        const b = wall.brickAt(x, y);
        const xs = [b.x0, ...neighbours(b.x0), b.x1, ...neighbours(b.x1), x];
        const ys = [b.y0, ...neighbours(b.y0), b.y1, ...neighbours(b.y1), y];
        expect(outside(wall, xs, ys).first).toBe('');
        // The half-open rule: a side belongs to the brick on its right or above it.
        expect(wall.brickAt(b.x0, y).id).toBe(b.id);
        expect(wall.brickAt(x, b.y0).id).toBe(b.id);
        expect(wall.brickAt(b.x1, y).id).not.toBe(b.id);
        expect(wall.brickAt(x, b.y1).id).not.toBe(b.id);
      }),
      { numRuns: 3000, seed: 11 },
    );
  });
});

describe('brick(i, j) takes every cell brickAt can name', () => {
  for (const opts of WALLS) {
    it(`near both ends of the domain: ${JSON.stringify(opts)}`, () => {
      const wall = createWall(opts);
      const edge = [-COORD_LIMIT, ...neighbours(-COORD_LIMIT), COORD_LIMIT, ...neighbours(COORD_LIMIT)].filter((v) => Math.abs(v) < COORD_LIMIT);
      const near = [...grid(-40, 40, 16).map((v) => v - COORD_LIMIT + 3), ...grid(-40, 40, 16).map((v) => v + COORD_LIMIT - 3)].filter((v) => Math.abs(v) < COORD_LIMIT);
      const pts = [...edge, ...near];
      const cells = new Set<string>();
      for (const x of pts) {
        for (const y of pts) {
          const b = wall.brickAt(x, y);
          const named = wall.brick(b.i, b.j);
          cells.add(`${b.i},${b.j}`);
          expect([named.id, named.x0, named.y0, named.x1, named.y1, named.random]).toEqual([b.id, b.x0, b.y0, b.x1, b.y1, b.random]);
        }
      }
      // Bricks whose corner lies in cell -2^23 - 1 are among them.
      expect([...cells].some((c) => c.startsWith(`${-COORD_LIMIT - 1},`))).toBe(true);
    });
  }

  it('names the value passed and its range when a cell is outside', () => {
    const wall = createWall();
    expect(() => wall.brick(2 ** 23, 0)).toThrow(new RangeError('i must be an integer in [-8388609, 8388607], got 8388608'));
    expect(() => wall.brick(0, -(2 ** 23) - 2)).toThrow(new RangeError('j must be an integer in [-8388609, 8388607], got -8388610'));
    expect(() => wall.brick(-(2 ** 23) - 1, 2 ** 23 - 1)).not.toThrow();
  });
});
