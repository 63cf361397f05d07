// bricksIn, forEachBrickIn and brickArraysIn: every brick that meets a rectangle, once
// each, in one order, equal to the bricks the point queries find; brick(i, j) from the
// solved blocks equals brickAt at its corner.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createTileableWall, createWall, COORD_LIMIT, type Brick, type Wall } from '../src/index.js';

const key = (b: Brick) => [b.id, b.x0, b.y0, b.x1, b.y1, b.random, b.i, b.j].join(',');

/** The three output forms of a region's bricks, each as keys in its own order. */
function forms(wall: Wall, x0: number, y0: number, x1: number, y1: number): { objects: string[]; visited: string[]; arrays: string[] } {
  const objects = wall.bricksIn(x0, y0, x1, y1).map(key);
  const visited: string[] = [];
  let record: Brick | undefined;
  const n = wall.forEachBrickIn(x0, y0, x1, y1, (b) => {
    // One reused record, filled afresh for each brick.
    record ??= b;
    expect(b).toBe(record);
    expect([b.u, b.v, b.distance]).toEqual([0, 0, 0]);
    visited.push(key(b));
  });
  expect(n).toBe(visited.length);
  const a = wall.brickArraysIn(x0, y0, x1, y1);
  for (const c of [a.x0, a.y0, a.x1, a.y1, a.i, a.j, a.random]) expect(c.length).toBe(a.count);
  const arrays = Array.from({ length: a.count }, (_, k) => {
    const i = a.i[k]!, j = a.j[k]!;
    return [(i + 2 ** 24) * 2 ** 25 + (j + 2 ** 24), a.x0[k], a.y0[k], a.x1[k], a.y1[k], a.random[k], i, j].join(',');
  });
  return { objects, visited, arrays };
}

