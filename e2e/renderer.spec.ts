// The renderer in headless Chromium (SwiftShader): each view draws what its name says,
// every bad input is refused, dispose frees its context, a loss is survived at any
// moment, and a drawing buffer smaller than the canvas keeps the pointer mapping.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';

type Check = { checked: number; bad: number; first: string };
declare global {
  interface Window {
    rendererTest: {
      ready: boolean;
      views(x?: number, y?: number, tileable?: { width: number; height: number } | null, openings?: object[] | null): Record<string, Check>;
      facade(x: number, y: number): object[];
      seams(): Record<string, { worst: number; share: number }>;
      badInput(): string[];
      attacks(): string[];
      disposeLoop(n: number): { keptLost: boolean; same: boolean; after: string[] };
      lostBeforeEvent(): Promise<{ errors: string[]; restored: boolean; equal: boolean }>;
      smallBuffer(): Check & { canvas: number[]; buffer: number[] };
      reducedResolution(): { bad: Record<string, number>; back: boolean; low: number };
      compiledCheck(): (boolean | string)[];
      polluted(): { same: boolean[]; errors: string[] };
      offscreen(): boolean;
      floatAsync(): Promise<{ differ: number[]; nonZero: boolean; rejected: string[] }>;
    };
  }
}

/** The renderer page, ready; the errors it shows. */
const openRendererPage = (page: Page) => open(page, '/pages/renderer.html', () => window.rendererTest?.ready, { console: ['error', 'warning'] });

test('every view draws what its name says, pixel for pixel against the core, near the origin and 2^23 away', async ({ page }) => {
  await openRendererPage(page);
  for (const [x, y] of [[10.25, -4.5], [8386000.25, -8388000.5]]) {
    const r = await page.evaluate(([x, y]) => window.rendererTest.views(x, y), [x, y]);
    expect(Object.keys(r)).toEqual(['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness']);
    for (const [view, c] of Object.entries(r)) {
      const what = `${view} at (${x}, ${y})`;
      expect(c.first, what).toBe('');
      expect(c.bad, what).toBe(0);
      expect(c.checked, what).toBeGreaterThan(5000);
    }
  }
});

test('a tileable wall laid around openings draws, in every view, the core\'s pieces, its openings repeating: three periods on, and across a corner of four periods', async ({ page }) => {
  await openRendererPage(page);
  // A facade inside the first 16 x 12 period, and two openings on its sides, whose copies lie across them.
  const openings = await page.evaluate(() => [...window.rendererTest.facade(8, 6), { x0: 14.75, y0: 9.5, x1: 16, y1: 11 }, { x0: 0, y0: 10.25, x1: 1.25, y1: 12, kind: 'stone' }]);
  for (const [x, y] of [[56.25, 6], [16, 11], [-16 * 9000 + 3.5, 12 * 500 + 9.25]]) {
    const r = await page.evaluate(([x, y, o]) => window.rendererTest.views(x as number, y as number, { width: 16, height: 12 }, o as object[]), [x, y, openings] as const);
    for (const [view, c] of Object.entries(r)) {
      const what = `tileable laid ${view} at (${x}, ${y})`;
      expect(c.first, what).toBe('');
      expect(c.bad, what).toBe(0);
      expect(c.checked, what).toBeGreaterThan(4000);
    }
  }
});

test('a wall laid around openings draws, in every view, the core\'s pieces, holes and set stones, pixel for pixel, near the origin and 2^23 away', async ({ page }) => {
  await openRendererPage(page);
  for (const [x, y] of [[10.25, -4.5], [8386000.25, -8388000.5]]) {
    const r = await page.evaluate(([x, y]) => window.rendererTest.views(x, y, null, window.rendererTest.facade(x!, y!)), [x, y]);
    for (const [view, c] of Object.entries(r)) {
      const what = `laid ${view} at (${x}, ${y})`;
      expect(c.first, what).toBe('');
      expect(c.bad, what).toBe(0);
      expect(c.checked, what).toBeGreaterThan(4000);
    }
  }
});

