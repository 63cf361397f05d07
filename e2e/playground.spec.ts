// The playground in headless Chromium (SwiftShader): it draws, every control changes
// the picture, the URL restores it, pan and zoom move it, the line histogram proves the
// limit, the exports equal the screen, the inspector names the core's brick, and touch
// works at phone width.
import { test, expect, type Page } from '@playwright/test';
import { open as openPage } from './open.js';
import { readFileSync } from 'node:fs';
import { createTileableWall, createWall, SHADING_FIELDS, presets } from '../src/index.js';
import { decodePng, unzip } from '../tests/files.js';
import { THUMB_CAMERA, THUMB_HEIGHT, THUMB_WIDTH } from '../src/playground/view.js';
import { paletteWords, WORDS } from '../src/playground/words.js';
import { takeGpu, watchGpu } from './waits.js';

declare global {
  interface Window {
    /** The playground canvas's pixels, top row first. */
    grab(): { w: number; h: number; d: Uint8Array };
    digest(): string;
    shots: Record<string, { w: number; h: number; d: Uint8Array }>;
  }
}

/** Helpers every page gets before its scripts run. */
function helpers(): void {
  window.shots = {};
  window.grab = () => {
    const c = document.querySelector<HTMLCanvasElement>('#wall')!;
    const gl = c.getContext('webgl2')!;
    const w = c.width, h = c.height, raw = new Uint8Array(w * h * 4), d = new Uint8Array(w * h * 4);
    // The test's own read-back, not the page's (e2e/waits.ts).
    if (window.gpuWatch) window.gpuWatch.own++;
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    if (window.gpuWatch) window.gpuWatch.own--;
    for (let y = 0; y < h; y++) d.set(raw.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    return { w, h, d };
  };
  window.digest = () => {
    const { d } = window.grab();
    let a = 0x811c9dc5;
    const seen = new Set<number>();
    for (let k = 0; k < d.length; k += 4) {
      seen.add((d[k]! << 16) | (d[k + 1]! << 8) | d[k + 2]!);
      for (let c = 0; c < 3; c++) a = Math.imul(a ^ d[k + c]!, 16777619);
    }
    return `${(a >>> 0).toString(16)}/${seen.size}`;
  };
}

/**
 * Waits until the page has drawn what its last event asked for at full resolution (the
 * redraw is one animation frame later; after a burst of changes the full frame follows a
 * reduced-resolution preview once the changes stop).
 */
async function settled(page: Page): Promise<string> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#wall')!.dataset.owed === undefined, undefined, { timeout: 30_000 });
  return page.evaluate(() => window.digest());
}

async function open(page: Page, query = ''): Promise<string[]> {
  const errors = await openPage(page, `/${query}`, () => Number(document.querySelector<HTMLCanvasElement>('#wall')?.dataset.frames ?? 0) > 0, { init: helpers });
  await expect(page.locator('#backend')).toHaveText('WebGL2 shader');
  return errors;
}

const distinct = (digest: string) => Number(digest.split('/')[1]);
/** A control of the panel by its API name: its label is in words, with the name beside it. */
const field = (page: Page, api: string) => page.locator(`#control-${api.replace(/\W+/g, '-')}`);
const param = (page: Page, name: string) => new URL(page.url()).searchParams.get(name);

test('loads with no console errors and draws a non-blank wall; every control has a label in words, and a description ending with its API name', async ({ page }) => {
  const errors = await open(page);
  expect(distinct(await settled(page))).toBeGreaterThan(200);
  for (const [name, href] of [['three.js', '/examples/three/'], ['a courtyard', '/examples/courtyard/'], ['react-three-fiber', '/examples/r3f/'], ['Babylon.js', '/examples/babylon/'], ['<stochastic-wall>', '/examples/element/'], ['WebGL2, no engine', '/examples/webgl2/'], ['WebGPU, no engine', '/examples/webgpu/']]) {
    await expect(page.getByRole('link', { name: name! })).toHaveAttribute('href', href!);
  }
  for (const name of ['seed', 'colors', 'maxLine', 'view', 'samples', 'tileable', 'x', 'y', 'scale', 'preset', ...SHADING_FIELDS.filter((f) => f.name !== 'palette').map((f) => f.name), 'palette 1 color', 'palette 1 weight']) {
    await expect(field(page, name), name).toHaveCount(1);
    // Words only; the API name ends the tooltip, for reading the URL and the code.
    const m = / (\d+) (color|weight)$/.exec(name);
    const words = m ? paletteWords(Number(m[1]), m[2] as 'color' | 'weight') : WORDS[name as keyof typeof WORDS];
    await expect(field(page, name), name).toHaveAccessibleName(words.label);
    await expect(field(page, name), name).toHaveAttribute('title', `${words.tip} (in the URL and the code: ${m ? 'palette' : name})`);
  }
  await expect(field(page, 'colors')).toHaveAccessibleName('brick-size variety');
  await expect(field(page, 'maxLine')).toHaveAccessibleName('longest straight joint');
  // Every visible control says what it does (and its unit) in a tooltip.
  const silent = await page.evaluate(() => Array.from(document.querySelectorAll<HTMLElement>('input, select, textarea, button')).filter((e) => e.offsetParent !== null && !e.title && !e.closest('[title]')).map((e) => e.outerHTML.slice(0, 80)));
  expect(silent).toEqual([]);
  // The debug views sit in a group of their own.
  expect(await field(page, 'view').locator('optgroup').evaluateAll((gs) => gs.map((g) => `${(g as HTMLOptGroupElement).label}: ${Array.from(g.children).map((o) => (o as HTMLOptionElement).value).join(' ')}`))).toEqual([
    'the wall: shaded albedo height normal roughness',
    'how it is built: orientation structure bricks uv distance',
  ]);
  const unlabelled = await page.evaluate(() => Array.from(document.querySelectorAll('input, select, textarea')).filter((e) => !(e as HTMLInputElement).labels?.length).map((e) => e.outerHTML));
  expect(unlabelled).toEqual([]);
  await expect(page.locator('#lines')).toHaveAttribute('data-limit', '2');
  await expect(page.locator('#frame')).toContainText('ms');
  expect(errors).toEqual([]);
});

