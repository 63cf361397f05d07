// The look of §3.2 in headless Chromium (SwiftShader): presets (distinct, stable:
// byte-exact snapshots, updated on purpose with --update-snapshots), parameters that
// change only what they should, normals against finite differences of the height,
// and supersampling that shares the structure yet equals per-sample evaluation.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';

type Locality = { changed: number; maxDistance: number; nearChanged: number; nearCount: number; farChanged: number; farCount: number };
type Normals = { compared: number; steep: number; worst: number; p99: number; unit: number };
declare global {
  interface Window {
    shadingTest: {
      ready: boolean;
      presetPictures(): Record<string, { png: string; distinct: number; differs: Record<string, number> }>;
      locality(a: object, b: object, view: string, near: number, far: number): Locality;
      sharedEqualsPerSample(): Record<string, number>;
      aliasing(): Record<number, number>;
      featuresCompileOut(): Record<string, number>;
      normals(preset: string, origin: [number, number]): Normals;
      normalView(preset: string): number;
      toneMap(x: number, y: number): { checked: number; worst: number };
      stampMap(): { black: number; disc: number };
      repaintedMap(): { before: number[]; after: number[] };
      badMaps(): string[];
    };
  }
}

/** The shading page, ready; the errors it shows. */
const openShadingPage = (page: Page) => open(page, '/pages/shading.html', () => window.shadingTest?.ready, { console: ['error', 'warning'] });

test('every preset renders, is not constant, differs from every other, and matches its snapshot', async ({ page }) => {
  const errors = await openShadingPage(page);
  const r = await page.evaluate(() => window.shadingTest.presetPictures());
  expect(Object.keys(r)).toEqual(['castle', 'ashlar', 'cobblestone', 'flagstone', 'magma', 'mosaic', 'stainedGlass']);
  for (const [name, p] of Object.entries(r)) {
    expect(p.distinct, name).toBeGreaterThan(200);
    for (const [other, share] of Object.entries(p.differs)) expect(share, `${name} vs ${other}`).toBeGreaterThan(0.5);
    expect(Buffer.from(p.png.slice(p.png.indexOf(',') + 1), 'base64')).toMatchSnapshot(`preset-${name}.png`, { threshold: 0, maxDiffPixels: 0 });
  }
  expect(errors).toEqual([]);
});

// A castle wall without the features that reach far from an edge (scratches) or bite
// into it (chips), with a wide gap: what the mortar width may change is then within
// half the widest gap (noise 0.3), the bevel and the highlight (1.5 bevels) of a side.
const BASE = { mortarWidth: 0.15, mortarNoise: 0.3, chips: 0, scratches: 0, bevel: 0.1 };

test('the mortar width changes pixels near the edges only; the palette changes the stones, not the mortar', async ({ page }) => {
  await openShadingPage(page);
  const reach = 0.5 * 0.25 * 1.3 + 1.5 * 0.1 + 1 / 64;
  const m = await page.evaluate(([a, b, r]) => window.shadingTest.locality(a, b, 'shaded', 0, r), [BASE, { ...BASE, mortarWidth: 0.25 }, reach] as const);
  console.log(`mortar width: ${JSON.stringify(m)}`);
  expect(m.changed).toBeGreaterThan(300);
  expect(m.maxDistance).toBeLessThan(reach);
  expect(m.farCount).toBeGreaterThan(400);
  expect(m.farChanged).toBe(0);
  // Within the narrowest half gap (noise -30 %), less a pixel, every pixel is mortar.
  const mortar = 0.5 * 0.15 * 0.7 - 1 / 64;
  const palette = [{ color: [0.9, 0.1, 0.1], weight: 1 }, { color: [0.1, 0.9, 0.1], weight: 1 }];
  const p = await page.evaluate(([a, b, n]) => window.shadingTest.locality(a, b, 'shaded', n, 0.3), [BASE, { ...BASE, palette }, mortar] as const);
  console.log(`palette: ${JSON.stringify(p)}`);
  expect(p.nearCount).toBeGreaterThan(100);
  expect(p.nearChanged).toBe(0);
  expect(p.farCount).toBeGreaterThan(400);
  expect(p.farChanged).toBe(p.farCount);
});

