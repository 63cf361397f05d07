// examples/webgpu: the WGSL library string in front of a user shader, plain WebGPU. Its
// bricks equal the core's at every pixel centre (grey from the brick's random value).
import { test, expect } from '@playwright/test';

test('the no-engine WebGPU example draws the core bricks at every pixel centre', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // Offscreen: headless Chromium on SwiftShader loses its WebGPU instance once a WebGPU canvas is presented.
  await page.goto('/examples/webgpu/?offscreen');
  await page.waitForFunction(() => (window as any).example?.ready, undefined, { timeout: 60_000 });
  await expect(page.locator('#status')).toContainText('one draw call');
  const r = await page.evaluate(async () => {
    const core = '/src/index.ts'; // served by Vite
    const { createWall } = (await import(core)) as typeof import('../src/index.js');
    const v = (window as any).example.VIEW;
    const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
    const { width: W, height: H } = canvas;
    // The example's own read-back: the draw into a texture, rows from the top.
    const px: Uint8Array = await (window as any).example.pixels();
    const wall = createWall({ seed: v.seed, colors: v.colors, maxLine: v.maxLine });
    let checked = 0, bad = 0, first = '';
    for (let row = 0; row < H; row++) for (let x = 0; x < W; x++) {
      const y = H - 1 - row;
      const b = wall.brickAt(v.x + (x + 0.5 - W / 2) / v.scale, v.y + (y + 0.5 - H / 2) / v.scale);
      if (Math.abs(b.distance - 0.04) < 1e-6) continue;
      const grey = 0.35 + 0.5 * b.random;
      const want = Math.round((b.distance < 0.04 ? 0.4 * grey : grey) * 255);
      checked++;
      if (Math.abs(px[4 * (row * W + x)]! - want) > 1) {
        if (!bad) first = `pixel (${x}, ${row} from the top): got ${px[4 * (row * W + x)]}, want ${want}`;
        bad++;
      }
    }
    return { checked, bad, first };
  });
  expect(r.first).toBe('');
  expect(r.checked).toBeGreaterThan(40000);
  expect(errors).toEqual([]);
});
