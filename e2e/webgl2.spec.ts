// examples/webgl2: the library string in front of a user main, plain WebGL2. Its bricks
// equal the core's at every pixel centre (grey from the brick's random value).
import { test, expect } from '@playwright/test';
import { open } from './open.js';
import { coreBricks } from './examples.js';

test('the no-engine WebGL2 example draws the core bricks at every pixel centre', async ({ page }) => {
  const errors = await open(page, '/examples/webgl2/', () => (window as any).example?.ready);
  const { view, width, height, px } = await page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
    const gl = canvas.getContext('webgl2')!;
    const px = new Uint8Array(canvas.width * canvas.height * 4);
    gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return { view: (window as any).example.VIEW, width: canvas.width, height: canvas.height, px: [...px] };
  });
  const r = coreBricks(px, width, height, view, false);
  expect(r.first).toBe('');
  expect(r.checked).toBeGreaterThan(40000);
  await expect(page.locator('#status')).toContainText('one draw call');
  expect(errors).toEqual([]);
});
