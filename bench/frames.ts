// npm run bench (second part): frame time of the wall shader in headless Chromium at
// the paper's Table 1 sizes and sample counts, next to Worley F1 noise (3 x 3 search)
// measured in the same run, with the hash calls per pixel of the wall's structure.
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';
import { createWall } from '../src/index.js';
import { hashCalls } from '../src/core/hash.js';
import { presets } from '../src/core/shading.js';

const FRAMES = Number(process.env.BENCH_FRAMES ?? 5);
const PART_RUNS = Number(process.env.BENCH_PART_RUNS ?? 3);
const ANGLE = process.env.BENCH_ANGLE ?? 'swiftshader';
const ROW_RUNS = Number(process.env.BENCH_ROW_RUNS ?? 3);
const SIZES: [number, number][] = (process.env.BENCH_SIZES ?? '1024x768,1920x1080').split(',').map((s) => s.split('x').map(Number) as [number, number]);
const SAMPLES = (process.env.BENCH_SAMPLES ?? '1,2,8,16,32').split(',').map(Number);
const PAPER: Record<string, number[]> = { '1024x768': [520, 515, 450, 180, 148], '1920x1080': [200, 220, 187, 70, 60] };

// Hash calls per pixel: the GLSL takes the same steps as the core's solves, so the
// core's counters over pixel-like points give the shader's counts, once the core's
// table of solved blocks (src/core/blocks.ts; the shader has none) is kept from hitting:
// each point lies 128 cells (one table width) from the last.
function callsPerPixel(maxLine: number): string {
  const wall = createWall({ seed: 1, maxLine });
  hashCalls.hash = hashCalls.next = 0;
  const n = 20000;
  for (let k = 0; k < n; k++) wall.brickAt(100 + 128 * k + (k % 200) / 7.3, -40 + Math.floor(k / 200) / 7.3);
  return `${(hashCalls.hash / n).toFixed(2)} + ${(hashCalls.next / n).toFixed(2)}`;
}

const server = await serve('WALL_BENCH_PORT');
// BENCH_ANGLE picks the backend; the table names the device that ran it either way.
const browser = await launchChromium(ANGLE);

