// npm run gallery: renders every preset and the paper's figure set-ups in headless
// Chromium (SwiftShader) into docs/gallery/*.png, and writes docs/gallery.md with the
// parameters that made each picture.
import type { Page } from '@playwright/test';
import { launchChromium } from './browser.js';
import { serve } from './serve.js';
import { mkdirSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { door, presets, windowOpening } from '../src/index.js';
import type { Shot } from '../pages/gallery.js';

const root = join(import.meta.dirname, '..');
// GALLERY_OUT: another folder for the pictures (gallery.md then goes beside it).
const out = process.env.GALLERY_OUT ?? join(root, 'docs', 'gallery');
const SIZE = Number(process.env.GALLERY_SIZE ?? 512);
const only = process.env.GALLERY_ONLY?.split(',');

interface Entry extends Shot {
  name: string;
  title: string;
}

const camera = { x: 10.5, y: 4.25, scale: 48 };
const CLOSE = { x: 11.02, y: 4.05, scale: 400 };
const GROUNDS = ['castle', 'cobblestone'];
/** The ground pictures' size: 640 x 360 at the default SIZE. */
const GROUND = [Math.round(SIZE * 1.25), Math.round(SIZE * 0.703125)] as const;
const FILTERED = ['castle', 'magma'];
const FAR = { x: 10.5, y: 4.25, scale: 2 };
/** Flat white stones and thin black joints, no relief or detail: the tiling's lines alone. */
const LINE_DRAWING = { palette: [{ color: [0.97, 0.96, 0.93] as const, weight: 1 }], mortarColor: [0.08, 0.08, 0.08] as const, mortarWidth: 0.05, jitter: 0, gradient: 0, mortarNoise: 0, mortarGlow: 0, cornerRadius: 0, chips: 0, highlight: 0, scratches: 0, stamps: 0, grain: 0, relief: 0, glass: 0 };
const entries: Entry[] = [
  ...Object.keys(presets).map((p): Entry => ({ name: `preset-${p}`, title: `Preset \`${p}\``, options: { shading: p as keyof typeof presets, samples: 8 }, camera, size: SIZE })),
  // Every preset up close (400 pixels per cell: the stone's detail) and far (2 pixels per
  // cell: filtered, at one sample), and castle far point-sampled for comparison.
  ...Object.keys(presets).map((p): Entry => ({ name: `close-${p}`, title: `Preset \`${p}\` up close, 400 px per cell, 1 sample`, options: { shading: p as keyof typeof presets }, camera: CLOSE, size: SIZE })),
  // Closer still (1400 px per cell, castle): a chip's scar, a scratch's groove
  // (docs/SHADING.md, "Up close").
  { name: 'detail-flake', title: 'Preset `castle` at 1400 px per cell: the scars of flakes broken off a stone\'s edge', options: { shading: 'castle' }, camera: { x: 10.95, y: 3.72, scale: 1400 }, size: SIZE },
  { name: 'detail-groove', title: 'Preset `castle` at 1400 px per cell: a scratch, a groove', options: { shading: 'castle' }, camera: { x: 11.355, y: 4.615, scale: 1400 }, size: SIZE },
  ...Object.keys(presets).map((p): Entry => ({ name: `far-${p}`, title: `Preset \`${p}\` far, 2 px per cell, 1 sample`, options: { shading: p as keyof typeof presets }, camera: FAR, size: SIZE })),
  { name: 'far-castle-point', title: 'Preset `castle` far, 2 px per cell, 1 sample, antialias off (point samples)', options: { antialias: false }, camera: FAR, size: SIZE },
  { name: 'fig14-no-dapping', title: 'Fig. 14, dapping off (orientation view)', options: { view: 'orientation', maxLine: Infinity, seed: 3 }, camera: { x: 0, y: 0, scale: 16 }, size: SIZE },
  { name: 'fig14-n2', title: 'Fig. 14, n = 2 (orientation view)', options: { view: 'orientation', maxLine: 2, seed: 3 }, camera: { x: 0, y: 0, scale: 16 }, size: SIZE },
  // Drawn as the paper's figure is, joints as ink lines on flat stones, so that the
  // straight lines the limit bounds can be seen (the shaded look hides them).
  ...[1, 3, 5].map((n): Entry => ({ name: `fig17-n${n}`, title: `Fig. 17, n = ${n} (joints as lines)`, options: { maxLine: n, seed: 5, samples: 8, shading: LINE_DRAWING }, camera: { x: 0, y: 0, scale: 24 }, size: SIZE })),
  { name: 'tileable-16x16', title: 'A tileable wall, 16 x 16 cells, 2 x 2 periods (castle, maxLine 3)', options: { tileable: { width: 16, height: 16 }, maxLine: 3, seed: 2, samples: 8 }, camera: { x: 16, y: 16, scale: SIZE / 32 }, size: SIZE },
  // 7 x 7 blocks: the checkerboard diagonals (P = 2 for maxLine 4) cannot close onto the torus, so some gaps get one more (docs/BASELINES.md).
  { name: 'tileable-14x14-mosaic', title: 'A tileable wall, 14 x 14 cells (7 x 7 blocks), 2 x 2 periods, maxLine 4 (mosaic)', options: { tileable: { width: 14, height: 14 }, maxLine: 4, seed: 6, shading: 'mosaic', samples: 4 }, camera: { x: 14, y: 14, scale: SIZE / 28 }, size: SIZE },
  {
    name: 'openings-castle',
    title: 'A wall laid around a door with quoins and lintel, two windows with sills and lintels, and a set plaque (castle, 8 samples; holes transparent, shown over the page). docs/OPENINGS.md',
    options: {
      seed: 11, samples: 8,
      openings: [
        ...door({ x: 7.2, y: 0, width: 2.1, height: 4.2, jambs: true }),
        ...windowOpening({ x: 2, y: 2.1, width: 2.2, height: 2.3 }),
        ...windowOpening({ x: 12.6, y: 2.1, width: 2.2, height: 2.3, jambs: { course: 0.575 } }),
        { x0: 7.1, y0: 6.4, x1: 9.4, y1: 7.3, kind: 'stone' as const },
      ],
    },
    camera: { x: 8.5, y: 5.5, scale: SIZE / 17 },
    size: SIZE,
  },
  ...(['albedo', 'height', 'normal', 'roughness'] as const).map((view): Entry => ({ name: `map-${view}`, title: `Castle, ${view} map`, options: { view, samples: 8 }, camera, size: SIZE })),
];

const server = await serve('WALL_GALLERY_PORT');
const browser = await launchChromium();
try {
  mkdirSync(out, { recursive: true });
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.error(e));
  /** Opens a harness page and waits for its window[name].ready. */
  const openHarness = async (path: string, name: string) => {
    await page.goto(server.origin + path);
    await page.waitForFunction((n) => (window as unknown as Record<string, { ready?: boolean } | undefined>)[n]?.ready, name);
  };
  await openHarness('/pages/gallery.html', 'gallery');
  for (const e of entries.filter((e) => !only || only.includes(e.name))) {
    const shot: Shot = { options: e.options, camera: e.camera, size: e.size };
    const t0 = performance.now();
    const url: string = await page.evaluate((s) => (window as any).gallery.shoot(s), shot as never);
    writeFileSync(join(out, `${e.name}.png`), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    console.log(`${e.name}.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('filter')) {
    // The filter against its truth (pages/filter.ts): castle and magma at 4 px per cell.
    const t0 = performance.now();
    await openHarness('/pages/filter.html', 'filterTest');
    for (const preset of FILTERED) {
      const url: string = await page.evaluate((p) => (window as any).filterTest.sideBySide(p, 4, 4), preset);
      writeFileSync(join(out, `filter-${preset}-4.png`), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    }
    console.log(`${FILTERED.map((p) => `filter-${p}-4.png`).join(', ')} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('ground')) {
    // A three.js ground at eye height (pages/ground.ts): point-sampled, filtered, the truth.
    const t0 = performance.now();
    await openHarness('/pages/ground.html', 'groundTest');
    for (const preset of GROUNDS) {
      const url: string = await page.evaluate(([p, s]) => (window as any).groundTest.picture({ shading: p }, [{ antialias: false }, {}], s[0], s[1]), [preset, GROUND] as const);
      writeFileSync(join(out, `ground-${preset}.png`), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    }
    console.log(`${GROUNDS.map((p) => `ground-${p}.png`).join(', ')} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('webgpu')) {
    // three.js on both renderers (pages/tsl.ts): wallMaterial on WebGLRenderer, then
    // wallNodeMaterial on WebGPURenderer's WebGPU backend and on its WebGL2 fallback.
    const t0 = performance.now();
    await openHarness('/pages/tsl.html', 'tslTest');
    const url: string = await page.evaluate(([w, h]) => (window as any).tslTest.picture({ seed: 3, scale: 6 }, w, h), [Math.round(SIZE * 0.625), Math.round(SIZE * 0.4167)] as const);
    writeFileSync(join(out, 'webgpu-three.png'), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    // wallNodeViewMaterial's views of a tileable wall laid around a window, on WebGPU.
    const views: string = await page.evaluate((side) => (window as any).tslTest.viewsPicture(side), Math.round(SIZE * 0.3));
    writeFileSync(join(out, 'webgpu-views.png'), Buffer.from(views.slice(views.indexOf(',') + 1), 'base64'));
    console.log(`webgpu-three.png, webgpu-views.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
    // The WGSL as shipped (min, max, clamp as selects) against the GLSL and the built-ins (pages/wgsl-cost.ts).
    await openHarness('/pages/wgsl-cost.html', 'wgslCost');
    const selects: { url: string; shipped: number; builtIns: number } = await page.evaluate(([w, h]) => (window as any).wgslCost.picture(w, h), [Math.round(SIZE * 0.3), Math.round(SIZE * 0.3)] as const);
    writeFileSync(join(out, 'wgsl-selects.png'), Buffer.from(selects.url.slice(selects.url.indexOf(',') + 1), 'base64'));
    console.log(`wgsl-selects.png (largest difference from the GLSL: ${selects.shipped} as shipped, ${selects.builtIns} with the built-ins, of 255)`);
  }
  if (!only || only.includes('hole-shadow')) {
    // A wall laid around a hole in its shadow (pages/games.ts): three's own depth
    // materials, then wallShadowMaterials.
    const t0 = performance.now();
    await openHarness('/pages/games.html', 'gamesTest');
    const url: string = await page.evaluate(([w, h]) => (window as any).gamesTest.holeShadowPicture(w, h), [Math.round(SIZE * 0.625), Math.round(SIZE * 0.46875)] as const);
    writeFileSync(join(out, 'hole-shadow.png'), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    console.log(`hole-shadow.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('box-mapping')) {
    // A turned box drawn with 'triplanar', 'world' and 'box' (pages/games.ts).
    const t0 = performance.now();
    await openHarness('/pages/games.html', 'gamesTest');
    const url: string = await page.evaluate(([w, h]) => (window as any).gamesTest.boxMappingPicture(w, h), [Math.round(SIZE * 0.5), Math.round(SIZE * 0.5)] as const);
    writeFileSync(join(out, 'box-mapping.png'), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    // A round tower in 'cylinder', in 'world', and in 'cylinder' from twice as far.
    const tower: string = await page.evaluate(([w, h]) => (window as any).gamesTest.cylinderPicture(w, h), [Math.round(SIZE * 0.5), Math.round(SIZE * 0.625)] as const);
    writeFileSync(join(out, 'cylinder-mapping.png'), Buffer.from(tower.slice(tower.indexOf(',') + 1), 'base64'));
    console.log(`box-mapping.png, cylinder-mapping.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('parallax')) {
    // A wall seen along its face, near, middle and far, without and with parallax (pages/games.ts).
    const t0 = performance.now();
    await openHarness('/pages/games.html', 'gamesTest');
    const url: string = await page.evaluate(([w, h]) => (window as any).gamesTest.parallaxPicture(w, h), [Math.round(SIZE * 0.5), Math.round(SIZE * 0.375)] as const);
    writeFileSync(join(out, 'parallax.png'), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    console.log(`parallax.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('three-scene')) {
    // examples/three: the game scene (world-mapped floor and walls, a triplanar box,
    // instanced pillars, a panel of baked maps, one wall's colliders as wireframes).
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 960, height: 540 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/examples/three/');
    await ui.waitForFunction(() => (window as unknown as { example?: { ready: boolean } }).example?.ready, undefined, { timeout: 60_000 });
    await ui.mouse.move(420, 250);
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'three-scene.png') });
    await ui.close();
    console.log(`three-scene.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  /**
   * The picture an example draws of itself (window.example.picture, at `size`) once it is
   * ready, after `prepare` (the pointer moved, frames stepped...), written as `name`.png.
   */
  const examplePicture = async (name: string, path: string, viewport: { width: number; height: number }, size: [number, number], prepare: (ui: Page) => Promise<void> = async () => {}) => {
    const ui = await browser.newPage({ viewport });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + path);
    await ui.waitForFunction(() => (window as unknown as { example?: { ready: boolean } }).example?.ready, undefined, { timeout: 120_000 });
    await prepare(ui);
    const url: string = await ui.evaluate(([w, h]) => (window as any).example.picture(w, h), size);
    writeFileSync(join(out, `${name}.png`), Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    await ui.close();
  };
  if (!only || only.includes('courtyard')) {
    // examples/courtyard: walls built along paths (a closed courtyard with a gate and
    // windows, a round tower), lit, a ball rolled through the gate; on WebGLRenderer and
    // on WebGPURenderer, each drawn into a target and read back (?still: no frame loop).
    const t0 = performance.now();
    for (const [name, query] of [['courtyard', '?still'], ['courtyard-webgpu', '?still&webgpu']] as const) {
      await examplePicture(name, '/examples/courtyard/' + query, { width: 480, height: 270 }, [960, 540], (ui) =>
        ui.evaluate(() => {
          const ex = (window as any).example;
          for (let k = 0; k < 96; k++) ex.step();
          ex.camera.position.set(-7.5, 5.2, -17);
          ex.camera.lookAt(1, 1.2, -3);
        }),
      );
    }
    console.log(`courtyard.png, courtyard-webgpu.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('r3f')) {
    // examples/r3f: the wall in react-three-fiber's JSX, the brick under the pointer outlined,
    // drawn into a target at twice the page's size and read back.
    const t0 = performance.now();
    await examplePicture('r3f', '/examples/r3f/', { width: 480, height: 300 }, [960, 600], async (ui) => {
      await ui.mouse.move(200, 120);
      await ui.waitForFunction(() => (window as unknown as { example: { hovered: unknown } }).example.hovered, undefined, { timeout: 30_000 });
    });
    console.log(`r3f.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('babylon')) {
    // examples/babylon: the wall as a Babylon.js material plugin, on StandardMaterial and PBRMaterial.
    const t0 = performance.now();
    await examplePicture('babylon', '/examples/babylon/?still', { width: 480, height: 300 }, [960, 600]);
    console.log(`babylon.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground')) {
    // The playground itself, as README shows it: 4 samples, a brick inspected, the line histogram.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?seed=7&samples=4&x=4.5&y=2&scale=44');
    await ui.waitForFunction(() => document.querySelector('#lines table') !== null && Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0);
    await ui.waitForFunction(() => document.querySelectorAll('#thumbs button[data-drawn]').length === document.querySelectorAll('#thumbs button').length, undefined, { timeout: 60_000 });
    await ui.mouse.move(760, 330);
    await ui.locator('#outline').waitFor();
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'playground.png') });
    await ui.close();
    console.log(`playground.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground-preview')) {
    // The playground's 3D preview: the look in force (cobblestone) on a short wall built along a path.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?seed=7&preset=cobblestone&samples=2');
    await ui.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0, undefined, { timeout: 60_000 });
    await ui.click('#preview-toggle');
    await ui.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#preview-canvas')!.dataset.frames ?? 0) > 0, undefined, { timeout: 120_000 });
    await ui.locator('#preview').evaluate((e) => e.scrollIntoView({ block: 'center' }));
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'playground-preview.png') });
    await ui.close();
    console.log(`playground-preview.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground-openings')) {
    // Openings drawn in the playground: a door, a window, a set stone and a hole, the window selected for editing, the lintel inspected.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?seed=7&samples=4&x=2&y=1.5&scale=56&openings=door:-1.5,-5,1.5,3.25;window:3,-1.5,1.25,1.5;stone:-2,1,2.5,0.625;hole:5.5,2,0.5,0.5');
    await ui.waitForFunction(() => document.querySelector('#lines table') !== null && Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0 && document.querySelector<HTMLCanvasElement>('#wall')!.dataset.owed === undefined, undefined, { timeout: 60_000 });
    await ui.waitForFunction(() => document.querySelectorAll('#thumbs button[data-drawn]').length === document.querySelectorAll('#thumbs button').length, undefined, { timeout: 60_000 });
    await ui.locator('#opening-tool').selectOption('edit');
    // The window's middle, on screen: centre (640, 400) at (2, 1.5), 56 pixels a cell.
    await ui.mouse.click(640 + (3.625 - 2) * 56, 400 - (-0.75 - 1.5) * 56);
    await ui.mouse.move(640 + (-0.75 - 2) * 56, 400 - (-1.4 - 1.5) * 56);
    await ui.locator('#outline').waitFor();
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'playground-openings.png') });
    await ui.close();
    console.log(`playground-openings.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground-phone')) {
    // Phone width with touch: a URL notice above the readouts, a tapped brick; then the panel open over the histogram.
    const t0 = performance.now();
    const phone = await browser.newContext({ viewport: { width: 390, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });
    const ui = await phone.newPage();
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?seed=abc&x=2.5&scale=40');
    await ui.waitForFunction(() => document.querySelector('#lines svg') !== null && Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0);
    await ui.touchscreen.tap(200, 420);
    await ui.locator('#outline').waitFor();
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'playground-phone.png') });
    await ui.getByRole('button', { name: 'controls' }).click();
    await ui.waitForFunction(() => document.querySelectorAll('#thumbs button[data-drawn]').length === document.querySelectorAll('#thumbs button').length, undefined, { timeout: 60_000 });
    await ui.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await ui.screenshot({ path: join(out, 'playground-phone-panel.png') });
    await phone.close();
    console.log(`playground-phone.png, playground-phone-panel.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground-export')) {
    // The export section after a material set: its fields, its buttons and what it wrote.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1100, height: 1400 }, acceptDownloads: true });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?seed=7&scale=30');
    await ui.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.frames ?? 0) > 0);
    await ui.getByLabel('width', { exact: true }).fill('256');
    await ui.getByLabel('height', { exact: true }).fill('256');
    await ui.getByLabel('normal map', { exact: true }).selectOption('directx');
    const download = ui.waitForEvent('download');
    await ui.getByRole('button', { name: 'export material set' }).click();
    await download;
    await ui.locator('#export-status').filter({ hasText: 'MB in' }).waitFor({ timeout: 120_000 });
    await ui.locator('#export').screenshot({ path: join(out, 'playground-export.png') });
    await ui.close();
    console.log(`playground-export.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('playground-period')) {
    // A 4096 x 4096 tileable period being built in the playground's worker: its progress and cancel.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1100, height: 700 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/?tileable=16x16&maxLine=2&scale=20');
    await ui.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#wall')!.dataset.tileable === '16x16', undefined, { timeout: 60_000 });
    await ui.locator('#control-tileable').fill('4096x4096');
    await ui.waitForFunction(() => document.querySelector<HTMLProgressElement>('#period-progress progress')!.value > 0.3, undefined, { timeout: 60_000, polling: 5 });
    await ui.screenshot({ path: join(out, 'playground-period.png'), clip: { x: 0, y: 0, width: 320, height: 260 } });
    await ui.close();
    console.log(`playground-period.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only || only.includes('elements')) {
    // 100 <stochastic-wall> thumbnails on one page: one shared WebGL2 context draws them all.
    const t0 = performance.now();
    const ui = await browser.newPage({ viewport: { width: 1000, height: 690 } });
    ui.on('pageerror', (e) => console.error(e));
    await ui.goto(server.origin + '/pages/renderer.html');
    await ui.evaluate(async () => {
      const looks = ['castle', 'ashlar', 'cobblestone', 'flagstone', 'magma', 'mosaic', 'stainedGlass'];
      document.body.style.margin = '0';
      document.body.innerHTML = Array.from({ length: 100 }, (_, k) => `<stochastic-wall id="w${k}" seed="${k}" shading="${looks[k % 7]}" scale="12" style="display: inline-block; width: 96px; height: 60px; margin: 2px"></stochastic-wall>`).join('');
      const module = '/src/element.ts';
      await import(module);
    });
    await ui.waitForFunction(() => Array.from(document.querySelectorAll('stochastic-wall')).every((e) => (e as unknown as { frames: number }).frames > 0), undefined, { timeout: 60_000 });
    await ui.screenshot({ path: join(out, 'elements.png') });
    await ui.close();
    console.log(`elements.png (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  }
  if (!only) {
    const json = (v: unknown) => JSON.stringify(v, (_, x) => (x === Infinity ? 'Infinity' : x));
    const md = [
      '# Gallery',
      '',
      `Made by \`npm run gallery\` (scripts/gallery.ts): each picture is the renderer in headless Chromium (SwiftShader), ${SIZE} x ${SIZE} pixels, with the options and camera below. A preset's fields are in \`src/core/shading.ts\`; docs/SHADING.md says what each does.`,
      '',
      ...entries.flatMap((e) => [`## ${e.title}`, '', `![${e.title}](${basename(out)}/${e.name}.png)`, '', `\`createWallRenderer(canvas, ${json(e.options)})\`, camera \`${json(e.camera)}\``, '']),
      '## Filtered against its truth',
      '',
      ...FILTERED.flatMap((p) => [`![${p} at 4 px per cell: the truth, antialiased, point-sampled](${basename(out)}/filter-${p}-4.png)`, '']),
      `Each picture, left to right: the truth (the look drawn at 8 x 8 the resolution and box-filtered), one antialiased sample, one point sample (\`antialias: false\`); 48 x 32 pixels at 4 pixels per cell, each shown 4 x 4 (pages/filter.ts, docs/SHADING.md, "Every distance").`,
      '',
      '## A ground at eye height',
      '',
      ...GROUNDS.flatMap((p) => [`![A three.js ground of ${p} from eye height: point-sampled, filtered, the truth](${basename(out)}/ground-${p}.png)`, '']),
      `wallMaterial on a three.js ground, 4 cells per metre, seen from 1.7 m up, ${GROUND[0]} x ${GROUND[1]}, top to bottom: point samples (\`antialias: false\`; before), one filtered sample (the default; after), the truth (the same frame at 4 x 4 the resolution, box-filtered). pages/ground.ts; docs/SHADING.md, "A ground at eye height".`,
      '',
      '## three.js on WebGL and on WebGPU',
      '',
      `![wallMaterial on WebGLRenderer, wallNodeMaterial on WebGPURenderer's WebGPU and WebGL2 backends](${basename(out)}/webgpu-three.png)`,
      '',
      "Left to right: `wallMaterial` on three's WebGLRenderer (GLSL), then `wallNodeMaterial` (stochastic-wall/tsl) on WebGPURenderer's WebGPU backend (WGSL) and on its WebGL2 fallback (GLSL); the same scene and options, `{ seed: 3, scale: 6 }`. pages/tsl.ts; docs/WGSL.md.",
      '',
      `![wallNodeViewMaterial's shaded, bricks, uv, distance, normal and height views of a tileable wall laid around a window, on WebGPU](${basename(out)}/webgpu-views.png)`,
      '',
      "`wallNodeViewMaterial` on WebGPURenderer's WebGPU backend, left to right: the shaded, bricks, uv, distance, normal and height views of one tileable wall (a 12 x 8-cell period, its edge map written into the WGSL by `withTileable`) laid around a window that repeats with the period; two periods across and up. pages/tsl.ts; docs/THREE.md.",
      '',
      `![The shaded wall in GLSL, in the WGSL as shipped, in the WGSL with its built-in min, max and clamp, and the difference times 64](${basename(out)}/wgsl-selects.png)`,
      '',
      "Left to right: `wallPixel` (castle, 1 sample, 24 px a cell) in the GLSL library on WebGL2, in the WGSL library as stochastic-wall/wgsl ships it (min, max and clamp written as selects, for speed on SwiftShader) and as shaders/*.wgsl write it, on WebGPU; then the first two's difference times 64: black, 0 levels of 255 at every pixel. pages/wgsl-cost.ts; docs/WGSL.md, \"What the WGSL costs\".",
      '',
      '## A laid wall\'s shadow, its hole open',
      '',
      `![A wall laid around a hole: its shadow with three's depth materials, then with wallShadowMaterials](${basename(out)}/hole-shadow.png)`,
      '',
      "A 4 x 4 m castle wall laid around a 1 x 2.5 m hole (`openings`), on WebGLRenderer with a directional light's shadow map: left, three's own depth material casts the shadow of a wall with no hole; right, `Object.assign(mesh, wallShadowMaterials(material))` lets the light through it. pages/games.ts, pages/shadows.ts; docs/OPENINGS.md, \"Shadows\".",
      '',
      "## A turned box: 'triplanar', 'world', 'box'",
      '',
      `![A box turned on three axes drawn with mapping 'triplanar', 'world' and 'box'](${basename(out)}/box-mapping.png)`,
      '',
      "A 2 x 1.2 x 1.2 box turned on three axes (castle, 5 cell heights a unit, WebGLRenderer), left to right in `mapping: 'triplanar'`, `'world'` and `'box'`. The first two lay the world's courses across it: level in the world, slanted against the box's edges and stretched on its faces; triplanar also blends in a faint second projection. `'box'` lays each face in the box's own frame: courses along its edges, bricks of their world size, one projection a face. pages/games.ts; docs/THREE.md, \"Where the wall lies\".",
      '',
      "## A round tower: 'cylinder'",
      '',
      `![A round tower in mapping 'cylinder', in 'world', and in 'cylinder' from twice as far](${basename(out)}/cylinder-mapping.png)`,
      '',
      "A tower of radius 1 (castle, 4 cell heights a unit, WebGLRenderer), the period's two ends turned towards the camera: left, `mapping: 'cylinder'` with `tileable: { width: 2 * Math.round(Math.PI * r * scale / aspect), height: 16 }`, the period once round: every course runs round at one height, the bricks keep their size, and no seam shows where the ends meet (mid-tower, filtered: the angle's derivatives come from the position's). Middle, `'world'`: the front and the sides are different projections, stretched towards the silhouette. Right, the cylinder from twice as far. pages/games.ts; docs/THREE.md, \"Where the wall lies\".",
      '',
      '## Relief in depth: parallax',
      '',
      `![A wall seen along its face from near, middle and far: without parallax above, with it below](${basename(out)}/parallax.png)`,
      '',
      "A castle wall (4 cell heights a metre, `mapping: 'world'`, WebGLRenderer) seen 72 degrees from its normal from 0.8, 2.5 and 8 m, lit from the left. Top row: the relief is the normal's alone, and the joints lie flat on the face. Bottom row: `parallax: { depth: 0.15, steps: 12 }`: each pixel shows the stone its view ray meets, so the near faces stand out of the mortar and hide the far side of each joint, the bed joints narrowing to slits; the silhouette (the wall's edge) stays flat. pages/games.ts; docs/SHADING.md, \"Relief in depth\".",
      '',
      '## A game scene in three.js',
      '',
      `![examples/three: world-mapped floor and walls, a triplanar box, instanced pillars, baked maps, colliders](${basename(out)}/three-scene.png)`,
      '',
      "examples/three at 960 x 540: a cobblestone floor and two castle walls in `mapping: 'world'` (the back wall is two meshes meeting with no seam), a flagstone box in `'triplanar'`, three ashlar pillars of one `InstancedMesh` (world mapping: each differs), a panel dressed with `bakeWallTextures` of a tileable mosaic wall (one period repeated twice), and `wallColliders` of the left back wall drawn as green wireframes. docs/THREE.md.",
      '',
      '## A courtyard built along paths',
      '',
      `![examples/courtyard on WebGLRenderer: a closed courtyard wall with a gate and windows, a round tower, a ball through the gate](${basename(out)}/courtyard.png)`,
      '',
      `![The same on WebGPURenderer](${basename(out)}/courtyard-webgpu.png)`,
      '',
      "examples/courtyard at 960 x 540, on WebGLRenderer (`stochastic-wall/three`), then on WebGPURenderer (`stochastic-wall/tsl`): `createWallPath` of a closed 16 x 12 m path with a gate (quoins up its jambs, a lintel) and four windows (lintels, sills), its stones folding round every corner, its coping in cobblestone; a tower of 64 segments; a flagstone ground in `mapping: 'world'`; Rapier rolls a ball through the gate against `wallPathColliders`' boxes, 96 steps in. docs/PATHS.md.",
      '',
      '## A wall in react-three-fiber',
      '',
      `![examples/r3f: a cobblestone ground and a castle wall in JSX, the brick under the pointer outlined](${basename(out)}/r3f.png)`,
      '',
      "examples/r3f at 960 x 600: `<wallMaterial {...look} />` on a ground and a wall in react-three-fiber's JSX (`extend({ WallMaterial })` from `stochastic-wall/r3f`), the brick under the pointer named by the core (`wallWorldPoint`, `brickAt`) and outlined. The browser test draws the same scene with `stochastic-wall/three` and finds no pixel different. docs/R3F.md.",
      '',
      '## A wall in Babylon.js',
      '',
      `![examples/babylon: a cobblestone ground, two castle walls with a door, a flagstone box, lit by a sun with shadows](${basename(out)}/babylon.png)`,
      '',
      "examples/babylon at 960 x 600, on Babylon.js's WebGL2 Engine: `wallMaterialPlugin` on a PBRMaterial ground (cobblestone), two StandardMaterial walls meeting at a corner (`mapping: 'world'`, the back one laid around a door, its hole discarded) and a PBRMaterial box in triplanar, under a sun with a shadow generator and a hemispheric sky. The browser test finds the plugin's views equal to stochastic-wall/three's for every preset, on both materials. docs/BABYLON.md.",
      '',
      '## The playground',
      '',
      `![The playground](${basename(out)}/playground.png)`,
      '',
      '`npm start`, 1280 x 800, `?seed=7&samples=4&x=4.5&y=2&scale=44`, a brick under the pointer (docs/PLAYGROUND.md).',
      '',
      '## The playground\'s 3D preview',
      '',
      `![The playground with its 3D preview open: the look on a wall along a path, a door and a window](${basename(out)}/playground-preview.png)`,
      '',
      '`npm start`, `?seed=7&preset=cobblestone&samples=2`, the 3D preview shown: the look in force on an L of wall built with `createWallPath` (a door with quoins, a window), on a flagstone ground; it follows every control, orbits with a drag, and a right or Shift drag moves its light. docs/PLAYGROUND.md.',
      '',
      '## Openings in the playground',
      '',
      `![The playground with a door, a window, a set stone and a hole](${basename(out)}/playground-openings.png)`,
      '',
      '`?seed=7&samples=4&scale=56&openings=door:...;window:...;stone:...;hole:...`: the wall laid around them (holes show the page), the window selected with the edit tool, the door\'s lintel inspected (docs/PLAYGROUND.md, "Openings").',
      '',
      '## The material set',
      '',
      `![The export section after a material set](${basename(out)}/playground-export.png)`,
      '',
      'The export section after "export material set" at 256 x 256 with DirectX normals: one zip of albedo, normal, roughness and a 16-bit height.',
      '',
      '## At phone width',
      '',
      `![The playground at phone width](${basename(out)}/playground-phone.png) ![Its panel open](${basename(out)}/playground-phone-panel.png)`,
      '',
      '390 x 740 with touch, `?seed=abc&x=2.5&scale=40`: the URL\'s notice sits above the readouts in one column, a tapped brick is inspected; with the panel open it covers the histogram, opaque.',
      '',
      '## Building a tileable period',
      '',
      `![The playground building a 4096 x 4096 period](${basename(out)}/playground-period.png)`,
      '',
      'The playground building a 4096 x 4096 period in its worker (progress and cancel; the wall in force stays on screen).',
      '',
      '## 100 elements on one page',
      '',
      `![100 <stochastic-wall> elements](${basename(out)}/elements.png)`,
      '',
      'One hundred `<stochastic-wall>` thumbnails (seeds 0 to 99, the seven presets in turn), drawn by one shared WebGL2 context.',
      '',
    ].join('\n');
    writeFileSync(join(dirname(out), 'gallery.md'), md);
  }
} finally {
  await browser.close();
  await server.close();
}