test('each control changes the picture; bad text is reported and changes nothing', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page);
  let last = await settled(page);
  const changed = async (what: string) => {
    const now = await settled(page);
    expect(now, what).not.toBe(last);
    last = now;
  };
  for (const [name, value] of [['seed', '5'], ['colors', '6'], ['samples', '2'], ['x', '3.5'], ['y', '-2.25']] as const) {
    await field(page, name).fill(value);
    await changed(name);
  }
  for (const [name, value] of [['maxLine', '5'], ['maxLine', 'off'], ['view', 'bricks'], ['view', 'shaded'], ['antialias', 'off'], ['antialias', 'on'], ['preset', 'cobblestone']] as const) {
    await field(page, name).selectOption(value);
    await changed(`${name} ${value}`);
  }
  // The filter's switch is in the URL when off, and a link restores it.
  await field(page, 'antialias').selectOption('off');
  await changed('antialias off again');
  await expect(page).toHaveURL(/[?&]antialias=off(&|$)/);
  await field(page, 'antialias').selectOption('on');
  await changed('antialias on again');
  await field(page, 'scale').fill('5.5');
  await changed('scale');
  const current = presets.cobblestone as unknown as Record<string, number>;
  for (const f of SHADING_FIELDS) {
    if (f.floats === 16) continue;
    const input = field(page, f.name);
    if (f.floats === 3) await input.fill('#ff00aa');
    else await input.fill(String(current[f.name] === f.min + 0.3 * (f.max - f.min) ? f.max : f.min + 0.3 * (f.max - f.min)));
    await changed(f.name);
  }
  await field(page, 'palette 2 color').fill('#00ff00');
  await changed('palette colour');
  await field(page, 'palette 1 weight').fill('9');
  await changed('palette weight');
  await page.getByRole('button', { name: 'remove palette 1' }).click();
  await changed('remove a colour');
  await page.getByRole('button', { name: 'add a colour' }).click();
  await expect(field(page, 'palette 4 color')).toHaveCount(1);
  await field(page, 'palette 4 color').fill('#0000ff');
  await changed('add a colour');
  await page.getByRole('button', { name: 'reset to the preset' }).click();
  await changed('reset');
  await page.getByRole('button', { name: 'random seed' }).click();
  await changed('dice');

  // Text is read strictly and refused with the API's message, naming the field as the panel does; the picture stays.
  for (const [name, text, message] of [
    ['colors', '2', 'brick-size variety must be an integer in [3, 64], got 2'],
    ['samples', '40', 'smoothing must be an integer in [1, 32], got 40'],
    ['seed', '0x10', 'pattern: "0x10" is not a decimal number'],
    ['x', '9000000', 'centre x must be a finite number in (-8388608, 8388608), got 9000000'],
  ] as const) {
    // At its field: the field is marked invalid and described by the message.
    const input = field(page, name);
    await input.fill(text);
    await expect(input).toHaveAttribute('aria-invalid', 'true');
    await expect(input).toHaveAccessibleDescription(message);
    await expect(page.locator(`#control-${name}-error`)).toBeVisible();
    await expect(page.locator('#error')).toBeHidden();
    expect(await settled(page)).toBe(last);
  }
  await field(page, 'colors').fill('4');
  // A good value clears its field; the change redraws the others from the state, clearing theirs.
  await expect(page.locator('[aria-invalid="true"]')).toHaveCount(0);
  await expect(page.locator('.field-error:visible')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('the URL holds the state: a link restores the same pixels; seeds differ; a malformed URL is reported and drawn with the defaults', async ({ page, browser }) => {
  await open(page, '?seed=7&maxLine=5&preset=mosaic&mortarWidth=0.2&x=3.5&y=-2&scale=20&samples=2');
  const a = await settled(page);
  const entries = await page.evaluate(() => history.length);
  await field(page, 'seed').fill('9');
  await field(page, 'jitter').fill('0.9');
  const b = await settled(page);
  await expect.poll(() => param(page, 'seed')).toBe('9');
  await expect.poll(() => param(page, 'jitter')).toBe('0.9');
  expect(param(page, 'mortarWidth')).toBe('0.2');
  expect(param(page, 'preset')).toBe('mosaic');
  const link = page.url();
  // replaceState: the changes made no history entries.
  expect(await page.evaluate(() => history.length)).toBe(entries);

  const other = await browser.newPage();
  await open(other, new URL(link).search);
  expect(await settled(other)).toBe(b);
  expect(b).not.toBe(a);

  await open(other, '?seed=7');
  const seven = await settled(other);
  await open(other, '?seed=8');
  expect(await settled(other)).not.toBe(seven);

  await open(other, '');
  const defaults = await settled(other);
  await open(other, '?seed=abc&maxLine=-3');
  await expect(other.locator('#notices')).toBeVisible();
  await expect(other.locator('#notices')).toContainText('seed="abc" was ignored');
  await expect(other.locator('#notices')).toContainText('maxLine="-3" was ignored (maxLine must be an integer in [1, 16] or off, got -3)');
  expect(await settled(other)).toBe(defaults);
  // Nothing from the URL becomes markup.
  await open(other, `?view=${encodeURIComponent('<img src=x onerror=alert(1)>')}`);
  await expect(other.locator('#notices')).toContainText('view="<img src=x onerror=alert(1)>" was ignored');
  expect(await other.locator('#notices img').count()).toBe(0);
  await other.close();
});

/** Fraction of the overlap where the current picture at (x + dx, y + dy) equals shot `name` at (x, y). */
async function shifted(page: Page, name: string, dx: number, dy: number): Promise<number> {
  return page.evaluate(([name, dx, dy]) => {
    const a = window.shots[name as string]!, b = window.grab();
    let same = 0, all = 0;
    for (let y = 0; y < a.h; y++) for (let x = 0; x < a.w; x++) {
      const X = x + (dx as number), Y = y + (dy as number);
      if (X < 0 || Y < 0 || X >= b.w || Y >= b.h) continue;
      all++;
      const p = 4 * (y * a.w + x), q = 4 * (Y * b.w + X);
      if (a.d[p] === b.d[q] && a.d[p + 1] === b.d[q + 1] && a.d[p + 2] === b.d[q + 2]) same++;
    }
    return same / all;
  }, [name, dx, dy] as const);
}

test('pan and zoom move the picture as expected: drag, wheel, arrows, + and -, 0 resets', async ({ page }) => {
  await open(page, '?view=bricks');
  const home = await settled(page);
  const shoot = (name: string) => page.evaluate((n) => (window.shots[n] = window.grab()), name);
  await shoot('a');
  await page.mouse.move(450, 200);
  await page.mouse.down();
  await page.mouse.move(430, 190, { steps: 2 });
  await page.mouse.move(410, 176, { steps: 2 });
  await page.mouse.up();
  await settled(page);
  // The wall follows the pointer: what was at (x, y) is now at (x - 40, y - 24).
  expect(await shifted(page, 'a', -40, -24)).toBeGreaterThan(0.99);
  await expect.poll(() => Number(param(page, 'x'))).toBeCloseTo(40 / 36, 12);

  await shoot('b');
  await page.keyboard.press('ArrowLeft');
  await settled(page);
  expect(await shifted(page, 'b', 50, 0)).toBeGreaterThan(0.99);

  // + zooms 1.25x about the centre: a point d from the centre moves to 1.25 d.
  await shoot('c');
  await page.keyboard.press('+');
  await settled(page);
  const zoomed = await page.evaluate(() => {
    const a = window.shots.c!, b = window.grab();
    let same = 0, all = 0;
    for (let y = 20; y < b.h - 20; y += 7) for (let x = 20; x < b.w - 20; x += 7) {
      const X = Math.floor(320 + (x + 0.5 - 320) / 1.25), Y = Math.floor(200 + (y + 0.5 - 200) / 1.25);
      const p = 4 * (Y * a.w + X), q = 4 * (y * b.w + x);
      all++;
      if (a.d[p] === b.d[q] && a.d[p + 1] === b.d[q + 1] && a.d[p + 2] === b.d[q + 2]) same++;
    }
    return same / all;
  });
  expect(zoomed).toBeGreaterThan(0.95);
  await expect.poll(() => Number(param(page, 'scale'))).toBeCloseTo(45, 9);
  await page.keyboard.press('-');
  await expect.poll(() => Number(param(page, 'scale'))).toBeCloseTo(36, 9);

  // The wheel zooms about the pointer: the brick under it stays under it.
  await page.mouse.move(500, 120);
  await shoot('d');
  await page.mouse.wheel(0, -200);
  await settled(page);
  expect(await page.evaluate(() => {
    const a = window.shots.d!, b = window.grab(), k = 4 * (120 * a.w + 500);
    return [a.d[k], a.d[k + 1], a.d[k + 2]].join() === [b.d[k], b.d[k + 1], b.d[k + 2]].join();
  })).toBe(true);
  await expect.poll(() => Number(param(page, 'scale'))).toBeGreaterThan(40);

  await page.keyboard.press('0');
  expect(await settled(page)).toBe(home);
});

test('the histogram of line lengths: the longest is at most n for each n tried, and exceeds it when the limit is off', async ({ page }) => {
  await open(page, '?view=orientation&scale=4&seed=3');
  const figure = page.locator('#lines');
  for (const n of [1, 2, 3, 5, 8]) {
    await field(page, 'maxLine').selectOption(String(n));
    await expect(figure).toHaveAttribute('data-limit', String(n));
    const longest = Number(await figure.getAttribute('data-longest'));
    expect(longest, `n = ${n}`).toBeLessThanOrEqual(n);
    expect(longest, `n = ${n}`).toBeGreaterThanOrEqual(Math.min(n, 3));
    await expect(figure.locator('svg line.limit')).toHaveCount(1);
    await expect(figure.locator('tbody tr')).toHaveCount(longest);
    await expect(figure.locator('tbody tr.over')).toHaveCount(0);
    await expect(figure).toContainText(`longest straight joint: ${longest} cells, within the limit of ${n}`);
  }
  await field(page, 'maxLine').selectOption('off');
  await expect(figure).toHaveAttribute('data-limit', 'off');
  expect(Number(await figure.getAttribute('data-longest'))).toBeGreaterThan(8);
  // The table's numbers are the bars' numbers.
  const rows = await figure.locator('tbody tr').allInnerTexts();
  expect(rows[0]).toMatch(/^1\s+\d+\s+\d+$/);
  // Panning counts the new region.
  const before = await figure.innerText();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => figure.innerText()).not.toBe(before);
});

/** The last export, decoded by the browser, compared with the screen at an offset: the largest channel difference over the overlap, and the overlap's size. */
async function exportedAgainstScreen(page: Page, dx: number, dy: number): Promise<{ w: number; h: number; worst: number; overlap: number }> {
  return page.evaluate(async ([dx, dy]) => {
    const blob = await (await fetch(document.querySelector<HTMLAnchorElement>('#export-link')!.href)).blob();
    const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = c.getContext('2d')!;
    g.drawImage(bitmap, 0, 0);
    const img = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const s = window.grab();
    let worst = 0, overlap = 0;
    for (let y = 0; y < s.h; y++) for (let x = 0; x < s.w; x++) {
      const X = x + dx!, Y = y + dy!;
      if (X < 0 || Y < 0 || X >= bitmap.width || Y >= bitmap.height) continue;
      overlap++;
      for (let k = 0; k < 4; k++) worst = Math.max(worst, Math.abs(img[4 * (Y * bitmap.width + X) + k]! - s.d[4 * (y * s.w + x) + k]!));
    }
    return { w: bitmap.width, h: bitmap.height, worst, overlap };
  }, [dx, dy]);
}

test('an exported PNG decodes, has the size asked for, and equals the screen where they overlap; maps export; a slow export cancels', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, '?seed=3&samples=2&x=0.3&y=-7.6');
  await settled(page);
  for (const [w, h] of [[800, 500], [517, 203], [300, 200]] as const) {
    await page.getByLabel('width', { exact: true }).fill(String(w));
    await page.getByLabel('height', { exact: true }).fill(String(h));
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'export PNG' }).click();
    expect((await download).suggestedFilename()).toBe(`stochastic-wall-3-shaded-${w}x${h}.png`);
    await expect(page.locator('#export-status')).toContainText('MB in');
    // The centres line up: floor(width / 2) from the left, height - floor(height / 2) from the top.
    const r = await exportedAgainstScreen(page, Math.floor(w / 2) - 320, h - Math.floor(h / 2) - 200);
    expect([r.w, r.h]).toEqual([w, h]);
    expect(r.overlap).toBe(Math.min(w, 640) * Math.min(h, 400));
    expect(r.worst).toBe(0);
  }
  // The normal map: its own picture, the size asked for, equal to the normal view on screen.
  await page.getByLabel('picture', { exact: true }).selectOption('normal');
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export PNG' }).click();
  expect((await download).suggestedFilename()).toBe('stochastic-wall-3-normal-300x200.png');
  await expect(page.locator('#export-status')).toContainText('normal');
  await field(page, 'view').selectOption('normal');
  await settled(page);
  const normal = await exportedAgainstScreen(page, 150 - 320, 100 - 200);
  expect([normal.w, normal.h, normal.worst]).toEqual([300, 200, 0]);

  // 8192 x 8192: started, then cancelled.
  await page.getByLabel('width', { exact: true }).fill('8192');
  await page.getByLabel('height', { exact: true }).fill('8192');
  await page.getByRole('button', { name: 'export PNG' }).click();
  await expect(page.locator('#export-progress')).toBeVisible();
  await expect.poll(() => page.locator('#export-progress progress').evaluate((p) => (p as HTMLProgressElement).value)).toBeGreaterThan(0);
  await page.getByRole('button', { name: 'cancel' }).click();
  await expect(page.locator('#export-status')).toHaveText('export cancelled');
  await expect(page.locator('#export-progress')).toBeHidden();
  await page.getByLabel('width', { exact: true }).fill('9000');
  await page.getByRole('button', { name: 'export PNG' }).click();
  await expect(page.locator('#export-status')).toHaveText('export failed: export width must be an integer in [1, 8192], got 9000');
  await page.getByLabel('width', { exact: true }).fill('0x10');
  await page.getByRole('button', { name: 'export PNG' }).click();
  await expect(page.locator('#export-status')).toHaveText('export failed: export width: "0x10" is not a decimal number');
  // The next export says it runs; the last one's failure does not stay. Cancelling it
  // throws nothing into the page (the PNG stream's reader is let go quietly).
  await page.getByLabel('width', { exact: true }).fill('8192');
  await page.getByRole('button', { name: 'export PNG' }).click();
  await expect(page.locator('#export-progress')).toBeVisible();
  await expect(page.locator('#export-status')).toHaveText('exporting 8192 x 8192 PNG…');
  await expect.poll(() => page.locator('#export-progress progress').evaluate((p) => (p as HTMLProgressElement).value)).toBeGreaterThan(0);
  await page.getByRole('button', { name: 'cancel' }).click();
  await expect(page.locator('#export-status')).toHaveText('export cancelled');
  await settled(page);
  expect(errors).toEqual([]);
});

