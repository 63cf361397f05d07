// npm run bench:paper: the paper's comparisons (§5), reproduced and written to
// docs/PAPER.md with its figures as SVG: Table 2 (NP, NPD, P, PD), Fig. 22 (line
// lengths, NPD against PD), Fig. 12 (the sequential tiling's long lines along its
// sides), the cyclic dapping's failures, and Table 1 (frames in headless Chromium, from
// bench/frames.ts). Every number is measured in this run; the paper's are beside them.
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { createTileableWall, createWall, type Wall } from '../src/index.js';
import { wallOfGrid } from '../src/tileable/wall.js';
import { dapple } from '../src/baselines/dappled.js';
import { nonProcedural, randomOrientations } from '../src/baselines/appendixA.js';
import { lineRuns, orientations } from '../src/tileable/grid.js';
import { randomBorder, sequentialTiling } from '../src/baselines/sequential.js';
import { createRandom } from '../src/tileable/random.js';
import { countLines } from '../src/playground/lines.js';
import { wallFrom } from '../src/core/wall.js';
import { brickParams } from '../src/core/brick.js';
import { createBlocks } from '../src/core/blocks.js';
import { dappingFor, type Dapping } from '../src/core/dapping.js';
import { hashKey } from '../src/core/hash.js';

/** Appendix A's NP (maxLine Infinity) or NPD wall: a side x side period, read by the core's brick code. */
const appendixA = (side: number, seed: number, maxLine: number): Wall => wallOfGrid(nonProcedural(side, side, 4, maxLine, seed), seed, maxLine);

const QUERIES = Number(process.env.PAPER_QUERIES ?? 1e7);
const RUNS = Number(process.env.PAPER_RUNS ?? 3);
const AREA = Number(process.env.PAPER_AREA ?? 512);
const SEEDS = Number(process.env.PAPER_SEEDS ?? 20);
const FRAMES = process.env.PAPER_FRAMES !== '0';
const OUT = process.env.PAPER_OUT ?? join(import.meta.dirname, '..', 'docs');
const root = join(import.meta.dirname, '..');

const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;
const md: string[] = [];
const say = (...lines: string[]) => {
  for (const l of lines) console.log(l);
  md.push(...lines);
};

