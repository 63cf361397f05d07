// npm run bench (part): the same three.js scene (pages/tsl.ts: a wall plane seen at
// an angle, lit) drawn by wallMaterial on WebGLRenderer (GLSL) and by wallNodeMaterial
// on WebGPURenderer's two backends (WGSL on WebGPU, GLSL on its WebGL2 fallback), frames
// interleaved in one run: medians and ratios to the GLSL path. Then the wall's own cost
// on each renderer and mapping (its frame less a textured plane's) and the first frames.
// Then what each mapping of
// the three.js materials costs (pages/games.ts: a box and a sphere): uv, world,
// triplanar, medians and ratios to uv. Then a bake's first time against the next, and a
// game's frames while a large bake draws at once or in slices.
import { launchChromium } from '../scripts/browser.js';
import { serve } from '../scripts/serve.js';

const [W, H] = (process.env.BENCH_TSL_SIZE ?? '640x360').split('x').map(Number) as [number, number];
const FRAMES = Number(process.env.BENCH_TSL_FRAMES ?? 7);
const PRESETS = (process.env.BENCH_TSL_PRESETS ?? 'castle,magma').split(',');
const BAKE = Number(process.env.BENCH_TSL_BAKE ?? 1024);

const server = await serve('WALL_BENCH_PORT');
const browser = await launchChromium(process.env.BENCH_ANGLE ?? 'swiftshader');
try {
  const page = await browser.newPage();
  await page.goto(server.origin + '/pages/tsl.html');
  await page.waitForFunction(() => (window as unknown as { tslTest?: { ready: boolean } }).tslTest?.ready);
  const adapter = await page.evaluate(async () => {
    const a = await navigator.gpu?.requestAdapter();
    return a ? `${a.info.vendor} ${a.info.architecture}` : 'none';
  });
  const median = (t: number[]) => [...t].sort((a, b) => a - b)[Math.floor(t.length / 2)]!;
  console.log(`\nthree.js, WebGL (GLSL) against WebGPU (WGSL, TSL), the same scene at ${W}x${H}: frame ms, each from the draw to a 1-pixel read-back (median of ${FRAMES} interleaved frames; WebGPU adapter: ${adapter})`);
  console.log('| preset | renderer, material | frame ms | x WebGLRenderer |');
  console.log('| --- | --- | --- | --- |');
  for (const shading of PRESETS) {
    const r = await page.evaluate(([o, w, h, n]) => (window as any).tslTest.frameMs(o, w, h, n) as Record<string, number[]>, [{ seed: 3, scale: 6, shading }, W, H, FRAMES] as const);
    const base = median(Object.values(r)[0]!);
    for (const [name, t] of Object.entries(r)) console.log(`| ${shading} | ${name} | ${median(t).toFixed(1)} | ${(median(t) / base).toFixed(2)} |`);
  }
  // What the wall itself costs (issue 33): each renderer's frame less its own frame of the same plane with a texture.
  const c = await page.evaluate(([w, h, n]) => (window as any).tslTest.costTable(w, h, n) as Record<string, Record<string, { first: number; frames: number[] }>>, [W, H, FRAMES] as const);
  const [gl, ...gpus] = Object.keys(c) as [string, ...string[]];
  const own = (r: string, k: string) => median(c[r]![k]!.frames) - median(c[r]!.texture!.frames);
  console.log(`\nWhat the wall costs: a tilted plane filling ${W}x${H} (castle), each renderer's frame ms and that frame less the same plane drawn by three's MeshStandardMaterial (or its node twin) with a mipmapped texture, the wall's own cost; its ratio to WebGLRenderer's own cost of the same mapping, and to uv on the same renderer; the first frame (compiling) and its ratio to WebGLRenderer's (median of ${FRAMES} interleaved frames)`);
  console.log('| renderer | material | frame ms | own ms | own x WebGLRenderer | own x uv | first frame ms | first x WebGLRenderer |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const r of [gl, ...gpus]) {
    for (const k of ['texture', 'uv', 'world', 'triplanar']) {
      const t = c[r]![k]!, wall = k !== 'texture';
      const cells = wall ? [own(r, k).toFixed(1), (own(r, k) / own(gl, k)).toFixed(2), (own(r, k) / own(r, 'uv')).toFixed(2)] : ['', '', ''];
      console.log(`| ${r} | ${wall ? `wall, ${k}` : 'texture (baseline)'} | ${median(t.frames).toFixed(1)} | ${cells.join(' | ')} | ${t.first.toFixed(0)} | ${(t.first / c[gl]![k]!.first).toFixed(2)} |`);
    }
  }
  await page.goto(server.origin + '/pages/games.html');
  await page.waitForFunction(() => (window as unknown as { gamesTest?: { ready: boolean } }).gamesTest?.ready);
  const m = await page.evaluate(([w, h, n]) => (window as any).gamesTest.mappingMs(w, h, n) as Record<string, number[]>, [W, H, FRAMES] as const);
  console.log(`\nthree.js mappings (wallMaterial on WebGLRenderer, castle): a box and a sphere filling ${W}x${H}, frame ms (median of ${FRAMES} interleaved frames)`);
  console.log('| mapping | frame ms | x uv |');
  console.log('| --- | --- | --- |');
  for (const [mapping, t] of Object.entries(m)) console.log(`| ${mapping} | ${median(t).toFixed(1)} | ${(median(t) / median(m.uv!)).toFixed(2)} |`);
  // A bake compiles its five programs once per renderer: the bakes after the first draw only.
  const b = await page.evaluate((n) => (window as any).gamesTest.bakeMs(n) as number[], Math.max(3, FRAMES));
  console.log('\nbakeWallTextures on WebGLRenderer, 64 x 64 texels, bakes of the same kind in a row (other seeds): ms');
  console.log('| bake | ms | x the first |');
  console.log('| --- | --- | --- |');
  console.log(`| first (compiles) | ${b[0]!.toFixed(1)} | 1.00 |`);
  console.log(`| the others, median | ${median(b.slice(1)).toFixed(1)} | ${(median(b.slice(1)) / b[0]!).toFixed(3)} |`);
  // A game's frames while a large bake draws: at once, or in slices (bakeWallTexturesAsync).
  console.log(`\nA game's frames on WebGLRenderer while a bake of ${BAKE} x ${BAKE} texels draws (a frame: a small scene drawn, one pixel read back), at once and in slices: ms`);
  console.log('| bake | longest frame | median frame | frames | bake ms | x at once |');
  console.log('| --- | --- | --- | --- | --- | --- |');
  const f: Record<string, { longest: number; median: number; frames: number; total: number }> = {};
  for (const [k, sliced] of [[0, false], [1, true]] as const) f[sliced ? 'bakeWallTexturesAsync' : 'bakeWallTextures'] = await page.evaluate(([size, s, seed]) => (window as any).gamesTest.bakeFrames(size, s, seed), [BAKE, sliced, 40 + k] as const);
  const once = f.bakeWallTextures!.total;
  for (const [name, r] of Object.entries(f)) console.log(`| ${name} | ${r.longest.toFixed(1)} | ${r.median.toFixed(1)} | ${r.frames} | ${r.total.toFixed(0)} | ${(r.total / once).toFixed(2)} |`);
} finally {
  await browser.close();
  await server.close();
}
