// A wall's table of solved blocks (src/core/blocks.ts) must not change any answer: a
// long-lived wall, whose entries are evicted and refilled, answers as fresh solves do.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall } from '../src/index.js';
import { createBlocks, edgeH, edgeV, solved } from '../src/core/blocks.js';
import { solveBlock, BLOCK_SLOTS } from '../src/core/tiling.js';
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
