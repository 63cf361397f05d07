// The branch-free steps of the query path against their plain definitions.
import { describe, expect, it } from 'vitest';
import { below, pick, same } from '../src/core/bits.js';
import { avoid, avoidChoices } from '../src/core/colour.js';

describe('bits', () => {
  it('same, below and pick agree with ===, < and ?: on [-300, 300]^2 (same on [0, 300]^2)', () => {
    let checked = 0;
    for (let a = -300; a <= 300; a++) {
      for (let b = -300; b <= 300; b++) {
        if (a >= 0 && b >= 0 && same(a, b) !== (a === b ? 1 : 0)) throw new Error(`same(${a}, ${b})`);
        if (below(a, b) !== (a < b ? 1 : 0)) throw new Error(`below(${a}, ${b})`);
        if (pick(1, a, b) !== a || pick(0, a, b) !== b) throw new Error(`pick(., ${a}, ${b})`);
        checked++;
      }
    }
    expect(checked).toBe(601 * 601);
  });

  it('hold at the ends of their domain, |a|, |b| < 2^30', () => {
    const ends = [-(2 ** 30) + 1, -(2 ** 24), -1, 0, 1, 2 ** 24, 2 ** 30 - 1];
    for (const a of ends) {
      for (const b of ends) {
        expect([below(a, b), pick(1, a, b), pick(0, a, b)]).toEqual([a < b ? 1 : 0, a, b]);
        if (a >= 0 && b >= 0) expect(same(a, b)).toBe(a === b ? 1 : 0);
      }
    }
  });
});

describe('avoid', () => {
  it('is the r-th colour differing from c1 and c2, for every colors 3..64, c1, c2, r', () => {
    for (let nc = 3; nc <= 64; nc++) {
      for (let c1 = 0; c1 < nc; c1++) {
        for (let c2 = 0; c2 < nc; c2++) {
          const allowed = Array.from({ length: nc }, (_, c) => c).filter((c) => c !== c1 && c !== c2);
          if (avoidChoices(nc, c1, c2) !== allowed.length) throw new Error(`avoidChoices(${nc}, ${c1}, ${c2})`);
          for (let r = 0; r < allowed.length; r++) {
            if (avoid(r, c1, c2) !== allowed[r]) throw new Error(`avoid(${r}, ${c1}, ${c2}) at ${nc} colours`);
          }
        }
      }
    }
    expect(avoid(0, 0, 0)).toBe(1);
  });
});
