// examples/r3f (react-three-fiber, JSX) against the same scene written with
// stochastic-wall/three (pages/r3f-three.ts): the same pixels, the same brick outlined for
// the same pointer; a prop change goes through setWall (the same material, no new
// program unless the defines change); unmounting the wall disposes its material.
import { test, expect, type Page } from '@playwright/test';
import { open } from './open.js';
import { routeReadmeBlock } from './bundle.js';
import { canvasCoverage, distinctColours, pngPixels } from './pixels.js';

const W = 320, H = 200;
/** Where the pointer goes: on the wall, left of the middle. */
const POINTER = [130, 80] as const;

declare global {
  interface Window {
    example: {
      ready: boolean;
      picture(w: number, h: number): Promise<string>;
      hovered?: { i: number; j: number } | null;
      hover?(x: number, y: number): { i: number; j: number } | null;
      setLook?(look: object): void;
      look?: Record<string, unknown>;
      setShown?(shown: boolean): void;
      renderer: { info: { programs: unknown[] | null } };
      scene: { traverse(f: (o: { material?: { isWallMaterial?: boolean; wallOptions: Record<string, unknown>; uuid: string; addEventListener(t: string, f: () => void): void } }) => void): void };
    };
  }
}

/** The picture of a page, its RGBA rows from the top. */
async function pictureOf(page: Page): Promise<Uint8Array> {
  return (await pngPixels(page, await page.evaluate(([w, h]) => window.example.picture(w, h), [W, H] as const))).data;
}

/** How two pictures differ: the largest channel difference and the pixels over 2 levels. */
function difference(a: Uint8Array, b: Uint8Array): { max: number; over2: number } {
  let max = 0, over2 = 0;
  for (let k = 0; k < a.length; k += 4) {
    const d = Math.max(Math.abs(a[k]! - b[k]!), Math.abs(a[k + 1]! - b[k + 1]!), Math.abs(a[k + 2]! - b[k + 2]!));
    max = Math.max(max, d);
    if (d > 2) over2++;
  }
  return { max, over2 };
}

/** Pixels of the outline's colour (#ffd23f). */
function outlinePixels(px: Uint8Array): number {
  let n = 0;
  for (let k = 0; k < px.length; k += 4) if (Math.abs(px[k]! - 0xff) < 4 && Math.abs(px[k + 1]! - 0xd2) < 4 && Math.abs(px[k + 2]! - 0x3f) < 4) n++;
  return n;
}

for (const webgpu of [false, true]) {
  const backend = webgpu ? 'WebGPURenderer, <wallNodeMaterial>' : 'WebGLRenderer, <wallMaterial>';
  test(`examples/r3f (${backend}) draws the pixels of the same scene written with ${webgpu ? '/tsl' : '/three'}, the same brick outlined under the same pointer`, async ({ browser }) => {
    test.setTimeout(180_000);
    const context = await browser.newContext({ viewport: { width: W, height: H } });
    const jsx = await context.newPage();
    const errors = await open(jsx, `/examples/r3f/${webgpu ? '?webgpu&still' : ''}`, 'window.example?.ready', { timeout: 120_000 });
    // A first frame before the pointer comes (its matrices: on WebGPU the page draws only when asked).
    await pictureOf(jsx);
    await jsx.mouse.move(...POINTER);
    await jsx.waitForFunction(() => !!window.example.hovered, undefined, { timeout: 30_000 });
    const hovered = await jsx.evaluate(() => window.example.hovered);
    const a = await pictureOf(jsx);
    const three = await context.newPage();
    errors.push(...(await open(three, `/pages/r3f-three.html${webgpu ? '?webgpu' : ''}`, 'window.example?.ready', { timeout: 120_000 })));
    expect(await three.evaluate(([x, y]) => window.example.hover!(x, y), POINTER)).toEqual(hovered);
    const b = await pictureOf(three);
    const d = difference(a, b);
    console.log(`r3f ${webgpu ? 'webgpu' : 'webgl'}: brick ${JSON.stringify(hovered)}, outline ${outlinePixels(a)} / ${outlinePixels(b)} px, largest difference ${d.max}, ${d.over2} pixels over 2`);
    expect(outlinePixels(a)).toBeGreaterThan(20);
    expect(outlinePixels(b)).toBe(outlinePixels(a));
    expect(d.max).toBeLessThanOrEqual(1);
    expect(errors).toEqual([]);
    await context.close();
  });
}

