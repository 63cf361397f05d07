// three.js as games use it (stochastic-wall/three on WebGLRenderer): clone-safe
// materials, world and triplanar mappings, instances, scale per axis, other base
// materials, a chained onBeforeCompile, live changes, baked maps.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';
import { bundleWith, routePage } from './bundle.js';

type Compare = { mean: number; share: number };
declare global {
  interface Window {
    gamesTest: Record<string, (...args: any[]) => any> & { ready: boolean };
  }
}

const call = <T = any>(page: Page, name: string, ...args: unknown[]): Promise<T> =>
  page.evaluate(([name, args]) => (window.gamesTest[name as string] as (...a: unknown[]) => unknown)(...(args as unknown[])), [name, args] as const) as Promise<T>;

// The same page and checks on the three installed (0.188) and on the oldest release the
// peer range names (0.160, as three-r160), the page bundled against it (e2e/bundle.ts).
const RELEASES = [
  { revision: '188', page: '/pages/games.html', three: null },
  { revision: '160', page: '/compat/r160/games.html', three: 'node_modules/three-r160/build/three.module.js' },
] as const;

for (const release of RELEASES) test.describe(`three.js for games (three r${release.revision})`, () => {
  let errors: string[];
  let bundle: Promise<string> | undefined;
  test.beforeEach(async ({ page }) => {
    if (release.three) await routePage(page, release.page, await (bundle ??= bundleWith('pages/games.ts', release.three)));
    errors = await open(page, release.page, 'window.gamesTest?.ready');
    expect(await page.evaluate(() => window.gamesTest.revision)).toBe(release.revision);
  });
  test.afterEach(() => expect(errors).toEqual([]));

  test('clone() and copy() draw what the original draws, with uniforms of their own; toJSON keeps the options', async ({ page }) => {
    const r = await call(page, 'clones');
    expect(r.clone.mean).toBe(0);
    expect(r.copy.mean).toBe(0);
    expect(r.againstFresh.mean).toBe(0);
    expect(r.againstWhite.mean).toBeGreaterThan(20);
    expect(r.cloneChanged.mean).toBeGreaterThan(5);
    expect(r.originalAfter.mean).toBe(0);
    expect(r.ownUniforms).toBe(true);
    expect(r.instance).toBe(true);
    expect(r.json).toEqual({ type: 'MeshStandardMaterial', seed: 9, origin: [12, -3] });
  });

  test("world mapping: the core's bricks on planes facing each axis, both ways", async ({ page }) => {
    for (const axis of [[0, 0, 1], [1, 0, 0], [0, 1, 0], [0, 0, -1], [-1, 0, 0], [0, -1, 0]]) {
      for (const o of [{ seed: 3, scale: 6 }, { seed: 9, colors: 5, maxLine: 4, scale: [7, 3], origin: [-4000, 2 ** 21], shading: 'mosaic' }]) {
        const r = await call(page, 'worldView', axis, o);
        expect(`${r.bad} ${r.first}`, `${axis} ${JSON.stringify(o)}`).toBe("0 ");
      }
    }
  });

  test('world mapping ignores the UVs, the instances of an InstancedMesh differ (uv: with wallInstanceOrigin), a BatchedMesh draws as its meshes', async ({ page }) => {
    const r = await call(page, 'worldIgnoresUvs');
    expect(r.world.mean).toBe(0);
    expect(r.uv.mean).toBeGreaterThan(5);
    const i = await call(page, 'instances');
    expect(i.uv.mean).toBe(0); // the same UVs, the same origin: identical instances
    expect(i.world.mean).toBeGreaterThan(5);
    expect(i.uvWithOrigins.mean).toBeGreaterThan(5);
    // A BatchedMesh draws what the same meshes draw one by one.
    console.log(`batched against meshes: ${JSON.stringify({ world: i.batchedWorld, triplanar: i.batchedTriplanar })}`);
    expect(i.batchedWorld.share).toBeLessThan(0.002);
    expect(i.batchedTriplanar.share).toBeLessThan(0.002);
  });

  test('triplanar: a box shows three different faces; at sharpness 64 each flat face is the world projection', async ({ page }) => {
    const r = await call(page, 'triplanarBox');
    console.log(`triplanar box: ${JSON.stringify({ pixels: r.pixels, differ: r.differ, sharp: r.sharpAgainstWorld, blended: r.blendedAgainstWorld, turned: r.turnedAgainstWorld })}`);
    for (const n of r.pixels) expect(n).toBeGreaterThan(1000);
    for (const d of r.differ) expect(d).toBeGreaterThan(10);
    expect(r.sharpAgainstWorld.share).toBeLessThan(0.002);
    // At sharpness 4 a flat face still weighs one projection only (the others are 0).
    expect(r.blendedAgainstWorld.share).toBeLessThan(0.002);
    // Turned 20 degrees, a weight under 2% of the sum is dropped: still the world projection.
    expect(r.turnedAgainstWorld.mean).toBe(0);
  });

  test('a 6 x 1.5 plane with scale [24, 6] has square cells: every pixel is the core brick of its square point', async ({ page }) => {
    expect((await call(page, 'squareCells')).first).toBe('');
  });

  test('Lambert, Physical, Phong (an instance, its colour kept) and Toon bases draw the wall', async ({ page }) => {
    const r = await call(page, 'bases');
    console.log(`bases: ${JSON.stringify(r)}`);
    expect(r.errors).toBe(0);
    for (const k of ['standard', 'lambert', 'physical', 'phong', 'toon']) expect(r[k].stone, k).toBeGreaterThan(r[k].mortar * 1.8);
    expect([r.lambert.type, r.physical.type, r.phong.type, r.toon.type]).toEqual(['MeshLambertMaterial', 'MeshPhysicalMaterial', 'MeshPhongMaterial', 'MeshToonMaterial']);
    expect(r.phong.red).toBeGreaterThan(r.phong.green * 1.5);
  });

  test("a user's onBeforeCompile runs after the wall's, and its clone keeps both", async ({ page }) => {
    const r = await call(page, 'chained');
    expect(r.ran).toBeGreaterThan(0);
    expect(r.green).toBe(0);
    expect(r.redRange).toBeGreaterThan(60);
    expect(r.clone.mean).toBe(0);
  });

  test('setWall: seed, colours, origin, scale and look change with no new program; other features recompile; bad values are refused', async ({ page }) => {
    const r = await call(page, 'live');
    expect(r.afterUniforms).toBe(0);
    expect(r.changed.mean).toBe(0);
    expect(r.afterFeatures).toBeGreaterThan(0);
    expect(r.magma.mean).toBe(0);
    expect(r.refused).toBe('RangeError: scale must be a number in (0, 1048576], got -1');
  });

  test('a bake compiles its programs once per renderer: a second of the same kind compiles nothing; a lost context is refused', async ({ page }) => {
    const r = await call(page, 'bakePrograms');
    expect(r.first).not.toBe(r.before);
    expect(r.second).toBe(r.first);
    expect(r.lost).toBe("Error: bakeWallTextures: the renderer's WebGL context is lost, so nothing can be drawn: bake again once the browser restores it (webglcontextrestored)");
    expect(r.lostAsync).toBe("Error: bakeWallTexturesAsync: the renderer's WebGL context is lost, so nothing can be drawn: bake again once the browser restores it (webglcontextrestored)");
  });

  test('bakeWallTexturesAsync draws in slices the texels bakeWallTextures draws at once, the game drawing between them; abort frees what it made', async ({ page }) => {
    const r = await call(page, 'slicedBake');
    console.log(`sliced bake: ${JSON.stringify(r)}`);
    expect(r.texels).toEqual([0, 0, 0]);
    expect(r.mipmaps).toBe(0);
    // 80 x 60 texels, five maps: a first slice of 4096 texels (51 rows), then runs of 64 in a row once sliceMs is passed.
    expect(r.slices).toBeGreaterThan(5 * 10);
    expect(r.increasing).toBe(true);
    expect(r.last).toBe(1);
    expect(r.restored).toBe(true);
    expect(r.aborted).toBe('Error: the player left');
    expect(r.left).toBe(0);
    expect(r.bad).toBe('RangeError: sliceMs must be a number in (0, 1000], got 0');
  });

  test("every tileable wall's edge map is freed on the GPU by the dispose() of what made it: bakes, 100 changes of period, the material", async ({ page }) => {
    const r = await call(page, 'textureCounts');
    console.log(`textures: ${JSON.stringify(r)}`);
    expect(r.afterBakes).toBe(r.start);
    // While drawn: the material's one edge map (and the draw's own targets), never one per change.
    expect(r.during).toBeLessThanOrEqual(r.start + 3);
    expect(r.afterChanges).toBe(r.start);
  });

  test('wallShadowMaterials: a wall laid around a hole lets the light through it in the shadow map (directional and point lights, uv and world), and follows setWall', async ({ page }) => {
    const r = await call<Record<string, { hole: number; wall: number; open: number }>>(page, 'holeShadows');
    console.log(`hole shadows (red at the hole's patch / the wall's shadow / the open): ${Object.entries(r).map(([k, v]) => `${k} ${v.hole}/${v.wall}/${v.open}`).join('; ')}`);
    for (const [name, v] of Object.entries(r)) {
      // The wall casts its shadow in every case; the open ground is lit.
      expect(v.open - v.wall, name).toBeGreaterThan(60);
      // three's own depth material knows no hole; the wall's lets the light through, after a setWall that lays the hole too.
      if (!name.endsWith('three')) expect(v.hole - v.wall, name).toBeGreaterThan(60);
      else expect(Math.abs(v.hole - v.wall), name).toBeLessThan(8);
    }
  });

  test('bakeWallTextures: a tileable period wraps with no seam; the baked maps on a plane match wallMaterial', async ({ page }) => {
    const s = await call(page, 'bakedSeam');
    console.log(`baked seam: ${JSON.stringify(s)}`);
    expect(s.wrap && s.mipmapped && s.targets).toBe(true);
    expect(s.insideStep).toBeGreaterThan(1); // a picture, not a blank read back
    expect(s.rolled.share).toBeLessThan(0.002);
    expect(s.wrapStep).toBeLessThan(s.insideStep * 1.5 + 2);
    // Mipmapped: minified 8 times, each pixel is its block's mean, not one texel of it.
    const mip = await call(page, 'bakedMipmaps');
    console.log(`baked mipmaps: ${JSON.stringify(mip)}`);
    expect(mip.againstMeans).toBeLessThan(mip.againstTexels / 2);
    for (const shading of ['castle', 'magma']) {
      for (const ambientOnly of [false, true]) {
        const r = await call<Compare>(page, 'bakedAgainstMaterial', shading, ambientOnly);
        console.log(`baked maps against wallMaterial, ${shading}, ${ambientOnly ? 'ambient light' : 'directional and ambient light'}: mean ${r.mean.toFixed(2)} / 255, ${(100 * r.share).toFixed(1)}% of pixels over 8 / 255`);
        // Under the ambient light alone they agree to 8-bit rounding; direct light shows
        // the one difference: three's aoMap dims only ambient light, wallMaterial's occlusion
        // all. From r188 three's AmbientLight also reflects (its radiance through the
        // specular BRDF), so the normal and roughness maps' 8 bits weigh in under it too:
        // 0.46 / 255 castle, 1.37 magma, where r160 gives 0.2 (docs/THREE.md).
        const reflects = Number(release.revision) >= 188;
        expect(r.mean).toBeLessThan(ambientOnly ? (reflects ? 2 : 0.5) : 2.5);
        expect(r.share).toBeLessThan(ambientOnly ? (reflects ? 0.05 : 0.005) : 0.25);
      }
    }
  });
});