test('the material set: albedo, normal (OpenGL or DirectX), roughness and a 16-bit height of one picture, in a zip or as four files, the parameters in each', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, '?seed=3&scale=24&x=0.3&y=-7.6');
  await settled(page);
  await page.getByLabel('width', { exact: true }).fill('96');
  await page.getByLabel('height', { exact: true }).fill('64');
  const read = async (d: Promise<import('@playwright/test').Download>) => new Uint8Array(readFileSync((await (await d).path())!));
  // One zip, OpenGL normals.
  const archive = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export material set' }).click();
  expect((await archive).suggestedFilename()).toBe('stochastic-wall-3-material-opengl-96x64.zip');
  const files = unzip(await read(archive));
  expect(files.map((f) => f.name)).toEqual(['albedo', 'normal-opengl', 'roughness', 'height16'].map((m) => `stochastic-wall-3-${m}-96x64.png`));
  const [albedo, normal, roughness, height] = files.map((f) => decodePng(f.data));
  for (const p of [albedo!, normal!, roughness!, height!]) {
    expect([p.width, p.height]).toEqual([96, 64]);
    expect(p.text).toContain(`stochastic-wall playground ?`);
    expect(p.text).toContain('seed=3');
  }
  expect(normal!.text).toContain('normal map, OpenGL (+y up)');
  expect(height!.text).toContain('height, 16-bit');
  expect(albedo!.text).toContain('albedo (no lighting)');
  // The height has 16 bits: more than 256 levels, and the 8-bit height map is its rounding.
  expect(new Set(height!.grey).size).toBeGreaterThan(256);
  await page.getByLabel('picture', { exact: true }).selectOption('height');
  const h8 = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export PNG' }).click();
  const eight = decodePng(await read(h8));
  let worst = 0;
  for (let p = 0; p < 96 * 64; p++) worst = Math.max(worst, Math.abs(height!.grey[p]! / 257 - eight.rgb[3 * p]!));
  expect(worst).toBeLessThanOrEqual(1);
  // The albedo map is the albedo view (no light): grey stones would differ from the lit view.
  await page.getByLabel('picture', { exact: true }).selectOption('view');
  await field(page, 'view').selectOption('albedo');
  await settled(page);
  const view = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export PNG' }).click();
  expect([...decodePng(await read(view)).rgb]).toEqual([...albedo!.rgb]);
  expect(new Set(roughness!.rgb).size).toBeGreaterThan(1);

  // Four files, DirectX normals: green inverted, red and blue the same.
  await page.getByLabel('normal map', { exact: true }).selectOption('directx');
  await page.getByLabel('material set as', { exact: true }).selectOption('files');
  const downloads: Promise<Uint8Array>[] = [], names: string[] = [];
  page.on('download', (d) => {
    names.push(d.suggestedFilename());
    downloads.push(d.path().then((p) => new Uint8Array(readFileSync(p!))));
  });
  await page.getByRole('button', { name: 'export material set' }).click();
  await expect(page.locator('#export-status')).toContainText('MB in');
  await expect.poll(() => names.length).toBe(4);
  expect(names).toEqual(['albedo', 'normal-directx', 'roughness', 'height16'].map((m) => `stochastic-wall-3-${m}-96x64.png`));
  const dx = decodePng((await Promise.all(downloads))[1]!);
  expect(dx.text).toContain('normal map, DirectX (+y down)');
  let same = true;
  for (let p = 0; p < 96 * 64; p++) {
    same &&= dx.rgb[3 * p] === normal!.rgb[3 * p] && dx.rgb[3 * p + 1] === 255 - normal!.rgb[3 * p + 1]! && dx.rgb[3 * p + 2] === normal!.rgb[3 * p + 2];
  }
  expect(same).toBe(true);
  expect(errors).toEqual([]);
});

test('the SVG export parses, opens at its real size in mm, its bricks are the core bricks tiling the view, its joints at the look\'s width and colour', async ({ page }) => {
  await open(page, '?scale=40&x=12.25&y=-3.5&preset=ashlar');
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export SVG' }).click();
  const file = await (await download).path();
  const text = readFileSync(file!, 'utf8');
  expect(await page.evaluate((t) => new DOMParser().parseFromString(t, 'image/svg+xml').querySelector('parsererror') === null, text)).toBe(true);
  const [vx, vy, vw, vh] = /viewBox="([^"]+)"/.exec(text)![1]!.split(' ').map(Number) as [number, number, number, number];
  const drawn = [...text.matchAll(/<rect x="([^"]+)" y="([^"]+)" width="([^"]+)" height="([^"]+)" fill="#[0-9a-f]{6}" data-i="(-?\d+)" data-j="(-?\d+)" data-brick="([^"]+)"\/>/g)];
  // The bricks' rectangles (clipped to the view), and the stones drawn inside them.
  const rects = drawn.map((m) => [...m[7]!.split(' ').map(Number), Number(m[5]), Number(m[6])]);
  const stones = drawn.map((m) => m.slice(1, 5).map(Number));
  // The view: 640 x 400 CSS pixels at 40 per cell height, cells 2 wide (ashlar).
  expect(vw).toBeCloseTo(640 / 40, 9);
  expect(vh).toBeCloseTo(400 / 40, 9);
  // At its real size: 100 mm per cell height by default.
  expect(/ width="([^"]+)mm" height="([^"]+)mm"/.exec(text)!.slice(1).map(Number)).toEqual([1600, 1000]);
  // The joints at the look's width and colour: the mortar behind, each stone inset by half
  // the joint on its own sides and not where the view cuts it.
  const ashlar = presets.ashlar, hex = `#${ashlar.mortarColor.map((v) => Math.round(v * 255).toString(16).padStart(2, '0')).join('')}`;
  expect(text).toContain(`<path id="mortar" fill-rule="evenodd" d="M${vx} ${vy}h${vw}v${vh}h${-vw}z" fill="${hex}"/>`);
  const half = ashlar.mortarWidth / 2;
  stones.forEach(([x, y, w, h], k) => {
    const [X, Y, W, H] = rects[k]!;
    const near = (a: number, b: number) => Math.abs(a - b) < 1e-6;
    expect(near(x!, X! + (near(X!, vx) ? 0 : half)), `stone ${k} left`).toBe(true);
    expect(near(y!, Y! + (near(Y!, vy) ? 0 : half)), `stone ${k} top`).toBe(true);
    expect(near(x! + w!, X! + W! - (near(X! + W!, vx + vw) ? 0 : half)), `stone ${k} right`).toBe(true);
    expect(near(y! + h!, Y! + H! - (near(Y! + H!, vy + vh) ? 0 : half)), `stone ${k} bottom`).toBe(true);
  });
  // Another cell size: another real size, the same drawing.
  await page.getByLabel('cell size, mm').fill('12.5');
  const again = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export SVG' }).click();
  const second = readFileSync((await (await again).path())!, 'utf8');
  expect(/ width="([^"]+)mm" height="([^"]+)mm"/.exec(second)!.slice(1).map(Number)).toEqual([200, 125]);
  await page.getByLabel('cell size, mm').fill('0');
  await page.getByRole('button', { name: 'export SVG' }).click();
  await expect(page.locator('#export-status')).toHaveText('export failed: cell size must be a number of millimetres in (0, 10000], got 0');
  const area = rects.reduce((s, [, , w, h]) => s + w! * h!, 0);
  expect(area / (vw * vh)).toBeCloseTo(1, 9);
  for (let a = 0; a < rects.length; a++) {
    const [x, y, w, h] = rects[a]!;
    expect(x! >= vx - 1e-9 && y! >= vy - 1e-9 && x! + w! <= vx + vw + 1e-9 && y! + h! <= vy + vh + 1e-9).toBe(true);
    for (let b = a + 1; b < rects.length; b++) {
      const [X, Y, W, H] = rects[b]!;
      const ox = Math.min(x! + w!, X! + W!) - Math.max(x!, X!), oy = Math.min(y! + h!, Y! + H!) - Math.max(y!, Y!);
      expect(ox > 1e-7 && oy > 1e-7, `bricks ${a} and ${b} overlap`).toBe(false);
    }
  }
  const core = createWall().bricksIn(vx / 2, -(vy + vh), (vx + vw) / 2, -vy);
  expect(rects.map(([, , , , i, j]) => `${i},${j}`).sort()).toEqual(core.map((b) => `${b.i},${b.j}`).sort());
});

