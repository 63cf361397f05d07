// npm run bench: the paper's Table 2 setup. Median time per brickAt over 10^7 random
// queries in a 100 x 100 region, for maxLine = Infinity (P) and 2 (PD), next to the
// paper's C++ figures, with hash calls per query and a baseline measured in the same
// run (one hash call), so the ratio survives a noisy machine. The "cold" rows spread
// the queries over 2^22 x 2^22 cells, where a wall's table of solved blocks
// (src/core/blocks.ts) never hits: every query solves its blocks afresh, as the paper's
// stateless C++ does.
import { createWall, hash, hashKey } from '../src/index.js';
import { hashCalls } from '../src/core/hash.js';

const QUERIES = Number(process.env.BENCH_QUERIES ?? 1e7);
const RUNS = Number(process.env.BENCH_RUNS ?? 5);
const POINTS = 1 << 20;
const TABLE2 = 100, COLD = 2 ** 22;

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
const regions = new Map([TABLE2, COLD].map((size) => [size, points(size)]));

const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;
let sink = 0;

interface Row {
  name: string;
  maxLine: number;
  paper: number;
  reuse: boolean;
  region: number;
}

function timeQueries(r: Row): number {
  const wall = createWall({ seed: 1, maxLine: r.maxLine });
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
  const wall = createWall({ seed: 1, maxLine: r.maxLine });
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
  { name: 'P  cold, brickInto', maxLine: Infinity, paper: 332, reuse: true, region: COLD },
  { name: 'PD cold, brickInto', maxLine: 2, paper: 373, reuse: true, region: COLD },
];
const times = new Map<string, number[]>(rows.map((r) => [r.name, []]));
const base: number[] = [];
console.log(`stochastic-wall brick queries: ${QUERIES.toExponential(0)} per run, ${RUNS} runs, node ${process.version}`);
for (let run = 0; run < RUNS; run++) {
  base.push(timeHash());
  for (const r of rows) times.get(r.name)!.push(timeQueries(r));
}
const h = median(base);
console.log('');
console.log('| algorithm | region (cells) | ns per query (median) | paper, C++ (ns) | paper time / ours | hash + next calls per query | query / one hash call |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  const t = median(times.get(r.name)!);
  const [c, n] = callsPerQuery(r);
  const region = r.region === TABLE2 ? '100²' : '2^22²';
  console.log(`| ${r.name} | ${region} | ${t.toFixed(0)} | ${r.paper} | ${(r.paper / t).toFixed(2)} | ${c.toFixed(2)} + ${n.toFixed(2)} | ${(t / h).toFixed(1)} |`);
}
console.log(`\none hash call (baseline, same run): ${h.toFixed(1)} ns`);
for (const [k, v] of times) console.log(`  ${k}: ${v.map((x) => x.toFixed(0)).join(' ')} ns`);
if (sink === 42) console.log('');
