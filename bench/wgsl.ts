// npm run bench (part): what the WGSL library costs against the GLSL one on the same
// fragment kernels (pages/wgsl-cost.ts; docs/WGSL.md, "What the WGSL costs"): WebGL2 and
// WebGPU in the same page, frames interleaved; the WGSL as stochastic-wall/wgsl ships it
// (min, max and clamp as selects) and as shaders/*.wgsl write it (the built-ins).
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';

const [W, H] = (process.env.BENCH_WGSL_SIZE ?? '640x360').split('x').map(Number) as [number, number];
const FRAMES = Number(process.env.BENCH_WGSL_FRAMES ?? 7);

const server = await serve('WALL_BENCH_PORT');
const browser = await launchChromium(process.env.BENCH_ANGLE ?? 'swiftshader');
try {
  const page = await browser.newPage();
  await page.goto(server.origin + '/pages/wgsl-cost.html');
  await page.waitForFunction(() => (window as unknown as { wgslCost?: { ready: boolean } }).wgslCost?.ready, null, { timeout: 120_000 });
  const r = await page.evaluate(([w, h, n]) => (window as any).wgslCost.costs(w, h, n) as Record<string, { glsl: number; shipped: number; builtIns: number }>, [W, H, FRAMES] as const);
  console.log(`\nWhat the WGSL costs: the same fragment kernel over ${W}x${H} in GLSL (WebGL2) and in WGSL (WebGPU), as shipped (min, max, clamp as selects) and with WGSL's built-ins; castle's features; frame ms, median of ${FRAMES} interleaved frames`);
  console.log('| kernel | GLSL ms | WGSL as shipped ms | x GLSL | WGSL, built-ins ms | x GLSL |');
  console.log('| --- | --- | --- | --- | --- | --- |');
  for (const [name, t] of Object.entries(r)) console.log(`| ${name} | ${t.glsl.toFixed(1)} | ${t.shipped.toFixed(1)} | ${(t.shipped / t.glsl).toFixed(2)} | ${t.builtIns.toFixed(1)} | ${(t.builtIns / t.glsl).toFixed(2)} |`);
} finally {
  await browser.close();
  await server.close();
}
