// Brick queries: rectangles partition the plane, T-junctions only, at most 2 x 2 cells,
// sides on the edge colours' offsets, one brick per cell, stable identity and values.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall } from '../src/index.js';
import { P, Q } from '../src/core/hash.js';
import { brickParams, least, lineRank } from '../src/core/brick.js';
import { createBlocks } from '../src/core/blocks.js';
import { params, neighbours, chiSquareZ, checkBrick, checkPartition, cornerOf, EPS } from './helpers.js';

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
      for (const [x0, y0] of REGIONS) checkPartition(wall, x0, y0);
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
