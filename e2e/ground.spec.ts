// A three.js ground seen from eye height (issue 16; pages/ground.ts): wallMaterial at
// 1 sample against the same frame at 4 x 4 the resolution, box-filtered, in bands of
// distance, and the far band's change as the camera moves 1/7 cell against the truth's.
import { test, expect } from '@playwright/test';
import { open } from './open.js';

type Errors = { error: number[]; bias: number[]; motion: number; pixels: number[] };
declare global {
  interface Window {
    groundTest: { ready: boolean; errors(base: object, cases: object[], w?: number, h?: number): Promise<Errors[]> };
  }
}

// wallMaterial on WebGLRenderer (GLSL), and wallNodeMaterial on WebGPURenderer's WebGPU backend (WGSL): the same bounds.
for (const [renderer, query] of [['WebGLRenderer, wallMaterial', ''], ['WebGPURenderer (WebGPU, WGSL), wallNodeMaterial', '?renderer=webgpu']] as const) {
  test(`a ground at eye height (${renderer}): 1 filtered sample within 2.5 (8-30 m) and 3.0 (30-150 m) of the 4x4 truth, its far band as steady as the truth when the camera moves`, async ({ page }) => {
    test.setTimeout(240_000);
    const errors = await open(page, `/pages/ground.html${query}`, () => window.groundTest?.ready, { console: ['error', 'warning'] });
    const [aa, box, point, four] = await page.evaluate(() => window.groundTest.errors({ shading: 'castle' }, [{}, { anisotropy: 1 }, { antialias: false }, { samples: 4 }]));
    console.log(`ground, castle, 320x180, ${renderer}: antialias ${JSON.stringify(aa)}; anisotropy 1 ${JSON.stringify(box)}; point ${JSON.stringify(point)}; 4 samples ${JSON.stringify(four)}`);
    // Both bands hold thousands of pixels.
    for (const n of aa!.pixels) expect(n).toBeGreaterThan(2000);
    expect(aa!.error[0]).toBeLessThanOrEqual(2.5);
    expect(aa!.error[1]).toBeLessThanOrEqual(3.0);
    expect(aa!.motion).toBeLessThanOrEqual(2);
    // The probes along the footprint are what bring the near band down: its bounding box alone blurs it.
    expect(box!.error[0]).toBeGreaterThan(1.5 * aa!.error[0]!);
    // Point samples sparkle: ten times the error, and the far band crawls.
    expect(point!.error[1]).toBeGreaterThan(10 * aa!.error[1]!);
    expect(point!.motion).toBeGreaterThan(10);
    // Samples compose with the filter: 4 of them (centred on the pixel) come nearer still in both bands.
    expect(four!.error[0]).toBeLessThan(aa!.error[0]!);
    expect(four!.error[1]).toBeLessThan(aa!.error[1]!);
    expect(errors).toEqual([]);
  });
}
