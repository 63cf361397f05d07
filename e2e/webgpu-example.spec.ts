// examples/webgpu: the WGSL library string in front of a user shader, plain WebGPU. Its
// bricks equal the core's at every pixel centre (grey from the brick's random value).
import { test, expect } from '@playwright/test';
import { coreBricks } from './examples.js';

test('the no-engine WebGPU example draws the core bricks at every pixel centre', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // Offscreen: headless Chromium on SwiftShader loses its WebGPU instance once a WebGPU canvas is presented.
  await page.goto('/examples/webgpu/?offscreen');
  await page.waitForFunction(() => (window as any).example?.ready, undefined, { timeout: 60_000 });
  await expect(page.locator('#status')).toContainText('one draw call');
  // The example's own read-back: the draw into a texture, rows from the top.
  const { view, width, height, px } = await page.evaluate(async () => {
    const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
    const px: Uint8Array = await (window as any).example.pixels();
    return { view: (window as any).example.VIEW, width: canvas.width, height: canvas.height, px: [...px] };
  });
  const r = coreBricks(px, width, height, view, true);
  expect(r.first).toBe('');
  expect(r.checked).toBeGreaterThan(40000);
  expect(errors).toEqual([]);
});
