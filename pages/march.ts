// Parallax's march (src/materials/fragment.ts, shaders/surface.glsl wallParallax) done
// here in float64 from the core's bricks, for the three.js and Babylon.js harness pages:
// what each pixel of a parallax 'uv' view should show, and the tally of a picture against it.
import { presets, type Brick, type Wall } from 'stochastic-wall';
import { SURFACE_CONSTANTS } from '../src/library/surface-constants.js';

type Vec = readonly [number, number, number];
const dot = (a: Vec, b: Vec) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** The castle's shape height at (x, y) (cells) as wallShapeHeight: mortar 0, a face's bevel rising to 0.85, the corners rounded. */
function shapeHeight(wall: Wall, x: number, y: number): number {
  const look = presets.castle;
  const b = wall.brickAt(x, y);
  const d0 = [(x - b.x0) * look.aspect, y - b.y0] as const, d1 = [(b.x1 - x) * look.aspect, b.y1 - y] as const;
  const v = [Math.min(d0[0], d1[0]), Math.min(d0[1], d1[1])] as const;
  const radius = Math.min(look.cornerRadius, 0.5 * Math.min(d0[0] + d1[0], d0[1] + d1[1]));
  const e = [radius - v[0], radius - v[1]] as const;
  const dist = radius - Math.hypot(Math.max(e[0], 0), Math.max(e[1], 0)) - Math.min(Math.max(e[0], e[1]), 0);
  const edge = dist - (b.kind === 'fill' ? 1024 : 0.5 * look.mortarWidth);
  const t = Math.min(Math.max(edge / look.bevel, 0), 1);
  return edge > 0 ? 0.4 + 0.45 * t * t * (3 - 2 * t) : 0;
}

/**
 * The brick a parallax view shows where the ray towards `toEye` (unit) enters the wall at
 * `at` (cells) on a face of unit normal `normal` (towards the eye), the wall's s and t
 * axes along the unit vectors axisX and axisY with equal gradients (so a cell height is
 * one of their units): the ray's step across the wall per unit depth, its lateral part
 * over its part along the normal (that at least 0.25), `depth` cell heights to the floor
 * in `steps` steps (the face taken as 0.15 above the shape, a stone's top), the step that
 * crosses halved WALL_PARALLAX_HALVINGS times and then interpolated. `close`: the march passed within 0.02 of a surface's depth at a step,
 * where float32 may decide either way.
 */
export function marchedBrick(wall: Wall, at: readonly [number, number], toEye: Vec, normal: Vec, axes: readonly [Vec, Vec], relief: { depth: number; steps: number }): { brick: Brick; close: boolean } {
  const vn = dot(toEye, normal), k = 1 / Math.max(vn, 0.25);
  const away = [0, 1, 2].map((i) => (vn * normal[i]! - toEye[i]!) * k) as unknown as Vec;
  const shift = [(dot(away, axes[0]) * relief.depth) / presets.castle.aspect, dot(away, axes[1]) * relief.depth];
  const gap = (t: number) => 1 - shapeHeight(wall, at[0] + t * shift[0]!, at[1] + t * shift[1]!) - t;
  // At the face the ray is taken to be above a stone's top, as wallParallax takes it.
  let t = 0, above = 0.15, next = 0, ahead = above, close = false;
  for (let i = 1; i <= relief.steps; i++) {
    next = i / relief.steps;
    ahead = gap(next);
    if (Math.abs(ahead) < 0.02) close = true;
    if (ahead <= 0) break;
    t = next;
    above = ahead;
  }
  for (let i = 0; i < SURFACE_CONSTANTS.WALL_PARALLAX_HALVINGS!; i++) {
    const mid = 0.5 * (t + next), g = gap(mid);
    if (Math.abs(g) < 0.02) close = true;
    if (g <= 0) [next, ahead] = [mid, g];
    else [t, above] = [mid, g];
  }
  const hit = t + ((next - t) * above) / Math.max(above - ahead, 1e-6);
  return { brick: wall.brickAt(at[0] + hit * shift[0]!, at[1] + hit * shift[1]!), close };
}

/** What parallaxTally counts. */
export interface ParallaxTally {
  checked: number;
  bad: number;
  first: string;
  near: number;
  drift: number;
  moved: number;
}

/**
 * A parallax 'uv' picture `px` (size x size RGBA, rows from the bottom) against the march:
 * `expected(x, y)` its brick at each pixel centre (null: off the mesh; a pixel `flat` leaves
 * clear, alpha 0, is off it too). A pixel is bad when
 * u or v is off by more than 12 levels (another point), but within 0.05 cells of a line
 * of the found point or where the march was close: those are `near`; off by 5-12 levels
 * is `drift` (float32's rounding, which a steep ray's interpolation magnifies). `moved`:
 * pixels that differ from `flat` (the same view without parallax).
 */
export function parallaxTally(px: Uint8Array, flat: Uint8Array, size: number, expected: (x: number, y: number) => { brick: Brick; close: boolean } | null): ParallaxTally {
  const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  const r: ParallaxTally = { checked: 0, bad: 0, first: '', near: 0, drift: 0, moved: 0 };
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    const e = expected(x, y), k = 4 * (y * size + x);
    // Off the mesh, or a silhouette's pixel the ray hits and the rasteriser does not cover (alpha 0).
    if (!e || flat[k + 3] === 0) continue;
    r.checked++;
    const b = e.brick;
    if (Math.abs(px[k]! - flat[k]!) > 4 || Math.abs(px[k + 1]! - flat[k + 1]!) > 4) r.moved++;
    const off = Math.max(Math.abs(px[k]! - byte(b.u)), Math.abs(px[k + 1]! - byte(b.v)));
    if (off > 12 && (b.distance < 0.05 || e.close)) r.near++;
    else if (off > 12 && !r.bad++) r.first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}, ${b.distance} cells from a side`;
    else if (off > 4) r.drift++;
  }
  return r;
}
