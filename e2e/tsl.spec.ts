// stochastic-wall/tsl on three's WebGPURenderer, both backends, against wallMaterial on
// WebGLRenderer: the same scene, the same picture; uniforms change it without compiling.
import { test, expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';

type Comparison = { meanA: number; meanB: number; meanDifference: number; pixelDifference: number };
declare global {
  interface Window {
    tslTest: {
      ready: boolean;
      against(backend: string, options: object): Promise<Comparison>;
      programs(backend: string): Promise<{ firstDraw: number; afterUniforms: number; newFeatures: number; pictureChanged: number; fromScratch: number }>;
      mismatch(): Promise<string[]>;
      brickNode(backend: string, c: object): Promise<{ checked: number; bad: number; first: string }>;
      readme(code: string): Promise<{ backend: string; distinct: number; mean: number; frames: number }>;
    };
  }
}

async function open(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/e2e/pages/tsl.html');
  await page.waitForFunction(() => window.tslTest?.ready, undefined, { timeout: 60_000 }).catch(() => {
    throw new Error(`TSL page did not start: ${errors.join('; ')}`);
  });
}

for (const backend of ['webgpu', 'webgl2']) {
  test(`wallNodeMaterial on WebGPURenderer (${backend}) draws wallMaterial's picture: within 2/255 mean luminance, castle and magma`, async ({ page }) => {
    test.setTimeout(180_000);
    await open(page);
    for (const options of [{ seed: 3, scale: 6 }, { seed: 4, scale: 5, shading: 'magma', maxLine: 2 }]) {
      const r = await page.evaluate(({ backend, options }) => window.tslTest.against(backend, options), { backend, options });
      console.log(`${backend} ${JSON.stringify(options)}: WebGL ${r.meanA.toFixed(2)}, TSL ${r.meanB.toFixed(2)}, mean difference ${r.meanDifference.toFixed(3)}, per pixel ${r.pixelDifference.toFixed(3)}`);
      expect(r.meanA).toBeGreaterThan(20);
      expect(r.meanDifference).toBeLessThanOrEqual(2);
    }
  });

  test(`wallBrick, the TSL node function, in a node material of our own (${backend}): the core's bricks at every pixel centre, near 0 and near 2^23`, async ({ page }) => {
    test.setTimeout(120_000);
    await open(page);
    for (const c of [{ seed: 7, colors: 5, maxLine: 3, scale: 8, origin: [0, 0] }, { seed: 2 ** 20, colors: 4, maxLine: Infinity, scale: 16, origin: [2 ** 23 - 64, -(2 ** 23) + 8] }]) {
      const r = await page.evaluate(({ backend, c }) => window.tslTest.brickNode(backend, { ...c, maxLine: c.maxLine ?? Infinity }), { backend, c: { ...c, maxLine: c.maxLine === Infinity ? null : c.maxLine } });
      expect(r.first, JSON.stringify(c)).toBe('');
      expect(r.checked).toBeGreaterThan(3900);
    }
  });

  test(`wallNodeMaterial (${backend}): seed, colours, scale, origin and shading change by uniform, compiling nothing`, async ({ page }) => {
    test.setTimeout(180_000);
    await open(page);
    const r = await page.evaluate((b) => window.tslTest.programs(b), backend);
    console.log(`${backend}: ${JSON.stringify(r)}`);
    expect(r.firstDraw).toBeGreaterThan(0);
    expect(r.afterUniforms).toBe(0);
    expect(r.pictureChanged).toBeGreaterThan(5);
    // Every changed uniform took effect: a material made with the new options draws the same.
    expect(r.fromScratch).toBe(0);
    expect(r.newFeatures).toBeGreaterThan(0);
  });
}

test('wallMaterial and wallShaderMaterial under WebGPURenderer say once that stochastic-wall/tsl is the one to use', async ({ page }) => {
  await open(page);
  const said = await page.evaluate(() => window.tslTest.mismatch());
  expect(said).toHaveLength(2);
  expect(said[0]).toMatch(/wallMaterial is for WebGLRenderer.*Use wallNodeMaterial from stochastic-wall\/tsl/);
  expect(said[1]).toMatch(/wallShaderMaterial is for WebGLRenderer/);
});

for (const gpu of [true, false]) {
  test(`README's WebGPU example runs ${gpu ? 'on WebGPU' : 'on WebGL2 where WebGPU is missing'} and draws a lit wall`, async ({ page }) => {
    test.setTimeout(120_000);
    // Without WebGPU: navigator.gpu hidden before the page's scripts run.
    if (!gpu) await page.addInitScript(() => Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined }));
    await open(page);
    const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
    const code = /```ts webgpu\n([\s\S]*?)```/.exec(readme)![1]!;
    const r = await page.evaluate((c) => window.tslTest.readme(c), code);
    console.log(`README WebGPU example: ${JSON.stringify(r)}`);
    expect(r.backend).toBe(gpu ? 'webgpu' : 'webgl2');
    expect(r.distinct).toBeGreaterThan(1000);
    expect(r.mean).toBeGreaterThan(40);
    expect(r.mean).toBeLessThan(200);
    if (!gpu) expect(r.frames).toBeGreaterThan(0);
  });
}
