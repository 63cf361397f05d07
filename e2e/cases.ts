// The cases the GLSL and the WGSL libraries are both held to, and the checks that run
// them: the core's tiles and bricks, cell by cell and pixel by pixel. A harness page
// (conformance.ts for GLSL, webgpu.ts for WGSL) exposes `tiles` and `bricks` under a
// window name; the spec files call these with that name.
import { expect, type Page } from '@playwright/test';
import { P, Q } from '../src/core/hash.js';

type Result = { total: number; mismatches: number; worstDistance?: number; first: string };
/** What a harness page exposes: tiles and bricks, answered at once (GLSL) or asynchronously (WGSL). */
export interface Harness {
  ready: boolean;
  tiles(c: object): Result | Promise<Result>;
  bricks(c: object): Result | Promise<Result>;
}
export type HarnessName = 'wallTest' | 'wallGpu';

// Origins in cells: 0, negative, +-2^22, and multiples of each hash modulus (blocks are
// 2 cells, so a block multiple of P is a cell multiple of 2P).
const ORIGINS: [number, number][] = [
  [0, 0],
  [-1000, -333],
  [2 ** 22, -(2 ** 22)],
  [-(2 ** 22) - 256, 2 ** 22 - 256],
  [2 * P * 5, 2 * Q * 3 - 128],
  [2 * P * 1000, -2 * Q * 1000 - 99],
  // The domain's ends: |cell| < 2^23.
  [2 ** 23 - 256, -(2 ** 23)],
];
const SEEDS = [0, 12345, 2 ** 20];
const LINES = [1, 2, 3, 4, 5, 10, Infinity];

/** Tile test origins; `specialised`: compiled for one dapping kind (GLSL's #define, WGSL's override WALL_DAPPING_KIND). */
export const TILE_CASES: { origin: [number, number]; specialised: boolean }[] = [
  ...ORIGINS.map((origin) => ({ origin, specialised: false })),
  { origin: [0, 0], specialised: true },
  { origin: [2 ** 22, -(2 ** 22)], specialised: true },
];

/** The tile test's title for one case. */
export function tileTitle(c: { origin: [number, number]; specialised: boolean }): string {
  return `wallTile${c.specialised ? ' (specialised per dapping kind)' : ''} equals the core at origin (${c.origin[0]}, ${c.origin[1]}): colors 3, 4, 7 x maxLine 1, 2, 3, 4, 5, 10, none x 3 seeds`;
}

/** 63 walls of 256 x 256 cells from one origin: every cell's four edges equal the core's. */
export async function expectTiles(page: Page, harness: HarnessName, c: { origin: [number, number]; specialised: boolean }): Promise<void> {
  const results = await page.evaluate(async ({ harness, ox, oy, SEEDS, LINES, specialised }) => {
    const h = (window as unknown as Record<string, Harness>)[harness]!;
    const out: string[] = [];
    let total = 0, bad = 0;
    for (const colors of [3, 4, 7]) for (const maxLine of LINES) for (const seed of SEEDS) {
      const r = await h.tiles({ origin: [ox, oy], size: 256, seed, colors, maxLine: maxLine === null ? Infinity : maxLine, specialised });
      total += r.total;
      bad += r.mismatches;
      if (r.mismatches) out.push(`colors ${colors} maxLine ${maxLine} seed ${seed}: ${r.mismatches} (${r.first})`);
    }
    return { out, total, bad };
  }, { harness, ox: c.origin[0], oy: c.origin[1], SEEDS, LINES: LINES.map((n) => (n === Infinity ? null : n)), specialised: c.specialised });
  expect(results.out).toEqual([]);
  expect(results.bad).toBe(0);
  expect(results.total).toBe(63 * 256 * 256);
}

/** wallBrickAt at pixel centres, power-of-two scales and integer offsets: every pixel must equal brickAt. */
const BRICK_CASES = [
  { origin: [0, 0], offset: [-64, -64], scale: 0.5, seed: 0, colors: 4, maxLine: 2 },
  { origin: [-5000, 77], offset: [0, 0], scale: 0.125, seed: 99, colors: 3, maxLine: Infinity },
  { origin: [2 ** 22, -(2 ** 22)], offset: [-3, 5], scale: 0.0625, seed: 2 ** 20, colors: 7, maxLine: 5 },
  { origin: [2 * P * 1000 - 64, 2 * P * 3], offset: [0, -16], scale: 0.25, seed: 7, colors: 4, maxLine: 1 },
  { origin: [123, -456], offset: [0, 0], scale: 1 / 32, seed: 5, colors: 64, maxLine: 10 },
  // Near both ends of the domain, where brick values once repeated (4093 x 4091 cells apart).
  { origin: [-(2 ** 23) + 8, 2 ** 23 - 200], offset: [0, 0], scale: 0.25, seed: 3, colors: 5, maxLine: 4 },
];

/** Every brick case: identity, random value and rectangle equal brickAt's at every pixel. */
export async function expectBricks(page: Page, harness: HarnessName): Promise<void> {
  for (const c of BRICK_CASES) {
    const r = await page.evaluate(({ harness, c }) => (window as unknown as Record<string, Harness>)[harness]!.bricks({ ...c, size: 192, maxLine: c.maxLine ?? Infinity }), { harness, c: { ...c, maxLine: c.maxLine === Infinity ? null : c.maxLine } });
    expect(r.first, JSON.stringify(c)).toBe('');
    expect(r.mismatches).toBe(0);
  }
}

/** A query at an arbitrary scale: >= 99.9 % of pixels equal, mismatches only on mortar lines (float rounding of the point itself). */
export async function expectArbitraryScale(page: Page, harness: HarnessName): Promise<void> {
  const r = await page.evaluate((harness) => (window as unknown as Record<string, Harness>)[harness]!.bricks({ origin: [31, -17], offset: [0.3183, -0.7071], scale: 0.0137, size: 256, seed: 1, colors: 5, maxLine: 3 }), harness);
  console.log(`arbitrary scale (${harness}): ${r.total - r.mismatches} / ${r.total} pixels equal, worst mismatch ${r.worstDistance!.toExponential(2)} cells from a mortar line`);
  expect((r.total - r.mismatches) / r.total).toBeGreaterThanOrEqual(0.999);
  expect(r.worstDistance).toBeLessThan(1e-5);
}