test('every word the panel shows is an artist\'s: no API name, no symbol of the paper, in the labels, the lists, the thumbnails and the readouts', async ({ page }) => {
  await open(page, '?view=bricks&seed=11&x=-100.5&y=30&scale=24');
  await page.getByLabel('exact figures in the inspector').check();
  await page.mouse.move(450.5, 150.5);
  await expect(page.locator('#inspector')).toContainText('random value');
  await expect(page.locator('#thumbs button[data-drawn]')).toHaveCount(Object.keys(presets).length, { timeout: 60_000 });
  await expect(page.locator('#frame')).toContainText('a frame');
  await expect(page.locator('#lines .summary')).toContainText('longest straight joint');
  // Every text a reader sees: the panel's labels, legends, list entries, buttons and
  // headings, the thumbnails, and the readouts (frame, inspector, line counts).
  const words = await page.evaluate(() => {
    const out: string[] = [];
    const seen = (e: Element) => (e as HTMLElement).checkVisibility?.() ?? true;
    for (const e of Array.from(document.querySelectorAll('label, legend, button, h1, h2, a, #frame, #inspector, #lines .summary, #lines text, #lines th, .hint, #backend'))) if (seen(e)) out.push((e as HTMLElement).innerText ?? e.textContent ?? '');
    for (const s of Array.from(document.querySelectorAll('select'))) if (seen(s)) for (const o of Array.from(s.querySelectorAll('option, optgroup'))) out.push(o instanceof HTMLOptGroupElement ? o.label : o.textContent!);
    return out.flatMap((t) => t.split('\n')).map((t) => t.trim()).filter(Boolean);
  });
  console.log(`the panel's words: ${[...new Set(words)].join(' | ')}`);
  // Names of products are spelt as their makers spell them.
  const api = words.map((t) => t.replace(/ShaderToy|WebGL2|WebGPU|OpenGL|DirectX/g, '')).filter((t) => /[a-z][A-Z]/.test(t) || /(^|[^\w-])n( |$|[=<>≤])/.test(t) || /\bcolors\b/.test(t) || /\((seed|colors|maxLine|samples|antialias|tileable|scale|preset|aspect|jitter|gradient|stamps|tilt|relief|glass|palette)\)/.test(t));
  expect(api).toEqual([]);
  for (const w of ['brick-size variety', 'longest straight joint', 'stained glass', 'stone colour 1', 'each stone a colour', 'no limit']) expect(words, w).toContain(w);
  expect(words.some((t) => /^\d+ x \d+ px · [\d.]+ ms a frame \(/.test(t)), 'the frame readout').toBe(true);
});

test('the inspector follows the pointer: a zoom or a pan that brings another stone under it says that one, and leaving the wall clears it', async ({ page }) => {
  await open(page, '?view=bricks&seed=11&x=-100.5&y=30&scale=24');
  const wall = createWall({ seed: 11 });
  const brickUnder = async (cx: number, cy: number) => {
    const [x, y, scale] = ['x', 'y', 'scale'].map((k) => Number(param(page, k)));
    return wall.brickAt(x! + (cx - 320) / scale!, y! + (200 - cy) / scale!);
  };
  const says = async (cx: number, cy: number) => {
    const b = await brickUnder(cx, cy);
    await expect(page.locator('#inspector')).toHaveAttribute('data-x0', String(b.x0));
    await expect(page.locator('#inspector')).toHaveAttribute('data-y0', String(b.y0));
    await expect(page.locator('#inspector')).toContainText(`its corner cell (${b.i}, ${b.j})`);
    return b.id;
  };
  await page.mouse.move(600.5, 60.5);
  const first = await says(600.5, 60.5);
  // Zoom out about the centre (the key), then pan (the keys): the pointer stays where it was.
  await page.locator('#wall').focus();
  const ids = [first];
  for (const key of ['-', '-', 'ArrowLeft', 'ArrowUp']) {
    const scale = param(page, 'scale'), x = param(page, 'x'), y = param(page, 'y');
    await page.keyboard.press(key);
    await expect.poll(() => [param(page, 'scale'), param(page, 'x'), param(page, 'y')].join()).not.toBe([scale, x, y].join());
    ids.push(await says(600.5, 60.5));
  }
  // Another stone came under the pointer on the way (so the inspector did not just stay).
  expect(new Set(ids).size).toBeGreaterThan(2);
  // Over the panel the pointer has left the wall: nothing is inspected or outlined.
  await page.mouse.move(100, 100);
  await expect(page.locator('#inspector')).toHaveText('hover or tap a brick');
  await expect(page.locator('#outline')).toBeHidden();
  expect(await page.locator('#inspector').evaluate((e) => Object.keys((e as HTMLElement).dataset))).toEqual([]);
  // A change of the wall while it is away says nothing of a stone.
  await field(page, 'seed').fill('12');
  await settled(page);
  await expect(page.locator('#inspector')).toHaveText('hover or tap a brick');
});

test("the hover inspector's brick is the core's brickAt at that point, said in words, outlined where the GPU drew it", async ({ page }) => {
  await open(page, '?view=bricks&seed=11&x=-100.5&y=30&scale=24');
  const wall = createWall({ seed: 11 });
  /** Bricks sharing a side with b, found by probing just outside each side (corners left out). */
  const sideNeighbours = (b: { x0: number; y0: number; x1: number; y1: number; id: number }) => {
    const ids = new Set<number>();
    for (let t = 0.005; t < 1; t += 0.005) {
      const x = b.x0 + t * (b.x1 - b.x0), y = b.y0 + t * (b.y1 - b.y0);
      for (const [px, py] of [[x, b.y0 - 1e-4], [x, b.y1 + 1e-4], [b.x0 - 1e-4, y], [b.x1 + 1e-4, y]] as const) ids.add(wall.brickAt(px, py).id);
    }
    return ids.size;
  };
  const at = (px: number, py: number) => wall.brickAt(-100.5 + (px + 0.5 - 320) / 24, 30 + (400 - py - 0.5 - 200) / 24).id;
  // Pixels just past a brick's side, across and down: a pixel off either way names another brick.
  const across = Array.from({ length: 200 }, (_, k) => 420 + k).find((x) => at(x, 150) !== at(x - 1, 150) && at(x, 150) === at(x + 1, 150))!;
  const down = Array.from({ length: 100 }, (_, k) => 20 + k).find((y) => at(500, y) !== at(500, y - 1) && at(500, y) === at(500, y + 1))!;
  for (const [px, py] of [[450, 150], [320, 190], [600, 60], [across, 150], [500, down]] as const) {
    // The renderer's convention: the centre at the pixel corner floor(w/2), floor(h/2) from the bottom-left.
    // The pointer at the pixel's centre, where the GPU sampled it.
    const b = wall.brickAt(-100.5 + (px + 0.5 - 320) / 24, 30 + (400 - py - 0.5 - 200) / 24);
    await page.mouse.move(px + 0.5, py + 0.5);
    await expect(page.locator('#inspector')).toContainText(`its corner cell (${b.i}, ${b.j})`);
    const d = await page.locator('#inspector').evaluate((e) => ({ ...(e as HTMLElement).dataset }));
    expect(d).toEqual({ i: String(b.i), j: String(b.j), x0: String(b.x0), y0: String(b.y0), x1: String(b.x1), y1: String(b.y1), random: String(b.random), opening: '-1', kind: 'stone' });
    // In words: its size, its colour of the palette (castle: 4 by weights 3, 2, 2, 1), its neighbours.
    const size = (v: number) => String(Number(v.toFixed(4)));
    const u = b.random * 8, tone = u >= 7 ? 4 : u >= 5 ? 3 : u >= 3 ? 2 : 1;
    await expect(page.locator('#inspector')).toContainText(`a stone ${size(b.x1 - b.x0)} x ${size(b.y1 - b.y0)} cells\ncolour ${tone} of 4, here #`);
    await expect(page.locator('#inspector')).toContainText(`${sideNeighbours(b)} stones share a side with it`);
    // The ids only on request.
    await expect(page.locator('#inspector')).not.toContainText('random');
    // (The box is on the panel: the pointer goes back to the wall after it.)
    await page.getByLabel('exact figures in the inspector').check();
    await page.mouse.move(px + 0.5, py + 0.5);
    await expect(page.locator('#inspector')).toContainText(`random value ${b.random}`);
    await expect(page.locator('#inspector')).toContainText(`id ${b.id}`);
    await page.getByLabel('exact figures in the inspector').uncheck();
    await page.mouse.move(px + 0.5, py + 0.5);
    // Inside the outline the GPU drew one flat colour: that of the pixel under the pointer.
    const box = (await page.locator('#outline').boundingBox())!;
    // (CSS layout rounds to 1/64 pixel.)
    expect(Math.abs(box.width - (b.x1 - b.x0) * 24)).toBeLessThan(0.02);
    expect(Math.abs(box.height - (b.y1 - b.y0) * 24)).toBeLessThan(0.02);
    const colours = await page.evaluate(([box, px, py]) => {
      const s = window.grab();
      const at = (x: number, y: number) => { const k = 4 * (Math.floor(y) * s.w + Math.floor(x)); return [s.d[k], s.d[k + 1], s.d[k + 2]].join(); };
      const inside = [];
      for (const fx of [0.15, 0.5, 0.85]) for (const fy of [0.15, 0.5, 0.85]) inside.push(at(box.x + fx * box.width, box.y + fy * box.height));
      return { pointer: at(px, py), inside, outside: at(box.x - 3, box.y + box.height / 2) };
    }, [box, px, py] as const);
    expect(new Set(colours.inside)).toEqual(new Set([colours.pointer]));
    expect(colours.outside).not.toBe(colours.pointer);
  }
});

test('nothing on the page\'s thread waits for the GPU on a first load, three times, nor during the exports (PNG, SVG, material set, height map) at 1280 x 800: every program it links was linked in the worker first', async ({ browser }) => {
  test.setTimeout(240_000);
  // The main-thread tasks' lengths are logged, never asserted (e2e/waits.ts says why).
  const tasks: string[] = [];
  for (let load = 1; load <= 3; load++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
    const page = await context.newPage();
    // Every task from the navigation on (buffered: those before the observer too).
    await page.addInitScript(() => {
      const w = window as unknown as { tasks: number[] };
      w.tasks = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) w.tasks.push(Math.round(e.duration));
      }).observe({ type: 'longtask', buffered: true });
    });
    await page.addInitScript(watchGpu);
    const errors = await openPage(page, '/', () => Number(document.querySelector<HTMLCanvasElement>('#wall')?.dataset.frames ?? 0) > 0, { init: helpers });
    // Loaded: the full frame, the thumbnails, the line counts (seconds each on a busy machine).
    await settled(page);
    await expect(page.locator('#thumbs button[data-drawn]')).toHaveCount(Object.keys(presets).length, { timeout: 60_000 });
    await expect(page.locator('#lines')).toHaveAttribute('data-longest', /\d/, { timeout: 60_000 });
    await page.waitForTimeout(500);
    const take = async (what: string) => {
      const t = await page.evaluate(() => (window as unknown as { tasks: number[] }).tasks.splice(0));
      tasks.push(`${what}: ${t.length ? t.join(', ') : 'none'} ms`);
      const gpu = await takeGpu(page);
      expect(gpu.waits, `${what}: the page's waits for the GPU`).toEqual([]);
      // The fragment sources of the keys sent to the worker, as the page's own module writes them.
      const sources = await page.evaluate(async (keys) => {
        const module = '/src/render/programs.ts';
        const { viewFragment } = (await import(/* @vite-ignore */ module)) as typeof import('../src/render/programs.js');
        return keys.map((k) => viewFragment(k as Parameters<typeof viewFragment>[0]));
      }, gpu.warmed);
      for (const link of gpu.links) {
        expect(sources.slice(0, link.warmedBefore).includes(link.fragment), `${what}: a program linked on the page's thread that the worker had not linked first:\n${link.fragment.slice(0, 400)}`).toBe(true);
      }
      return gpu.links.length;
    };
    expect(await take(`load ${load}`), 'programs linked on a first load').toBeGreaterThan(0);
    if (load === 3) {
      for (const [button, picture] of [['#export-png', 'view'], ['#export-svg', 'view'], ['#export-set', 'view'], ['#export-png', 'height']] as const) {
        await page.locator('#export-picture').selectOption(picture);
        await page.locator('#export-status').evaluate((e) => (e.textContent = ''));
        await page.locator(button).click();
        await expect(page.locator('#export-status')).toHaveText(/ MB in [\d.]+ s$/, { timeout: 120_000 });
        await take(`${button.slice(8)} of the ${picture}`);
      }
    }
    expect(errors).toEqual([]);
    await context.close();
  }
  console.log(`long tasks (logged, not asserted): ${tasks.join('; ')}`);
});

