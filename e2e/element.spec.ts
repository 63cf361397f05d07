// <stochastic-wall> in a plain HTML page (examples/element/): it draws, follows its
// attributes, shows a bad attribute or a missing WebGL2 in its box, pauses off screen.
import { test, expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';

/** Frames drawn, the message shown, and a digest of the element's pixels (its 2D canvas, a copy of the shared renderer's frame). */
async function state(page: Page, id: string): Promise<{ frames: number; error: string; distinct: number; sum: number }> {
  return page.evaluate((id) => {
    const el = document.getElementById(id) as HTMLElement & { frames: number; error: string };
    const canvas = el.shadowRoot!.querySelector('canvas');
    let distinct = 0, sum = 0;
    const g = canvas?.getContext('2d');
    if (g && canvas!.width > 0 && canvas!.height > 0) {
      const px = g.getImageData(0, 0, canvas!.width, canvas!.height).data;
      const seen = new Set<number>();
      for (let k = 0; k < px.length; k += 4) {
        seen.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
        sum = (sum * 31 + px[k]! + 3 * px[k + 1]! + 7 * px[k + 2]!) % 1000000007;
      }
      distinct = seen.size;
    }
    return { frames: el.frames, error: el.error, distinct, sum };
  }, id);
}

/** Counts the WebGL2 contexts the page makes, in `window.contexts`. */
async function countContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    (window as unknown as { contexts: number }).contexts = 0;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') (window as unknown as { contexts: number }).contexts++;
      return (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof get;
  });
}

/** A page of `n` small elements (seeds 0 .. n - 1), the module loaded from the sources. */
async function gallery(page: Page, n: number): Promise<void> {
  await page.goto('/pages/renderer.html');
  await page.evaluate(async (n) => {
    document.body.innerHTML = Array.from({ length: n }, (_, k) => `<stochastic-wall id="w${k}" seed="${k}" view="bricks" scale="6" style="width: 40px; height: 30px; display: inline-block"></stochastic-wall>`).join('');
    const module = '/src/element.ts';
    await import(module);
  }, n);
}

test('the element draws, follows its attributes, and shows a bad one in its box', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/examples/element/');
  await expect.poll(async () => (await state(page, 'castle')).distinct, { timeout: 20_000 }).toBeGreaterThan(50);
  await expect.poll(async () => (await state(page, 'tiles')).distinct, { timeout: 20_000 }).toBe(2);
  const before = await state(page, 'castle');
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('seed', '8'));
  await expect.poll(async () => (await state(page, 'castle')).sum).not.toBe(before.sum);

  // A bad attribute: the message in the box, over the last good picture (never blank).
  expect((await state(page, 'bad')).error).toBe('colors must be an integer in [3, 64], got 2');
  await expect(page.locator('#bad').locator('p[role=alert]')).toBeVisible();
  const good = await state(page, 'castle');
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('max-line', '0x10'));
  await expect.poll(async () => (await state(page, 'castle')).error).toBe('max-line: "0x10" is not a decimal number, or Infinity for no limit');
  expect((await state(page, 'castle')).sum).toBe(good.sum);
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('max-line', '4'));
  await expect.poll(async () => (await state(page, 'castle')).error).toBe('');
  // The message clears at once, the picture at the next frame: wait for max-line 4's picture.
  await expect.poll(async () => (await state(page, 'castle')).sum).not.toBe(good.sum);

  // The shading attribute picks a preset; a name that is none is refused.
  const castle = await state(page, 'castle');
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('shading', 'magma'));
  await expect.poll(async () => (await state(page, 'castle')).sum).not.toBe(castle.sum);
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('shading', 'marble'));
  await expect.poll(async () => (await state(page, 'castle')).error).toContain('shading must be one of castle, ashlar, cobblestone');
  await page.evaluate(() => document.getElementById('castle')!.removeAttribute('shading'));
  await expect.poll(async () => (await state(page, 'castle')).sum).toBe(castle.sum);

  // antialias="false" point-samples (another picture); a value that is not true or false is refused; true is the default.
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('antialias', 'false'));
  await expect.poll(async () => (await state(page, 'castle')).sum).not.toBe(castle.sum);
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('antialias', 'off'));
  await expect.poll(async () => (await state(page, 'castle')).error).toBe('antialias: "off" is not true or false');
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('antialias', ' TRUE '));
  await expect.poll(async () => (await state(page, 'castle')).sum).toBe(castle.sum);
  expect((await state(page, 'castle')).error).toBe('');

  // Interactive: a drag pans it.
  const panned = await state(page, 'castle');
  const box = (await page.locator('#castle').boundingBox())!;
  await page.mouse.move(box.x + 200, box.y + 100);
  await page.mouse.down();
  await page.mouse.move(box.x + 120, box.y + 60, { steps: 3 });
  await page.mouse.up();
  await expect.poll(async () => (await state(page, 'castle')).sum).not.toBe(panned.sum);
  expect(errors).toEqual([]);
});

