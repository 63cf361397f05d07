// Every documented input that changes a renderer program, met with every other: the
// pairwise matrix of e2e/matrix.ts, each row compiled and drawn once on a 4 x 4 canvas;
// and a tone map with every preset at 1 and 4 samples.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';
import { AXES, extremes, pairwise, type Row } from './matrix.js';
import { PROGRAM_MAPS } from '../src/library/maps.js';
import { presets } from '../src/index.js';

declare global {
  interface Window {
    matrixTest: { ready: boolean; draw(row: Row): string; mapOptions(): Record<string, string> };
  }
}

/** The matrix page, ready; the errors it shows. */
const openMatrixPage = (page: Page) => open(page, '/pages/matrix.html', () => window.matrixTest?.ready);

test('every shading feature, view, dapping kind, sample count and map, pairwise, and all of them at once: each row compiles and draws', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = await openMatrixPage(page);
  // The page knows an option for every map a program can read.
  expect(Object.keys(await page.evaluate(() => window.matrixTest.mapOptions()))).toEqual(Object.keys(PROGRAM_MAPS));
  const rows = [...pairwise(AXES), ...extremes(AXES)];
  const failed: string[] = [];
  for (const row of rows) {
    const why = await page.evaluate((r) => window.matrixTest.draw(r), row);
    if (why) failed.push(`${JSON.stringify(row)}:\n${why}`);
  }
  expect(failed, failed.join('\n\n')).toEqual([]);
  expect(errors).toEqual([]);
});

test('a tone map works with every preset, at 1 and 4 samples', async ({ page }) => {
  test.setTimeout(180_000);
  await openMatrixPage(page);
  const failed: string[] = [];
  for (const preset of Object.keys(presets)) for (const samples of [1, 4]) {
    const why = await page.evaluate((r) => window.matrixTest.draw(r), { preset, view: 'shaded', maxLine: 2, samples, toneMap: true, stampMap: false, edgeMap: false });
    if (why) failed.push(`${preset}, ${samples} samples: ${why}`);
  }
  expect(failed, failed.join('\n\n')).toEqual([]);
});
