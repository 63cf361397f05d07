// The browser tests' compile matrix (e2e/matrix.ts) covers what it says: every axis the
// definitions have, and every pair of values of two axes in some row.
import { describe, expect, it } from 'vitest';
import { AXES, extremes, pairwise } from '../e2e/matrix.js';
import { SHADING_FEATURES } from '../src/core/shading.js';
import { DAPPING_KINDS, dappingKind } from '../src/core/dapping.js';
import { VIEWS } from '../src/library/views.js';
import { PROGRAM_MAPS } from '../src/library/maps.js';

describe('the compile matrix', () => {
  it('has an axis for every shading feature, every view, every dapping kind, samples 1 and > 1, and every map', () => {
    const names = AXES.map((a) => a.name);
    expect(names).toEqual([...SHADING_FEATURES, 'view', 'maxLine', 'samples', ...Object.keys(PROGRAM_MAPS)]);
    expect(AXES.find((a) => a.name === 'view')!.values).toEqual(VIEWS);
    expect(AXES.find((a) => a.name === 'maxLine')!.values.map((n) => dappingKind(n as number))).toEqual(DAPPING_KINDS.map((_, k) => k));
    expect(AXES.find((a) => a.name === 'samples')!.values).toEqual([1, 4]);
  });

  it('meets every value of every axis with every value of every other axis', () => {
    const rows = pairwise(AXES);
    expect(rows.length).toBeLessThan(60);
    for (const a of AXES) for (const b of AXES) {
      if (a === b) continue;
      for (const va of a.values) for (const vb of b.values) expect(rows.some((r) => r[a.name] === va && r[b.name] === vb), `${a.name}=${String(va)} with ${b.name}=${String(vb)}`).toBe(true);
    }
    // A small example by hand: three on/off axes need 4 rows, and get them.
    const small = pairwise([{ name: 'a', values: [false, true] }, { name: 'b', values: [false, true] }, { name: 'c', values: [false, true] }]);
    expect(small.length).toBe(4);
  });

  it('adds, for every view, dapping kind and sample count, the rows with every feature and map on and with all off', () => {
    const rows = extremes(AXES);
    expect(rows).toHaveLength(2 * VIEWS.length * DAPPING_KINDS.length * 2);
    expect(rows.filter((r) => SHADING_FEATURES.every((f) => r[f] === true) && r.toneMap && r.stampMap && r.edgeMap)).toHaveLength(rows.length / 2);
  });
});
