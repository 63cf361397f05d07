// examples/webgl2: the library string in front of a user main, plain WebGL2. Its bricks
// equal the core's at every pixel centre (grey from the brick's random value).
import { test, expect } from '@playwright/test';

test('the no-engine WebGL2 example draws the core bricks at every pixel centre', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/examples/webgl2/');
  await page.waitForFunction(() => (window as any).example?.ready);
  const r = await page.evaluate(async () => {
    const core = '/src/index.ts'; // served by Vite
    const { createWall } = (await import(core)) as typeof import('../src/index.js');
    const v = (window as any).example.VIEW;
    const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
    const gl = canvas.getContext('webgl2')!;
    const { width: W, height: H } = canvas;
    const px = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const wall = createWall({ seed: v.seed, colors: v.colors, maxLine: v.maxLine });
    let checked = 0, bad = 0, first = '';
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const b = wall.brickAt(v.x + (x + 0.5 - W / 2) / v.scale, v.y + (y + 0.5 - H / 2) / v.scale);
      if (Math.abs(b.distance - 0.04) < 1e-6) continue;
      const grey = 0.35 + 0.5 * b.random;
      const want = Math.round((b.distance < 0.04 ? 0.4 * grey : grey) * 255);
      checked++;
      if (Math.abs(px[4 * (y * W + x)]! - want) > 1) {
        if (!bad) first = `pixel (${x}, ${y}): got ${px[4 * (y * W + x)]}, want ${want}`;
        bad++;
      }
    }
    return { checked, bad, first };
  });
  expect(r.first).toBe('');
  expect(r.checked).toBeGreaterThan(40000);
  await expect(page.locator('#status')).toContainText('one draw call');
  expect(errors).toEqual([]);
});