// Table 2: initialisation, and 10^7 brick retrievals at random points of a 100 x 100 grid.
let s = 12345;
const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
const POINTS = 1 << 20;
const pointsIn = (size: number) => {
  const xs = new Float64Array(POINTS), ys = new Float64Array(POINTS);
  for (let k = 0; k < POINTS; k++) (xs[k] = rand() * size), (ys[k] = rand() * size);
  return [xs, ys] as const;
};
const grid = pointsIn(100), cold = pointsIn(2 ** 22);
let sink = 0;
function retrievals(wall: Wall, [xs, ys]: readonly [Float64Array, Float64Array]): number {
  const out = wall.brickAt(0.5, 0.5);
  let sum = 0;
  const t0 = performance.now();
  for (let k = 0; k < QUERIES; k++) {
    const p = k & (POINTS - 1);
    sum += wall.brickInto(xs[p]!, ys[p]!, out).random;
  }
  sink += sum;
  return performance.now() - t0;
}
const ALGORITHMS = [
  { name: 'NP', make: () => appendixA(100, 1, Infinity), paper: [2.1, 790] },
  { name: 'NPD (n = 2)', make: () => appendixA(100, 1, 2), paper: [2.5, 790] },
  { name: 'P', make: () => createWall({ seed: 1, maxLine: Infinity }), paper: [0, 3320] },
  { name: 'PD (n = 2)', make: () => createWall({ seed: 1, maxLine: 2 }), paper: [0, 3726] },
];
const rows = ALGORITHMS.map((a) => ({ ...a, init: [] as number[], time: [] as number[] }));
for (let run = 0; run < RUNS; run++) {
  // Interleaved, so that drift on a shared machine hits every row alike.
  for (const r of rows) {
    const t0 = performance.now();
    const wall = r.make();
    r.init.push(performance.now() - t0);
    r.time.push(retrievals(wall, grid));
  }
}
const coldRows = ['P', 'PD (n = 2)'].map((name) => {
  const maxLine = name === 'P' ? Infinity : 2;
  const t = Array.from({ length: RUNS }, () => retrievals(createWall({ seed: 1, maxLine }), cold));
  return { name: `${name} cold (2^22 x 2^22 cells)`, time: median(t) };
});
const np = median(rows[0]!.time);
const scale = 1e7 / QUERIES;
say(
  '# The paper\'s comparisons, reproduced',
  '',
  'Written by `npm run bench:paper` (bench/paper.ts) on the machine that ran it; rerun it to regenerate every table and figure below. The baselines are in `src/baselines/` (docs/BASELINES.md).',
  '',
  `## Table 2: brick retrievals on the CPU`,
  '',
  `${QUERIES.toExponential(0)} retrievals (\`brickInto\`) at random points of a 100 x 100 grid, median of ${RUNS} interleaved runs, Node ${process.versions.node}; times scaled to 10^7. NP and NPD are Appendix A on a 100 x 100 period, answered from its precomputed grid through the same brick code (\`wallOfGrid\`), P and PD \`createWall\`. The cold rows spread the queries over 2^22 x 2^22 cells, where no block is solved twice: the stateless cost the paper's C++ pays.`,
  '',
  '| algorithm | initialisation ms | ms for 10^7 | x NP | paper: initialisation ms | paper: ms for 10^7 | paper: x NP |',
  '| --- | --- | --- | --- | --- | --- | --- |',
  ...rows.map((r) => `| ${r.name} | ${median(r.init).toFixed(2)} | ${(median(r.time) * scale).toFixed(0)} | ${(median(r.time) / np).toFixed(2)} | ${r.paper[0]} | ${r.paper[1]} | ${(r.paper[1]! / 790).toFixed(1)} |`),
  ...coldRows.map((r) => `| ${r.name} | 0 | ${(r.time * scale).toFixed(0)} | ${(r.time / np).toFixed(2)} | | | |`),
  '',
);

