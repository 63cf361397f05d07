// The look at every distance (issue 16) in headless Chromium (SwiftShader): one
// antialiased sample against the truth (the same look at 8x the resolution,
// box-filtered), each feature's resolution independence, point samples with
// `antialias: false`, colours kept, and no preset clipping.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';

type Errors = { aa: number; point: number; point8: number };
declare global {
  interface Window {
    filterTest: {
      ready: boolean;
      errors(preset: string, scale: number): Errors;
      features(scale: number): Record<string, { aa: number; point: number }>;
      edges(): { point: number; aa: number; total: number };
      colours(): { stone: number; mortar: number; checked: [number, number] };
      clipping(): Record<string, number>;
    };
  }
}

/** The filter page, ready; the errors it shows. */
const openFilterPage = (page: Page) => open(page, '/pages/filter.html', () => window.filterTest?.ready, { console: ['error', 'warning'] });

test('one antialiased sample is nearer the 8x box-filtered truth than one point sample, and than 8 point samples', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = await openFilterPage(page);
  for (const preset of ['castle', 'cobblestone', 'magma']) {
    for (const scale of [1.5, 4, 16]) {
      const e = await page.evaluate(([p, s]) => window.filterTest.errors(p, s), [preset, scale] as const);
      console.log(`${preset} at ${scale} px/cell: ${JSON.stringify(e)}`);
      expect(e.aa, `${preset} at ${scale}: antialiased vs point`).toBeLessThanOrEqual(0.45 * e.point);
      expect(e.aa, `${preset} at ${scale}: antialiased vs 8 point samples`).toBeLessThanOrEqual(e.point8);
    }
  }
  expect(errors).toEqual([]);
});

test('each feature alone: antialiased nearer the truth than point-sampled, at 4 and 16 px per cell (the look does not change with resolution)', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = await openFilterPage(page);
  for (const scale of [4, 16]) {
    const r = await page.evaluate((s) => window.filterTest.features(s), scale);
    console.log(`features at ${scale} px/cell: ${JSON.stringify(r)}`);
    for (const [feature, e] of Object.entries(r)) {
      // (0.3: the floor of a feature too smooth to alias, whose two errors are both about 0.)
      expect(e.aa, `${feature} at ${scale}`).toBeLessThanOrEqual(0.5 * e.point + 0.3);
    }
  }
  expect(errors).toEqual([]);
});

test('antialias: false point-samples: every pixel of a plain albedo is the mortar or a stone colour; antialiased edges blend', async ({ page }) => {
  const errors = await openFilterPage(page);
  const r = await page.evaluate(() => window.filterTest.edges());
  console.log(`edge pixels: ${JSON.stringify(r)}`);
  expect(r.point).toBe(0);
  expect(r.aa).toBeGreaterThan(0.05 * r.total);
  expect(errors).toEqual([]);
});

test('colours kept: a flat lit stone shows its palette colour, the middle of a gap its mortar colour; no preset clips over 3 % at 4 samples', async ({ page }) => {
  const errors = await openFilterPage(page);
  const c = await page.evaluate(() => window.filterTest.colours());
  console.log(`colours: ${JSON.stringify(c)}`);
  expect(c.checked[0]).toBeGreaterThan(200);
  expect(c.checked[1]).toBeGreaterThan(20);
  // The specular lobe of a flat face adds up to 4/255 at castle's roughness.
  expect(c.stone).toBeLessThanOrEqual(5);
  expect(c.mortar).toBeLessThanOrEqual(2);
  const clip = await page.evaluate(() => window.filterTest.clipping());
  console.log(`clipped: ${JSON.stringify(clip)}`);
  for (const [name, share] of Object.entries(clip)) expect(share, name).toBeLessThanOrEqual(0.03);
  expect(errors).toEqual([]);
});
