// A wall's table of solved blocks (src/core/blocks.ts) must not change any answer: a
// long-lived wall, whose entries are evicted and refilled, answers as fresh solves do;
// and it is small until a wall's queries need it larger.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall } from '../src/index.js';
import { createBlocks, edgeH, edgeV, maybeGrow, solved } from '../src/core/blocks.js';
import { brickAt, brickParams, emptyBrick } from '../src/core/brick.js';
import { hashCalls } from '../src/core/hash.js';
import { solveBlock } from '../src/core/tiling.js';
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

describe('a wall costs what it uses', () => {
  const bytes = (b: ReturnType<typeof createBlocks>) => b.edges.byteLength + b.tags.byteLength;
  /** A table and a query on it, as a wall makes them. */
  function table(colors: number, maxLine: number) {
    const blocks = createBlocks(params(4, colors, maxLine));
    const p = brickParams(blocks, 4);
    const out = emptyBrick();
    return { blocks, query: (x: number, y: number) => brickAt(p, x, y, out) };
  }
  let s = 99;
  const rand = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32;

  it('a new wall holds under 1 KB of table; one queried in a 10 x 10-cell region, at most 2 KB', () => {
    for (const [x0, y0] of [[0, 0], [-3.5, 7.25], [2 ** 22 + 0.5, -(2 ** 22) - 5]]) {
      const { blocks, query } = table(4, 2);
      expect(bytes(blocks)).toBeLessThan(1024);
      for (let k = 0; k < 20000; k++) query(x0! + 10 * rand(), y0! + 10 * rand());
      expect(bytes(blocks)).toBeLessThanOrEqual(2048);
    }
  });

  it('grows to hold a 124 x 124-cell window (64 x 64 blocks with the neighbours): once warm, its queries solve no block', () => {
    const { blocks, query } = table(5, 3);
    for (let k = 0; k < 200000; k++) query(124 * rand() - 62, 124 * rand() + 1000);
    hashCalls.hash = 0;
    for (let k = 0; k < 100000; k++) query(124 * rand() - 62, 124 * rand() + 1000);
    // One hash per query remains: the brick's random value.
    expect(hashCalls.hash).toBe(100000);
    expect(bytes(blocks)).toBeLessThanOrEqual(80 * 1024);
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
