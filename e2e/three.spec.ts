// The three.js integration in headless Chromium: the wall's views equal the core at
// pixel centres, the lit material shades mortar and stone, bad options are refused.
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { open } from './open.js';
import { bundleCode, routePage } from './bundle.js';
import { distinctColours, pngPixels } from './pixels.js';
import { createWall } from '../src/index.js';
import { wallWorldPoint } from '../src/materials/point.js';

declare global {
  interface Window {
    threeTest: {
      ready: boolean;
      uvView(o: object): { checked: number; bad: number; first: string };
      boxView(o: object): { checked: number; bad: number; first: string; online: number; differFromWorld: number };
      cylinderView(o: object): { checked: number; bad: number; first: string; online: number; seam: number };
      parallaxView(o: object): { checked: number; bad: number; first: string; near: number; drift: number; moved: number };
      lit(o: object): { mortar: number; stone: number; errors: string };
      badOptions(): string[];
      antialiasing(): { differ: number; roughFiltered: number; roughPoint: number };
      laid(o: object): Record<string, { checked: number; bad: number; first: string; holes: number }>;
    };
  }
}

test('wallShaderMaterial on a three.js plane: its bricks equal the core at pixel centres', async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  for (const o of [{ seed: 3, scale: 8 }, { seed: 11, colors: 6, maxLine: 5, scale: 4, origin: [2 ** 22, -(2 ** 22)] }, { seed: 2, colors: 3, maxLine: Infinity, scale: 16, origin: [-40, 7] }]) {
    const r = await page.evaluate((o) => window.threeTest.uvView(o), o);
    expect(r.first, JSON.stringify(o)).toBe('');
    expect(r.bad).toBe(0);
  }
  expect(errors).toEqual([]);
});

test("mapping 'box' on a turned, scaled, moved plane: its bricks turn with it, the core's at every pixel centre of the frame point wallMeshPoint gives (on a line, either side)", async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  for (const o of [{ seed: 3, scale: 4, turn: 0.5, scale3: [1.5, 0.75, 2] }, { seed: 8, colors: 6, maxLine: 5, scale: 6, turn: -2.2, scale3: [0.6, 1.8, 1], origin: [2 ** 22, -77] }]) {
    const r = await page.evaluate((o) => window.threeTest.boxView(o), o);
    console.log(`box ${JSON.stringify(o)}: ${r.bad} of ${r.checked} pixels off the core, ${r.online} more on a line; ${(100 * r.differFromWorld).toFixed(0)} % drawn otherwise by 'world'`);
    expect(r.first, JSON.stringify(o)).toBe('');
    expect(r.bad).toBe(0);
    expect(r.online).toBeLessThan(0.05 * r.checked);
    expect(r.differFromWorld).toBeGreaterThan(0.5);
  }
  expect(errors).toEqual([]);
});

test('parallax: each pixel shows the brick its view ray meets, as a float64 march through the core\'s bricks finds it; face on (orthographic) nothing moves', async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  for (const o of [{ seed: 3, scale: 6, tilt: -1.0, depth: 0.1, steps: 8 }, { seed: 7, colors: 6, maxLine: 5, scale: 4, tilt: -1.2, depth: 0.3, steps: 16, origin: [2 ** 22, -9] }]) {
    const r = await page.evaluate((o) => window.threeTest.parallaxView(o), o);
    console.log(`parallax ${JSON.stringify(o)}: ${r.bad} of ${r.checked} pixels off the march, ${r.near} more where float32 may decide either way, ${r.drift} within 12 levels; ${r.moved} moved by it`);
    expect(r.first, JSON.stringify(o)).toBe('');
    expect(r.bad).toBe(0);
    expect(r.near + r.drift).toBeLessThan(0.02 * r.checked);
    expect(r.checked).toBeGreaterThan(1000);
    expect(r.moved).toBeGreaterThan(0.5 * r.checked);
  }
  // Face on, the ray has no step across the wall: the bricks are the core's at every pixel centre.
  const r = await page.evaluate(() => window.threeTest.uvView({ seed: 3, scale: 8, parallax: { depth: 0.2, steps: 8 } }));
  expect(r.first).toBe('');
  expect(r.bad).toBe(0);
  expect(errors).toEqual([]);
});