test('the normal is unit length and agrees with finite differences of the height, near the origin and far from it', async ({ page }) => {
  await openShadingPage(page);
  for (const preset of ['castle', 'cobblestone', 'flagstone']) {
    expect(await page.evaluate((p) => window.shadingTest.normalView(p), preset), preset).toBeLessThan(0.02);
    for (const origin of [[0, 0], [4194304, -4194304]] as [number, number][]) {
      const n = await page.evaluate(([p, o]) => window.shadingTest.normals(p, o), [preset, origin] as const);
      const what = `${preset} at ${origin}`;
      console.log(`normal against finite differences, ${what}: ${JSON.stringify(n)}`);
      expect(n.compared, what).toBeGreaterThan(3000);
      expect(n.steep, what).toBeGreaterThan(100); // the rims and the stamps are compared, not just flat tops
      expect(n.unit, what).toBeLessThan(1e-5);
      expect(n.p99, what).toBeLessThan(0.01);
      expect(n.worst, what).toBeLessThan(0.05);
    }
  }
});

test('supersampling that shares the structure equals the per-sample program, and lowers aliasing', async ({ page }) => {
  await openShadingPage(page);
  const eq = await page.evaluate(() => window.shadingTest.sharedEqualsPerSample());
  expect(Object.keys(eq).length).toBe(24);
  // Float pictures: the same samples, summed in another order (the shared loop adds a
  // corner pixel's third brick last), so at most a few float32 ulps apart: a hundredth
  // of an 8-bit step.
  for (const [what, worst] of Object.entries(eq)) expect(worst, what).toBeLessThan(0.01);
  const a = await page.evaluate(() => window.shadingTest.aliasing());
  console.log(`mean absolute difference from 64 point samples: ${JSON.stringify(a)}; shared vs per-sample, worst: ${Math.max(...Object.values(eq))}/255`);
  expect(a[4]!).toBeLessThan(a[1]!);
  expect(a[16]!).toBeLessThan(a[4]!);
  expect(a[16]!).toBeLessThan(0.5 * a[1]!);
});

test('a feature whose field is 0 draws the same compiled out (as the renderer does) as compiled in', async ({ page }) => {
  await openShadingPage(page);
  const r = await page.evaluate(() => window.shadingTest.featuresCompileOut());
  expect(Object.keys(r).length).toBe(33);
  for (const [feature, worst] of Object.entries(r)) expect(worst, feature).toBe(0);
});

test('a tone map colours each brick from the map under its centre, near 0 and 2^23 away; a stamp map shapes the dabs', async ({ page }) => {
  const errors = await openShadingPage(page);
  for (const [x, y] of [[10.25, -4.5], [8386000.25, -8388000.5]] as [number, number][]) {
    const t = await page.evaluate(([x, y]) => window.shadingTest.toneMap(x, y), [x, y] as [number, number]);
    expect(t.checked, `${x}, ${y}`).toBeGreaterThan(1500);
    expect(t.worst, `${x}, ${y}`).toBeLessThanOrEqual(2);
  }
  // The same canvas, repainted and set again, is uploaded again.
  const m = await page.evaluate(() => window.shadingTest.repaintedMap());
  expect(m.before[0]).toBeGreaterThan(200);
  expect(m.before[1]).toBeLessThan(20);
  expect(m.after[0]).toBeLessThan(20);
  expect(m.after[1]).toBeGreaterThan(200);
  const s = await page.evaluate(() => window.shadingTest.stampMap());
  expect(s.black).toBe(0);
  expect(s.disc).toBeGreaterThan(1000);
  expect(await page.evaluate(() => window.shadingTest.badMaps())).toEqual([
    'RangeError: toneMap.image must be an image, canvas, ImageBitmap, ImageData or video frame, or null, got the string "wall.png"',
    'RangeError: toneMap.cells must be an integer in [1, 4096], got 0',
    'RangeError: unknown option "scale": toneMap takes image, cells',
    'RangeError: stampMap must be an image, canvas, ImageBitmap, ImageData or video frame, or null, got an object',
    'RangeError: stampMap has no pixels (0 x 0): wait for the image to load',
  ]);
  expect(errors).toEqual([]);
});