// Fig. 22: vertical line lengths, NPD and the tileable wall (one period, on the torus) against PD (the same area, lines followed whole).
const bar = (title: string, series: { name: string; share: number[]; colour: string }[], mark: number): string => {
  const n = Math.max(mark + 1, ...series.map((x) => x.share.length - 1));
  const W = 480, H = 220, left = 40, bottom = 30, top = Math.max(...series.flatMap((x) => x.share.slice(1)));
  const bw = (W - left - 10) / n;
  const parts = [`<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`, `<rect width="${W}" height="${H}" fill="white"/>`, `<text x="${left}" y="14" font-size="12">${title}</text>`];
  for (let k = 1; k <= n; k++) {
    series.forEach((x, c) => {
      const h = ((H - bottom - 30) * (x.share[k] ?? 0)) / top;
      parts.push(`<rect x="${(left + (k - 1) * bw + c * (bw / series.length) + 1).toFixed(1)}" y="${(H - bottom - h).toFixed(1)}" width="${(bw / series.length - 2).toFixed(1)}" height="${h.toFixed(1)}" fill="${x.colour}"><title>${x.name}, length ${k}: ${((x.share[k] ?? 0) * 100).toFixed(1)} %</title></rect>`);
    });
    parts.push(`<text x="${(left + (k - 0.5) * bw).toFixed(1)}" y="${H - bottom + 14}" text-anchor="middle">${k}</text>`);
  }
  // The marker starts below the legend (top right), so the two never overlap.
  parts.push(`<line x1="${left + mark * bw}" x2="${left + mark * bw}" y1="${26 + 14 * series.length}" y2="${H - bottom}" stroke="#1565c0" stroke-dasharray="4 3"/>`, `<text x="${left + mark * bw + 3}" y="${H - bottom - 6}" fill="#1565c0">n = ${mark}</text>`);
  parts.push(`<text x="4" y="${H - bottom}">0</text><text x="4" y="40">${(top * 100).toFixed(0)} %</text><text x="${W / 2}" y="${H - 4}" text-anchor="middle">line length (cells)</text>`);
  series.forEach((x, c) => parts.push(`<rect x="${W - 150}" y="${20 + 14 * c}" width="10" height="10" fill="${x.colour}"/><text x="${W - 136}" y="${29 + 14 * c}">${x.name}</text>`));
  parts.push('</svg>');
  return parts.join('\n');
};
const shares = (lengths: number[]) => {
  const c: number[] = [0];
  for (const n of lengths) c[n] = (c[n] ?? 0) + 1;
  for (let k = 0; k < c.length; k++) c[k] ??= 0;
  const total = lengths.length;
  return { counts: c, share: c.map((v) => v / total), total };
};
mkdirSync(OUT, { recursive: true });
say('## Fig. 22: line lengths, NPD against PD', '', `Vertical lines (runs of vertical tiles up a column) over ${AREA} x ${AREA} cells, seed 1: NPD is one period of Appendix A on the cyclic dappled tiling of [7], counted on the torus; PD is \`createWall\` over the same area, every line that crosses it followed whole; the tileable wall (\`createTileableWall\`: PD closed onto a torus) one period, counted on the torus. Share of lines of each length.`, '');
const torusRuns = (w: Wall) => lineRuns(Uint8Array.from({ length: AREA * AREA }, (_, k) => +(w.tile(k % AREA, Math.floor(k / AREA)).orientation === 'vertical')), AREA, AREA, true).vertical;
for (const n of [3, 4, 5, 10]) {
  const a = shares(torusRuns(appendixA(AREA, 1, n)));
  const t = shares(torusRuns(createTileableWall({ width: AREA, height: AREA, seed: 1, maxLine: n })));
  const pd = countLines(createWall({ seed: 1, maxLine: n }), { i0: 0, j0: 0, width: AREA, height: AREA });
  const pdLengths = pd.vertical.flatMap((count, k) => Array(count).fill(k) as number[]);
  const b = shares(pdLengths);
  const file = `fig22-n${n}.svg`;
  writeFileSync(join(OUT, file), bar(`Fig. 22, n = ${n}: vertical line lengths`, [{ name: 'PD (procedural)', share: b.share, colour: '#c0392b' }, { name: 'NPD (Appendix A)', share: a.share, colour: '#7f8c8d' }, { name: 'tileable (PD on a torus)', share: t.share, colour: '#2e86c1' }], n));
  say(`### n = ${n}`, '', `![Fig. 22, n = ${n}](${file})`, '', '| length | PD lines | PD share | NPD lines | NPD share | tileable lines | tileable share |', '| --- | --- | --- | --- | --- | --- | --- |');
  for (let k = 1; k <= Math.max(b.share.length, a.share.length, t.share.length) - 1; k++) say(`| ${k} | ${b.counts[k] ?? 0} | ${(((b.share[k] ?? 0)) * 100).toFixed(1)} % | ${a.counts[k] ?? 0} | ${((a.share[k] ?? 0) * 100).toFixed(1)} % | ${t.counts[k] ?? 0} | ${((t.share[k] ?? 0) * 100).toFixed(1)} % |`);
  const ratio = (x: number[], k: number) => ((x[k] ?? 0) / (x[k - 1] || 1)).toFixed(2);
  say('', `Share at n over share at n - 1 (above 1: a pile at n): PD ${ratio(b.share, n)}, NPD ${ratio(a.share, n)}, tileable ${ratio(t.share, n)}; at n - 1: PD ${ratio(b.share, n - 1)}, NPD ${ratio(a.share, n - 1)}, tileable ${ratio(t.share, n - 1)}.`, '');
}