test('examples/r3f: a prop change goes through setWall (the same material, no new program), a change of defines draws with a program of its own; unmounting the wall disposes its material', async ({ page }) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: W, height: H });
  // ?still: nothing is drawn but the pictures the test asks for, so the program a material was
  // last drawn with is the picture's (the canvas, with its own output colour space, draws with
  // another, and a demand frame may come after a picture or not).
  const errors = await open(page, '/examples/r3f/?still', 'window.example?.ready', { timeout: 120_000 });
  // The wall's material (seed 7 at first; the ground's is 3) and the program it was last drawn with.
  const wallMaterial = () =>
    page.evaluate(() => {
      let found: { uuid: string; seed: unknown; maxLine: unknown; program: number } | null = null;
      const ex = window.example as unknown as { scene: { traverse(f: (o: { material?: never }) => void): void }; renderer: { properties: { get(m: object): { currentProgram?: { id: number } } } } };
      ex.scene.traverse((o) => {
        const m = o.material as { isWallMaterial?: boolean; wallOptions: Record<string, unknown>; uuid: string } | undefined;
        if (m?.isWallMaterial && m.wallOptions.seed !== 3) found = { uuid: m.uuid, seed: m.wallOptions.seed, maxLine: m.wallOptions.maxLine, program: ex.renderer.properties.get(m).currentProgram?.id ?? -1 };
      });
      return found!;
    });
  const programs = () => page.evaluate(() => window.example.renderer.info.programs!.length);
  const before = await pictureOf(page);
  const first = await wallMaterial();
  const compiled = await programs();
  expect(first).toMatchObject({ seed: 7, maxLine: 3 });
  await page.evaluate(() => window.example.setLook!({ ...window.example.look, seed: 9 }));
  await expect.poll(async () => (await wallMaterial()).seed).toBe(9);
  const reseeded = await pictureOf(page);
  expect(difference(before, reseeded).over2, 'pixels the new seed changed').toBeGreaterThan(1000);
  expect(await wallMaterial(), 'the material after a new seed: the same one, drawn with the same program').toEqual({ ...first, seed: 9 });
  expect(await programs(), 'programs after a new seed').toBe(compiled);
  await page.evaluate(() => window.example.setLook!({ ...window.example.look, maxLine: 2 }));
  await expect.poll(async () => (await wallMaterial()).maxLine).toBe(2);
  await pictureOf(page);
  const relaid = await wallMaterial();
  // maxLine 3 to 2 changes the dapping kind, a define (diagonal to pairs): a program of its own.
  expect(relaid.uuid).toBe(first.uuid);
  expect(relaid.program, 'the program after maxLine 3 to 2').not.toBe(first.program);
  expect(await programs()).toBeGreaterThan(compiled);
  await page.evaluate(() => {
    const w = window as unknown as { disposed: string[] };
    w.disposed = [];
    window.example.scene.traverse(({ material: m }) => m?.isWallMaterial && m.addEventListener('dispose', () => w.disposed.push(String(m.wallOptions.seed))));
    window.example.setShown!(false);
  });
  // react-three-fiber disposes what it unmounts when the page is idle: the wall's material, not the ground's.
  await expect.poll(() => page.evaluate(() => (window as unknown as { disposed: string[] }).disposed), { timeout: 20_000 }).toEqual(['9']);
  expect(errors).toEqual([]);
});

test("README's react-three-fiber example, pasted as the main.tsx of a new app, draws a lit wall", async ({ page }) => {
  test.setTimeout(120_000);
  // The block as it is, bundled as a bundler would bundle an app's main.tsx, on a blank page.
  await routeReadmeBlock(page, '/readme-r3f/index.html', 'r3f', 'tsx');
  const errors = await open(page, '/readme-r3f/index.html', () => (document.querySelector('canvas')?.height ?? 0) > 100);
  // The wall's material is a wall material, drawn: the canvas (a screenshot: it keeps no
  // drawing buffer) in many colours; the page's white shows through where nothing is drawn.
  const { distinct, share, mean } = await canvasCoverage(page, (r, g, b) => (r + g + b) / 3 < 250);
  console.log(`README r3f example: ${distinct} colours, the wall on ${(100 * share).toFixed(0)} % of the canvas, mean ${mean.toFixed(1)} there`);
  expect(distinct).toBeGreaterThan(1000);
  expect(share).toBeGreaterThan(0.5);
  // Lit: neither black nor blown out.
  expect(mean).toBeGreaterThan(40);
  expect(mean).toBeLessThan(200);
  expect(errors).toEqual([]);
});