describe('bricksIn', () => {
  const walls = [createWall({ seed: 3, colors: 4, maxLine: 2 }), createWall({ seed: 40, colors: 7, maxLine: 5 }), createWall({ seed: 9, colors: 64, maxLine: Infinity })];

  it('gives exactly the bricks that meet the rectangle, once each (property test against brick(i, j) and brickAt)', () => {
    const corner = fc.double({ min: -COORD_LIMIT + 20, max: COORD_LIMIT - 40, noNaN: true });
    const size = fc.double({ min: 0, max: 12, noNaN: true });
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 }), corner, corner, size, size, (w, x0, y0, dx, dy) => {
        const wall = walls[w]!;
        const x1 = x0 + dx, y1 = y0 + dy;
        const got = wall.bricksIn(x0, y0, x1, y1);
        const ids = got.map((b) => b.id);
        const f = forms(wall, x0, y0, x1, y1);
        expect(f.visited).toEqual(f.objects);
        expect(f.arrays).toEqual(f.objects);
        expect(new Set(ids).size).toBe(ids.length);
        // Brute force: every brick named by a cell around the rectangle, kept when it overlaps.
        const want: string[] = [];
        for (let j = Math.floor(y0) - 3; j <= Math.ceil(y1) + 2; j++) for (let i = Math.floor(x0) - 3; i <= Math.ceil(x1) + 2; i++) {
          const b = wall.brick(i, j);
          if (x0 < x1 && y0 < y1 && b.x0 < x1 && x0 < b.x1 && b.y0 < y1 && y0 < b.y1) want.push(key(b));
        }
        expect(got.map(key).sort()).toEqual(want.sort());
        // Every point of the rectangle lies in one of them.
        const found = new Set(ids);
        for (let a = 0; a < 5; a++) for (let c = 0; c < 5; c++) {
          const x = x0 + (dx * a) / 5, y = y0 + (dy * c) / 5;
          if (x0 < x1 && y0 < y1) expect(found.has(wall.brickAt(x, y).id)).toBe(true);
        }
      }),
      { numRuns: 300, seed: 5 },
    );
  });

  it('gives the same bricks in every form over large regions and on tileable walls, bottom row first, as brick(i, j) does', () => {
    const tileable = createTileableWall({ width: 24, height: 16, seed: 3, maxLine: 3 });
    const regions: [Wall, number, number, number, number][] = [
      [walls[0]!, -150.5, -90.25, 149.75, 210],
      [walls[1]!, 2 ** 23 - 301, -(2 ** 23) + 0.5, 2 ** 23 - 1, -(2 ** 23) + 300.5],
      [walls[2]!, -3, 1e6, 97, 1e6 + 100],
      [tileable, -30.5, -20, 41, 33.5],
    ];
    for (const [wall, x0, y0, x1, y1] of regions) {
      const f = forms(wall, x0, y0, x1, y1);
      expect(f.visited).toEqual(f.objects);
      expect(f.arrays).toEqual(f.objects);
      const want: string[] = [];
      for (let j = Math.floor(y0) - 1; j <= Math.ceil(y1) - 1; j++) for (let i = Math.floor(x0) - 1; i <= Math.ceil(x1) - 1; i++) {
        const b = wall.brick(i, j);
        if (b.x0 < x1 && x0 < b.x1 && b.y0 < y1 && y0 < b.y1) want.push(key(b));
      }
      expect(f.objects).toEqual(want);
    }
    // A tileable wall's bricks repeat with its period, values included.
    const a = tileable.bricksIn(0, 0, 24, 16).filter((b) => b.i >= 0 && b.j >= 0);
    const b = tileable.bricksIn(48, -32, 72, -16).filter((b) => b.i >= 48 && b.j >= -32);
    // (Sides to 1e-9: i + offset rounds differently at i and i + 48.)
    const shape = (r: Brick, dx: number, dy: number) => [r.i - dx, r.j - dy, ...[r.x0 - dx, r.y0 - dy, r.x1 - dx, r.y1 - dy].map((v) => Math.round(v * 1e9)), r.random];
    expect(b.map((r) => shape(r, 48, -32))).toEqual(a.map((r) => shape(r, 0, 0)));
  });

  it('forEachBrickIn refuses a visit that is not a function, and every form refuses a bad region by its own name', () => {
    const wall = walls[0]!;
    expect(() => wall.forEachBrickIn(0, 0, 1, 1, 'f' as never)).toThrow(new TypeError('visit must be a function, got the string "f"'));
    expect(() => wall.forEachBrickIn(0, 0, -1, 1, () => {})).toThrow(new RangeError('forEachBrickIn needs x0 <= x1 and y0 <= y1, got [0, -1) x [0, 1)'));
    expect(() => wall.brickArraysIn(0, 0, 2000, 2000)).toThrow('brickArraysIn takes a region of at most 2^20 cells, got 4000000 (2000 x 2000): split it');
    expect(wall.forEachBrickIn(3, 3, 3, 9, () => {})).toBe(0);
    expect(wall.brickArraysIn(3, 3, 9, 3).count).toBe(0);
  });

  it("forEachBrickIn says so when a visit freezes the record it is lent; a visit's own error passes through", () => {
    const wall = walls[0]!;
    expect(() => wall.forEachBrickIn(0, 0, 8, 8, (b) => void Object.freeze(b))).toThrow(new TypeError('forEachBrickIn: visit froze the brick record it is lent, which is reused for the next brick: keep a copy instead ({ ...brick })'));
    const mine = new Error('mine');
    expect(() => wall.forEachBrickIn(0, 0, 8, 8, () => {
      throw mine;
    })).toThrow(mine);
    // A copy kept is the way: every brick, each its own.
    const kept: object[] = [];
    expect(wall.forEachBrickIn(0, 0, 8, 8, (b) => void kept.push(Object.freeze({ ...b })))).toBe(kept.length);
  });

  it('covers a region with its bricks: their areas add up to at least the region', () => {
    const wall = walls[1]!;
    const bricks = wall.bricksIn(-50.5, 20.25, 49.5, 120.25);
    let inside = 0;
    for (const b of bricks) inside += (Math.min(b.x1, 49.5) - Math.max(b.x0, -50.5)) * (Math.min(b.y1, 120.25) - Math.max(b.y0, 20.25));
    expect(inside).toBeCloseTo(100 * 100, 6);
    expect(bricks.length).toBeGreaterThan(9000);
  });

  it('is empty for an empty rectangle, and refuses bad corners and oversized regions by name', () => {
    const wall = walls[0]!;
    expect(wall.bricksIn(3.5, 2, 3.5, 8)).toEqual([]);
    expect(() => wall.bricksIn(0, 0, -1, 1)).toThrow(new RangeError('bricksIn needs x0 <= x1 and y0 <= y1, got [0, -1) x [0, 1)'));
    expect(() => wall.bricksIn(0, NaN, 1, 1)).toThrow(new RangeError('y0 must be a finite number in (-8388608, 8388608), got NaN'));
    expect(() => wall.bricksIn(0, 0, '1' as never, 1)).toThrow(/^x1 must be a finite number .*got the string "1"$/);
    expect(() => wall.bricksIn(0, 0, 2000, 2000)).toThrow('bricksIn takes a region of at most 2^20 cells, got 4000000 (2000 x 2000): split it');
  });

  it('takes a region of exactly 2^20 cells, refuses one more column, and answers [] for a zero-height strip however wide', () => {
    const wall = walls[0]!;
    // 1024 x 1024 cells from 0 (the documented limit), and shifted by half a cell: 1025 x 1024.
    expect(wall.bricksIn(0, 0, 1024, 1024).length).toBeGreaterThan(500_000);
    expect(() => wall.bricksIn(-0.5, 0, 1023.5, 1024)).toThrow('got 1049600 (1025 x 1024)');
    expect(wall.bricksIn(-1e6, 5.5, 1e6, 5.5)).toEqual([]);
    expect(wall.bricksIn(7, -1e6, 7, 1e6)).toEqual([]);
  });
});