test('a 10-step slider drag answers at once: nothing on the page\'s thread waits for the GPU or links a program, a reduced-resolution preview, then the full frame', async ({ browser }) => {
  test.setTimeout(120_000);
  // A desktop window: a full frame takes about a second on SwiftShader here.
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.addInitScript(watchGpu);
  const errors = await open(page, '?seed=4');
  await settled(page);
  await page.evaluate(() => {
    const w = window as unknown as { longest: number; details: string[] };
    w.longest = 0;
    w.details = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.longest = Math.max(w.longest, e.duration);
    }).observe({ type: 'longtask' });
    new MutationObserver(() => w.details.push(document.querySelector<HTMLCanvasElement>('#wall')!.dataset.detail ?? '')).observe(document.querySelector('#wall')!, { attributeFilter: ['data-detail'] });
  });
  await takeGpu(page);
  const slider = field(page, 'jitter');
  await slider.scrollIntoViewIfNeeded();
  const box = (await slider.boundingBox())!;
  await page.mouse.move(box.x + 4, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) {
    await page.mouse.move(box.x + 4 + (k * (box.width - 8)) / 10, box.y + box.height / 2);
    await page.waitForTimeout(50);
  }
  await page.mouse.up();
  // The tasks are read before settled's own read-back, which waits for the full frame.
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#wall')!.dataset.owed === undefined, undefined, { timeout: 30_000 });
  const { longest, details } = await page.evaluate(() => {
    const w = window as unknown as { longest: number; details: string[] };
    return { longest: w.longest, details: w.details };
  });
  const done = await settled(page);
  const gpu = await takeGpu(page);
  // Logged, not asserted (e2e/waits.ts says why).
  console.log(`longest main-thread task ${longest.toFixed(0)} ms; details ${details.join(' ')}; ${await page.locator('#frame').innerText()}`);
  expect(gpu.waits, "the page's waits for the GPU during the drag").toEqual([]);
  expect(gpu.links.length, 'programs linked during the drag').toBe(0);
  expect(details).toContain('preview');
  await expect(page.locator('#wall')).toHaveAttribute('data-detail', 'full');
  // The frame it ends on is the full one: the same pixels as a page opened at that URL.
  await expect.poll(() => param(page, 'jitter')).toBe('1');
  const other = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await open(other, new URL(page.url()).search);
  expect(await settled(other)).toBe(done);
  await other.close();
  await expect(page.locator('#frame')).toContainText('ms');
  // Timed by the GPU's own clock where the browser has it (SwiftShader does), never by a read-back.
  const timing = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')!.getExtension('EXT_disjoint_timer_query_webgl2'));
  await expect(page.locator('#frame')).toHaveAttribute('data-timing', timing ? 'GPU timer' : 'fence');
  expect(errors).toEqual([]);
  await page.close();
});

test('a preset whose shader is not compiled yet says "compiling" before the page waits for it, then draws it', async ({ page }) => {
  const errors = await open(page, '?seed=2');
  await settled(page);
  // Watch the status from the page itself: it is up only between two frames.
  await page.evaluate(() => {
    const w = window as unknown as { said: string[] };
    w.said = [];
    const box = document.querySelector('#compiling')!;
    new MutationObserver(() => w.said.push((box as HTMLElement).hidden ? 'hidden' : box.textContent!)).observe(box, { attributes: true, childList: true });
  });
  await field(page, 'preset').selectOption('stainedGlass');
  const glass = await settled(page);
  const said = await page.evaluate(() => (window as unknown as { said: string[] }).said);
  expect(said).toContain('compiling the shader…');
  expect(said.at(-1)).toBe('hidden');
  await expect.poll(() => param(page, 'preset')).toBe('stainedGlass');
  // Compiled now: back and forth again says nothing.
  await field(page, 'preset').selectOption('castle');
  await settled(page);
  await page.evaluate(() => ((window as unknown as { said: string[] }).said = []));
  await field(page, 'preset').selectOption('stainedGlass');
  expect(await settled(page)).toBe(glass);
  expect(await page.evaluate(() => (window as unknown as { said: string[] }).said)).toEqual([]);
  expect(errors).toEqual([]);
});

test("preset thumbnails: drawn by the renderer in a worker, each the renderer's own picture of that preset; a click picks it", async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '?seed=5');
  await expect(page.locator('#thumbs button[data-drawn]')).toHaveCount(Object.keys(presets).length, { timeout: 60_000 });
  // Each thumbnail against the renderer on the page, same options, same camera.
  const worst = await page.evaluate(async ([camera, W, H]) => {
    const { createWallRenderer } = await import('/src/render/renderer.ts' as string);
    const out: Record<string, number> = {};
    for (const b of Array.from(document.querySelectorAll<HTMLButtonElement>('#thumbs button'))) {
      const img = b.querySelector('img')!;
      await img.decode();
      const c2 = new OffscreenCanvas(W, H), g = c2.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const shown = g.getImageData(0, 0, W, H).data;
      const c = document.createElement('canvas');
      const r = createWallRenderer(c, { seed: 0, colors: 4, maxLine: 2, shading: b.dataset.preset });
      r.resize(W, H);
      r.render(camera);
      const gl = c.getContext('webgl2')!, px = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
      r.dispose();
      let w = 0;
      for (let y = 0; y < H; y++) for (let k = 0; k < W * 4; k++) w = Math.max(w, Math.abs(shown[y * W * 4 + k]! - px[(H - 1 - y) * W * 4 + k]!));
      out[b.dataset.preset!] = w;
    }
    return out;
  }, [THUMB_CAMERA, THUMB_WIDTH, THUMB_HEIGHT] as const);
  expect(worst).toEqual(Object.fromEntries(Object.keys(presets).map((p) => [p, 0])));
  await expect(page.getByRole('button', { name: 'style castle' })).toHaveAttribute('aria-pressed', 'true');
  await page.getByRole('button', { name: 'style magma' }).click();
  await expect.poll(() => param(page, 'preset')).toBe('magma');
  await expect(field(page, 'preset')).toHaveValue('magma');
  await expect(page.getByRole('button', { name: 'style magma' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByRole('button', { name: 'style castle' })).toHaveAttribute('aria-pressed', 'false');
  expect(errors).toEqual([]);
});

