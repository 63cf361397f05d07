// stochastic-wall/tsl on three's WebGPURenderer, both backends, against wallMaterial on
// WebGLRenderer: the same scene, the same picture; uniforms change it without compiling.
import { test, expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { open } from './open.js';

type Comparison = { meanA: number; meanB: number; meanDifference: number; pixelDifference: number };
declare global {
  interface Window {
    tslTest: {
      ready: boolean;
      against(backend: string, options: object): Promise<Comparison>;
      bakedNode(backend: string, shading: string, ambientOnly: boolean): Promise<{ mean: number; share: number; lit: number; mipAgainstMeans: number; mipAgainstTexels: number }>;
      againstGame(backend: string, kind: string, options: object, base?: string): Promise<Comparison & { type: string; clone: number; cloneChanged: number; originalAfter: number; ownUniforms: boolean }>;
      bakesKept(backend: string): Promise<{ first: number; second: number; slices: number; differ: Record<string, number>; lost: string; lostAsync: string }>;
      programs(backend: string): Promise<{ firstDraw: number; afterUniforms: number; newFeatures: number; pictureChanged: number; fromScratch: number }>;
      mismatch(): Promise<string[]>;
      nodeOnWebGL(): string;
      brickNode(backend: string, c: object): Promise<{ checked: number; bad: number; first: string }>;
      laidNode(backend: string, c: object): Promise<Record<string, { checked: number; bad: number; holes: number; first: string }>>;
      holeShadowsNode(backend: string): Promise<Record<string, { hole: number; wall: number; open: number }>>;
      nodeShader(backend: string, options: object): Promise<string>;
      viewsNode(backend: string, views: readonly string[]): Promise<{ views: Record<string, { off: number; mean: number; distinct: number }>; bricks: { checked: number; bad: number; holes: number; first: string; pieces: number; colours: number } }>;
      tileableNode(backend: string, c: object): Promise<Record<string, { checked: number; bad: number; holes: number; first: string }>>;
      bakeParity(backend: string, tileable: boolean): Promise<{ maps: Record<string, { worst: number; share: number }>; textures: Record<string, string>; halves: Record<string, number> }>;
      readme(code: string): Promise<{ backend: string; distinct: number; mean: number; frames: number }>;
    };
  }
}

/** The TSL page, started (its console errors are not checked here: the tests check what they draw). */
const openPage = (page: Page) => open(page, '/pages/tsl.html', 'window.tslTest?.ready');

for (const backend of ['webgpu', 'webgl2']) {
  test(`wallNodeMaterial on WebGPURenderer (${backend}) draws wallMaterial's picture: within 2/255 mean luminance, castle and magma`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    for (const options of [{ seed: 3, scale: 6 }, { seed: 4, scale: 5, shading: 'magma', maxLine: 2 }]) {
      const r = await page.evaluate(({ backend, options }) => window.tslTest.against(backend, options), { backend, options });
      console.log(`${backend} ${JSON.stringify(options)}: WebGL ${r.meanA.toFixed(2)}, TSL ${r.meanB.toFixed(2)}, mean difference ${r.meanDifference.toFixed(3)}, per pixel ${r.pixelDifference.toFixed(3)}`);
      expect(r.meanA).toBeGreaterThan(20);
      expect(r.meanDifference).toBeLessThanOrEqual(2);
    }
  });

  test(`wallNodeMaterial (${backend}) takes wallMaterial's game options: world, triplanar and box-mapped boxes, a cylinder-mapped column, parallax (world, triplanar, box, cylinder), instances, a BatchedMesh, scale [x, y], other bases; its clone draws the same with its own uniforms`, async ({ page }) => {
    test.setTimeout(300_000);
    await openPage(page);
    const cases: [string, object, string?][] = [
      ['box', { seed: 8, scale: 5, mapping: 'world' }],
      ['box', { seed: 8, scale: 5, mapping: 'triplanar', sharpness: 2 }],
      ['sphere', { seed: 5, scale: 6, mapping: 'triplanar', sharpness: 3 }],
      ['turned', { seed: 8, scale: 5, mapping: 'box' }],
      ['box', { seed: 8, scale: 5, mapping: 'world', parallax: { depth: 0.25, steps: 8 } }],
      ['sphere', { seed: 5, scale: 6, mapping: 'triplanar', sharpness: 3, parallax: { depth: 0.15, steps: 4 } }],
      ['turned', { seed: 8, scale: 5, mapping: 'box', parallax: { depth: 0.2, steps: 6 } }],
      ['column', { seed: 5, scale: 4, mapping: 'cylinder', tileable: { width: 20, height: 12 } }],
      ['column', { seed: 5, scale: 4, mapping: 'cylinder', tileable: { width: 20, height: 12 }, parallax: { depth: 0.2, steps: 8 } }],
      ['batched', { seed: 6, scale: 6, mapping: 'box' }],
      ['instances', { seed: 3, scale: 6 }],
      ['instances', { seed: 3, scale: 6, mapping: 'world', shading: 'cobblestone' }],
      ['batched', { seed: 6, scale: 6, mapping: 'world' }],
      ['batched', { seed: 6, scale: 6, mapping: 'triplanar' }],
      ['long', { seed: 12, scale: [24, 6] }, 'lambert'],
      ['long', { seed: 12, scale: [24, 6], shading: 'magma' }, 'physical'],
      ['long', { seed: 2, scale: [12, 3] }, 'phong'],
    ];
    for (const [kind, options, base] of cases) {
      const r = await page.evaluate(({ backend, kind, options, base }) => window.tslTest.againstGame(backend, kind, options, base), { backend, kind, options, base });
      const what = `${backend} ${kind} ${JSON.stringify(options)} ${base ?? ''}`;
      console.log(`${what}: WebGL ${r.meanA.toFixed(2)}, TSL ${r.meanB.toFixed(2)}, mean difference ${r.meanDifference.toFixed(3)}, per pixel ${r.pixelDifference.toFixed(3)}`);
      expect(r.meanA, what).toBeGreaterThan(10);
      // The same code on both sides (the libraries are twins): measured at most 0.002.
      expect(r.pixelDifference, what).toBeLessThanOrEqual(0.1);
      if (base) expect(r.type, what).toBe(`Mesh${base[0]!.toUpperCase()}${base.slice(1)}NodeMaterial`);
      expect(r.clone, what).toBe(0);
      expect(r.cloneChanged, what).toBeGreaterThan(3);
      expect(r.originalAfter, what).toBe(0);
      expect(r.ownUniforms, what).toBe(true);
    }
  });

  test(`bakeWallTextures (${backend}): the baked maps on a plane match wallNodeMaterial, and are mipmapped`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    for (const shading of ['castle', 'magma']) {
      for (const ambientOnly of [false, true]) {
        const r = await page.evaluate(({ backend, shading, ambientOnly }) => window.tslTest.bakedNode(backend, shading, ambientOnly), { backend, shading, ambientOnly });
        console.log(`${backend} baked maps against wallNodeMaterial, ${shading}, ${ambientOnly ? 'ambient light' : 'directional and ambient light'}: mean ${r.mean.toFixed(2)} / 255 (lit ${r.lit.toFixed(0)} / 255), ${(100 * r.share).toFixed(1)}% of pixels over 8 / 255; minified ${r.mipAgainstMeans.toFixed(1)} from the block means, ${r.mipAgainstTexels.toFixed(1)} for single texels`);
        // Under ambient light, near 8-bit rounding; three's aoMap dims only that. Since r188
        // three's AmbientLight also reflects (its radiance / pi through the specular BRDF), so
        // the normal and roughness maps' 8 bits weigh in: 0.46 / 255 castle, 1.37 magma (its
        // smooth glowing stones), where r187 gave 0.2 (docs/THREE.md).
        expect(r.lit).toBeGreaterThan(40);
        expect(r.mean).toBeLessThan(ambientOnly ? 2 : 2.5);
        expect(r.share).toBeLessThan(ambientOnly ? 0.05 : 0.25);
        expect(r.mipAgainstMeans).toBeLessThan(r.mipAgainstTexels / 2);
      }
    }
  });

  test(`bakes as a game calls them (${backend}): a second of the same kind compiles nothing; in slices, the same texels; a lost device refused`, async ({ page }) => {
    await openPage(page);
    const r = await page.evaluate((b) => window.tslTest.bakesKept(b), backend);
    console.log(`${backend} bakes: ${JSON.stringify(r)}`);
    expect(r.first).toBeGreaterThan(0);
    expect(r.second).toBe(0);
    expect(r.slices).toBeGreaterThan(5 * 10);
    expect(r.differ).toEqual({ albedo: 0, normal: 0, roughness: 0, emission: 0, minified: 0 });
    expect(r.lost).toBe("Error: bakeWallTextures: the renderer's GPU device is lost, so nothing can be drawn: bake again on a new WebGPURenderer");
    expect(r.lostAsync).toBe("Error: bakeWallTexturesAsync: the renderer's GPU device is lost, so nothing can be drawn: bake again on a new WebGPURenderer");
  });

  test(`wallBrick, the TSL node function, in a node material of our own (${backend}): the core's bricks at every pixel centre, near 0 and near 2^23`, async ({ page }) => {
    test.setTimeout(120_000);
    await openPage(page);
    for (const c of [{ seed: 7, colors: 5, maxLine: 3, scale: 8, origin: [0, 0] }, { seed: 2 ** 20, colors: 4, maxLine: Infinity, scale: 16, origin: [2 ** 23 - 64, -(2 ** 23) + 8] }]) {
      const r = await page.evaluate(({ backend, c }) => window.tslTest.brickNode(backend, { ...c, maxLine: c.maxLine ?? Infinity }), { backend, c: { ...c, maxLine: c.maxLine === Infinity ? null : c.maxLine } });
      expect(r.first, JSON.stringify(c)).toBe('');
      expect(r.checked).toBeGreaterThan(3900);
    }
  });

  test(`a wall laid around openings in TSL (${backend}): wallBrick gives the core's pieces, wallNodeMaterial discards the holes, the baked albedo is alpha 0 there`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    for (const c of [{ seed: 5, colors: 5, maxLine: 3, origin: [3, -2] }, { seed: 9, colors: 4, maxLine: 2, origin: [2 ** 22 + 17, -(2 ** 22) - 5] }]) {
      const r = await page.evaluate(({ backend, c }) => window.tslTest.laidNode(backend, c as never), { backend, c });
      expect(Object.keys(r)).toEqual(['pieces', 'lit', 'world', 'baked']);
      for (const [name, v] of Object.entries(r)) {
        expect(v.first, `${name} ${JSON.stringify(c)}`).toBe('');
        expect(v.bad).toBe(0);
        expect(v.holes).toBeGreaterThan(0.1 * v.checked);
      }
    }
  });

  test(`wallNodeMaterial (${backend}) writes the surface's call once, for every mapping: the normal and the colour share it, and triplanar loops over the projections that weigh`, async ({ page }) => {
    await openPage(page);
    for (const mapping of ['uv', 'world', 'triplanar']) {
      const code = await page.evaluate(({ backend, mapping }) => window.tslTest.nodeShader(backend, { seed: 3, mapping }), { backend, mapping });
      // A call has no space before its bracket; the definitions (fn / mat4 wallNodeSurface ( ...) have one.
      expect(code.match(/wallNodeSurface(Tilted)?\(/g)?.length, mapping).toBe(1);
      if (mapping === 'triplanar') expect(code).toMatch(/for \(.*\{[\s\S]*wallNodeSurfaceTilted\(/);
    }
  });

  test(`wallNodeViewMaterial (${backend}): every view of wallShaderMaterial, as it draws them; the bricks of a laid wall the core's, its hole discarded`, async ({ page }) => {
    test.setTimeout(240_000);
    await openPage(page);
    const views = ['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness'];
    const r = await page.evaluate(({ backend, views }) => window.tslTest.viewsNode(backend, views), { backend, views });
    console.log(`${backend} views: ${JSON.stringify(r)}`);
    expect(Object.keys(r.views)).toEqual(views);
    for (const [view, v] of Object.entries(r.views)) {
      expect(v.mean, view).toBeLessThan(0.5);
      expect(v.off, view).toBeLessThan(0.01);
      expect(v.distinct, view).toBeGreaterThan(3);
    }
    expect(r.bricks.first).toBe('');
    expect(r.bricks.checked).toBeGreaterThan(3000);
    expect(r.bricks.holes).toBeGreaterThan(300);
    expect(r.bricks.colours).toBeGreaterThan(0.8 * r.bricks.pieces);
  });

  test(`a tileable wall in TSL (${backend}): wallBrick gives the core's bricks and pieces across its periods, wallNodeMaterial discards the holes that repeat with it`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    for (const c of [{ origin: [-13, 21] }, { origin: [2 ** 22 + 5, -(2 ** 22) - 3] }]) {
      const r = await page.evaluate(({ backend, c }) => window.tslTest.tileableNode(backend, c as never), { backend, c });
      expect(Object.keys(r)).toEqual(['plain', 'laid', 'lit']);
      for (const [name, v] of Object.entries(r)) {
        expect(v.first, `${name} ${JSON.stringify(c)}`).toBe('');
        expect(v.checked).toBeGreaterThan(8000);
        if (name !== 'plain') expect(v.holes).toBeGreaterThan(0.05 * v.checked);
      }
    }
  });

  for (const tileable of [false, true]) test(`bakeWallTextures (${backend})${tileable ? ', a tileable wall\'s period' : ''}: stochastic-wall/three's texels, anisotropy and wrapping; the wrap option wraps as it says on both renderers`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    const r = await page.evaluate(({ backend, tileable }) => window.tslTest.bakeParity(backend, tileable), { backend, tileable });
    console.log(`${backend} bake parity${tileable ? ' (tileable)' : ''}: ${JSON.stringify(r)}`);
    // The same texels, to a level of rounding (GLSL and WGSL of the same look).
    for (const [map, v] of Object.entries(r.maps)) expect(v.worst, map).toBeLessThanOrEqual(2);
    // Anisotropic as /three's (SwiftShader's most, 16), wrapping as asked: three's RepeatWrapping 1000, ClampToEdgeWrapping 1001, MirroredRepeatWrapping 1002.
    const code = { repeat: 1000, clamp: 1001, mirror: 1002 } as const;
    for (const [name, v] of Object.entries(r.textures)) {
      const c = code[name.split(' ')[0] as keyof typeof code];
      expect(v, name).toBe(`16/${c}/${c} 16/${c}/${c}`);
    }
    for (const [name, v] of Object.entries(r.halves)) expect(v, name).toBeLessThanOrEqual(1);
  });

  test(`wallNodeMaterial (${backend}): a wall laid around a hole lets the light through it in the shadow map`, async ({ page }) => {
    test.setTimeout(120_000);
    await openPage(page);
    const r = await page.evaluate((backend) => window.tslTest.holeShadowsNode(backend), backend);
    console.log(`${backend} hole shadows (red at the hole's patch / the wall's shadow / the open): ${Object.entries(r).map(([k, v]) => `${k} ${v.hole}/${v.wall}/${v.open}`).join('; ')}`);
    for (const v of Object.values(r)) expect(v.open - v.wall).toBeGreaterThan(60);
    expect(Math.abs(r.plain!.hole - r.plain!.wall)).toBeLessThan(8);
    expect(r.laid!.hole - r.laid!.wall).toBeGreaterThan(60);
  });

  test(`wallNodeMaterial (${backend}): seed, colours, scale, origin and shading change by uniform, compiling nothing`, async ({ page }) => {
    test.setTimeout(180_000);
    await openPage(page);
    const r = await page.evaluate((b) => window.tslTest.programs(b), backend);
    console.log(`${backend}: ${JSON.stringify(r)}`);
    expect(r.firstDraw).toBeGreaterThan(0);
    expect(r.afterUniforms).toBe(0);
    expect(r.pictureChanged).toBeGreaterThan(5);
    // Every changed uniform took effect: a material made with the new options draws the same.
    expect(r.fromScratch).toBe(0);
    expect(r.newFeatures).toBeGreaterThan(0);
  });
}

test('wallMaterial and wallShaderMaterial under WebGPURenderer say once that stochastic-wall/tsl is the one to use; wallNodeMaterial under WebGLRenderer says the converse', async ({ page }) => {
  await openPage(page);
  const said = await page.evaluate(() => window.tslTest.mismatch());
  expect(said).toHaveLength(2);
  expect(said[0]).toMatch(/wallMaterial is for WebGLRenderer.*Use wallNodeMaterial from stochastic-wall\/tsl/);
  expect(said[1]).toMatch(/wallShaderMaterial is for WebGLRenderer.*Use wallNodeViewMaterial from stochastic-wall\/tsl/);
  // And the converse: a node material on WebGLRenderer says what to use, not three's unnamed TypeError.
  expect(await page.evaluate(() => window.tslTest.nodeOnWebGL())).toBe("TypeError: stochastic-wall/tsl: WallNodeMaterial is for three's WebGPURenderer (both of its backends); on WebGLRenderer draw the wall with wallMaterial from stochastic-wall/three (the same options)");
});

for (const gpu of [true, false]) {
  test(`README's WebGPU example runs ${gpu ? 'on WebGPU' : 'on WebGL2 where WebGPU is missing'} and draws a lit wall`, async ({ page }) => {
    test.setTimeout(120_000);
    // Without WebGPU: navigator.gpu hidden before the page's scripts run.
    if (!gpu) await page.addInitScript(() => Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined }));
    await openPage(page);
    const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
    const code = /```ts webgpu\n([\s\S]*?)```/.exec(readme)![1]!;
    const r = await page.evaluate((c) => window.tslTest.readme(c), code);
    console.log(`README WebGPU example: ${JSON.stringify(r)}`);
    expect(r.backend).toBe(gpu ? 'webgpu' : 'webgl2');
    expect(r.distinct).toBeGreaterThan(1000);
    expect(r.mean).toBeGreaterThan(40);
    expect(r.mean).toBeLessThan(200);
    if (!gpu) expect(r.frames).toBeGreaterThan(0);
  });
}