test("mapping 'cylinder' on a column turned so that its period's ends meet mid-view: the core's tileable bricks at every pixel centre, through three's raycast and wallMeshPoint, no seam", async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  for (const o of [{ seed: 5, scale: 4, tileable: { width: 20, height: 12 } }, { seed: 9, colors: 6, maxLine: 5, scale: 6, tileable: { width: 32, height: 14 }, origin: [-3, 8] }]) {
    const r = await page.evaluate((o) => window.threeTest.cylinderView(o), o);
    console.log(`cylinder ${JSON.stringify(o)}: ${r.bad} of ${r.checked} pixels off the core, ${r.online} more on a line; ${r.seam} within a cell of the seam`);
    expect(r.first, JSON.stringify(o)).toBe('');
    expect(r.bad).toBe(0);
    expect(r.online).toBeLessThan(0.05 * r.checked);
    expect(r.checked).toBeGreaterThan(0.5 * 64 * 64);
    expect(r.seam).toBeGreaterThan(100);
  }
  expect(errors).toEqual([]);
});

test('a wall laid around openings in wallShaderMaterial, wallMaterial and bakeWallTextures: holes discarded (alpha 0 when baked), the core\'s pieces at every pixel centre', async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  for (const o of [{ seed: 5, colors: 5, maxLine: 3, origin: [3, -2] }, { seed: 9, colors: 4, maxLine: 2, origin: [2 ** 22 + 17, -(2 ** 22) - 5], shading: 'ashlar' }]) {
    const r = await page.evaluate((o) => window.threeTest.laid(o), o);
    for (const [name, v] of Object.entries(r)) {
      expect(v.first, `${name} ${JSON.stringify(o)} ${JSON.stringify(r)}`).toBe("");
      expect(v.bad).toBe(0);
      // The facade's holes cover a good share of the plane.
      expect(v.holes).toBeGreaterThan(0.1 * v.checked);
    }
    expect(Object.keys(r)).toEqual(['uv', 'bricks', 'lit', 'world', 'triplanar', 'baked', 'tileable baked']);
  }
  expect(errors).toEqual([]);
});

test('wallMaterial lights a MeshStandardMaterial with the surface: mortar darker than stone, a glowing gap for magma; bad options are RangeErrors', async ({ page }) => {
  const errors = await open(page, '/pages/three.html', 'window.threeTest?.ready');
  const r = await page.evaluate(() => window.threeTest.lit({ seed: 5, scale: 2, shading: { mortarWidth: 0.12 } }));
  expect(r.errors).toBe('0');
  // Castle: dark mortar (0x2e2822) against stones about three times lighter.
  expect(r.stone).toBeGreaterThan(r.mortar * 2);
  // Magma: the emission reaches three's output, and the gap outshines the rock.
  const m = await page.evaluate(() => window.threeTest.lit({ seed: 5, scale: 2, shading: 'magma' }));
  expect(m.mortar).toBeGreaterThan(m.stone * 2);
  expect(await page.evaluate(() => window.threeTest.badOptions())).toEqual([
    'RangeError: scale must be a number in (0, 1048576], got 0',
    'RangeError: shading.mortarWidth must be a number in [0, 0.5], got 1',
    'RangeError: shading must be one of castle, ashlar, cobblestone, flagstone, magma, mosaic, stainedGlass or an object of Shading fields, got the string "marble"',
    'RangeError: origin[0] must be an integer in [-8388607, 8388607], got 0.5',
    'RangeError: unknown option "colours": wallMaterial takes seed, colors, maxLine, mapping, scale, origin, sharpness, shading, antialias, samples, anisotropy, tileable, openings, parallax, material, baseMaterial',
    'RangeError: seed must be an integer in [0, 1048576], got null',
    'RangeError: antialias must be true or false, got the string "no"',
    'RangeError: samples must be an integer in [1, 32], got 0',
    'RangeError: anisotropy must be an integer in [1, 16], got 17',
    'RangeError: samples must be an integer in [1, 32], got 2.5',
  ]);
  // Far away (about 1.6 cells per pixel), filtered and point-sampled differ, and the point samples are the noisier.
  const aa = await page.evaluate(() => window.threeTest.antialiasing());
  console.log(`three.js antialiasing: ${JSON.stringify(aa)}`);
  expect(aa.differ).toBeGreaterThan(0.5);
  expect(aa.roughFiltered).toBeLessThan(0.6 * aa.roughPoint);
  expect(errors).toEqual([]);
});