test("a tileable wall draws, in every view, what the core's createTileableWall says, near the origin and 2^23 away; two periods side by side are the same picture", async ({ page }) => {
  await openRendererPage(page);
  for (const [x, y] of [[10.25, -4.5], [8386000.25, -8388000.5]]) {
    const r = await page.evaluate(([x, y]) => window.rendererTest.views(x, y, { width: 16, height: 12 }), [x, y]);
    for (const [view, c] of Object.entries(r)) {
      const what = `tileable ${view} at (${x}, ${y})`;
      expect(c.first, what).toBe('');
      expect(c.bad, what).toBe(0);
      expect(c.checked, what).toBeGreaterThan(5000);
    }
  }
  const seams = await page.evaluate(() => window.rendererTest.seams());
  console.log('tileable seams:', JSON.stringify(seams));
  expect(seams.bricks!.worst).toBe(0);
  expect(seams.orientation!.worst).toBe(0);
  expect(seams.shaded!.share).toBeLessThan(0.02);
  expect(seams.normal!.share).toBeLessThan(0.02);
});

test('bad options, cameras and sizes are RangeErrors naming the field; nothing changes', async ({ page }) => {
  await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.badInput())).toEqual([
    'RangeError: unknown option "colours": set takes seed, colors, maxLine, view, samples, antialias, shading, toneMap, stampMap, tileable, resolution, openings, holeColor',
    'RangeError: seed must be an integer in [0, 1048576], got null',
    'RangeError: samples must be an integer in [1, 32], got the string "4"',
    'RangeError: antialias must be true or false, got the string "no"',
    'RangeError: resolution must be a number in [0.0625, 1], got 0.05',
    'RangeError: resolution must be a number in [0.0625, 1], got NaN',
    'RangeError: view must be one of shaded, orientation, structure, bricks, uv, distance, albedo, height, normal, roughness, got an object',
    'RangeError: x must be a finite number in (-8388608, 8388608), got NaN',
    'RangeError: y must be a finite number in (-8388608, 8388608), got 8388608',
    'RangeError: scale must be a number of pixels per cell in [1/256, 65536], got 0',
    'RangeError: scale must be a number of pixels per cell in [1/256, 65536], got Infinity',
    'RangeError: scale must be a number of pixels per cell in [1/256, 65536], got 0.001',
    'RangeError: x must be a finite number in (-8388608, 8388608), got the string "0"',
    'RangeError: unknown option "zoom": render takes x, y, scale',
    'TypeError: render takes a camera { x, y, scale }, got null',
    'RangeError: width must be an integer in [1, 16384], got 0',
    'RangeError: width must be an integer in [1, 16384], got 10.5',
    'RangeError: height must be an integer in [1, 16384], got 16385',
    'RangeError: height must be an integer in [1, 16384], got the string "20"',
    'RangeError: unknown option "colours": createWallRenderer takes seed, colors, maxLine, view, samples, antialias, shading, toneMap, stampMap, tileable, resolution, openings, holeColor',
    'RangeError: shading must be one of castle, ashlar, cobblestone, flagstone, magma, mosaic, stainedGlass or an object of Shading fields, got the string "marble"',
    'RangeError: shading must be one of castle, ashlar, cobblestone, flagstone, magma, mosaic, stainedGlass or an object of Shading fields, got null',
    'RangeError: shading.relief must be a number in [0, 4], got 9',
    'RangeError: shading.palette must be an array of 1 to 4 { color, weight } entries, got 0 entries',
    'RangeError: tileable.width must be an even integer in [4, 4096] (even: the wall is read in 2 x 2 blocks), got 15',
    'RangeError: tileable.height must be an even integer in [4, 4096] (even: the wall is read in 2 x 2 blocks), got undefined',
    'TypeError: tileable takes a { width, height } object, a TileableWall, or null, got 5',
    'no error',
    'RangeError: width must be an integer in [1, 16777216], got 0',
    'RangeError: x must be an integer in [0, 16777216], got -1',
    'RangeError: y must be an integer in [0, 16777216], got undefined',
    'RangeError: unknown option "z": renderTile takes width, height, x, y',
    'TypeError: renderTile takes a tile { width, height, x, y }, got null',
    'RangeError: scale must be a number of pixels per cell in [1/256, 65536], got 0',
    'RangeError: scale x shading.aspect (pixels per cell width) must be in [1/256, 65536], got 0.0009765625 (scale 0.00390625, aspect 0.25)',
    'TypeError: createWallRenderer takes a canvas (an HTMLCanvasElement or an OffscreenCanvas), got null',
    'TypeError: createWallRenderer takes a canvas (an HTMLCanvasElement or an OffscreenCanvas), got an object',
    "RangeError: tileable was built for seed 2, but the renderer draws seed 1: build it with the same options, or pass { width, height }",
    'RangeError: tileable.blocks must be the Int8Array of 192 colours a 8 x 8 period has, got an object',
    'TypeError: openings takes a wall createWall laid around openings (createWall({ seed, colors, maxLine, openings })), or null, got an array',
    'TypeError: openings takes a wall createWall laid around openings (createWall({ seed, colors, maxLine, openings })), or null, got an object',
    'no error',
    'RangeError: openings was laid on a wall of seed 1, colors 4, maxLine 2, but the renderer draws seed 1, colors 4, maxLine 30: lay it with the same options',
    'RangeError: openings was laid on a wall of seed 2, colors 4, maxLine 30, but the renderer draws seed 1, colors 4, maxLine 30: lay it with the same options',
    'RangeError: holeColor[2] must be a number in [0, 1], got 2',
    'RangeError: holeColor must be [r, g, b, a], four numbers in [0, 1], got the string "red"',
    'RangeError: openings on a tileable wall of 8 x 8 cells repeat with it: lay them with createTileableWall({ width: 8, height: 8, seed, colors, maxLine, openings }) and pass that wall as openings (and as tileable)',
    'no error',
    '8x8',
    'no error',
  ]);
});

