// npm run bench (second part): frame time of the wall shader in headless Chromium at
// the paper's Table 1 sizes and sample counts, next to Worley F1 noise (3 x 3 search)
// measured in the same run, with the hash calls per pixel of the wall's structure.
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { createWall } from '../src/index.js';
import { hashCalls } from '../src/core/hash.js';

const FRAMES = Number(process.env.BENCH_FRAMES ?? 3);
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

const server = await createServer({ server: { port: 4177, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--no-sandbox', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage();
  await page.goto('http://127.0.0.1:4177/bench/pages/frames.html');
  await page.waitForFunction(() => (window as unknown as { frameBench?: { ready: boolean } }).frameBench?.ready);
  for (const maxLine of [2]) {
    console.log(`\nframe time, shaded view, maxLine ${maxLine}, median of ${FRAMES} frames; hash + next calls per sample: ${callsPerPixel(maxLine)} (Worley: 9 + 0)`);
    console.log('| size | samples | wall ms | Worley (wall hash) ms | Worley (uint PCG) ms | wall / Worley (wall hash) | wall / Worley (uint) | wall fps | paper fps (Quadro K620) |');
    console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- |');
    let renderer = '';
    for (const [w, h] of SIZES) {
      for (const s of SAMPLES) {
        const r = await page.evaluate(({ w, h, s, f, m }) => (window as any).frameBench.measure(w, h, s, f, m), { w, h, s, f: FRAMES, m: maxLine });
        renderer = r.renderer;
        const paper = PAPER[`${w}x${h}`]?.[[1, 2, 8, 16, 32].indexOf(s)] ?? '-';
        console.log(`| ${w}x${h} | ${s} | ${r.wallMs.toFixed(1)} | ${r.worleyExactMs.toFixed(1)} | ${r.worleyUintMs.toFixed(1)} | ${(r.wallMs / r.worleyExactMs).toFixed(2)} | ${(r.wallMs / r.worleyUintMs).toFixed(2)} | ${(1000 / r.wallMs).toFixed(1)} | ${paper} |`);
      }
    }
    console.log(`renderer: ${renderer}`);
  }
} finally {
  await browser.close();
  await server.close();
}
