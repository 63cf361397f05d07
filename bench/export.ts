// npm run bench (third part): the playground's PNG export, 8192 x 8192 by default, timed
// as a user runs it (the export button, tiles of 512, a streamed PNG), median of
// BENCH_EXPORT_RUNS runs, next to one frame of the view on screen in the same run.
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';

const SIZE = Number(process.env.BENCH_EXPORT ?? 8192);
const RUNS = Number(process.env.BENCH_EXPORT_RUNS ?? 1);
const server = await serve('WALL_BENCH_PORT');
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 1024, height: 768 }, acceptDownloads: true });
  console.log(`\nPNG export from the playground, ${SIZE} x ${SIZE}, shaded (castle), 1 sample, in 512 x 512 tiles; median of ${RUNS}`);
  console.log('| picture | seconds | MB | Mpixel / s |');
  console.log('| --- | --- | --- | --- |');
  await page.goto(server.origin + '/?samples=1');
  await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0);
  await page.getByLabel('width', { exact: true }).fill(String(SIZE));
  await page.getByLabel('height', { exact: true }).fill(String(SIZE));
  const times: number[] = [];
  let mb = 0;
  for (let r = 0; r < RUNS; r++) {
    const download = page.waitForEvent('download', { timeout: 1_800_000 });
    await page.getByRole('button', { name: 'export PNG' }).click();
    await download;
    const status = await page.locator('#export-status').innerText({ timeout: 60_000 });
    const m = /([\d.]+) MB in ([\d.]+) s/.exec(status);
    if (!m) throw new Error(`the export did not finish: ${status}`);
    mb = Number(m[1]);
    times.push(Number(m[2]));
  }
  const s = [...times].sort((a, b) => a - b)[times.length >> 1]!;
  console.log(`| ${SIZE} x ${SIZE} | ${s.toFixed(1)} | ${mb.toFixed(1)} | ${((SIZE * SIZE) / 1e6 / s).toFixed(2)} |`);
  console.log(`frame on screen (1024 x 768, the readout): ${await page.locator('#frame').innerText()}`);
} finally {
  await browser.close();
  await server.close();
}
