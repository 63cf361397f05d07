// npm run bench (part): a three.js ground seen from eye height (pages/ground.ts;
// docs/SHADING.md, "A ground at eye height"): each filter's mean luminance error from
// the 4 x 4 box-filtered truth in two bands of distance, how much its far band changes
// when the camera moves 1/7 cell (over the truth's own change), and the frame time.
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';

const size = (v: string) => v.split('x').map(Number) as [number, number];
const [W, H] = size(process.env.BENCH_GROUND_SIZE ?? '320x180');
const [FW, FH] = size(process.env.BENCH_GROUND_FRAME ?? '640x360');
const PRESETS = (process.env.BENCH_GROUND_PRESETS ?? 'castle,cobblestone').split(',');
const RUNS = Number(process.env.BENCH_GROUND_RUNS ?? 3);
const CASES: [string, object][] = [
  ['antialias, 1 sample', {}],
  ['antialias, anisotropy 1', { anisotropy: 1 }],
  ['point, 1 sample', { antialias: false }],
  ['point, 8 samples', { antialias: false, samples: 8 }],
  ['antialias, 4 samples', { samples: 4 }],
];

const server = await serve('WALL_BENCH_PORT');
const browser = await launchChromium(process.env.BENCH_ANGLE ?? 'swiftshader');
type Errors = { error: number[]; bias: number[]; motion: number };
try {
  const page = await browser.newPage();
  await page.goto(server.origin + '/pages/ground.html');
  await page.waitForFunction(() => (window as unknown as { groundTest?: { ready: boolean } }).groundTest?.ready);
  const median = (t: number[]) => [...t].sort((a, b) => a - b)[Math.floor(t.length / 2)]!;
  console.log(`\nA three.js ground at eye height (wallMaterial, 4 cells per metre, the camera 1.7 m up), ${W}x${H}: mean absolute luminance error (0-255) from the same frame at 4x4 the resolution, box-filtered, in bands of distance; the far band's change when the camera moves 1/7 cell over the truth's; frame time at ${FW}x${FH} (median of ${RUNS} interleaved runs of 3 frames)`);
  console.log('| preset | filter | error 8-30 m | error 30-150 m | bias 8-30 m | bias 30-150 m | far change / truth | frame ms | x antialias |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const shading of PRESETS) {
    const r = await page.evaluate(([b, c, w, h]) => (window as any).groundTest.errors(b, c, w, h) as Errors[], [{ shading }, CASES.map(([, o]) => o), W, H] as const);
    const times: number[][] = CASES.map(() => []);
    for (let run = 0; run < RUNS; run++) {
      for (const [k, [, o]] of CASES.entries()) times[k]!.push(await page.evaluate(([o, w, h]) => (window as any).groundTest.frameMs(o, w, h, 3) as number, [{ shading, ...o }, FW, FH] as const));
    }
    const base = median(times[0]!);
    CASES.forEach(([name], k) => {
      const e = r[k]!, ms = median(times[k]!);
      console.log(`| ${shading} | ${name} | ${e.error[0]!.toFixed(2)} | ${e.error[1]!.toFixed(2)} | ${e.bias[0]!.toFixed(2)} | ${e.bias[1]!.toFixed(2)} | ${e.motion.toFixed(2)} | ${ms.toFixed(1)} | ${(ms / base).toFixed(2)} |`);
    });
  }
} finally {
  await browser.close();
  await server.close();
}
