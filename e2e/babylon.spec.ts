// stochastic-wall/babylon in a real browser (Babylon.js's WebGL2 Engine on SwiftShader):
// the plugin's bricks equal the core at pixel centres on StandardMaterial and
// PBRMaterial, left- and right-handed, every mapping, laid around openings.
import { test, expect } from '@playwright/test';
import { open } from './open.js';
import { canvasCoverage, distinctColours, pngPixels } from './pixels.js';
import { routeReadmeBlock } from './bundle.js';

test('wallMaterialPlugin on a Babylon.js plane: its bricks equal the core at pixel centres, and wallPickPoint names them (StandardMaterial, PBRMaterial; left- and right-handed; uv, world, triplanar, box on a turned plane; openings discarded)', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const kind of ['standard', 'pbr'] as const) for (const rightHanded of [false, true]) {
    for (const [o, withOpenings] of [
      [{ seed: 3, scale: 8 }, false],
      [{ seed: 11, colors: 6, maxLine: 5, scale: 4, origin: [2 ** 22, -(2 ** 22)] }, false],
      [{ seed: 2, colors: 3, maxLine: Infinity, scale: 4, origin: [-40, 7], mapping: 'world' }, false],
      [{ seed: 9, scale: 2, mapping: 'triplanar' }, false],
      [{ seed: 6, scale: 4, mapping: 'box', frame: { turn: 0.5, scaling: [1.5, 0.75], position: [0.3, -0.2] } }, false],
      [{ seed: 5, colors: 5, maxLine: 3, scale: 8 }, true],
    ] as const) {
      const r = await page.evaluate(([kind, o, rh, laid]) => window.babylonTest.uvView(kind, o, rh, laid), [kind, o, rightHanded, withOpenings] as const);
      const what = `${kind} ${rightHanded ? 'right' : 'left'}-handed ${JSON.stringify(o)}${withOpenings ? ' laid' : ''}`;
      expect(r.first, what).toBe('');
      expect(r.bad).toBe(0);
      // wallPickPoint names the same brick under scene.pick.
      expect(r.pickBad, what).toBe('');
      expect(r.picked).toBe(256);
      if (withOpenings) expect(r.holes, what).toBeGreaterThan(0.1 * r.checked);
    }
  }
  expect(errors).toEqual([]);
});

test("wallMaterialPlugin with mapping 'cylinder' on a Babylon.js column turned half round: the core's tileable bricks under wallPickPoint at its pixel centres, across the period's ends (StandardMaterial, PBRMaterial; left- and right-handed)", async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const kind of ['standard', 'pbr'] as const) for (const rightHanded of [false, true]) {
    const o = { seed: 5, scale: 4, tileable: { width: 20, height: 12 }, origin: [7, -2] as [number, number] };
    const r = await page.evaluate(([kind, o, rh]) => window.babylonTest.cylinderView(kind, o, rh), [kind, o, rightHanded] as const);
    const what = `${kind} ${rightHanded ? 'right' : 'left'}-handed`;
    expect(r.first, what).toBe('');
    expect(r.bad).toBe(0);
    expect(r.checked, what).toBeGreaterThan(600);
  }
  expect(errors).toEqual([]);
});

test('wallMaterialPlugin with parallax on a tilted plane under a perspective camera: each pixel shows the brick its view ray meets, as the float64 march through the core\'s bricks finds it, and face on (orthographic) nothing moves (StandardMaterial, PBRMaterial; left- and right-handed)', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const kind of ['standard', 'pbr'] as const) for (const rightHanded of [false, true]) {
    const o = { seed: 4, scale: 6, tilt: rightHanded ? 1.0 : -1.1, depth: 0.2, steps: 8, origin: [3, 2 ** 21] as [number, number] };
    const r = await page.evaluate(([kind, o, rh]) => window.babylonTest.parallaxView(kind, o, rh), [kind, o, rightHanded] as const);
    const what = `${kind} ${rightHanded ? 'right' : 'left'}-handed`;
    console.log(`parallax ${what}: ${r.bad} of ${r.checked} pixels off the march, ${r.near} more where float32 may decide either way, ${r.drift} within 12 levels; ${r.moved} moved by it`);
    expect(r.first, what).toBe('');
    expect(r.bad).toBe(0);
    expect(r.near + r.drift, what).toBeLessThan(0.02 * r.checked);
    expect(r.checked, what).toBeGreaterThan(1000);
    expect(r.moved, what).toBeGreaterThan(0.5 * r.checked);
    // Face on under an orthographic camera the ray has no step across the wall: the core's bricks at every pixel centre.
    const flat = await page.evaluate(([kind, rh]) => window.babylonTest.uvView(kind, { seed: 3, scale: 8, parallax: { depth: 0.2, steps: 8 } }, rh, false), [kind, rightHanded] as const);
    expect(flat.first, `${what}, orthographic`).toBe('');
  }
  expect(errors).toEqual([]);
});

test('wallMaterialPlugin draws every preset\'s surface as stochastic-wall/three does: its shaded, albedo, normal and height views equal wallShaderMaterial\'s', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  const seen: string[] = [];
  for (const shading of ['castle', 'ashlar', 'cobblestone', 'flagstone', 'magma', 'mosaic', 'stainedGlass'] as const) {
    for (const view of ['shaded', 'albedo', 'normal', 'height'] as const) {
      const r = await page.evaluate(([o, view]) => window.babylonTest.viewPair(o, view), [{ seed: 4, scale: 3, shading, origin: [12, -5] }, view] as const);
      seen.push(`${shading} ${view}: ${r.standard}, ${r.pbr}`);
      expect(Math.max(r.standard, r.pbr), `${shading} ${view}: StandardMaterial ${r.standard}, PBRMaterial ${r.pbr}`).toBeLessThanOrEqual(1);
    }
  }
  console.log(`largest channel difference from three's, StandardMaterial and PBRMaterial: ${seen.join('; ')}`);
  expect(errors).toEqual([]);
});

