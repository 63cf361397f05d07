import { chromium } from '@playwright/test';
import { createServer } from 'vite';
const server = await createServer({ root: '/work/main', server: { port: 4179, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--ignore-gpu-blocklist'] });
const page = await browser.newPage();
page.on('pageerror', (e) => console.error(e));
await page.goto('http://127.0.0.1:4179/bench/pages/frames.html');
await page.waitForFunction(() => (window as any).frameBench?.ready);
const cases = JSON.parse(process.env.CASES!);
for (const c of cases) {
  const ms = await page.evaluate((c) => (window as any).frameBench.timeView({ width: 1024, height: 768, frames: 3, ...c }), c);
  console.log(JSON.stringify(c), ms.toFixed(1));
}
const w = await page.evaluate(() => (window as any).frameBench.measure(1024, 768, 1, 3, 2, 'bricks'));
console.log('worley exact', w.worleyExactMs.toFixed(1), 'bricks view', w.wallMs.toFixed(1));
await browser.close(); await server.close();
