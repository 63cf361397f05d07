// npm run bench: the paper's Table 2 setup. Median time per brickAt over 10^7 random
// queries in a 100 x 100 region, for maxLine = Infinity (P) and 2 (PD), next to the
// paper's C++ figures, with hash calls per query and a baseline measured in the same
// run (one hash call), so the ratio survives a noisy machine. The "cold" rows spread
// the queries over 2^22 x 2^22 cells, where a wall's table of solved blocks
// (src/core/blocks.ts) never hits: every query solves its blocks afresh, as the paper's
// stateless C++ does. The "full table" rows make the wall's table of solved blocks its
// largest from the start, as every wall had it before tables grew with use: the growing
// table must answer as fast. Then the bytes a wall holds, for 10,000 walls (run with
// node --expose-gc). Last, how long createTileableWall takes for large periods, per
// cell beside Appendix A's NPD (the construction it replaced) in the same run.
// npm run bench bundles this file as the package build does (hash-call counters compiled
// away, so the times are a user's), and bench/counts.ts apart, with the counters on.
import { createTileableWall, createWall, type Wall } from '../src/index.js';
import { nonProcedural } from '../src/baselines/appendixA.js';
import { hash, hashKey } from '../src/internals.js';
import { wallWithTable } from '../src/core/wall.js';
import { callsPerQuery } from './counts.js';

const QUERIES = Number(process.env.BENCH_QUERIES ?? 1e7);
const RUNS = Number(process.env.BENCH_RUNS ?? 5);
const WALLS = Number(process.env.BENCH_WALLS ?? 10000);
const POINTS = 1 << 20;
const TABLE2 = 100, WINDOW = 128, COLD = 2 ** 22;
/** log2 of the largest table side (src/core/blocks.ts). */
const FULL = 6;

let s = 12345;
const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
/** POINTS random points in [0, size)^2, as x and y arrays. */
function points(size: number): [Float64Array, Float64Array] {
  const xs = new Float64Array(POINTS), ys = new Float64Array(POINTS);
  for (let k = 0; k < POINTS; k++) {
    xs[k] = rand() * size;
    ys[k] = rand() * size;
  }
  return [xs, ys];
}
const regions = new Map([TABLE2, WINDOW, COLD].map((size) => [size, points(size)]));

const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;
let sink = 0;

interface Row {
  name: string;
  maxLine: number;
  paper: number;
  reuse: boolean;
  region: number;
  /** The table made full from the start. */
  full?: boolean;
}

const wallFor = (r: Row) => wallWithTable({ seed: 1, maxLine: r.maxLine }, r.full ? FULL : undefined);

function timeQueries(r: Row): number {
  const wall = wallFor(r);
  const [xs, ys] = regions.get(r.region)!;
  const out = wall.brickAt(0.5, 0.5);
  // A local sum keeps the results alive; a module-level one would box a number per query.
  let sum = 0;
  const t0 = performance.now();
  if (r.reuse) {
    for (let k = 0; k < QUERIES; k++) {
      const p = k & (POINTS - 1);
      sum += wall.brickInto(xs[p]!, ys[p]!, out).random;
    }
  } else {
    for (let k = 0; k < QUERIES; k++) {
      const p = k & (POINTS - 1);
      sum += wall.brickAt(xs[p]!, ys[p]!).random;
    }
  }
  const ns = ((performance.now() - t0) * 1e6) / QUERIES;
  sink += sum;
  return ns;
}

function timeHash(): number {
  const key = hashKey(1, 0);
  let sum = 0;
  const t0 = performance.now();
  for (let k = 0; k < QUERIES; k++) sum += hash(k & 1023, k >> 10, key);
  const ns = ((performance.now() - t0) * 1e6) / QUERIES;
  sink += sum;
  return ns;
}