test('createWallRenderer and every method and option refuse the attack values of tests/attacks.ts, naming the argument', async ({ page }) => {
  await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.attacks())).toEqual([]);
});

test('renderers made and disposed in a loop never evict a live one; after dispose every method throws', async ({ page }) => {
  const errors = await openRendererPage(page);
  const r = await page.evaluate(() => window.rendererTest.disposeLoop(40));
  expect(r.keptLost).toBe(false);
  expect(r.same).toBe(true);
  const disposed = (m: string) => `Error: WallRenderer.${m}: the renderer was disposed; create a new one, on a new canvas`;
  expect(r.after).toEqual([disposed('render'), disposed('set'), disposed('resize'), disposed('dispose')]);
  // Chromium warns "Too many active WebGL contexts" when it evicts one.
  expect(errors.filter((e) => /WebGL/i.test(e))).toEqual([]);
});

test('set() and render() right after a loss, before its event, wait for the restore and then draw the new settings', async ({ page }) => {
  await openRendererPage(page);
  const r = await page.evaluate(() => window.rendererTest.lostBeforeEvent());
  expect(r.errors).toEqual([]);
  expect(r.restored).toBe(true);
  expect(r.equal).toBe(true);
});

test('a drawing buffer smaller than the canvas shows the same view, neither shifted nor stretched', async ({ page }) => {
  await openRendererPage(page);
  const r = await page.evaluate(() => window.rendererTest.smallBuffer());
  expect(r.buffer[0]).toBeLessThan(r.canvas[0]!);
  expect(r.first).toBe('');
  expect(r.bad).toBe(0);
  expect(r.checked).toBeGreaterThan(10000);
});

test('a reduced resolution draws each pixel as a canvas that small would, stretched nearest; back at 1 it draws every pixel', async ({ page }) => {
  const errors = await openRendererPage(page);
  const r = await page.evaluate(() => window.rendererTest.reducedResolution());
  expect(r).toEqual({ bad: { '1/2': 0, '1/4': 0 }, back: true, low: 0 });
  expect(errors).toEqual([]);
});

test('renderTileFloatAsync reads back the floats renderTileFloat gives, without waiting on the page\'s thread; bad tiles reject', async ({ page }) => {
  const errors = await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.floatAsync())).toEqual({
    differ: [0, 0, 0, 0],
    nonZero: true,
    rejected: ['RangeError: width must be an integer in [1, 16777216], got 0', 'Error: WallRenderer.renderTileFloatAsync: the renderer was disposed; create a new one, on a new canvas'],
  });
  expect(errors).toEqual([]);
});

test('compiled() says whether set() would compile a program first, and checks its options as set does', async ({ page }) => {
  await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.compiledCheck())).toEqual([true, false, true, true, false, 'RangeError: samples must be an integer in [1, 32], got 0']);
});

test('an OffscreenCanvas takes a renderer too (a worker can draw), and draws the same pixels', async ({ page }) => {
  await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.offscreen())).toBe(true);
});

test('ten fields set on Object.prototype change no picture: the plain wall, a tileable one, a tone map', async ({ page }) => {
  await openRendererPage(page);
  expect(await page.evaluate(() => window.rendererTest.polluted())).toEqual({ same: [true, true, true], errors: [] });
});
