// npm run bench (part): what openings cost and how they lay (docs/OPENINGS.md). brickInto
// on a street of 10,000 doors and windows, at points whose bricks no opening meets and at
// points in the facades' band, against the same wall without openings: medians of runs
// and ratios, in one run. Laying the 10,000 (createWall). Then a sweep of facades at
// round coordinates (rows and columns of windows and doors, jambs or none, 3 to 12
// colours): pieces, fills, cut stones, and the crosses left, counted by brute force.
import { createWall, door, windowOpening, type OpeningOptions, type Wall } from '../src/index.js';
import { facade, meeting } from './facades.js';

const QUERIES = Number(process.env.BENCH_OPENINGS_QUERIES ?? 2e6);
const RUNS = Number(process.env.BENCH_OPENINGS_RUNS ?? 5);
const FACADES = Number(process.env.BENCH_OPENINGS_FACADES ?? 150);

let s = 12345;
const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;

/** A street: a house every 9 cells along x, each a door with its lintel and a window with its lintel and sill (5 openings). */
function street(houses: number): OpeningOptions[] {
  const out: OpeningOptions[] = [];
  for (let k = 0; k < houses; k++) {
    out.push(...door({ x: 9 * k + 1, y: 0, width: 1.5, height: 3 }), ...windowOpening({ x: 9 * k + 5, y: 1, width: 1.5, height: 1.6 }));
  }
  return out;
}

/** `QUERIES` points, x along the street, y in [y0, y1). */
function points(y0: number, y1: number): [Float64Array, Float64Array] {
  const x = new Float64Array(QUERIES), y = new Float64Array(QUERIES);
  for (let k = 0; k < QUERIES; k++) {
    x[k] = rand() * 9 * 2000;
    y[k] = y0 + rand() * (y1 - y0);
  }
  return [x, y];
}

let sink = 0;
function timeQueries(w: Wall, [x, y]: [Float64Array, Float64Array]): number {
  const out = w.brickAt(0.5, 0.5);
  const t0 = performance.now();
  for (let k = 0; k < x.length; k++) sink += w.brickInto(x[k]!, y[k]!, out).random;
  return ((performance.now() - t0) * 1e6) / x.length;
}

const t0 = performance.now();
const openings = street(2000);
const wall = createWall({ seed: 3, openings });
const layMs = performance.now() - t0;
const plain = createWall({ seed: 3 });
// Far: above the roofs (no opening's brick reaches y 8); near: the facades' band.
const far = points(8, 40), near = points(-0.5, 4.5);
const cases: [string, Wall, [Float64Array, Float64Array]][] = [
  ['no openings, the same points as far', plain, far],
  ['10,000 openings, no opening near', wall, far],
  ['no openings, the same points as near', plain, near],
  ['10,000 openings, in the facades (y -0.5 to 4.5)', wall, near],
];
const times = cases.map(() => [] as number[]);
for (let r = 0; r < RUNS; r++) cases.forEach(([, w, p], k) => times[k]!.push(timeQueries(w, p)));
console.log(`\nOpenings: brickInto, ${QUERIES.toExponential(0)} points per run, median of ${RUNS} runs, node ${process.version}; a street of 2,000 houses (a door and its lintel, a window with its lintel and sill: ${openings.length} openings) laid in ${layMs.toFixed(0)} ms`);
console.log('| points | ns per query | x no openings |');
console.log('| --- | --- | --- |');
cases.forEach(([name], k) => {
  const base = median(times[k - (k % 2)]!);
  console.log(`| ${name} | ${median(times[k]!).toFixed(1)} | ${(median(times[k]!) / base).toFixed(2)} |`);
});

let crosses = 0, theirs = 0, corners = 0, fills = 0, pieces = 0, cut = 0;
const t1 = performance.now();
for (let f = 0; f < FACADES; f++) {
  const { wall: laid, region } = facade(f);
  const all = laid.bricksIn(...region);
  pieces += all.length;
  const seen = new Set<string>();
  for (const b of all) {
    if (b.kind === 'fill') fills++;
    if (b.opening < 0 && b.piece > 0) cut++;
    for (const [cx, cy] of [[b.x0, b.y0], [b.x1, b.y0], [b.x0, b.y1], [b.x1, b.y1]] as const) {
      if (seen.has(`${cx},${cy}`)) continue;
      seen.add(`${cx},${cy}`);
      corners++;
      const met = meeting(laid, cx, cy, 1e-7);
      if (met === 'layout') theirs++;
      else if (met === 'cross') crosses++;
    }
  }
}
console.log(`\nOpenings laid in ${FACADES} facades at round coordinates (12 doors and windows each, jambs or none, 3 to 12 colours), brute force over every piece corner, ${(performance.now() - t1).toFixed(0)} ms`);
console.log('| pieces | cut stones (pieces after the first) | fills (mortar) | corners | crosses of the wall | crosses of the openings\' own lines |');
console.log('| --- | --- | --- | --- | --- | --- |');
console.log(`| ${pieces} | ${cut} | ${fills} (${((100 * fills) / pieces).toFixed(1)}%) | ${corners} | ${crosses} | ${theirs} |`);
if (sink === 42) console.log('');