test('the three.js example: a game scene, the brick under the pointer from the core, one collider per brick of the wall', async ({ page }) => {
  const errors = await open(page, '/examples/three/', 'window.example?.ready');
  await page.mouse.move(320, 160);
  await expect(page.locator('#info')).toContainText('brick (');
  const r = await page.evaluate(async () => {
    const ex = (window as any).example;
    const { wallPoint } = await import('/src/three.ts' as string);
    const gl = ex.renderer.getContext() as WebGL2RenderingContext;
    ex.renderer.render(ex.scene, ex.camera);
    const px = new Uint8Array(4 * 64 * 64);
    gl.readPixels(gl.drawingBufferWidth / 2 - 32, gl.drawingBufferHeight / 2 - 32, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const seen = new Set<number>();
    for (let k = 0; k < px.length; k += 4) seen.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
    // The wall's region (world x, y on the face looking +z) in cells, as the materials map it.
    const o = { scale: 4 }, [x0, y0] = wallPoint({ x: -2.5, y: 0 }, o), [x1, y1] = wallPoint({ x: 0.5, y: 2.4 }, o);
    const cells = ex.wall.bricksIn(x0, y0, x1, y1);
    // In world space: each box from the wall's face (z = -1.85, to the float32 of its geometry) 0.3 m back into it, within the wall.
    type Box = { center: number[]; halfExtents: number[] };
    const e = 1e-6, placed = (ex.colliders as Box[]).every((c) => Math.abs(c.center[2]! + c.halfExtents[2]! + 1.85) < e && Math.abs(c.halfExtents[2]! - 0.15) < 1e-9 && c.center[0]! - c.halfExtents[0]! >= -2.5 - e && c.center[0]! + c.halfExtents[0]! <= 0.5 + e && c.center[1]! - c.halfExtents[1]! >= -e && c.center[1]! + c.halfExtents[1]! <= 2.4 + e);
    return { distinct: seen.size, colliders: ex.colliders.length, bricks: cells.length, placed };
  });
  expect(r.distinct).toBeGreaterThan(50);
  expect(r.colliders).toBe(r.bricks);
  expect(r.placed).toBe(true);
  expect(errors.filter((e) => !/favicon|404/.test(e))).toEqual([]);
});

test("README's first example, pasted as the main.ts of a new app, draws a lit wall and floor and names the brick under the pointer as the core does", async ({ page }) => {
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  // The block as it is, bundled as a bundler would bundle an app's main.ts, on a blank page.
  const script = await bundleCode(/```ts three\n([\s\S]*?)```/.exec(readme)![1]!, 'node_modules/three/build/three.module.js', 'ts');
  await routePage(page, '/readme/index.html', script);
  const errors = await open(page, '/readme/index.html', () => document.querySelector('canvas') !== null);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  // What the page shows (a screenshot: the canvas keeps no drawing buffer), its distinct colours.
  const distinct = distinctColours((await pngPixels(page, (await page.screenshot()).toString('base64'))).data);
  expect(distinct).toBeGreaterThan(1000);
  // The same scene in Node: the brick under each pointer position, by the core.
  const { width, height, left, top } = await page.evaluate(() => {
    const r = document.querySelector('canvas')!.getBoundingClientRect();
    return { width: innerWidth, height: innerHeight, left: r.left, top: r.top };
  });
  const camera = new THREE.PerspectiveCamera(50, width / height, 0.1, 100);
  camera.position.set(2, 2, 5);
  camera.lookAt(0, 1, 0);
  const wall = new THREE.Mesh(new THREE.BoxGeometry(6, 2.5, 0.3));
  wall.position.set(0, 1.25, -1);
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(10, 10).rotateX(-Math.PI / 2));
  for (const m of [camera, wall, floor]) m.updateMatrixWorld();
  const options = { seed: 7, maxLine: 3, mapping: 'world', scale: 4 } as const;
  const bricks = createWall({ seed: 7, maxLine: 3 });
  const named = new Set<string>();
  for (const [x, y] of [[320, 120], [200, 180], [420, 230], [320, 360], [120, 380]] as const) {
    const ray = new THREE.Raycaster();
    ray.setFromCamera(new THREE.Vector2(((x - left) / width) * 2 - 1, 1 - ((y - top) / height) * 2), camera);
    const hit = ray.intersectObjects([wall, floor])[0]!;
    const brick = bricks.brickAt(...wallWorldPoint(hit.point, hit.face!.normal.clone().transformDirection(hit.object.matrixWorld), options));
    const expected = `brick (${brick.i}, ${brick.j}), ${(brick.x1 - brick.x0).toFixed(2)} x ${(brick.y1 - brick.y0).toFixed(2)} cells`;
    await page.mouse.move(x, y);
    await expect.poll(() => page.title()).toBe(expected);
    named.add(`${hit.object === wall ? 'wall' : 'floor'} ${expected}`);
  }
  // Both meshes were pointed at, and different bricks named.
  expect([...named].filter((n) => n.startsWith('wall')).length).toBeGreaterThan(1);
  expect([...named].filter((n) => n.startsWith('floor')).length).toBeGreaterThan(0);
  expect(errors).toEqual([]);
});
