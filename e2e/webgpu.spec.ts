// The WGSL library (stochastic-wall/wgsl) against the TypeScript core in headless
// Chromium's WebGPU (SwiftShader): compute shaders write tiles and bricks to a storage
// buffer, compared bit for bit with the core, as conformance.spec.ts does for the GLSL.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';
type Difference = { max: number; mean: number; distinct: number };
import { type Harness, expectArbitraryScale, expectBricks, expectTiles, TILE_CASES, tileTitle } from './cases.js';

declare global {
  interface Window {
    wallGpu: Harness & {
      adapter: { vendor: string; architecture: string };
      views(c: object): Promise<Difference>;
      over(c: object): Promise<Difference>;
      laid(c: object): Promise<{ total: number; mismatches: number; holes: number; first: string }>;
      tileable(c: object): Promise<{ total: number; mismatches: number; holes: number; first: string }>;
    };
  }
}

/** The webgpu page, ready; the errors it shows. */
const openWebgpuPage = (page: Page) => open(page, '/pages/webgpu.html', () => window.wallGpu?.ready, { hint: 'Chromium needs --enable-unsafe-webgpu and an http page' });

test('WebGPU runs here, on SwiftShader', async ({ page }) => {
  await openWebgpuPage(page);
  const a = await page.evaluate(() => window.wallGpu.adapter);
  console.log(`WebGPU adapter: ${a.vendor} ${a.architecture}`);
  expect(a.vendor).not.toBe('');
});

for (const c of TILE_CASES) {
  test(`WGSL ${tileTitle(c)}`, async ({ page }) => {
    test.setTimeout(240_000);
    await openWebgpuPage(page);
    await expectTiles(page, 'wallGpu', c);
  });
}

test('WGSL wallBrickAt equals brickAt at pixel centres, power-of-two scales and integer offsets: 100 %', async ({ page }) => {
  test.setTimeout(240_000);
  await openWebgpuPage(page);
  await expectBricks(page, 'wallGpu');
});

test('WGSL wallBrickAt at an arbitrary scale: >= 99.9 % of pixels equal, mismatches only on mortar lines', async ({ page }) => {
  test.setTimeout(120_000);
  await openWebgpuPage(page);
  await expectArbitraryScale(page, 'wallGpu');
});

// WGSL's look against GLSL's: every preset, filtered (1 and 4 samples) and point-sampled,
// at the filter tests' scales (1.5, 4 and 16 pixels per cell), and every map view. The
// two compile to one machine here (SwiftShader), where they agree to the float; another
// GPU's two compilers may round differently, hence half a level of 8 bits.
const PRESETS = ['castle', 'ashlar', 'cobblestone', 'flagstone', 'magma', 'mosaic', 'stainedGlass'];

test('WGSL wallPixel draws what the GLSL renderer draws: every preset, filtered and point-sampled, at 1.5, 4 and 16 px per cell, every view', async ({ page }) => {
  test.setTimeout(240_000);
  await openWebgpuPage(page);
  const cases: object[] = [];
  for (const preset of PRESETS) {
    for (const [samples, antialias] of [[1, true], [4, true], [1, false]] as const) for (const scale of [1.5, 4, 16]) cases.push({ preset, view: 'shaded', samples, antialias, scale });
  }
  for (const view of ['orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness']) cases.push({ preset: 'castle', view, samples: 4, antialias: true, scale: 9 });
  const out: string[] = [];
  let worst = 0;
  for (const c of cases) {
    const r = await page.evaluate((c) => window.wallGpu.views({ ...c, width: 48, height: 32, x: 10.3, y: -4.7 }), c);
    worst = Math.max(worst, r.max);
    if (!(r.max < 0.5 && r.mean < 0.01 && r.distinct > 1)) out.push(`${JSON.stringify(c)}: max ${r.max} mean ${r.mean} distinct ${r.distinct}`);
  }
  console.log(`WGSL against GLSL, ${cases.length} pictures: largest channel difference ${worst.toFixed(5)} / 255`);
  expect(out).toEqual([]);
});

