// The compile matrix (e2e/matrix.spec.ts): every input that specialises a renderer
// program, generated from the definitions themselves, so that a new shading feature, view,
// dapping kind or map joins it by itself. Crossing them all would be 2^13 x 10 x 3 x 2
// programs; a pairwise covering set (every value of every axis meets every value of every
// other axis in some row) is about 35, and catches what broke before: two features
// declaring the same name (a tone map and scratches) only fail when both are compiled in.
import { SHADING_FEATURES } from '../src/core/shading.js';
import { DAPPING_KINDS, dappingKind } from '../src/core/dapping.js';
import { VIEWS } from '../src/library/views.js';
import { PROGRAM_MAPS } from '../src/library/maps.js';

export type Value = string | number | boolean;
/** One input: its name and the values the matrix takes. */
export interface Axis {
  readonly name: string;
  readonly values: readonly Value[];
}

/** A maxLine of each dapping kind: the first of 1, 2, ..., 64, Infinity whose kind it is. */
const MAX_LINES = DAPPING_KINDS.map((_, kind) => [...Array.from({ length: 64 }, (_, k) => k + 1), Infinity].find((n) => dappingKind(n) === kind)!);

/** Every axis: each shading feature on or off, every view, a maxLine of each dapping kind, 1 and 4 samples, each map bound or not. */
export const AXES: readonly Axis[] = [
  ...SHADING_FEATURES.map((name) => ({ name, values: [false, true] })),
  { name: 'view', values: VIEWS },
  { name: 'maxLine', values: MAX_LINES },
  { name: 'samples', values: [1, 4] },
  ...Object.keys(PROGRAM_MAPS).map((name) => ({ name, values: [false, true] })),
];

/** A row of the matrix: a value for every axis, by name. */
export type Row = Record<string, Value>;

/**
 * A pairwise covering set of rows over `axes` (greedy, as AETG: each row starts from an
 * uncovered pair and takes, axis by axis in a shuffled order, the value covering most
 * uncovered pairs; the best of 24 candidates is kept), deterministic for `seed`.
 */
export function pairwise(axes: readonly Axis[], seed = 1): Row[] {
  let s = seed >>> 0;
  const random = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
  const key = (a: number, va: number, b: number, vb: number) => (a < b ? `${a}:${va}/${b}:${vb}` : `${b}:${vb}/${a}:${va}`);
  const uncovered = new Set<string>();
  for (let a = 0; a < axes.length; a++) for (let b = a + 1; b < axes.length; b++) {
    for (let va = 0; va < axes[a]!.values.length; va++) for (let vb = 0; vb < axes[b]!.values.length; vb++) uncovered.add(key(a, va, b, vb));
  }
  const covers = (row: number[]) => {
    const out: string[] = [];
    for (let a = 0; a < row.length; a++) for (let b = a + 1; b < row.length; b++) if (row[a]! >= 0 && row[b]! >= 0 && uncovered.has(key(a, row[a]!, b, row[b]!))) out.push(key(a, row[a]!, b, row[b]!));
    return out;
  };
  const rows: number[][] = [];
  while (uncovered.size) {
    let best: number[] = [], bestScore = -1;
    const [start] = uncovered;
    const [[a, va], [b, vb]] = start!.split('/').map((p) => p.split(':').map(Number)) as [[number, number], [number, number]];
    for (let candidate = 0; candidate < 24; candidate++) {
      const row = axes.map(() => -1);
      row[a] = va;
      row[b] = vb;
      const order = axes.map((_, k) => k).filter((k) => k !== a && k !== b).sort(() => random() - 0.5);
      for (const k of order) {
        let pick = 0, most = -1;
        for (let v = 0; v < axes[k]!.values.length; v++) {
          row[k] = v;
          const n = covers(row).length + random() * 0.5;
          if (n > most) [most, pick] = [n, v];
        }
        row[k] = pick;
      }
      const score = covers(row).length;
      if (score > bestScore) [best, bestScore] = [row, score];
    }
    for (const k of covers(best)) uncovered.delete(k);
    rows.push(best);
  }
  return rows.map((row) => Object.fromEntries(row.map((v, k) => [axes[k]!.name, axes[k]!.values[v]!])));
}

/** Every value of the axes that are not on/off (views, dapping kinds, samples) with every on/off axis on, and then off: the most and fewest declarations in one program. */
export function extremes(axes: readonly Axis[]): Row[] {
  const many = axes.filter((a) => !(a.values.length === 2 && a.values.every((v) => typeof v === 'boolean')));
  let rows: Row[] = [{}];
  for (const a of many) rows = rows.flatMap((r) => a.values.map((v) => ({ ...r, [a.name]: v })));
  const flags = axes.filter((a) => !many.includes(a));
  return [true, false].flatMap((on) => rows.map((r) => ({ ...r, ...Object.fromEntries(flags.map((a) => [a.name, on])) })));
}