const rows: Row[] = [
  { name: 'P  (no dapping), brickAt', maxLine: Infinity, paper: 332, reuse: false, region: TABLE2 },
  { name: 'P  (no dapping), brickInto', maxLine: Infinity, paper: 332, reuse: true, region: TABLE2 },
  { name: 'PD (maxLine 2), brickAt', maxLine: 2, paper: 373, reuse: false, region: TABLE2 },
  { name: 'PD (maxLine 2), brickInto', maxLine: 2, paper: 373, reuse: true, region: TABLE2 },
  { name: 'PD (maxLine 2), brickInto, full table', maxLine: 2, paper: 373, reuse: true, region: TABLE2, full: true },
  { name: 'PD (maxLine 2), brickInto', maxLine: 2, paper: 373, reuse: true, region: WINDOW },
  { name: 'PD (maxLine 2), brickInto, full table', maxLine: 2, paper: 373, reuse: true, region: WINDOW, full: true },
  { name: 'P  cold, brickInto', maxLine: Infinity, paper: 332, reuse: true, region: COLD },
  { name: 'PD cold, brickInto', maxLine: 2, paper: 373, reuse: true, region: COLD },
];
const key = (r: Row) => `${r.name} @ ${r.region}`;
const times = new Map<string, number[]>(rows.map((r) => [key(r), []]));
const base: number[] = [];
console.log(`stochastic-wall brick queries: ${QUERIES.toExponential(0)} per run, ${RUNS} runs, node ${process.version}`);
for (let run = 0; run < RUNS; run++) {
  base.push(timeHash());
  for (const r of rows) times.get(key(r))!.push(timeQueries(r));
}
const h = median(base);
console.log('');
console.log('| algorithm | region (cells) | ns per query (median) | paper, C++ (ns) | paper time / ours | hash + next calls per query | query / one hash call |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  const t = median(times.get(key(r))!);
  const [c, n] = callsPerQuery(r.maxLine, r.full ? FULL : undefined, ...regions.get(r.region)!, QUERIES);
  const region = r.region === COLD ? '2^22²' : `${r.region}²`;
  console.log(`| ${r.name} | ${region} | ${t.toFixed(0)} | ${r.paper} | ${(r.paper / t).toFixed(2)} | ${c.toFixed(2)} + ${n.toFixed(2)} | ${(t / h).toFixed(1)} |`);
}
console.log(`\none hash call (baseline, same run): ${h.toFixed(1)} ns`);
for (const [k, v] of times) console.log(`  ${k}: ${v.map((x) => x.toFixed(0)).join(' ')} ns`);

/** The three output forms of a region's bricks, each returning how many it gave. */
const FORMS: [string, (w: Wall, size: number) => number][] = [
  ['bricksIn (an object per brick)', (w, n) => {
    const b = w.bricksIn(0, 0, n, n);
    sink += b[b.length >> 1]!.random;
    return b.length;
  }],
  ['forEachBrickIn (one reused record)', (w, n) => {
    const acc = new Float64Array(1); // a closure's number would be boxed per brick
    const count = w.forEachBrickIn(0, 0, n, n, (b) => {
      acc[0]! += b.random;
    });
    sink += acc[0]!;
    return count;
  }],
  ['brickArraysIn (typed arrays)', (w, n) => {
    const a = w.brickArraysIn(0, 0, n, n);
    sink += a.random[a.count >> 1]!;
    return a.count;
  }],
];

/**
 * ns per brick of one form over n x n cells from the origin, maxLine 2, median of RUNS
 * runs of about 2e6 bricks each: on a new wall each call, or (twice) the second call on
 * the same wall, the first one untimed.
 */
function timeForm(form: (w: Wall, n: number) => number, n: number, twice: boolean): number {
  const reps = Math.max(2, Math.round(2e6 / n ** 2));
  const t: number[] = [];
  for (let run = 0; run < RUNS; run++) {
    const walls = Array.from({ length: reps }, (_, r) => createWall({ seed: r, maxLine: 2 }));
    if (twice) for (const w of walls) form(w, n);
    let count = 0;
    const t0 = performance.now();
    for (const w of walls) count += form(w, n);
    t.push(((performance.now() - t0) * 1e6) / count);
  }
  return median(t);
}