test('WGSL wallViewOver filters anisotropically as the GLSL does: probes along a footprint 8 times longer than wide, 1 and 4 samples', async ({ page }) => {
  await openWebgpuPage(page);
  const out: string[] = [];
  for (const preset of ['castle', 'cobblestone', 'magma']) for (const samples of [1, 4]) for (const view of ['shaded', 'albedo', 'normal']) {
    const c = { preset, view, samples, size: 48, origin: [1000, -2000], offset: [0.25, 0.5], scale: 0.11, dx: [0.6, 0.05], dy: [0.02, 0.07] };
    const r = await page.evaluate((c) => window.wallGpu.over(c), c);
    if (!(r.max < 0.5 && r.mean < 0.01 && r.distinct > 100)) out.push(`${preset} ${view} ${samples}: max ${r.max} mean ${r.mean} distinct ${r.distinct}`);
  }
  expect(out).toEqual([]);
});

test('WGSL withOpenings: a wall laid around openings, its table bound as a texture or written in as a constant array, gives the core\'s piece at every pixel centre, near 0 and near 2^23', async ({ page }) => {
  test.setTimeout(120_000);
  await openWebgpuPage(page);
  // Power-of-two scales and dyadic offsets: the pixel centres exact in f32, as the core's points (an arbitrary scale rounds them, and a point on a mortar line may fall either side).
  for (const c of [
    { origin: [3.25, -2.5], seed: 5, colors: 5, maxLine: 3, size: 96, scale: 1 / 16, form: 'pipeline constants' },
    { origin: [2 ** 23 - 40.75, -(2 ** 23) + 33.5], seed: 9, colors: 4, maxLine: 2, size: 96, scale: 1 / 16, form: 'withConstants' },
    { origin: [-120.5, 44.25], seed: 2, colors: 7, maxLine: Infinity, size: 64, scale: 1 / 4, form: 'constant array' },
    { origin: [77.125, -3.375], seed: 5, colors: 5, maxLine: 3, size: 96, scale: 1 / 16, form: 'pipeline constants' },
    { origin: [77.125, -3.375], seed: 5, colors: 5, maxLine: 3, size: 96, scale: 1 / 16, form: 'constant array' },
  ]) {
    const r = await page.evaluate((c) => window.wallGpu.laid(c), c);
    expect(r.first, JSON.stringify(c)).toBe('');
    expect(r.mismatches).toBe(0);
    expect(r.holes).toBeGreaterThan(0.05 * r.total);
  }
});

test('WGSL withTileable: a tileable wall, its edge map bound as a texture or written in as a constant array, plain or laid around openings that repeat with it, gives the core\'s brick at every pixel centre across its periods, near 0 and near 2^23', async ({ page }) => {
  test.setTimeout(120_000);
  await openWebgpuPage(page);
  for (const c of [
    { origin: [-9.5, 13.25], width: 12, height: 8, seed: 5, colors: 5, maxLine: 3, size: 96, scale: 1 / 4, bound: true, laid: false },
    { origin: [2 ** 23 - 40.75, -(2 ** 23) + 33.5], width: 8, height: 10, seed: 9, colors: 4, maxLine: 2, size: 96, scale: 1 / 4, bound: false, laid: false },
    { origin: [-20.125, 6.5], width: 10, height: 6, seed: 2, colors: 7, maxLine: Infinity, size: 96, scale: 1 / 4, bound: true, laid: true },
    { origin: [44.25, -17.75], width: 10, height: 6, seed: 2, colors: 7, maxLine: Infinity, size: 96, scale: 1 / 4, bound: false, laid: true },
  ]) {
    const r = await page.evaluate((c) => window.wallGpu.tileable(c as never), c);
    expect(r.first, JSON.stringify(c)).toBe('');
    expect(r.mismatches).toBe(0);
    if (c.laid) expect(r.holes).toBeGreaterThan(0.03 * r.total);
  }
});