// Fig. 12: the sequential tiling's longest lines along its sides, by colours.
say('## Fig. 12: long lines along the sides of the sequential tiling', '', `The sequential tiling of [2] on 100 x 100 cells inside a random border, ${SEEDS} seeds, medians: its last cell of each row is forced by the right border (vertical with probability (colours - 1) / colours), and the last two rows by the bottom one. Against it, the procedural wall without dapping (P) over 100 x 100 cells, lines followed whole.`, '', '| colours | sequential: right column | sequential: bottom row | sequential: any other column | P: any column |', '| --- | --- | --- | --- | --- |');
for (const colors of [3, 5, 10]) {
  const right: number[] = [], bottomRow: number[] = [], inner: number[] = [], proc: number[] = [];
  for (let seed = 0; seed < SEEDS; seed++) {
    const r = createRandom(seed * 101 + colors);
    const o = orientations(sequentialTiling(100, 100, colors, randomBorder(100, 100, colors, false, r), r));
    const column = (i: number) => Math.max(0, ...lineRuns(Array.from({ length: 100 }, (_, j) => o[j * 100 + i]!), 1, 100, false).vertical);
    right.push(column(99));
    inner.push(Math.max(...Array.from({ length: 99 }, (_, i) => column(i))));
    bottomRow.push(Math.max(0, ...lineRuns(o.subarray(0, 100), 100, 1, false).horizontal));
    proc.push(countLines(createWall({ seed, colors, maxLine: Infinity }), { i0: 0, j0: 0, width: 100, height: 100 }).vertical.length - 1);
  }
  say(`| ${colors} | ${median(right)} | ${median(bottomRow)} | ${median(inner)} | ${median(proc)} |`);
}
say('');

// Where the cyclic dappled tiling of [7] fails.
say('## The dappled tiling of [7]: where it fails', '', `${SEEDS * 5} random 2-colourings per cell, each dappled with both limits n; the share left with a run over n. Plain (a rectangle) and cyclic (a torus, the runs that start a row or a column capped one short). Appendix A's NPD retries from the next random grid until one is valid (256 tries), and uses the checkerboard for n = 1; that is why \`createTileableWall\` no longer uses it (a 2048 x 2048 period with n = 2 almost never succeeds).`, '', '| size | n | plain fails | cyclic fails |', '| --- | --- | --- | --- |');
for (const size of [16, 100]) for (const n of [1, 2, 3, 4, 5]) {
  let plain = 0, cyclic = 0;
  const tries = SEEDS * 5;
  for (let seed = 0; seed < tries; seed++) {
    const init = randomOrientations(size, size, createRandom(seed));
    plain += +(dapple(init, size, size, { horizontal: n, vertical: n }, false).violations > 0);
    cyclic += +(dapple(init, size, size, { horizontal: n, vertical: n }, true).violations > 0);
  }
  say(`| ${size} x ${size} | ${n} | ${((100 * plain) / tries).toFixed(0)} % | ${((100 * cyclic) / tries).toFixed(0)} % |`);
}
say('');