/** ns per brick of a loop of brick(i, j) over the cells bricksIn looks at, on a new wall: the random-access way to the same bricks. */
function timeLoop(n: number): number {
  const t: number[] = [];
  for (let run = 0; run < RUNS; run++) {
    const wall = createWall({ seed: run, maxLine: 2 });
    const acc = new Float64Array(1);
    const t0 = performance.now();
    for (let j = -1; j < n; j++) for (let i = -1; i < n; i++) acc[0]! += wall.brick(i, j).random;
    t.push(((performance.now() - t0) * 1e6) / (n + 1) ** 2);
    sink += acc[0]!;
  }
  return median(t);
}

const hashNs = timeHash();
const REGION_SIZES = (process.env.BENCH_REGIONS ?? '100,300,1000').split(',').map(Number);
console.log(`\n| bricks of n x n cells, maxLine 2, ns per brick (median of ${RUNS}) | ${REGION_SIZES.map((n) => `${n}², new wall | ${n}², asked twice`).join(' | ')} |`);
console.log(`| --- | ${REGION_SIZES.map(() => '--- | ---').join(' | ')} |`);
for (const [name, form] of FORMS) console.log(`| ${name} | ${REGION_SIZES.map((n) => `${timeForm(form, n, false).toFixed(1)} | ${timeForm(form, n, true).toFixed(1)}`).join(' | ')} |`);
console.log(`| baseline: loop of brick(i, j), new wall | ${REGION_SIZES.map((n) => `${timeLoop(n).toFixed(1)} | `).join(' | ')} |`);
console.log(`| baseline: one hash call, same run | ${REGION_SIZES.map(() => `${hashNs.toFixed(1)} | `).join(' | ')} |`);

/** Heap and array-buffer bytes in use after a full collection. */
function used(): number {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (!gc) throw new Error('bench/bricks.ts needs node --expose-gc to measure memory');
  gc();
  gc();
  const m = process.memoryUsage();
  return m.heapUsed + m.arrayBuffers;
}

/** Bytes per wall, over WALLS walls each queried QUERIED times in a size x size region (0: not queried). */
function bytesPerWall(size: number, tableBits: number | undefined): number {
  const QUERIED = size ? 2000 : 0;
  const [xs, ys] = regions.get(TABLE2)!;
  const before = used();
  const walls = [];
  for (let w = 0; w < WALLS; w++) {
    const wall = wallWithTable({ seed: w % 1000, maxLine: 2 }, tableBits);
    for (let k = 0; k < QUERIED; k++) sink += wall.brickAt((xs[k]! * size) / TABLE2, (ys[k]! * size) / TABLE2).random;
    walls.push(wall);
  }
  const bytes = (used() - before) / WALLS;
  sink += walls.length;
  return bytes;
}

console.log(`\n| ${WALLS} walls, each | bytes per wall, full table from the start (before) | bytes per wall, growing table (now) |`);
console.log('| --- | --- | --- |');
for (const [label, size] of [['new, not queried', 0], ['queried 2000 times in 10 x 10 cells', 10], ['queried 2000 times in 128 x 128 cells', 128]] as const) {
  console.log(`| ${label} | ${bytesPerWall(size, FULL).toFixed(0)} | ${bytesPerWall(size, undefined).toFixed(0)} |`);
}

/** Median ms of `runs` calls of f. */
function timeMs(f: () => unknown, runs: number): number {
  const t: number[] = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    sink += +!!f();
    t.push(performance.now() - t0);
  }
  return median(t);
}

const npd = timeMs(() => nonProcedural(256, 256, 4, 4, 3), 5);
console.log(`\n| createTileableWall (median of 3) | ms | ns per cell | x Appendix A's NPD per cell (256 x 256, maxLine 4: ${npd.toFixed(1)} ms, same run) |`);
console.log('| --- | --- | --- | --- |');
for (const side of [2048, 4096]) for (const maxLine of [2, 3]) {
  const ms = timeMs(() => createTileableWall({ width: side, height: side, maxLine, seed: 5 }), 3);
  const perCell = (ms * 1e6) / side ** 2;
  console.log(`| ${side} x ${side}, maxLine ${maxLine} | ${ms.toFixed(0)} | ${perCell.toFixed(1)} | ${(perCell / ((npd * 1e6) / 256 ** 2)).toFixed(2)} |`);
}
if (sink === 42) console.log('');
