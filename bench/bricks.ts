// npm run bench: the paper's Table 2 setup. Median time per brickAt over 10^7 random
// queries in a 100 x 100 region, for maxLine = Infinity (P) and 2 (PD), next to the
// paper's C++ figures, with hash calls per query and a baseline measured in the same
// run (one hash call), so the ratio survives a noisy machine.
import { createWall, hash, hashKey } from '../src/index.js';
import { hashCalls } from '../src/core/hash.js';

const QUERIES = Number(process.env.BENCH_QUERIES ?? 1e7);
const RUNS = Number(process.env.BENCH_RUNS ?? 5);
const POINTS = 1 << 20;
const xs = new Float64Array(POINTS), ys = new Float64Array(POINTS);
let s = 12345;
const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
for (let k = 0; k < POINTS; k++) {
  xs[k] = rand() * 100;
  ys[k] = rand() * 100;
}

const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;
let sink = 0;

function timeQueries(maxLine: number, reuse: boolean): number {
  const wall = createWall({ seed: 1, maxLine });
  const out = wall.brickAt(0.5, 0.5);
  // A local sum keeps the results alive; a module-level one would box a number per query.
  let sum = 0;
  const t0 = performance.now();
  if (reuse) {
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

function callsPerQuery(maxLine: number): [number, number] {
  const wall = createWall({ seed: 1, maxLine });
  hashCalls.hash = hashCalls.next = 0;
  const n = 100000;
  for (let k = 0; k < n; k++) sink += wall.brickAt(xs[k]!, ys[k]!).random;
  return [hashCalls.hash / n, hashCalls.next / n];
}

const rows: { name: string; maxLine: number; paper: number; reuse: boolean }[] = [
  { name: 'P  (no dapping), brickAt', maxLine: Infinity, paper: 332, reuse: false },
  { name: 'P  (no dapping), brickInto', maxLine: Infinity, paper: 332, reuse: true },
  { name: 'PD (maxLine 2), brickAt', maxLine: 2, paper: 373, reuse: false },
  { name: 'PD (maxLine 2), brickInto', maxLine: 2, paper: 373, reuse: true },
];
const times = new Map<string, number[]>(rows.map((r) => [r.name, []]));
const base: number[] = [];
console.log(`stochastic-wall brick queries: ${QUERIES.toExponential(0)} per run, ${RUNS} runs, node ${process.version}`);
for (let run = 0; run < RUNS; run++) {
  base.push(timeHash());
  for (const r of rows) times.get(r.name)!.push(timeQueries(r.maxLine, r.reuse));
}
const h = median(base);
console.log('');
console.log('| algorithm | ns per query (median) | paper, C++ (ns) | paper time / ours | hash + next calls per query | query / one hash call |');
console.log('| --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  const t = median(times.get(r.name)!);
  const [c, n] = callsPerQuery(r.maxLine);
  console.log(`| ${r.name} | ${t.toFixed(0)} | ${r.paper} | ${(r.paper / t).toFixed(2)} | ${c.toFixed(2)} + ${n.toFixed(2)} | ${(t / h).toFixed(1)} |`);
}
console.log(`\none hash call (baseline, same run): ${h.toFixed(1)} ns`);
for (const [k, v] of times) console.log(`  ${k}: ${v.map((x) => x.toFixed(0)).join(' ')} ns`);
if (sink === 42) console.log('');