// Beyond the paper: odd n without the bump at n. Each attempt is a dapping the core can
// be given (src/core/dapping.ts), measured as Fig. 22 is.
say('## Odd n without the bump: what was tried', '', `For odd n the procedural dapping makes every checkerboard the same type; an earlier note expected a bump in its histogram at n from that. Measured here, the histogram decreases for every n, odd or even, with a kink at n where the ratio of successive shares rises (even n as much as odd n). Each construction below is measured over ${AREA} x ${AREA} cells, seed 1, vertical and horizontal lines followed whole: the longest line, and the ratios of successive shares, at n - 1 (share n - 1 over share n - 2) and at n (share n over share n - 1); a geometric histogram has them equal, a bump has the second above 1. The last column is the ratio at n for runs of same-orientation tiles of both orientations along rows and columns inside the area, the count docs/ALGORITHM.md pins.`, '', '| n | construction | longest line | lines: ratio at n - 1 | lines: ratio at n | tile runs: ratio at n |', '| --- | --- | --- | --- | --- | --- |');
for (const n of [3, 4, 5, 6, 7]) {
  const attempts: [string, Dapping][] = n % 2 === 0 ? [['the paper (even n): P = n / 2, both checkerboard types', dappingFor(n)]] : [
    ['the paper: P = (n + 1) / 2, one checkerboard type', dappingFor(n)],
    ['P = (n + 1) / 2, both checkerboard types (as for even n)', { kind: 'diagonal', period: (n + 1) / 2, fixedType: false }],
    ['the even dapping of n - 1: P = (n - 1) / 2, both types', dappingFor(n - 1)],
  ];
  for (const [name, dapping] of attempts) {
    const wall = wallFrom(1, 4, n, brickParams(createBlocks({ colors: 4, dapping, key: hashKey(1, 0) }), 1));
    const c = countLines(wall, { i0: 0, j0: 0, width: Math.min(AREA, 768), height: Math.min(AREA, 768) });
    const all = c.vertical.map((v, k) => v + (c.horizontal[k] ?? 0));
    const ratio = (h: number[], k: number) => ((h[k] ?? 0) / ((h[k - 1] ?? 0) || 1)).toFixed(2);
    // Runs of same-orientation tiles, both orientations along rows and columns (what docs/ALGORITHM.md pins), inside the area.
    const side = Math.min(AREA, 768);
    const o = Uint8Array.from({ length: side * side }, (_, k) => +(wall.tile(k % side, Math.floor(k / side)).orientation === 'vertical'));
    const runs = [lineRuns(o, side, side, false), lineRuns(o.map((v) => 1 - v), side, side, false)].flatMap((r) => [...r.vertical, ...r.horizontal]);
    const tiles = shares(runs).counts;
    say(`| ${n} | ${name} | ${c.longest} | ${ratio(all, n - 1)} | ${ratio(all, n)} | ${ratio(tiles, n)} |`);
  }
}
say('', 'The paper\'s construction already decreases for odd n, and its kink at n is no larger than even n\'s. Both checkerboard types (as for even n) smooth the kink but let a run of n + 1 through: a row can leave a checkerboard of one type on a horizontal tile and, n - 1 free cells on, enter one of the other type on a horizontal tile. The even dapping of n - 1 has no kink at n because it stops at n - 1. Removing the kink while reaching n needs the free cells next to a checkerboard to depend on the next checkerboard\'s type, which the 2 x 2 solver of a free block does not see; no such construction was found in this work.', '');

// Table 1: frames per second in headless Chromium (bench/frames.ts, its Table 1 only).
if (FRAMES) {
  const out = execFileSync('node', ['--import', 'tsx', join(root, 'bench', 'frames.ts')], { cwd: root, encoding: 'utf8', env: { ...process.env, BENCH_PART_RUNS: '0' } });
  const table = out.split('\n').filter((l) => /^\| (size|---|\d+x\d+) /.test(l));
  const device = /^device: (.*)$/m.exec(out)?.[1] ?? 'unknown';
  say('## Table 1: frames in headless Chromium', '', `Device: ${device}. The shaded view (preset castle), maxLine 2, by samples per pixel; \`npm run bench\` prints the same table with the cost of each part. On a CPU rasteriser, compare the ratios, not the frame rates.`, '', ...table, '');
}
say('## Rerun', '', '```sh', 'npm run bench:paper   # every table and figure above, into docs/', '```', '', 'Knobs: `PAPER_QUERIES`, `PAPER_RUNS`, `PAPER_AREA` (Fig. 22\'s side), `PAPER_SEEDS`, `PAPER_FRAMES=0` (skip Table 1), `PAPER_OUT` (another folder); `BENCH_ANGLE=vulkan` (or `gl`) runs Table 1 on a real GPU instead of SwiftShader, and the table names the device.');
writeFileSync(join(OUT, 'PAPER.md'), md.join('\n') + '\n');
if (sink === 42) console.log('');
