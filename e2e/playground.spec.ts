// The playground in headless Chromium: it draws the wall, pans, and shows bad input.
import { test, expect, type Page } from '@playwright/test';

async function pixels(page: Page): Promise<{ distinct: number; sum: number; redOrYellow: number }> {
  return page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('#wall')!;
    const gl = c.getContext('webgl2')!;
    const d = new Uint8Array(c.width * c.height * 4);
    gl.readPixels(0, 0, c.width, c.height, gl.RGBA, gl.UNSIGNED_BYTE, d);
    const seen = new Set<number>();
    let sum = 0, ry = 0;
    for (let k = 0; k < d.length; k += 4) {
      const rgb = (d[k]! << 16) | (d[k + 1]! << 8) | d[k + 2]!;
      seen.add(rgb);
      if (rgb === 0xd93333 || rgb === 0xedcc33) ry++;
      sum = (sum * 31 + d[k]! + d[k + 1]! * 7 + d[k + 2]! * 13) % 1000000007;
    }
    return { distinct: seen.size, sum, redOrYellow: ry / (d.length / 4) };
  });
}

test('draws the wall, pans, and reports bad parameters', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto('/');
  await expect(page.locator('#backend')).toHaveText('WebGL2 shader');
  for (const [name, href] of [['three.js', '/examples/three/'], ['<stochastic-wall>', '/examples/element/'], ['WebGL2, no engine', '/examples/webgl2/']]) {
    await expect(page.getByRole('link', { name: name! })).toHaveAttribute('href', href!);
  }
  await expect.poll(async () => (await pixels(page)).distinct, { timeout: 20_000 }).toBeGreaterThan(20);
  const before = await pixels(page);

  await page.mouse.move(300, 200);
  await page.mouse.down();
  await page.mouse.move(200, 150, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => (await pixels(page)).sum).not.toBe(before.sum);
  await expect(page.locator('#info')).toContainText('brick (');

  await page.fill('input[name=colors]', '2');
  await expect(page.locator('#error')).toBeVisible();
  await expect(page.locator('#error')).toContainText('colors must be an integer in [3, 64], got 2');
  await page.fill('input[name=colors]', '5');
  await expect(page.locator('#error')).toBeHidden();
  await page.fill('input[name=samples]', '40');
  await expect(page.locator('#error')).toContainText('samples must be an integer in [1, 32], got 40');
  await page.fill('input[name=samples]', '2');
  await expect(page.locator('#error')).toBeHidden();
  // Fields parse strictly and quote what was typed.
  await page.fill('input[name=seed]', '0x10');
  await expect(page.locator('#error')).toContainText('seed: "0x10" is not a decimal number');
  await page.fill('input[name=seed]', '16');
  await expect(page.locator('#error')).toBeHidden();
  await page.fill('input[name=colors]', '1e309');
  await expect(page.locator('#error')).toContainText('colors: "1e309" is not a decimal number');
  await page.fill('input[name=colors]', '5');
  await page.fill('input[name=maxLine]', '2.5');
  await expect(page.locator('#error')).toContainText('maxLine must be an integer in [1, 1048576] or Infinity, got 2.5');

  // A drag far past the canvas, and past the domain's edge: no page error, a notice.
  await page.evaluate(() => {
    const c = document.querySelector('#wall')!;
    const at = (x: number, y: number) => ({ clientX: x, clientY: y, pointerId: 1, bubbles: true });
    c.dispatchEvent(new PointerEvent('pointerdown', at(300, 200)));
    c.dispatchEvent(new PointerEvent('pointermove', at(-1e9, 1e9)));
    c.dispatchEvent(new PointerEvent('pointermove', at(1e9, -1e9)));
    c.dispatchEvent(new PointerEvent('pointerup', at(1e9, -1e9)));
  });
  await expect(page.locator('#info')).toContainText("outside the wall's domain");
  await expect.poll(async () => (await pixels(page)).distinct, { timeout: 20_000 }).toBeGreaterThan(20);

  await page.fill('input[name=maxLine]', 'Infinity');
  await page.selectOption('select[name=view]', 'orientation');
  // Fig. 14's colours: vertical tiles red, horizontal yellow (2 samples blend the seams).
  await expect.poll(async () => (await pixels(page)).redOrYellow, { timeout: 20_000 }).toBeGreaterThan(0.9);
  expect(errors).toEqual([]);
});
