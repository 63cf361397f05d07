// The GLSL library against the TypeScript core in headless Chromium (SwiftShader).
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';
import { readFileSync } from 'node:fs';
import { type Harness, expectArbitraryScale, expectBricks, expectTiles, TILE_CASES, tileTitle } from './cases.js';

declare global {
  interface Window {
    wallTest: Harness & {
      views(samples: number): Record<string, { distinct: number; sum: number; again: number; error: number }>;
      shadertoy(): { linked: boolean; equal: Record<string, number>; distinct: number; holes: number };
      library(): { total: number; mismatches: number };
      missingChunk(): string;
      readmeExample(code: string): { frames: { distinct: number; sum: number }[]; afterDispose: string };
      readmeGlsl(code: string): { total: number; mismatches: number };
      pastingIncludes(): { pasted: number; total: number; mismatches: number };
      badOptions(): string[];
      compileError(): string;
      noWebGL2(): string;
      contextLoss(): Promise<{ before: number; lostFlag: boolean; renderWhileLost: string; restoredFlag: boolean; after: number }>;
    };
  }
}

/** The conformance page, ready; the errors it shows. */
const openConformancePage = (page: Page) => open(page, '/pages/conformance.html', () => window.wallTest?.ready);

for (const c of TILE_CASES) {
  test(tileTitle(c), async ({ page }) => {
    test.setTimeout(240_000);
    await openConformancePage(page);
    await expectTiles(page, 'wallTest', c);
  });
}

test('wallBrick equals brickAt at pixel centres, power-of-two scales and integer offsets: 100 %', async ({ page }) => {
  test.setTimeout(240_000);
  await openConformancePage(page);
  await expectBricks(page, 'wallTest');
});

test('wallBrick at an arbitrary scale: >= 99.9 % of pixels equal, mismatches only on mortar lines', async ({ page }) => {
  test.setTimeout(120_000);
  await openConformancePage(page);
  await expectArbitraryScale(page, 'wallTest');
});

test('every view renders without GL errors, is not constant, and renders the same twice', async ({ page }) => {
  await openConformancePage(page);
  for (const samples of [1, 4]) {
    const v = await page.evaluate((s) => window.wallTest.views(s), samples);
    expect(Object.keys(v)).toEqual(['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness']);
    for (const [name, r] of Object.entries(v)) {
      expect(r.error, name).toBe(0);
      expect(r.distinct, name).toBeGreaterThan(1);
      expect(r.again, name).toBe(r.sum);
    }
  }
});

test('the ShaderToy snippet compiles in a ShaderToy-style harness and draws what the renderer draws: the same bricks, the preset its #define picks, filtered or not (WALL_ANTIALIAS), laid around openings (a constant array)', async ({ page }) => {
  await openConformancePage(page);
  const r = await page.evaluate(() => window.wallTest.shadertoy());
  expect(r.linked).toBe(true);
  expect(r.distinct).toBeGreaterThan(10);
  // The largest channel difference: none.
  expect(r.equal).toEqual({ bricks: 0, shaded: 0, 'shaded, point-sampled': 0, 'bricks, openings': 0, 'shaded, openings': 0 });
  // Laid around openings (the table a constant array): the holes in the colour asked for, both views.
  expect(r.holes).toBeGreaterThan(2 * 0.1 * 128 * 128);
});

test('the pasteable library compiles in front of a user main and gives the core bricks; so does the README GLSL example', async ({ page }) => {
  await openConformancePage(page);
  const r = await page.evaluate(() => window.wallTest.library());
  expect(r.total).toBe(4096);
  expect(r.mismatches).toBe(0);
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  const code = /```ts glsl\n([\s\S]*?)```/.exec(readme)![1]!;
  const g = await page.evaluate((c) => window.wallTest.readmeGlsl(c), code);
  expect(g.total).toBe(4096);
  expect(g.mismatches).toBe(0);
});

test('the raw chunks compile in an include table that pastes every repeat (three.js style), and give the core bricks', async ({ page }) => {
  await openConformancePage(page);
  const r = await page.evaluate(() => window.wallTest.pastingIncludes());
  expect(r.pasted).toBeGreaterThan(20);
  expect(r.mismatches).toBe(0);
});

test('the include resolver fails loudly on a missing chunk', async ({ page }) => {
  await openConformancePage(page);
  expect(await page.evaluate(() => window.wallTest.missingChunk())).toMatch(/#include <nope> in source: no such chunk \(have: brick, colour, /);
});

test('the README renderer example runs, and bad renderer options are RangeErrors', async ({ page }) => {
  await openConformancePage(page);
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  const code = /```ts renderer\n([\s\S]*?)```/.exec(readme)![1]!;
  const r = await page.evaluate((c) => window.wallTest.readmeExample(c), code);
  // Three renders: castle, cobblestone, the normal map; each different from the last.
  expect(r.frames).toHaveLength(3);
  for (const f of r.frames) expect(f.distinct).toBeGreaterThan(1);
  expect(r.frames[0]!.sum).not.toBe(r.frames[1]!.sum);
  expect(r.frames[1]!.sum).not.toBe(r.frames[2]!.sum);
  expect(r.afterDispose).toBe('WallRenderer.render: the renderer was disposed; create a new one, on a new canvas');
  expect(await page.evaluate(() => window.wallTest.badOptions())).toEqual([
    'RangeError: samples must be an integer in [1, 32], got 0',
    'RangeError: samples must be an integer in [1, 32], got 33',
    'RangeError: view must be one of shaded, orientation, structure, bricks, uv, distance, albedo, height, normal, roughness, got the string "nope"',
    'RangeError: colors must be an integer in [3, 64], got 2',
  ]);
});

test('shader errors are line-numbered with the bad line marked; a missing WebGL2 is a clear error', async ({ page }) => {
  await openConformancePage(page);
  const message = await page.evaluate(() => window.wallTest.compileError());
  expect(message).toContain('wall shader failed to compile or link');
  // Line 5 of the full source (after #version): numbered, marked, with its message.
  expect(message).toMatch(/\n5: {3}o = vec4\(undefinedThing\);\n\^\^\^ 'undefinedThing' : undeclared identifier/);
  expect(await page.evaluate(() => window.wallTest.noWebGL2())).toBe('WebGL2 is not available in this browser: the wall renderer needs it');
});

test('the renderer survives a lost WebGL context and draws the same image once it is restored', async ({ page }) => {
  await openConformancePage(page);
  const r = await page.evaluate(() => window.wallTest.contextLoss());
  expect(r.lostFlag).toBe(true);
  expect(r.renderWhileLost).toBe('ok');
  expect(r.restoredFlag).toBe(true);
  expect(r.after).toBe(r.before);
});