test('the element draws nothing while off screen, and again once it is back', async ({ page }) => {
  await page.goto('/examples/element/');
  await expect.poll(async () => (await state(page, 'castle')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  await page.evaluate(() => {
    const el = document.getElementById('castle')!;
    el.style.position = 'absolute';
    el.style.top = '-5000px';
  });
  await page.waitForTimeout(300);
  const hidden = (await state(page, 'castle')).frames;
  await page.evaluate(() => document.getElementById('castle')!.setAttribute('seed', '99'));
  await page.waitForTimeout(500);
  expect((await state(page, 'castle')).frames).toBe(hidden);
  await page.evaluate(() => (document.getElementById('castle')!.style.top = '0px'));
  await expect.poll(async () => (await state(page, 'castle')).frames).toBeGreaterThan(hidden);
});

test('without WebGL2 the element says so in its box', async ({ page }) => {
  await page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof get;
  });
  await page.goto('/examples/element/');
  await expect(page.locator('#castle').locator('p[role=alert]')).toHaveText('WebGL2 is not available in this browser: the wall renderer needs it');
});

test("README's element snippet draws a wall", async ({ page }) => {
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  const html = /```html element\n([\s\S]*?)```/.exec(readme)![1]!;
  const [script, markup] = [/<script type="module">import '([^']+)';<\/script>/.exec(html)![1]!, html.replace(/<script[\s\S]*?<\/script>\n?/, '')];
  expect(script).toBe('stochastic-wall/element');
  await page.goto('/pages/renderer.html');
  await page.evaluate(async (markup) => {
    document.body.innerHTML = markup.replace('<stochastic-wall ', '<stochastic-wall id="readme" ');
    const module = '/src/element.ts'; // served by Vite: the page's own copy of the sources
    await import(module);
  }, markup);
  await expect.poll(async () => (await state(page, 'readme')).distinct, { timeout: 20_000 }).toBeGreaterThan(50);
  expect((await state(page, 'readme')).error).toBe('');
});

