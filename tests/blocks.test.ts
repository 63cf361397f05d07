// A wall's table of solved blocks (src/core/blocks.ts) must not change any answer: a
// long-lived wall, whose entries are evicted and refilled, answers as fresh solves do;
// and it is small until a wall's queries need it larger.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall } from '../src/index.js';
import { createBlocks, edgeH, edgeV, maybeGrow, solved } from '../src/core/blocks.js';
import { brickAt, brickParams, emptyBrick } from '../src/core/brick.js';
import { hashCalls } from '../src/core/hash.js';
import { createRowSolver, solveBlock } from '../src/core/tiling.js';
import { BLOCK_SLOTS } from '../src/core/slots.js';
import { params } from './helpers.js';

describe('table of solved blocks', () => {
  it('hands back the colours of a fresh solve, through evictions (blocks 64 apart share an entry)', () => {
    for (const [seed, colors, maxLine] of [[3, 4, 2], [9, 7, Infinity], [12, 3, 5], [1, 64, 1]] as const) {
      const t = params(seed, colors, maxLine);
      const blocks = createBlocks(t);
      const fresh = new Int8Array(BLOCK_SLOTS);
      let s = seed + 1;
      const next = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0);
      for (let k = 0; k < 4000; k++) {
        // Few residues mod 64, many positions: most lookups evict an entry.
        const bx = ((next() % 5) - 2) * 64 + (next() % 3), by = ((next() % 5) - 2) * 64 + (next() % 3) - (k % 2) * 2 ** 22;
        const o = solved(blocks, bx, by);
        solveBlock(t, bx, by, fresh, 0);
        if (!fresh.every((c, q) => blocks.edges[o + q] === c)) throw new Error(`block ${bx}, ${by} of ${JSON.stringify([seed, colors, maxLine])}`);
      }
      expect(edgeH(blocks, -128, 64)).toBe(edgeH(createBlocks(t), -128, 64));
      expect(edgeV(blocks, 129, -63)).toBe(edgeV(createBlocks(t), 129, -63));
    }
  });

  it('gives every brick and tile a long-lived wall gives as a new wall would (property test)', () => {
    const lived = createWall({ seed: 77, colors: 5, maxLine: 3 });
    fc.assert(
      fc.property(fc.double({ min: -5e6, max: 5e6, noNaN: true }), fc.double({ min: -5e6, max: 5e6, noNaN: true }), fc.integer({ min: -3, max: 3 }), (x, y, d) => {
        // d * 128 + x: points one table width apart, which share entries.
        const px = x + d * 128, py = y - d * 128;
        const fresh = createWall({ seed: 77, colors: 5, maxLine: 3 });
        expect(lived.brickAt(px, py)).toEqual(fresh.brickAt(px, py));
        const i = Math.floor(px), j = Math.floor(py);
        expect(lived.tile(i, j)).toEqual(createWall({ seed: 77, colors: 5, maxLine: 3 }).tile(i, j));
      }),
      { numRuns: 300, seed: 2017 },
    );
  });
});

describe('row solver (the scans of bricksIn)', () => {
  it('gives each block of consecutive rows the colours solveBlock gives, every dapping kind, near 0 and near +-2^22 (property test)', () => {
    const cases = [[3, 4, 2], [9, 7, Infinity], [12, 3, 5], [1, 64, 1], [5, 5, 8], [6, 4, 3]] as const;
    const at = fc.integer({ min: -(2 ** 22), max: 2 ** 22 - 100 });
    fc.assert(
      fc.property(fc.integer({ min: 0, max: cases.length - 1 }), fc.oneof(at, fc.integer({ min: -40, max: 40 })), at, fc.integer({ min: 1, max: 40 }), fc.integer({ min: 1, max: 12 }), (c, bx0, by0, count, rows) => {
        const [seed, colors, maxLine] = cases[c]!;
        const t = params(seed, colors, maxLine);
        const solve = createRowSolver(t, bx0, count);
        const e = new Int8Array(count * BLOCK_SLOTS), fresh = new Int8Array(BLOCK_SLOTS);
        // Rows in increasing order, as a scan asks for them, one skipped now and then.
        for (let by = by0; by < by0 + rows; by += 1 + +(by % 5 === 0)) {
          solve(by, e, 0);
          for (let b = 0; b < count; b++) {
            solveBlock(t, bx0 + b, by, fresh, 0);
            for (let q = 0; q < BLOCK_SLOTS; q++) if (e[b * BLOCK_SLOTS + q] !== fresh[q]) throw new Error(`block ${bx0 + b}, ${by}, slot ${q} of ${JSON.stringify(cases[c])}`);
          }
        }
      }),
      { numRuns: 300, seed: 21 },
    );
  });
});

describe('a wall costs what it uses', () => {
  const bytes = (b: ReturnType<typeof createBlocks>) => b.edges.byteLength + b.tags.byteLength; // values share the tags' buffer
  /** A table and a query on it, as a wall makes them. */
  function table(colors: number, maxLine: number) {
    const blocks = createBlocks(params(4, colors, maxLine));
    const p = brickParams(blocks, 4);
    const out = emptyBrick();
    return { blocks, query: (x: number, y: number) => brickAt(p, x, y, out) };
  }
  let s = 99;
  const rand = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32;

  it('a new wall holds under 1 KB of table; one queried in a 10 x 10-cell region, at most 2.25 KB (edges, tags and the kept values)', () => {
    for (const [x0, y0] of [[0, 0], [-3.5, 7.25], [2 ** 22 + 0.5, -(2 ** 22) - 5]]) {
      const { blocks, query } = table(4, 2);
      expect(bytes(blocks)).toBeLessThan(1024);
      for (let k = 0; k < 20000; k++) query(x0! + 10 * rand(), y0! + 10 * rand());
      expect(bytes(blocks)).toBeLessThanOrEqual(2304);
    }
  });

  it('grows to hold a 124 x 124-cell window (64 x 64 blocks with the neighbours): once warm, its queries solve no block and hash almost no brick value', () => {
    const { blocks, query } = table(5, 3);
    for (let k = 0; k < 200000; k++) query(124 * rand() - 62, 124 * rand() + 1000);
    hashCalls.hash = hashCalls.next = 0;
    for (let k = 0; k < 100000; k++) query(124 * rand() - 62, 124 * rand() + 1000);
    expect(hashCalls.next).toBe(0);
    // The values are kept beside their blocks: only those of the few bricks not met
    // while warming are hashed (one per query before they were kept).
    expect(hashCalls.hash).toBeLessThan(200);
    expect(bytes(blocks)).toBeLessThanOrEqual(144 * 1024);
  });

  it('answers as a fresh solve while it grows', () => {
    const t = params(8, 6, 4);
    const blocks = createBlocks(t);
    const fresh = new Int8Array(BLOCK_SLOTS);
    for (let k = 0; k < 30000; k++) {
      const bx = Math.floor(200 * rand()) - 100, by = Math.floor(200 * rand()) - 100;
      maybeGrow(blocks);
      const o = solved(blocks, bx, by);
      solveBlock(t, bx, by, fresh, 0);
      if (!fresh.every((c, q) => blocks.edges[o + q] === c)) throw new Error(`block ${bx}, ${by} after ${k} lookups`);
    }
    expect(bytes(blocks)).toBeGreaterThan(8 * 1024);
  });
});
