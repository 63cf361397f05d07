// The playground's 3D preview (src/playground/preview.ts): the look in force on a short
// wall built along a path, with a door and a window, on a bit of ground; it follows the
// controls live, and a Shift drag moves its light.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';

/** The preview's picture now, and how many frames it has drawn. */
const shot = (page: Page) => page.evaluate(() => (window as any).playgroundPreview.picture() as string);
const frames = (page: Page) => page.evaluate(() => Number(document.querySelector<HTMLCanvasElement>('#preview-canvas')!.dataset.frames ?? 0));

/** Mean absolute difference (0-255) of two PNG data URLs of one size, in the page. */
function difference(page: Page, a: string, b: string): Promise<number> {
  return page.evaluate(async ([a, b]) => {
    const read = async (url: string) => {
      const image = new Image();
      image.src = url;
      await image.decode();
      const g = new OffscreenCanvas(image.width, image.height).getContext('2d')!;
      g.drawImage(image, 0, 0);
      return g.getImageData(0, 0, image.width, image.height).data;
    };
    const [p, q] = [await read(a!), await read(b!)];
    let sum = 0;
    for (let k = 0; k < p.length; k += 4) sum += Math.abs(p[k]! - q[k]!) + Math.abs(p[k + 1]! - q[k + 1]!) + Math.abs(p[k + 2]! - q[k + 2]!);
    return sum / (3 * (p.length / 4));
  }, [a, b] as const);
}

test('the 3D preview: the look on a wall along a path with a door and a window; it follows the style, the pattern and the light dragged', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, '/?seed=7', () => Number(document.querySelector<HTMLCanvasElement>('#wall')?.dataset.frames ?? 0) > 0);
  await expect(page.locator('#preview-canvas')).toBeHidden();
  await page.click('#preview-toggle');
  await expect(page.locator('#preview-toggle')).toHaveAttribute('aria-expanded', 'true');
  await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#preview-canvas')!.dataset.frames ?? 0) > 0, undefined, { timeout: 120_000 });
  await expect(page.locator('#preview-status')).toContainText('right drag or Shift drag moves the light');
  const castle = await shot(page);
  expect(await page.locator('#preview-canvas').getAttribute('data-wall')).toBe('7 4 2 1');
  // Another style: the same wall, another look.
  await page.selectOption('#control-preset', 'magma');
  await page.waitForFunction((n) => Number(document.querySelector<HTMLCanvasElement>('#preview-canvas')!.dataset.frames) > n, await frames(page));
  const magma = await shot(page);
  expect(await difference(page, castle, magma)).toBeGreaterThan(15);
  // Another pattern: the wall laid again.
  await page.fill('#control-seed', '8');
  await page.press('#control-seed', 'Enter');
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#preview-canvas')!.dataset.wall === '8 4 2 1');
  const eight = await shot(page);
  expect(await difference(page, magma, eight)).toBeGreaterThan(2);
  // The light, dragged with Shift.
  await page.locator('#preview-canvas').scrollIntoViewIfNeeded();
  const box = (await page.locator('#preview-canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
  await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await expect(page.locator('#preview-canvas')).toHaveAttribute('data-light', /./);
  expect(await difference(page, eight, await shot(page))).toBeGreaterThan(2);
  // Hidden again, it draws nothing more.
  await page.click('#preview-toggle');
  await expect(page.locator('#preview-canvas')).toBeHidden();
  expect(errors).toEqual([]);
});