test('a bad camera attribute is refused with the renderer\'s own message', async ({ page }) => {
  await page.goto('/examples/element/');
  await expect.poll(async () => (await state(page, 'tiles')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  await page.evaluate(() => document.getElementById('tiles')!.setAttribute('scale', '0'));
  await expect.poll(async () => (await state(page, 'tiles')).error).toBe('scale must be a number of pixels per cell in [1/256, 65536], got 0');
  await page.evaluate(() => document.getElementById('tiles')!.setAttribute('x', '9000000'));
  await page.evaluate(() => document.getElementById('tiles')!.setAttribute('scale', '12'));
  await expect.poll(async () => (await state(page, 'tiles')).error).toBe('x must be a finite number in (-8388608, 8388608), got 9000000');
});

for (const n of [40, 100]) {
  test(`${n} elements on one page all draw, each its own wall, in one shared WebGL2 context`, async ({ page }) => {
    test.setTimeout(120_000);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'warning' && /WebGL/i.test(m.text()) && errors.push(m.text()));
    await countContexts(page);
    await gallery(page, n);
    await expect.poll(async () => {
      const all = await Promise.all(Array.from({ length: n }, (_, k) => state(page, `w${k}`)));
      return all.filter((s) => s.frames > 0 && s.distinct > 3 && s.error === '').length;
    }, { timeout: 90_000 }).toBe(n);
    const sums = new Set((await Promise.all(Array.from({ length: n }, (_, k) => state(page, `w${k}`)))).map((s) => s.sum));
    expect(sums.size).toBe(n);
    expect(await page.evaluate(() => (window as unknown as { contexts: number }).contexts)).toBe(1);
    expect(errors).toEqual([]);
  });
}

test('an element at devicePixelRatio 0.5 and a tiny scale draws, and says nothing is wrong', async ({ browser }) => {
  const page = await browser.newPage({ deviceScaleFactor: 0.5 });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/pages/renderer.html');
  await page.evaluate(async () => {
    document.body.innerHTML = '<stochastic-wall id="tiny" scale="0.004" view="bricks" style="width: 200px; height: 100px"></stochastic-wall><stochastic-wall id="half" scale="20" style="width: 200px; height: 100px"></stochastic-wall>';
    const module = '/src/element.ts';
    await import(module);
  });
  expect(await page.evaluate(() => devicePixelRatio)).toBe(0.5);
  await expect.poll(async () => (await state(page, 'tiny')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  await expect.poll(async () => (await state(page, 'half')).distinct, { timeout: 20_000 }).toBeGreaterThan(20);
  expect((await state(page, 'tiny')).error).toBe('');
  expect(errors).toEqual([]);
  await page.close();
});

test('a change of devicePixelRatio (a window moved to another screen) redraws the element at the new ratio, attributes unchanged', async ({ page }) => {
  // Chromium's emulated ratio (CDP) changes devicePixelRatio but fires no media query
  // change, which a real move to another screen does: the page's resolution queries are
  // recorded, and their change listeners called, as the browser would call them.
  await page.addInitScript(() => {
    const listeners = new Set<EventListenerOrEventListenerObject>();
    const real = window.matchMedia.bind(window);
    window.matchMedia = (query: string) => {
      const m = real(query);
      if (/resolution/.test(query)) {
        const add = m.addEventListener.bind(m), remove = m.removeEventListener.bind(m);
        m.addEventListener = (type: string, f: EventListenerOrEventListenerObject) => (listeners.add(f), add(type, f));
        m.removeEventListener = (type: string, f: EventListenerOrEventListenerObject) => (listeners.delete(f), remove(type, f));
      }
      return m;
    };
    (window as unknown as { resolutionListeners: typeof listeners }).resolutionListeners = listeners;
  });
  await page.goto('/pages/renderer.html');
  await page.evaluate(async () => {
    document.body.innerHTML = '<stochastic-wall id="moved" view="bricks" style="width: 200px; height: 100px"></stochastic-wall>';
    const module = '/src/element.ts';
    await import(module);
  });
  const canvas = () => page.evaluate(() => {
    const c = document.getElementById('moved')!.shadowRoot!.querySelector('canvas')!;
    return { width: c.width, height: c.height, frames: (document.getElementById('moved') as HTMLElement & { frames: number }).frames };
  });
  await expect.poll(async () => (await canvas()).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  expect(await canvas()).toMatchObject({ width: 200, height: 100 });
  const cdp = await page.context().newCDPSession(page);
  for (const ratio of [2.5, 0.5, 1]) {
    const before = (await canvas()).frames;
    await cdp.send('Emulation.setDeviceMetricsOverride', { width: 640, height: 400, deviceScaleFactor: ratio, mobile: false });
    expect(await page.evaluate(() => devicePixelRatio)).toBe(ratio);
    // One query watched at a time, set again for the new ratio after each change.
    const watched = await page.evaluate(() => {
      const listeners = (window as unknown as { resolutionListeners: Set<EventListener> }).resolutionListeners;
      const count = listeners.size;
      for (const f of [...listeners]) f(new Event('change'));
      return count;
    });
    expect(watched).toBe(1);
    await expect.poll(canvas, { timeout: 20_000 }).toMatchObject({ width: Math.round(200 * ratio), height: Math.round(100 * ratio) });
    expect((await canvas()).frames).toBeGreaterThan(before);
    expect((await state(page, 'moved')).distinct).toBeGreaterThan(10);
  }
  // The last element gone, nothing is watched.
  await page.evaluate(() => document.getElementById('moved')!.remove());
  expect(await page.evaluate(() => (window as unknown as { resolutionListeners: Set<unknown> }).resolutionListeners.size)).toBe(0);
});

test('the only element moved to another parent keeps the shared context; removed, it lets it go', async ({ page }) => {
  await countContexts(page);
  await page.goto('/pages/renderer.html');
  await page.evaluate(async () => {
    document.body.innerHTML = '<div id="a"><stochastic-wall id="moving" view="bricks" style="width: 80px; height: 60px"></stochastic-wall></div><div id="b"></div>';
    const module = '/src/element.ts';
    await import(module);
  });
  await expect.poll(async () => (await state(page, 'moving')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  for (let k = 0; k < 5; k++) {
    const frames = (await state(page, 'moving')).frames;
    await page.evaluate((k) => document.getElementById(k % 2 ? 'a' : 'b')!.append(document.getElementById('moving')!), k);
    await expect.poll(async () => (await state(page, 'moving')).frames, { timeout: 20_000 }).toBeGreaterThan(frames);
    expect((await state(page, 'moving')).error).toBe('');
  }
  const contexts = () => page.evaluate(() => (window as unknown as { contexts: number }).contexts);
  expect(await contexts()).toBe(1);
  // Removed for good, the context goes; an element added later makes a new one.
  await page.evaluate(() => document.getElementById('moving')!.remove());
  await page.evaluate(() => document.body.insertAdjacentHTML('beforeend', '<stochastic-wall id="later" view="bricks" style="width: 80px; height: 60px"></stochastic-wall>'));
  await expect.poll(async () => (await state(page, 'later')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  expect(await contexts()).toBe(2);
});

test('the tileable attribute draws a period that repeats, refuses a bad one by name, and "none" goes back to the unbounded wall', async ({ page }) => {
  await page.goto('/pages/renderer.html');
  await page.evaluate(async () => {
    document.body.innerHTML = '<stochastic-wall id="tiles" tileable="8x6" view="bricks" scale="4" style="width: 96px; height: 24px"></stochastic-wall><stochastic-wall id="plain" view="bricks" scale="4" style="width: 96px; height: 24px"></stochastic-wall>';
    const module = '/src/element.ts';
    await import(module);
  });
  // One period is 8 cells, 32 pixels: the picture's columns repeat every 32 pixels.
  const repeats = (id: string) => page.evaluate((id) => {
    const c = document.getElementById(id)!.shadowRoot!.querySelector('canvas')!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let same = 0, all = 0;
    for (let y = 0; y < c.height; y++) for (let x = 0; x + 32 < c.width; x++) {
      const a = 4 * (y * c.width + x), b = a + 4 * 32;
      all++;
      if (d[a] === d[b] && d[a + 1] === d[b + 1] && d[a + 2] === d[b + 2]) same++;
    }
    return all ? same / all : NaN;
  }, id);
  // Polled: a first frame may come before the box has its size.
  await expect.poll(() => repeats('tiles'), { timeout: 20_000 }).toBe(1);
  await expect.poll(() => repeats('plain'), { timeout: 20_000 }).toBeLessThan(0.9);
  expect((await state(page, 'tiles')).error).toBe('');
  for (const [value, message] of [
    ['8x5', 'tileable.height must be an even integer in [4, 4096]'],
    ['big', 'tileable: "big" is not a period "WIDTHxHEIGHT" in cells (e.g. 16x16) or none'],
    ['0x10x4', 'tileable: "0x10x4" is not a period'],
  ] as const) {
    await page.evaluate((v) => document.getElementById('tiles')!.setAttribute('tileable', v), value);
    await expect.poll(async () => (await state(page, 'tiles')).error).toContain(message);
  }
  // A refused attribute still redraws the last good picture (a frame that may come after
  // the next change): the unbounded wall is waited for, not a frame count.
  await page.evaluate(() => document.getElementById('tiles')!.setAttribute('tileable', 'none'));
  await expect.poll(() => repeats('tiles'), { timeout: 20_000 }).toBeLessThan(0.9);
  expect((await state(page, 'tiles')).error).toBe('');
});

test('the openings property draws a wall laid around openings with its holes transparent, says in the box a wall that does not fit, and null goes back', async ({ page }) => {
  await page.goto('/pages/renderer.html');
  await page.evaluate(async () => {
    document.body.innerHTML = '<stochastic-wall id="laid" seed="3" view="bricks" scale="8" style="width: 96px; height: 64px"></stochastic-wall>';
    const element = '/src/element.ts', core = '/src/index.ts';
    await import(element);
    const { createWall } = await import(core);
    const el = document.getElementById('laid') as HTMLElement & { openings: unknown };
    // A hole of 4 x 2 cells round the view's centre (0, 0).
    el.openings = createWall({ seed: 3, openings: [{ x0: -2, y0: -1, x1: 2, y1: 1 }] });
    Object.assign(window, { createWall });
  });
  // Alpha at the centre (in the hole) and at a corner (a stone), read from the element's canvas.
  const alpha = () => page.evaluate(() => {
    const c = document.getElementById('laid')!.shadowRoot!.querySelector('canvas')!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const at = (x: number, y: number) => d[4 * (y * c.width + x) + 3];
    return `${at(c.width >> 1, c.height >> 1)}/${at(1, 1)}`;
  });
  await expect.poll(alpha, { timeout: 20_000 }).toBe('0/255');
  expect((await state(page, 'laid')).error).toBe('');
  await page.evaluate(() => {
    const el = document.getElementById('laid') as HTMLElement & { openings: unknown };
    el.openings = (window as unknown as { createWall: (o: object) => unknown }).createWall({ seed: 4, openings: [{ x0: -2, y0: -1, x1: 2, y1: 1 }] });
  });
  await expect.poll(async () => (await state(page, 'laid')).error).toContain('openings was laid on a wall of seed 4, colors 4, maxLine 2, but the renderer draws seed 3');
  await page.evaluate(() => void ((document.getElementById('laid') as HTMLElement & { openings: unknown }).openings = null));
  await expect.poll(alpha, { timeout: 20_000 }).toBe('255/255');
  expect((await state(page, 'laid')).error).toBe('');
});

test('a lost context is said in every box, and the walls come back when it is restored', async ({ page }) => {
  await page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      const c = (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
      if (type === 'webgl2' && c) (window as unknown as { gl: WebGL2RenderingContext }).gl = c as WebGL2RenderingContext;
      return c;
    } as typeof get;
  });
  await gallery(page, 3);
  await expect.poll(async () => (await state(page, 'w2')).frames, { timeout: 20_000 }).toBeGreaterThan(0);
  const before = await state(page, 'w1');
  await page.evaluate(() => ((window as unknown as { lose: WEBGL_lose_context }).lose = (window as unknown as { gl: WebGL2RenderingContext }).gl.getExtension('WEBGL_lose_context')!).loseContext());
  for (const id of ['w0', 'w1', 'w2']) await expect.poll(async () => (await state(page, id)).error).toContain('The WebGL context was lost');
  // The last picture stays under the message.
  expect((await state(page, 'w1')).sum).toBe(before.sum);
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  for (const id of ['w0', 'w1', 'w2']) await expect.poll(async () => (await state(page, id)).error).toBe('');
  await expect.poll(async () => (await state(page, 'w1')).frames).toBeGreaterThan(before.frames);
  expect((await state(page, 'w1')).sum).toBe(before.sum);
  // Lost and never restored (as an evicted context): a change of attribute brings a fresh context.
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.loseContext());
  await expect.poll(async () => (await state(page, 'w1')).error).toContain('The WebGL context was lost');
  await page.evaluate(() => document.getElementById('w1')!.setAttribute('seed', '1'));
  await expect.poll(async () => (await state(page, 'w1')).error).toBe('');
  await expect.poll(async () => (await state(page, 'w1')).frames).toBeGreaterThan(before.frames + 1);
});