test('bakeWallTextures bakes on Babylon the maps stochastic-wall/three bakes, texel for texel', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const o of [{ seed: 5, size: 64 }, { seed: 2, maxLine: 4, shading: 'cobblestone', size: [96, 48], cells: [8, 4], origin: [2 ** 22, -7] }, { seed: 3, shading: 'magma', size: 64, tileable: { width: 8, height: 8 }, normalConvention: 'directx' }] as const) {
    const r = await page.evaluate((o) => window.babylonTest.bakePair(o), o);
    console.log(`bake ${JSON.stringify(o)}: ${JSON.stringify(r)}`);
    const [w, h] = Array.isArray(o.size) ? o.size : [o.size, o.size];
    expect(r.width, JSON.stringify(o)).toBe(w);
    expect(r.levels).toBe(1);
    // Measured: the same bytes but 14 of 18,432 normal channels (a few texels on stones' edges) in the 96 x 48 case.
    expect(r.albedo, JSON.stringify(o)).toBeLessThanOrEqual(1);
    for (const map of ['albedo', 'normal', 'roughness']) expect(r[`${map} off`]!, `${map} ${JSON.stringify(o)}`).toBeLessThanOrEqual(0.002 * w * h * 4);
  }
  expect(errors).toEqual([]);
});

test('setWall on a drawn material: a uniform change draws the new wall with the same effect, a define change compiles another; both as if drawn so from the start', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const kind of ['standard', 'pbr'] as const) {
    const seed = await page.evaluate((k) => window.babylonTest.live(k, { seed: 3, scale: 4, view: 'shaded' }, { seed: 4, origin: [9, -3], shading: { mortarWidth: 0.1 } }), kind);
    expect(seed, `${kind}: seed, origin, a shading value`).toEqual({ same: true, sameEffect: true });
    const mapping = await page.evaluate((k) => window.babylonTest.live(k, { seed: 3, scale: 4, view: 'shaded' }, { mapping: 'world', shading: 'magma' }), kind);
    expect(mapping, `${kind}: mapping and features`).toEqual({ same: true, sameEffect: false });
  }
  expect(errors).toEqual([]);
});

test('wallMaterialPlugin lit on a StandardMaterial draws what stochastic-wall/three draws on a MeshLambertMaterial under the same light, within a small difference, its relief tilted the same way (left- and right-handed)', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/pages/babylon.html', 'window.babylonTest?.ready');
  for (const o of [{ seed: 5, scale: 2 }, { seed: 8, scale: 4, shading: 'cobblestone' }, { seed: 2, scale: 3, shading: 'ashlar', mapping: 'world' }] as const) {
    for (const rightHanded of [false, true]) {
      const r = await page.evaluate(([o, rh]) => window.babylonTest.litPair(o, rh), [o, rightHanded] as const);
      const what = `lit ${rightHanded ? 'right' : 'left'}-handed ${JSON.stringify(o)}: ${JSON.stringify(r)}`;
      console.log(what);
      // StandardMaterial lights display colours, three linear ones: they part where the
      // relief turns a face from the light (measured: mean 2.5 to 5.4 levels, max 42).
      expect(r.mean, what).toBeLessThan(8);
      expect(r.over8, what).toBeLessThan(0.3);
      // The relief tilts the same way in both (an inverted one gives -0.99).
      expect(r.relief, what).toBeGreaterThan(0.95);
    }
  }
  expect(errors).toEqual([]);
});

test('examples/babylon: a lit scene in Babylon.js draws with no error, in the many colours of its stones', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = await open(page, '/examples/babylon/?still', 'window.example?.ready', { timeout: 90_000 });
  const url = await page.evaluate(() => (window as unknown as { example: { picture(w: number, h: number): Promise<string> } }).example.picture(320, 200));
  const { data } = await pngPixels(page, url);
  // Stone, mortar and sky: many colours, not one material's flat grey.
  expect(distinctColours(data)).toBeGreaterThan(2000);
  expect(errors).toEqual([]);
});

test("README's Babylon.js example, pasted as the main.ts of a new app, draws a lit wall", async ({ page }) => {
  test.setTimeout(120_000);
  // The block as it is, bundled as a bundler would bundle an app's main.ts, on a blank page.
  await routeReadmeBlock(page, '/readme-babylon/index.html', 'babylon', 'ts');
  const errors = await open(page, '/readme-babylon/index.html', () => (document.querySelector('canvas')?.height ?? 0) > 100);
  // Babylon compiles its effects over the first frames; its clear colour (0.2, 0.2, 0.3) shows where nothing is drawn.
  await page.waitForTimeout(1500);
  const { distinct, share, mean } = await canvasCoverage(page, (r, g, b) => Math.abs(r - 51) + Math.abs(g - 51) + Math.abs(b - 76) > 6);
  console.log(`README Babylon example: ${distinct} colours, the wall on ${(100 * share).toFixed(0)} % of the canvas, mean ${mean.toFixed(1)} there`);
  expect(distinct).toBeGreaterThan(1000);
  expect(share).toBeGreaterThan(0.2);
  expect(mean).toBeGreaterThan(40);
  expect(mean).toBeLessThan(220);
  expect(errors).toEqual([]);
});