type ViewCase = { samples: number; view?: string; shading?: Record<string, number>; preset?: string; perSample?: boolean; antialias?: boolean };
const FILTER_RUNS = Number(process.env.BENCH_FILTER_RUNS ?? 5);
const LAID_RUNS = Number(process.env.BENCH_LAID_RUNS ?? 5);
const FILTER_SCALES = (process.env.BENCH_FILTER_SCALES ?? '1.5,2,4,8,16').split(',').map(Number);
try {
  const page = await browser.newPage();
  await page.goto(server.origin + '/pages/frames.html');
  await page.waitForFunction(() => (window as unknown as { frameBench?: { ready: boolean } }).frameBench?.ready);
  const wall = (w: number, h: number, c: ViewCase) => page.evaluate((o) => (window as any).frameBench.timeView(o) as number, { width: w, height: h, frames: FRAMES, ...c });
  const worley = (w: number, h: number, s: number) => page.evaluate(([w, h, s, f]) => (window as any).frameBench.worleyMs(w, h, s, f) as { exact: number; uint: number }, [w, h, s, FRAMES]);
  const renderer = await page.evaluate(() => (window as any).frameBench.rendererName() as string);
  // Warm up (the first frames after start run slower: threads spin up), untimed.
  for (let k = 0; k < 2; k++) await wall(SIZES[0]![0], SIZES[0]![1], { samples: 1 }), await worley(SIZES[0]![0], SIZES[0]![1], 1);
  console.log(`\ndevice: ${renderer}`);
  console.log(`\nTable 1: the shaded view, preset castle (every feature), maxLine 2, median of ${FRAMES} frames; hash + next calls per sample of the structure: ${callsPerPixel(2)} (Worley: 9 + 0)`);
  console.log('| size | samples | shared ms | per-sample ms | Worley (wall hash) ms | Worley (uint) ms | shared / Worley (wall hash) | shared / shared at 1 | shared fps | paper fps (Quadro K620) |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  // Each row: the shared program and Worley measured ROW_RUNS times, interleaved, and
  // their medians (drift between the two hits both alike); the per-sample reference once.
  const median = (t: number[]) => [...t].sort((a, b) => a - b)[Math.floor(t.length / 2)]!;
  for (const [w, h] of SIZES) {
    let one = 0;
    for (const s of SAMPLES) {
      const shared: number[] = [], exact: number[] = [], uint: number[] = [];
      for (let run = 0; run < ROW_RUNS; run++) {
        shared.push(await wall(w, h, { samples: s }));
        const ref = await worley(w, h, s);
        exact.push(ref.exact);
        uint.push(ref.uint);
      }
      const ms = median(shared);
      const perSample = s === 1 ? ms : await wall(w, h, { samples: s, perSample: true });
      if (s === 1) one = ms;
      const paper = PAPER[`${w}x${h}`]?.[[1, 2, 8, 16, 32].indexOf(s)] ?? '-';
      console.log(`| ${w}x${h} | ${s} | ${ms.toFixed(1)} | ${perSample.toFixed(1)} | ${median(exact).toFixed(1)} | ${median(uint).toFixed(1)} | ${(ms / median(exact)).toFixed(2)} | ${(ms / one).toFixed(2)} | ${(1000 / ms).toFixed(1)} | ${paper} |`);
    }
  }

  // What each part costs at 1 sample: the structure alone (the 'uv' view needs the whole
  // brick query), the surface with every feature off, then each feature as the
  // difference between the full look and the look without it (compiled out). Each is
  // the median of PART_RUNS runs, interleaved, so that drift hits every part alike
  // (BENCH_PART_RUNS=0 skips it: npm run bench:paper wants Table 1 only).
  if (PART_RUNS > 0) {
    const [w, h] = SIZES[0]!;
    const OFF = { mortarNoise: 0, cornerRadius: 0, chips: 0, highlight: 0, scratches: 0, stamps: 0, grain: 0, gradient: 0, tilt: 0 };
    const parts: [string, ViewCase][] = [
      ['full', { samples: 1 }],
      ['structure', { samples: 1, view: 'uv' }],
      ['base', { samples: 1, shading: OFF }],
      ...Object.keys(OFF).map((f): [string, ViewCase] => [f, { samples: 1, shading: { ...OFF, [f]: (presets.castle as unknown as Record<string, number>)[f]! } }]),
    ];
    const times: Record<string, number[]> = { worley: [] };
    for (let run = 0; run < PART_RUNS; run++) {
      times.worley!.push((await worley(w, h, 1)).exact);
      for (const [name, c] of parts) (times[name] ??= []).push(await wall(w, h, c));
    }
    const med = (name: string) => median(times[name]!);
    const ref = med('worley'), full = med('full'), structure = med('structure'), base = med('base');
    console.log(`\nCost of each part, ${w}x${h}, 1 sample, medians of ${PART_RUNS} interleaved runs (ms, and x Worley F1 with the wall hash, ${ref.toFixed(1)} ms); each feature on its own, over the surface with every feature off`);
    console.log('| part | ms | x Worley |');
    console.log('| --- | --- | --- |');
    const row = (name: string, ms: number) => console.log(`| ${name} | ${ms.toFixed(1)} | ${(ms / ref).toFixed(2)} |`);
    row('structure: brick query, rectangle (uv view)', structure);
    row('surface with every feature off, lit', base - structure);
    for (const f of Object.keys(OFF)) row(`feature ${f}`, med(f) - base);
    row('full look (castle)', full);
  }

  // Filtering (docs/SHADING.md, "Every distance"): what antialias costs, frames with and
  // without it interleaved (BENCH_FILTER_RUNS each, medians), and how near each comes
  // to the truth (pages/filter.ts: 48 x 32 pixels against the same look drawn at 8x
  // and box-filtered; mean absolute luminance error, 0 to 255).
  // Openings in view (docs/OPENINGS.md, "On the GPU"): the same view with and without
  // about 100 of them (windows: hole, lintel, sill), timed in turn.
  if (LAID_RUNS > 0) {
    const [w, h] = SIZES[0]!;
    console.log(`\nOpenings in view, ${w}x${h}, shaded castle, 32 px a cell, medians of ${LAID_RUNS} interleaved runs of ${FRAMES} frames`);
    console.log('| samples | openings in view | none ms | laid ms | laid / none |');
    console.log('| --- | --- | --- | --- | --- |');
    for (const samples of [1, 4]) {
      const t = await page.evaluate((o) => (window as any).frameBench.timeLaid(o) as { none: number[]; laid: number[]; openings: number }, { width: w, height: h, samples, frames: FRAMES, windows: 34, runs: LAID_RUNS });
      console.log(`| ${samples} | ${t.openings} | ${median(t.none).toFixed(1)} | ${median(t.laid).toFixed(1)} | ${(median(t.laid) / median(t.none)).toFixed(2)} |`);
    }
  }

  if (FILTER_RUNS > 0) {
    const [w, h] = SIZES[0]!;
    console.log(`
Filtering, ${w}x${h}, 1 sample, medians of ${FILTER_RUNS} interleaved runs`);
    console.log('| preset | antialias ms | point-sampled ms | ratio |');
    console.log('| --- | --- | --- | --- |');
    for (const preset of ['castle', 'cobblestone', 'magma']) {
      const on: number[] = [], off: number[] = [];
      for (let run = 0; run < FILTER_RUNS; run++) {
        on.push(await wall(w, h, { samples: 1, preset, antialias: true }));
        off.push(await wall(w, h, { samples: 1, preset, antialias: false }));
      }
      console.log(`| ${preset} | ${median(on).toFixed(1)} | ${median(off).toFixed(1)} | ${(median(on) / median(off)).toFixed(2)} |`);
    }
    await page.goto(server.origin + '/pages/filter.html');
    await page.waitForFunction(() => (window as unknown as { filterTest?: { ready: boolean } }).filterTest?.ready);
    console.log('\nError from the 8x box-filtered truth (mean absolute luminance, 0-255): 1 sample antialiased, 1 and 8 shared samples point-sampled');
    console.log('| preset | px per cell | antialias | point | 8 point samples | antialias / point | antialias / 8 point samples |');
    console.log('| --- | --- | --- | --- | --- | --- | --- |');
    for (const preset of ['castle', 'cobblestone', 'magma']) {
      for (const scale of FILTER_SCALES) {
        const e = await page.evaluate(([p, s]) => (window as any).filterTest.errors(p, s) as { aa: number; point: number; point8: number }, [preset, scale] as const);
        console.log(`| ${preset} | ${scale} | ${e.aa.toFixed(2)} | ${e.point.toFixed(2)} | ${e.point8.toFixed(2)} | ${(e.aa / e.point).toFixed(2)} | ${(e.aa / e.point8).toFixed(2)} |`);
      }
    }
  }
} finally {
  await browser.close();
  await server.close();
}
