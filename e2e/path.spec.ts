// Walls along a path (docs/PATHS.md) on both renderers: a stone reaching a corner folds
// round it, in the bricks view, at every corner of a closed square path and of a round
// tower, and at the closing point; and the courtyard example, on each renderer.
import { test, expect } from '@playwright/test';
import { open } from './open.js';

for (const backend of ['webgl', 'webgpu'] as const) {
  test(`walls along a path (${backend}): the bricks drawn either side of every corner are the core's, one stone folding round it, at the closing corner too`, async ({ page }) => {
    test.setTimeout(240_000);
    const errors = await open(page, '/pages/path.html', 'window.pathTest?.ready');
    const r = await page.evaluate((b) => (window as any).pathTest.corners(b), backend);
    console.log(`${backend}: ${JSON.stringify(r)}`);
    for (const name of ['square', 'tower']) {
      // The picture says what the core says under each pixel: one stone, or a joint within a centimetre of the corner.
      expect(r[name].disagree, name).toEqual([]);
      // Mostly one stone folding round (a joint runs up a corner within 1 cm now and then).
      expect(r[name].same, name).toBeGreaterThanOrEqual(0.7 * (r[name].same + r[name].differ));
      // Where the path closes too (its cells start again there): its two faces' three heights.
      expect(r[name].closing, name).toBeGreaterThanOrEqual(5);
    }
    // No seam: the shaded picture across the closing corner steps no more than across the
    // other corners, within 10 %: the step is the look's own variation at four corners, and
    // the closing one came out largest by 5 % once the chips became flakes' scars (17.7
    // against 16.8, WebGPU), where the bricks either side were the core's (above).
    const s = await page.evaluate((b) => (window as any).pathTest.seam(b), backend);
    console.log(`${backend} seam: ${JSON.stringify(s)}`);
    expect(s.others).toHaveLength(3);
    expect(s.closing).toBeLessThanOrEqual(1.1 * Math.max(...s.others));
    // Nothing drawn in the door: its middle shows what is behind the wall (nothing: the clear colour), the wall beside it its stones.
    const d = await page.evaluate((b) => (window as any).pathTest.door(b), backend);
    expect(d.middle).toEqual([0, 0, 0]);
    expect(d.beside).not.toEqual([0, 0, 0]);
    expect(errors).toEqual([]);
  });
}

for (const webgpu of [false, true]) {
  test(`examples/courtyard on ${webgpu ? 'WebGPURenderer' : 'WebGLRenderer'}: a ball rolled at the gate goes through it, one rolled at the wall stays out; the scene drawn`, async ({ page }) => {
    test.setTimeout(180_000);
    const errors = await open(page, `/examples/courtyard/?still${webgpu ? '&webgpu' : ''}`, 'window.example?.ready', { timeout: 120_000 });
    const r = await page.evaluate(async () => {
      const ex = (window as any).example;
      // Seven seconds: the balls aimed at the gate's middle, either side of it, and at the wall 3 m off it.
      for (let k = 0; k < 420; k++) ex.step();
      const z = ex.balls.map((b: any) => b.body.translation().z);
      const url: string = await ex.picture(160, 90);
      const image = new Image();
      image.src = url;
      await image.decode();
      const g = new OffscreenCanvas(160, 90).getContext('2d')!;
      g.drawImage(image, 0, 0);
      const d = g.getImageData(0, 0, 160, 90).data, seen = new Set<number>();
      for (let k = 0; k < d.length; k += 4) seen.add((d[k]! << 16) | (d[k + 1]! << 8) | d[k + 2]!);
      return { z, distinct: seen.size, colliders: ex.colliders.length, groups: ex.walls[0].geometry.groups.map((g: any) => g.materialIndex) };
    });
    console.log(`courtyard (${webgpu ? 'webgpu' : 'webgl'}): ${JSON.stringify(r)}`);
    // The gate is 2.2 m wide round x = 0 in the wall at z = -6: through it, into the courtyard.
    expect(r.z[0]).toBeGreaterThan(-5);
    expect(r.z[1]).toBeGreaterThan(-5);
    expect(r.z[2]).toBeGreaterThan(-5);
    // At x = 3, the stones: it stays outside the wall's outer face (z = -6.3).
    expect(r.z[3]).toBeLessThan(-6.3);
    expect(r.colliders).toBeGreaterThan(5000);
    // Sides, coping and reveals (a closed path has no ends), each its material.
    expect(r.groups).toEqual([0, 1, 3]);
    expect(r.distinct).toBeGreaterThan(500);
    expect(errors).toEqual([]);
  });
}