test('undo and redo: the dice, a slider drag as one step, a preset; the camera stays; reset all, copy link, the shortcut list', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const errors = await open(page, '?seed=3&view=bricks&scale=30');
  const undoButton = page.getByRole('button', { name: 'undo' }), redoButton = page.getByRole('button', { name: 'redo' });
  // The URL's state is where the page starts: nothing to undo.
  await expect(undoButton).toBeDisabled();
  const start = await settled(page);
  await page.getByRole('button', { name: 'random seed' }).click();
  await expect.poll(() => param(page, 'seed')).not.toBe('3');
  const rolled = await settled(page);
  expect(rolled).not.toBe(start);
  await undoButton.click();
  await expect(field(page, 'seed')).toHaveValue('3');
  expect(await settled(page)).toBe(start);
  await redoButton.click();
  expect(await settled(page)).toBe(rolled);
  // From the keyboard, the focus on the wall.
  await page.locator('#wall').focus();
  await page.keyboard.press('Control+z');
  expect(await settled(page)).toBe(start);
  await page.keyboard.press('Control+Shift+z');
  expect(await settled(page)).toBe(rolled);
  await page.keyboard.press('Control+z');

  // A drag of the mortar slider (many input events in a burst) is one step; the camera is not a step.
  await field(page, 'view').selectOption('shaded');
  const shaded = await settled(page);
  const slider = field(page, 'mortarWidth');
  await slider.scrollIntoViewIfNeeded();
  const box = (await slider.boundingBox())!;
  await page.mouse.move(box.x + 4, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + 4 + k * (box.width - 8) / 10, box.y + box.height / 2);
  await page.mouse.up();
  await expect.poll(() => param(page, 'mortarWidth')).toBe('0.5');
  await page.locator('#wall').focus();
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => param(page, 'x')).not.toBe('0');
  const x = param(page, 'x');
  await undoButton.click();
  await expect.poll(() => param(page, 'mortarWidth')).toBe(null);
  expect(param(page, 'x')).toBe(x);
  await undoButton.click();
  await expect(field(page, 'view')).toHaveValue('bricks');
  await page.getByRole('button', { name: 'redo' }).click();
  await page.locator('#wall').focus();
  await page.keyboard.press('ArrowRight');
  expect(await settled(page)).toBe(shaded);
  // A new change after an undo drops what could be redone.
  await undoButton.click();
  await field(page, 'preset').selectOption('magma');
  await expect(redoButton).toBeDisabled();

  // Reset all: the defaults, camera too; undo brings the parameters back.
  await page.getByRole('button', { name: 'reset all' }).click();
  await expect(field(page, 'preset')).toHaveValue('castle');
  await expect(field(page, 'seed')).toHaveValue('0');
  await undoButton.click();
  await expect(field(page, 'preset')).toHaveValue('magma');

  // Copy link: the clipboard holds this picture's URL, and it draws the same.
  await page.getByRole('button', { name: 'copy link' }).click();
  await expect(page.locator('#link-status')).toHaveText('link copied');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toBe(page.url());
  const here = await settled(page);
  const other = await context.newPage();
  await open(other, new URL(link).search);
  expect(await settled(other)).toBe(here);
  await other.close();

  // ? lists the shortcuts; Escape closes the list.
  await page.locator('#wall').focus();
  await page.keyboard.press('?');
  await expect(page.getByRole('dialog', { name: 'keyboard shortcuts' })).toBeVisible();
  await expect(page.getByRole('dialog')).toContainText('undo the last change');
  await page.keyboard.press('Escape');
  await expect(page.getByRole('dialog')).toBeHidden();
  expect(errors).toEqual([]);
});

test('from the keyboard, export and code are a few tab stops away; the inspector does not speak on every pointer move', async ({ page }) => {
  const errors = await open(page, '?view=bricks');
  // From the wall (the page's first tab stop): Tab to the panel's jump links, Enter, Tab to the button.
  const tabUntil = async (done: () => Promise<boolean>, most: number) => {
    for (let k = 1; k <= most; k++) {
      await page.keyboard.press('Tab');
      if (await done()) return k;
    }
    return Infinity;
  };
  const focused = (name: string) => () => page.evaluate((n) => (document.activeElement as HTMLElement | null)?.textContent?.trim() === n, name);
  await page.locator('#wall').focus();
  expect(await tabUntil(focused('export'), 6)).toBeLessThanOrEqual(6);
  await page.keyboard.press('Enter');
  // Past the export's own fields (picture, width, height, keep, normal map, material set as, cell size).
  expect(await tabUntil(focused('export PNG'), 8)).toBeLessThanOrEqual(8);
  await page.locator('#wall').focus();
  expect(await tabUntil(focused('code'), 6)).toBeLessThanOrEqual(6);
  await page.keyboard.press('Enter');
  expect(await tabUntil(focused('copy'), 6)).toBeLessThanOrEqual(6);
  // Hover readouts change on every move: not a live region (a screen reader would read each one).
  await page.mouse.move(400, 200);
  await expect(page.locator('#inspector')).toContainText('corner cell');
  const live = await page.evaluate(() => ['#frame', '#inspector'].filter((id) => {
    for (let e: Element | null = document.querySelector(id); e; e = e.parentElement) {
      const role = e.getAttribute('role'), polite = e.getAttribute('aria-live');
      if ((polite && polite !== 'off') || (role && ['status', 'alert', 'log'].includes(role))) return true;
    }
    return false;
  }));
  expect(live).toEqual([]);
  expect(errors).toEqual([]);
});

test('phone width with touch: the panel folds away, one finger pans, two pinch', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = await open(page, '?view=bricks&seed=abc');
  await expect(page.locator('#panel')).toBeHidden();
  await expect(page.getByRole('button', { name: 'controls' })).toHaveAttribute('aria-expanded', 'false');
  const cdp = await context.newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: [number, number][]) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  const before = await settled(page);
  await touch('touchStart', [[200, 400]]);
  await touch('touchMove', [[180, 390]]);
  await touch('touchMove', [[160, 380]]);
  await touch('touchEnd', []);
  expect(await settled(page)).not.toBe(before);
  await expect.poll(() => Number(param(page, 'x'))).toBeCloseTo(40 / 36, 9);
  await expect.poll(() => Number(param(page, 'y'))).toBeCloseTo(-20 / 36, 9);
  // The fields show the centre to a hundredth of a pixel (4 decimals at 36 pixels per
  // cell), not 16 digits; the URL keeps it exact.
  await page.getByRole('button', { name: 'controls' }).click();
  await expect(field(page, 'x')).toHaveValue('1.1111');
  await expect(field(page, 'y')).toHaveValue('-0.5556');
  await page.getByRole('button', { name: 'controls' }).click();
  // Pinch out to twice the distance: twice the scale.
  await touch('touchStart', [[150, 400], [250, 400]]);
  await touch('touchMove', [[125, 400], [275, 400]]);
  await touch('touchMove', [[100, 400], [300, 400]]);
  await touch('touchEnd', []);
  await expect.poll(() => Number(param(page, 'scale'))).toBeCloseTo(72, 6);
  // A tap inspects.
  await touch('touchStart', [[200, 300]]);
  await touch('touchEnd', []);
  await expect(page.locator('#inspector')).toContainText('corner cell');
  // The URL's notice (seed="abc") and the readouts each keep their own place.
  await expect(page.locator('#notices')).toContainText('seed="abc" was ignored');
  const boxes = await Promise.all(['#notices', '#frame', '#inspector', '#lines'].map(async (id) => [id, (await page.locator(id).boundingBox())!] as const));
  for (const [a, p] of boxes) for (const [b, q] of boxes) {
    if (a < b) expect(p.x + p.width <= q.x || q.x + q.width <= p.x || p.y + p.height <= q.y || q.y + q.height <= p.y, `${a} overlaps ${b}`).toBe(true);
  }
  await page.getByRole('button', { name: 'controls' }).click();
  await expect(page.locator('#panel')).toBeVisible();
  // The open panel hides the histogram: it is on top, and opaque (no text showing through).
  const under = await page.evaluate(() => {
    const r = document.querySelector('#lines')!.getBoundingClientRect();
    const top = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
    return { inPanel: !!top?.closest('#panel'), background: getComputedStyle(document.querySelector('#panel')!).backgroundColor };
  });
  expect(under.inPanel).toBe(true);
  expect(under.background).toMatch(/^rgb\(/);
  expect(errors).toEqual([]);
  await context.close();
});

test('a lost WebGL context is shown, and the same wall comes back when it is restored', async ({ page }) => {
  await open(page, '?seed=4');
  const before = await settled(page);
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose = document.querySelector<HTMLCanvasElement>('#wall')!.getContext('webgl2')!.getExtension('WEBGL_lose_context')!);
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.loseContext());
  await expect(page.locator('#status')).toContainText('The WebGL context was lost');
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  await expect(page.locator('#status')).toBeHidden();
  await expect.poll(() => settled(page), { timeout: 20_000 }).toBe(before);
});

/** The worst channel difference between the playground's canvas and the npm snippet `source` run as written (its imports pointed at the sources) on a canvas the playground's size. */
function runNpm(page: Page, source: string): Promise<number> {
  return page.evaluate(async (source) => {
    const canvas = Object.assign(document.createElement('canvas'), { id: 'copy' });
    canvas.style.cssText = 'position: fixed; left: 0; top: 0; width: 640px; height: 400px; visibility: hidden';
    document.body.append(canvas);
    const body = source
      .replace(/^import .*$/gm, '')
      .replace("document.querySelector('canvas')", "document.getElementById('copy')");
    const { createWallRenderer } = await import('/src/render.ts' as string);
    const { presets, createWall, door, windowOpening } = await import('/src/index.ts' as string);
    new Function('createWallRenderer', 'presets', 'createWall', 'door', 'windowOpening', body)(createWallRenderer, presets, createWall, door, windowOpening);
    const main = window.grab();
    const gl = canvas.getContext('webgl2')!;
    const d = new Uint8Array(640 * 400 * 4);
    gl.readPixels(0, 0, 640, 400, gl.RGBA, gl.UNSIGNED_BYTE, d);
    let worst = 0;
    for (let y = 0; y < 400; y++) for (let k = 0; k < 640 * 4; k++) worst = Math.max(worst, Math.abs(d[(399 - y) * 640 * 4 + k]! - main.d[y * 640 * 4 + k]!));
    canvas.remove();
    return worst;
  }, source);
}

/** The worst colour difference between the playground's canvas and the ShaderToy `snippet` in a ShaderToy-style harness (its holes black and opaque, the playground's transparent: colour only). */
function runToy(page: Page, snippet: string): Promise<number> {
  return page.evaluate(async (snippet) => {
    const { compileProgram } = await import('/src/render/programs.ts' as string);
    const c = document.createElement('canvas');
    c.width = 640;
    c.height = 400;
    const g = c.getContext('webgl2', { preserveDrawingBuffer: true })!;
    const p = compileProgram(g, `#version 300 es\nprecision highp float;\nprecision highp int;\nuniform vec3 iResolution;\nuniform float iTime;\nuniform vec4 iMouse;\nout vec4 toyColor;\n${snippet}\nvoid main() { mainImage(toyColor, gl_FragCoord.xy); }`);
    g.viewport(0, 0, 640, 400);
    g.useProgram(p.program);
    g.bindVertexArray(g.createVertexArray());
    g.uniform3f(g.getUniformLocation(p.program, 'iResolution'), 640, 400, 1);
    g.drawArrays(g.TRIANGLES, 0, 3);
    const d = new Uint8Array(640 * 400 * 4);
    g.readPixels(0, 0, 640, 400, g.RGBA, g.UNSIGNED_BYTE, d);
    const main = window.grab();
    let worst = 0;
    for (let y = 0; y < 400; y++) for (let k = 0; k < 640 * 4; k++) if (k % 4 !== 3) worst = Math.max(worst, Math.abs(d[(399 - y) * 640 * 4 + k]! - main.d[y * 640 * 4 + k]!));
    return worst;
  }, snippet);
}

