import { chromium } from '@playwright/test';
import { createServer } from 'vite';
const server = await createServer({ root: '/work/main', server: { port: 4179, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--ignore-gpu-blocklist'] });
const page = await browser.newPage();
page.on('pageerror', (e) => console.error(e));
await page.goto('http://127.0.0.1:4179/bench/pages/frames.html');
await page.waitForFunction(() => (window as any).frameBench?.ready);
const cases = JSON.parse(process.env.CASES ?? '[{"samples":1},{"samples":32}]');
const res: Record<string, number[]> = {};
for (let rep = 0; rep < 3; rep++) {
  const w = await page.evaluate(() => (window as any).frameBench.worleyMs(1024, 768, 1, 3));
  (res.worley ??= []).push(w.exact);
  for (const c of cases) (res[JSON.stringify(c)] ??= []).push(await page.evaluate((c) => (window as any).frameBench.timeView({ width: 1024, height: 768, frames: 3, ...c }), c));
}
const med = (a: number[]) => a.sort((x, y) => x - y)[1]!;
for (const [k, v] of Object.entries(res)) console.log(k, med(v).toFixed(1), (med(v) / med(res.worley!)).toFixed(2));
await browser.close(); await server.close();
