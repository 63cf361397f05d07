/**
 * From a wall's options to what a program of the library is compiled for (its #defines,
 * the WGSL's overrides) and what its WallParams uniform holds: one reading that the
 * renderer, the three.js and TSL materials and the ShaderToy snippet share, so that the
 * same options compile the same shader everywhere.
 */
import { dappingKind } from '../core/dapping.js';
import { shadingFeatures, type Shading } from '../core/shading.js';
import { glslMaxLine } from './constants.js';

/** What shapes the code of a program: fixed when it is compiled, a uniform cannot change it. */
export interface Compiled {
  /** WALL_DAPPING_KIND: the index of the maxLine's dapping kind in DAPPING_KINDS. */
  dappingKind: number;
  /** WALL_FEATURES: the bits of SHADING_FEATURES the look uses. */
  features: number;
  /** WALL_ANTIALIAS: the look filtered over the pixel (default true). */
  antialias?: boolean | undefined;
  /** WALL_SAMPLES: samples per pixel, 1 to 32. */
  samples: number;
}

/** What `o` (checked options) compiles: its dapping kind, its look's features, filtering and samples. */
export function compiledFor(o: { maxLine: number; shading: Shading; antialias: boolean; samples: number }): Compiled {
  return { dappingKind: dappingKind(o.maxLine), features: shadingFeatures(o.shading), antialias: o.antialias, samples: o.samples };
}

/** The #defines (or WGSL overrides) of `c`: WALL_DAPPING_KIND, WALL_FEATURES, WALL_ANTIALIAS (0 or 1), WALL_SAMPLES. */
export function compiledDefines(c: Compiled): Record<string, number> {
  return { WALL_DAPPING_KIND: c.dappingKind, WALL_FEATURES: c.features, WALL_ANTIALIAS: c.antialias === false ? 0 : 1, WALL_SAMPLES: c.samples };
}

/** seed, colors and maxLine as the WallParams uniform holds them (maxLine 0: no limit). */
export function wallParams(w: { seed: number; colors: number; maxLine: number }): [number, number, number] {
  return [w.seed, w.colors, glslMaxLine(w.maxLine)];
}