test('the code snippets draw what the playground shows: the npm renderer, the element and the ShaderToy snippet', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page, '?seed=7&view=bricks&preset=mosaic&mortarWidth=0.2&samples=2&x=5.5&y=-3&scale=32');
  const screen = await settled(page);
  const kind = page.getByLabel('snippet', { exact: true });
  const code = page.getByLabel('snippet code', { exact: true });

  await kind.selectOption('npm');
  const npm = await code.inputValue();
  expect(npm).toContain("seed: 7, colors: 4, maxLine: 2, view: 'bricks', samples: 2, shading: { ...presets.mosaic, mortarWidth: 0.2 }");
  expect(await runNpm(page, npm)).toBe(0);

  await kind.selectOption('element');
  const element = await code.inputValue();
  expect(element).toContain('seed="7" colors="4" max-line="2" view="bricks" samples="2" shading="mosaic" x="5.5" y="-3" scale="32"');
  expect(element).toContain('the changed fields (mortarWidth)');

  await kind.selectOption('shadertoy');
  const toy = await code.inputValue();
  expect(toy).toContain('#define WALL_PRESET wallShadingCustom');
  expect(await runToy(page, toy)).toBe(0);
  expect(await settled(page)).toBe(screen);
});

test('the snippets of a wall laid around openings draw it as the playground does: the npm renderer to the byte, ShaderToy\'s table to the colour', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page, '?seed=2&view=bricks&x=1&y=0.5&scale=48&openings=door:-2,-3,1.25,2.5;window:1.5,0,1,1.25;stone:-1,1.5,1.5,0.5;hole:3,-2,0.25,0.25');
  await settled(page);
  const kind = page.getByLabel('snippet', { exact: true });
  const code = page.getByLabel('snippet code', { exact: true });
  await kind.selectOption('npm');
  const npm = await code.inputValue();
  expect(npm).toContain('...door({ x: -2, y: -3, width: 1.25, height: 2.5, jambs: true })');
  expect(await runNpm(page, npm)).toBe(0);
  await kind.selectOption('shadertoy');
  expect(await runToy(page, await code.inputValue())).toBe(0);
});

test('without WebGL2 the core draws the wall on a 2D canvas and the page says so', async ({ page }) => {
  await page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (get as (...a: unknown[]) => RenderingContext | null).call(this, type, ...rest);
    } as typeof get;
  });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/?view=bricks');
  await expect(page.locator('#backend')).toContainText('canvas 2D: WebGL2 is not available in this browser');
  await expect(page.locator('#backend')).toContainText('the core draws the bricks and orientation views only');
  await expect(page.getByRole('button', { name: 'export PNG' })).toBeDisabled();
  const colours = () => page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('#wall')!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let k = 0; k < d.length; k += 4) seen.add((d[k]! << 16) | (d[k + 1]! << 8) | d[k + 2]!);
    return seen.size;
  });
  await expect.poll(colours).toBeGreaterThan(20);
  // The inspector and the line counts need no GPU.
  await page.mouse.move(450, 150);
  await expect(page.locator('#inspector')).toContainText('corner cell');
  await expect(page.locator('#lines')).toHaveAttribute('data-limit', '2');
  expect(errors).toEqual([]);
});

test('a tileable wall: from the URL, counted, inspected, exported as one seamless period, and in the npm snippet', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '?tileable=16x12&maxLine=3&view=bricks&seed=5&x=3.5&y=-1&scale=24');
  // The period is built in a worker, then comes into force.
  await expect(page.locator('#wall')).toHaveAttribute('data-tileable', '16x12');
  await expect(field(page, 'tileable')).toHaveValue('16x12');
  const figure = page.locator('#lines');
  await expect(figure).toHaveAttribute('data-limit', '3');
  expect(Number(await figure.getAttribute('data-longest'))).toBeLessThanOrEqual(3);
  // The inspector names the core's tileable brick.
  const tiles = createTileableWall({ width: 16, height: 12, seed: 5, maxLine: 3 });
  const b = tiles.brickAt(3.5 + (450.5 - 320) / 24, -1 + (400 - 150.5 - 200) / 24);
  await page.getByLabel('exact figures in the inspector').check();
  await page.mouse.move(450.5, 150.5);
  await expect(page.locator('#inspector')).toContainText(`its corner cell (${b.i}, ${b.j})`);
  await expect(page.locator('#inspector')).toContainText(`random value ${b.random}`);
  // One period, 256 pixels wide: 192 high, and the same picture one period further on.
  await page.getByLabel('keep', { exact: true }).selectOption('period');
  await page.getByLabel('width', { exact: true }).fill('256');
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export PNG' }).click();
  expect((await download).suggestedFilename()).toBe('stochastic-wall-5-bricks-256x192.png');
  await expect(page.getByLabel('height', { exact: true })).toHaveValue('192');
  const worst = await page.evaluate(async () => {
    const blob = await (await fetch(document.querySelector<HTMLAnchorElement>('#export-link')!.href)).blob();
    const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const g = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
    g.drawImage(bitmap, 0, 0);
    const png = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const { createWallRenderer } = await import('/src/render.ts' as string);
    const c = Object.assign(document.createElement('canvas'), { width: 256, height: 192 });
    const r = createWallRenderer(c, { seed: 5, maxLine: 3, view: 'bricks', tileable: { width: 16, height: 12 } });
    r.renderTile({ x: 3.5 + 16, y: -1 - 12, scale: 16 }, { width: 256, height: 192, x: 0, y: 0 });
    const gl = c.getContext('webgl2')!;
    const d = new Uint8Array(256 * 192 * 4);
    gl.readPixels(0, 0, 256, 192, gl.RGBA, gl.UNSIGNED_BYTE, d);
    let worst = 0;
    for (let y = 0; y < 192; y++) for (let k = 0; k < 256 * 4; k++) worst = Math.max(worst, Math.abs(png[y * 256 * 4 + k]! - d[(191 - y) * 256 * 4 + k]!));
    r.dispose();
    return { worst, size: [bitmap.width, bitmap.height] };
  });
  expect(worst).toEqual({ worst: 0, size: [256, 192] });
  // Without a period there is nothing to tile: a clear message.
  await field(page, 'tileable').fill('');
  await page.getByRole('button', { name: 'export PNG' }).click();
  await expect(page.locator('#export-status')).toHaveText('export failed: a seamless export needs a tileable wall: set tileable to a period, e.g. 16x16');
  await field(page, 'tileable').fill('15x12');
  await expect(field(page, 'tileable')).toHaveAccessibleDescription(/width must be an even integer in \[4, 4096\] \(even: the wall is read in 2 x 2 blocks\), got 15/);
  await field(page, 'tileable').fill('16x12');
  await expect(field(page, 'tileable')).not.toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('#error')).toBeHidden();
  await expect(page.locator('#wall')).toHaveAttribute('data-tileable', '16x12');
  // Every limit fits every period: a new maxLine builds the period again.
  await field(page, 'maxLine').selectOption('12');
  await expect(figure).toHaveAttribute('data-limit', '12');
  await field(page, 'maxLine').selectOption('4');
  await expect(figure).toHaveAttribute('data-limit', '4');
  await expect(page.locator('#error')).toBeHidden();
  await page.getByLabel('snippet', { exact: true }).selectOption('npm');
  await expect(page.getByLabel('snippet code', { exact: true })).toHaveValue(/maxLine: 4, .*tileable: \{ width: 16, height: 12 \}/);
  expect(errors).toEqual([]);
});

test('a 4096 x 4096 period with maxLine 2 builds in a worker with progress, never freezing the page, and a build can be cancelled', async ({ page }) => {
  test.setTimeout(180_000);
  // Every value the bar takes while its row is shown, from the first moment. (A MutationObserver, not a
  // timer: on a fast machine the worker's messages can queue behind a frame and run back to back, so a
  // timer between them would see only 0 and then the hidden row.)
  await page.addInitScript(() => {
    const seen: number[] = ((window as unknown as { seen: number[] }).seen = []);
    new MutationObserver((changes) => {
      for (const c of changes) {
        const bar = c.target as Element;
        if (bar instanceof HTMLProgressElement && !bar.closest('div')!.hidden) seen.push(bar.value);
      }
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ['value'] });
  });
  const errors = await open(page, '?tileable=4096x4096&maxLine=2&view=bricks&scale=8');
  await expect(page.locator('#wall')).toHaveAttribute('data-tileable', '4096x4096', { timeout: 60_000 });
  const seen = await page.evaluate(() => (window as unknown as { seen: number[] }).seen);
  expect(seen.some((v) => v > 0 && v < 1), `progress seen: ${seen.slice(0, 20).join(', ')}`).toBe(true);
  await expect(page.locator('#period-progress')).toBeHidden();
  await page.mouse.move(300, 200);
  await expect(page.locator('#inspector')).toContainText('corner cell');
  await expect(page.locator('#lines')).toHaveAttribute('data-limit', '2');
  expect(Number(await page.locator('#lines').getAttribute('data-longest'))).toBeLessThanOrEqual(2);
  // Another period, cancelled: the one in force stays, and so does its field.
  // (Asked and cancelled in one task, so the build cannot finish in between.)
  const shown = await page.evaluate(() => {
    const f = document.querySelector<HTMLInputElement>('#control-tileable')!;
    f.value = '4094x4096';
    f.dispatchEvent(new Event('input', { bubbles: true }));
    const visible = !document.querySelector<HTMLElement>('#period-progress')!.hidden;
    document.querySelector<HTMLButtonElement>('#period-cancel')!.click();
    f.blur();
    return visible;
  });
  expect(shown).toBe(true);
  await expect(page.locator('#period-progress')).toBeHidden();
  await expect(field(page, 'tileable')).toHaveValue('4096x4096');
  await expect(page.locator('#wall')).toHaveAttribute('data-tileable', '4096x4096');
  expect(errors).toEqual([]);
});

