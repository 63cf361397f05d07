// Brick queries: rectangles partition the plane, T-junctions only, at most 2 x 2 cells,
// sides on the edge colours' offsets, one brick per cell, stable identity and values.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall, colourOffset, type Brick, type Wall } from '../src/index.js';
import { P, Q } from '../src/core/hash.js';
import { brickParams, least, lineRank } from '../src/core/brick.js';
import { createBlocks } from '../src/core/blocks.js';
import { params, neighbours, chiSquareZ } from './helpers.js';

const EPS = 1e-7;

/** The bottom-left brick corner held by cell (i, j): the up-stub of a horizontal tile, the right stub of a vertical one. */
function cornerOf(wall: Wall, i: number, j: number): [number, number] {
  const t = wall.tile(i, j);
  const off = (c: number) => colourOffset(c, wall.colors);
  return t.orientation === 'horizontal' ? [i + off(t.top), j + off(t.left)] : [i + off(t.bottom), j + off(t.right)];
}

function checkBrick(wall: Wall, b: Brick, x: number, y: number): void {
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

const WALLS = [
  { seed: 0, colors: 4, maxLine: 2 },
  { seed: 17, colors: 3, maxLine: Infinity },
  { seed: 1 << 20, colors: 7, maxLine: 5 },
  { seed: 5, colors: 64, maxLine: 1 },
];
const REGIONS: [number, number][] = [[0, 0], [-40.5, -1000], [2 ** 23 - 40, -(2 ** 23) + 3]];

describe('bricks on sampled regions', () => {
  for (const opts of WALLS) {
    it(`partition the plane with T-junctions only, one brick per cell: ${JSON.stringify(opts)}`, () => {
      const wall = createWall(opts);
      for (const [x0, y0] of REGIONS) {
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
    });
  }

  it('holds for arbitrary points (property test)', () => {
    const wall = createWall({ seed: 42, colors: 5, maxLine: 3 });
    const coord = fc.double({ min: -(2 ** 23) + 1, max: 2 ** 23 - 1, noNaN: true });
    fc.assert(
      fc.property(coord, coord, (x, y) => {
        const b = wall.brickAt(x, y);
        checkBrick(wall, b, x, y);
        // Same brick from its own centre, and from its corner cell.
        const c = wall.brickAt((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2);
        expect(c.id).toBe(b.id);
        expect(c.random).toBe(b.random);
      }),
      { numRuns: 2000 },
    );
  });

  it('gives bricks stable, unique identities and well-spread values', () => {
    const wall = createWall({ seed: 3 });
    const ids = new Set<number>();
    const buckets = new Array(10).fill(0);
    for (let i = -50; i < 50; i++) for (let j = -50; j < 50; j++) {
      const [cx, cy] = cornerOf(wall, i, j);
      const b = wall.brickAt(cx + EPS, cy + EPS);
      ids.add(b.id);
      buckets[Math.floor(b.random * 10)]++;
    }
    expect(ids.size).toBe(10000);
    for (const n of buckets) expect(Math.abs(n - 1000)).toBeLessThan(150);
    expect(createWall({ seed: 3 }).brickAt(0.5, 0.5)).toEqual(wall.brickAt(0.5, 0.5));
  });
});

describe('brick values', () => {
  it('do not repeat along either axis anywhere in the domain (the hash period is 4093 x 4091 blocks, twice the domain)', () => {
    const wall = createWall({ seed: 3 });
    const period = P * Q;
    let sameX = 0, sameY = 0;
    for (let k = 0; k < 6000; k++) {
      const c = -8388600 + k, r = (k * 7919) % 2000 - 1000;
      sameX += +(wall.brick(c, r).random === wall.brick(c + period, r).random);
      sameY += +(wall.brick(r, c).random === wall.brick(r, c + period).random);
    }
    // Two independent values in [0, 1) on a 2^24 grid agree with probability about 6e-8.
    expect([sameX, sameY]).toEqual([0, 0]);
  });

  it('are independent between the four bricks of a block (chi-square of neighbour pairs)', () => {
    const wall = createWall({ seed: 21, colors: 5, maxLine: 4 });
    const B = 8;
    const pairs = [[1, 0], [0, 1], [1, 1]].map(() => new Array(B * B).fill(0));
    for (let bx = -128; bx < 128; bx++) for (let by = -128; by < 128; by++) {
      const r = (di: number, dj: number) => Math.floor(wall.brick(2 * bx + di, 2 * by + dj).random * B);
      const r0 = r(0, 0);
      pairs[0]![r0 * B + r(1, 0)]++;
      pairs[1]![r0 * B + r(0, 1)]++;
      pairs[2]![r0 * B + r(1, 1)]++;
    }
    for (const counts of pairs) expect(chiSquareZ(counts, new Array(B * B).fill(65536 / (B * B)))).toBeLessThan(4.5);
  });
});

describe('query steps', () => {
  it('lineRank counts the lines i + offset at or before x, exactly, at and next to every line, for colors 3..64 and cells up to 2^23', () => {
    for (let nc = 3; nc <= 64; nc++) {
      const p = brickParams(createBlocks(params(0, nc, 2)), 0);
      for (const i of [0, 1, -1, 7, -4093, 2 ** 22 + 1, 2 ** 23 - 1, -(2 ** 23)]) {
        const lines = [...p.offsets].map((o) => i + o);
        const probes = [i, neighbours(i)[1], neighbours(i + 1)[0], i + 0.5, i + 1 / 3, i + 2 / 3];
        for (const l of lines) probes.push(l, ...neighbours(l), (i * (nc + 1) + 1) / (nc + 1));
        for (let k = 0; k < 50; k++) probes.push(i + Math.random());
        for (const x of probes) {
          if (Math.floor(x) !== i) continue;
          const expected = lines.filter((l) => l <= x).length;
          if (lineRank(p.ranks, i, x) !== expected) throw new Error(`lineRank(${i}, ${x}) at ${nc} colours`);
        }
      }
    }
    expect(lineRank(brickParams(createBlocks(params(0, 4, 2)), 0).ranks, 1, 1.2)).toBe(1);
  });

  it('least is Math.min on non-negative doubles (property test)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 2 ** 24, noNaN: true }), fc.double({ min: 0, max: 2 ** 24, noNaN: true }), (a, b) => {
        expect(least(a, b)).toBe(Math.min(a, b));
        expect(least(a, a)).toBe(a);
      }),
      { numRuns: 2000, seed: 7 },
    );
  });
});
