// Relief in depth for the wall materials (docs/SHADING.md, "Relief in depth"): the
// `parallax` option, checked once for three.js, TSL and Babylon.js.
import { checkInteger, checkNumber, checkOptions, formatValue, isArray } from '../core/check.js';

/** What `parallax` sets: the mortar's depth below the stones' faces and the march's steps. */
export interface ParallaxOptions {
  /** How deep the mortar's floor lies below the mesh's surface, in cell heights: a number in (0, 1]; default 0.1 (the depth the normals show at relief 1). */
  depth?: number | undefined;
  /** Steps of the march from the surface to the floor, an integer in [1, 64]; default 8. */
  steps?: number | undefined;
}

/**
 * The least cosine the march takes between the view ray and the normal: beyond it (at
 * more than about 75.5 degrees from the normal) the ray's step across the wall stays
 * that of 75.5 degrees, about 3.9 times the depth, rather than growing without bound
 * towards the silhouette, where the steps would stand apart as slices.
 */
export const PARALLAX_MIN_COS = 0.25;

/** The `parallax` option as { depth, steps }, or null when off (undefined, null or false); RangeError naming the field on bad input. */
export function parallaxOption(value: unknown): { depth: number; steps: number } | null {
  if (value === undefined || value === null || value === false) return null;
  if (typeof value !== 'object' || isArray(value)) throw new RangeError(`parallax must be { depth, steps } or null, got ${formatValue(value)}`);
  const o = checkOptions('parallax', value as ParallaxOptions, ['depth', 'steps']);
  return {
    depth: checkNumber('parallax.depth', o.depth, 0.1, (v) => v > 0 && v <= 1, '(0, 1]'),
    steps: checkInteger('parallax.steps', o.steps === undefined ? 8 : o.steps, 1, 64),
  };
}