test('openings: a drag draws a door, a click places a window; the holes are the core\'s, in the URL, undo, the inspector, the SVG and the snippets; the edit tool moves, resizes and removes', async ({ browser }) => {
  test.setTimeout(120_000);
  // A desktop window, so that the wall left of centre is clear of the panel.
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = await open(page, '?view=bricks&seed=3&scale=40');
  /** The wall point at the centre of CSS pixel (px, py) of the 1280 x 800 canvas at 40 pixels per cell (castle cells are square). */
  const at = (px: number, py: number): [number, number] => [(px + 0.5 - 640) / 40, (800 - py - 0.5 - 400) / 40];
  const screen = (x: number, y: number): [number, number] => [640 + x * 40, 400 - y * 40];
  const openings = () => param(page, 'openings');
  const drag = async (from: [number, number], to: [number, number]) => {
    await page.mouse.move(...from);
    await page.mouse.down();
    await page.mouse.move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2);
    await page.mouse.move(...to);
    await page.mouse.up();
    await settled(page);
  };
  await page.getByLabel('a drag on the wall').selectOption('door');
  await drag([420, 600], [470, 490]);
  await expect(page).toHaveURL(/[?&]openings=door:/);
  // The door's hole: from the drag's corners, snapped to 1/64 cell.
  const snap = (v: number) => Math.round(v * 64) / 64;
  /** The wall point under the pointer at CSS pixel (px, py), as the page maps it. */
  const pointer = (px: number, py: number) => [(px - 640) / 40, (400 - py) / 40] as const;
  const [x0, y0] = pointer(420, 600), [x1, y1] = pointer(470, 490);
  const [hx, hy, hw, hh] = [snap(x0), snap(y0), snap(x1) - snap(x0), snap(y1) - snap(y0)];
  expect(openings()).toBe(`door:${hx},${hy},${hw},${hh}`);
  await expect(page.locator('#opening-status')).toHaveText(/^door 1 of 1: /);
  // Every pixel centre: transparent exactly where the core laid a hole, one colour per piece.
  const { door } = await import('../src/index.js');
  const check = async (list: Parameters<typeof createWall>[0]) => {
    const wall = createWall(list);
    const shot = await page.evaluate(() => {
      const g = window.grab();
      return { w: g.w, h: g.h, d: Array.from(g.d) };
    });
    let bad = 0, holes = 0;
    const colours = new Map<string, number>();
    for (let py = 0; py < shot.h; py += 2) for (let px = 0; px < shot.w; px += 2) {
      const b = wall.brickAt(...at(px, py)), k = 4 * (py * shot.w + px);
      if (b.kind === 'hole') {
        holes++;
        bad += +(shot.d[k + 3] !== 0);
        continue;
      }
      const rgb = (shot.d[k]! << 16) | (shot.d[k + 1]! << 8) | shot.d[k + 2]!, key = `${b.id}/${b.piece}/${b.opening}`;
      if (!colours.has(key)) colours.set(key, rgb);
      bad += +(shot.d[k + 3] !== 255 || colours.get(key) !== rgb);
    }
    return { bad, holes };
  };
  const laid = door({ x: hx, y: hy, width: hw, height: hh, jambs: true });
  const first = await check({ seed: 3, openings: laid });
  expect(first.bad).toBe(0);
  expect(first.holes).toBeGreaterThan(500);
  // The inspector names the part: over the hole's head, the door's lintel.
  await page.getByLabel('a drag on the wall').selectOption('pan');
  const wall = createWall({ seed: 3, openings: laid });
  const lintel = wall.openings.findIndex((o, k) => k > 0 && o.y0 >= hy + hh);
  const l = wall.openings[lintel]!;
  await page.mouse.move(...screen((l.x0 + l.x1) / 2, (l.y0 + l.y1) / 2));
  await expect(page.locator('#inspector')).toContainText("door 1's lintel: a set stone");
  await page.mouse.move(...screen(hx + hw / 2, hy + hh / 2));
  await expect(page.locator('#inspector')).toContainText("door 1's hole: a hole");
  // Undo takes the door away, redo brings it back.
  await page.getByRole('button', { name: 'undo' }).click();
  await expect.poll(openings).toBe(null);
  await page.getByRole('button', { name: 'redo' }).click();
  await expect.poll(openings).toBe(`door:${hx},${hy},${hw},${hh}`);
  // A click with the window tool places one of the usual size (1 x 1.3 cells) centred on it.
  await page.getByLabel('a drag on the wall').selectOption('window');
  await page.mouse.click(720, 450);
  await settled(page);
  const [cx, cy] = pointer(720, 450);
  await expect.poll(openings).toBe(`door:${hx},${hy},${hw},${hh};window:${snap(cx - 0.5)},${snap(cy - 0.65)},${snap(cx + 0.5) - snap(cx - 0.5)},${snap(cy + 0.65) - snap(cy - 0.65)}`);
  // The edit tool: a drag from inside the door moves it by whole pixels' worth of cells.
  await page.getByLabel('a drag on the wall').selectOption('edit');
  await drag(screen(hx + hw / 2, hy + hh / 2), screen(hx + hw / 2 + 1, hy + hh / 2 + 1));
  await expect.poll(() => openings()?.split(';')[0]).toBe(`door:${hx + 1},${hy + 1},${hw},${hh}`);
  await expect(page.locator('#opening-status')).toHaveText(/^door 1 of 2: /);
  // From its top-right corner, it resizes; the bottom-left corner stays.
  const [tx, ty] = screen(hx + 1 + hw, hy + 1 + hh);
  await drag([tx, ty], [tx + 40, ty - 20]);
  await expect.poll(() => openings()?.split(';')[0]).toBe(`door:${hx + 1},${hy + 1},${hw + 1},${hh + 0.5}`);
  const moved = { x: hx + 1, y: hy + 1, width: hw + 1, height: hh + 0.5 };
  const windowHole = openings()!.split(';')[1]!.slice('window:'.length).split(',').map(Number) as [number, number, number, number];
  const { windowOpening } = await import('../src/index.js');
  const both = [...door({ ...moved, jambs: true }), ...windowOpening({ x: windowHole[0], y: windowHole[1], width: windowHole[2], height: windowHole[3] })];
  expect((await check({ seed: 3, openings: both })).bad).toBe(0);
  // The SVG: the holes cut out of the mortar, the pieces' rectangles and the holes tiling the view.
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'export SVG' }).click();
  const svg = readFileSync((await (await download).path())!, 'utf8');
  const holes = Number(/data-holes="(\d+)"/.exec(svg)![1]);
  expect(holes).toBe(createWall({ seed: 3, openings: both }).bricksIn(-16, -10, 16, 10).filter((b) => b.kind === 'hole').length);
  // (the view: 1280 x 800 pixels at 40 a cell, 32 x 20 cells about the origin)
  // The snippets lay the same wall: the npm one with door and windowOpening, ShaderToy's as a table.
  await page.locator('#snippet-kind').selectOption('npm');
  await expect(page.locator('#snippet-code')).toHaveValue(/import \{ createWall, door, windowOpening \} from 'stochastic-wall';[\s\S]*\.\.\.door\(\{ x: [^}]*jambs: true \}\)[\s\S]*openings \}\);/);
  await page.locator('#snippet-kind').selectOption('shadertoy');
  await expect(page.locator('#snippet-code')).toHaveValue(/const vec4 wallOpeningsData\[\d+\]/);
  // Delete removes the one selected; "remove all" the rest, undone as one step.
  await page.locator('#wall').focus();
  await page.keyboard.press('Delete');
  await expect.poll(openings).toMatch(/^window:[^;]*$/);
  await page.getByRole('button', { name: 'remove all' }).click();
  await expect.poll(openings).toBe(null);
  await expect(page.getByRole('button', { name: 'remove all' })).toBeDisabled();
  expect(errors).toEqual([]);
});

test('openings in the URL are read strictly: a bad entry is a notice naming it, and the wall is drawn without it', async ({ page }) => {
  await open(page, '?openings=door:1,2,3');
  await expect(page.locator('#notices')).toContainText('openings="door:1,2,3" was ignored (openings[0] must be kind:x,y,width,height with kind one of door, window, stone, hole, got the string "door:1,2,3"); it is none (the default)');
  await open(page, '?openings=stone:0,0,2,0.01');
  await expect(page.locator('#notices')).toContainText('openings[0].height must be a number of cells in [0.05, 64], got 0.01');
});

test('openings on a tileable wall repeat with its period: the door drawn in the first period is a hole a period on, each way', async ({ page }) => {
  const errors = await open(page, '?view=bricks&scale=12&tileable=16x12&openings=door:2,0,1.25,2.5');
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#wall')!.dataset.tileable === '16x12', undefined, { timeout: 60_000 });
  await settled(page);
  await expect(page.locator('#error')).toBeHidden();
  const alpha = await page.evaluate(() => {
    const g = window.grab();
    // The door's middle, (2.625, 1.25), and its copies a period left and right: at 12 px a cell about the centre (320, 200).
    return [-16, 0, 16].map((dx) => g.d[4 * (Math.round(200 - 1.25 * 12) * g.w + Math.round(320 + (2.625 + dx) * 12)) + 3]);
  });
  expect(alpha).toEqual([0, 0, 0]);
  // An opening of the URL outside the period is a notice, and the wall is drawn without it.
  await open(page, '?view=bricks&scale=12&tileable=16x12&openings=hole:15,0,2,1');
  await expect(page.locator('#notices')).toContainText('openings="hole:15,0,2,1" was ignored (openings[0] must lie inside one period of the tileable wall, [0, 16] x [0, 12] (the openings repeat with it))');
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#wall')!.dataset.tileable === '16x12', undefined, { timeout: 60_000 });
  // One drawn there is refused with the same words.
  await page.getByLabel('a drag on the wall').selectOption('hole');
  await page.mouse.click(320 + 15.9 * 12, 200 - 0.5 * 12); // a hole of the usual 0.6 cells across x = 16
  await expect(page.locator('#error')).toContainText('openings[0] must lie inside one period of the tileable wall');
  expect(errors).toEqual([]);
});
