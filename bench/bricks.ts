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
import { createTileableWall, createWall } from '../src/index.js';
import { nonProcedural } from '../src/baselines/appendixA.js';
import { hash, hashKey } from '../src/internals.js';
import { hashCalls } from '../src/core/hash.js';
import { wallWithTable } from '../src/core/wall.js';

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

/** Hash and hashNext calls per query, over as many queries as a timed run makes. */
function callsPerQuery(r: Row): [number, number] {
  const wall = wallFor(r);
  const [xs, ys] = regions.get(r.region)!;
  const out = wall.brickAt(0.5, 0.5);
  hashCalls.hash = hashCalls.next = 0;
  for (let k = 0; k < QUERIES; k++) {
    const p = k & (POINTS - 1);
    sink += wall.brickInto(xs[p]!, ys[p]!, out).random;
  }
  return [hashCalls.hash / QUERIES, hashCalls.next / QUERIES];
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
  const [c, n] = callsPerQuery(r);
  const region = r.region === COLD ? '2^22²' : `${r.region}²`;
  console.log(`| ${r.name} | ${region} | ${t.toFixed(0)} | ${r.paper} | ${(r.paper / t).toFixed(2)} | ${c.toFixed(2)} + ${n.toFixed(2)} | ${(t / h).toFixed(1)} |`);
}
console.log(`\none hash call (baseline, same run): ${h.toFixed(1)} ns`);
for (const [k, v] of times) console.log(`  ${k}: ${v.map((x) => x.toFixed(0)).join(' ')} ns`);

/**
 * bricksIn on the Table 2 region against a loop of brick(i, j) over the same cells, each
 * on a new wall (every block solved once per call), in the same run: ns per brick.
 */
function timeRegion(maxLine: number): { region: number; loop: number; count: number } {
  const reps = Math.max(1, Math.round(QUERIES / 1e5));
  const region: number[] = [], loop: number[] = [];
  let count = 0;
  for (let run = 0; run < RUNS; run++) {
    let t0 = performance.now(), n = 0;
    for (let r = 0; r < reps; r++) {
      const bricks = createWall({ seed: r, maxLine }).bricksIn(0, 0, TABLE2, TABLE2);
      n += bricks.length;
      sink += bricks[bricks.length >> 1]!.random;
    }
    region.push(((performance.now() - t0) * 1e6) / n);
    count = n / reps;
    t0 = performance.now();
    let m = 0;
    for (let r = 0; r < reps; r++) {
      const wall = createWall({ seed: r, maxLine });
      for (let j = -1; j < TABLE2; j++) for (let i = -1; i < TABLE2; i++) {
        sink += wall.brick(i, j).random;
        m++;
      }
    }
    loop.push(((performance.now() - t0) * 1e6) / m);
  }
  return { region: median(region), loop: median(loop), count };
}

console.log('\n| bricks of the 100 x 100 region, a new wall each time | bricks | bricksIn, ns per brick | loop of brick(i, j) over the same cells, ns per brick |');
console.log('| --- | --- | --- | --- |');
for (const [name, maxLine] of [['P (no dapping)', Infinity], ['PD (maxLine 2)', 2]] as const) {
  const reg = timeRegion(maxLine);
  console.log(`| ${name} | ${reg.count} | ${reg.region.toFixed(1)} | ${reg.loop.toFixed(1)} |`);
}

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
