// npm run bench (part): what parallax costs (issue 32; docs/SHADING.md, "Relief in depth"):
// wallMaterial on WebGLRenderer, a castle wall seen 72 degrees from its normal at 2.5 m
// filling the view (pages/games.ts parallaxMs), without parallax and with 4, 8 and 16
// steps, frames interleaved in one run: medians and ratios to no parallax.
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';

const SIZES = (process.env.BENCH_PARALLAX_SIZES ?? '640x360,1280x720').split(',').map((s) => s.split('x').map(Number) as [number, number]);
const FRAMES = Number(process.env.BENCH_PARALLAX_FRAMES ?? 7);

const server = await serve('WALL_BENCH_PORT');
const browser = await launchChromium(process.env.BENCH_ANGLE ?? 'swiftshader');
try {
  const page = await browser.newPage();
  await page.goto(server.origin + '/pages/games.html');
  await page.waitForFunction(() => (window as unknown as { gamesTest?: { ready: boolean } }).gamesTest?.ready);
  const median = (t: number[]) => [...t].sort((a, b) => a - b)[Math.floor(t.length / 2)]!;
  console.log(`\nParallax (wallMaterial on WebGLRenderer, castle, depth 0.15): a wall seen 72 degrees from its normal at 2.5 m, frame ms from the draw to a 1-pixel read-back (median of ${FRAMES} interleaved frames)`);
  console.log('| size | parallax | frame ms | x no parallax |');
  console.log('| --- | --- | --- | --- |');
  for (const [w, h] of SIZES) {
    const r = await page.evaluate(([w, h, n]) => (window as any).gamesTest.parallaxMs(w, h, n) as Record<string, number[]>, [w, h, FRAMES] as const);
    const base = median(r['no parallax']!);
    for (const [name, t] of Object.entries(r)) console.log(`| ${w}x${h} | ${name} | ${median(t).toFixed(1)} | ${(median(t) / base).toFixed(2)} |`);
  }
} finally {
  await browser.close();
  await server.close();
}
