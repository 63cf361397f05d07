/**
 * The options a wall material takes, checked, for both three.js integrations
 * (stochastic-wall/three on WebGLRenderer, stochastic-wall/tsl on WebGPURenderer): one
 * definition, so that the two take exactly the same options and give the same errors.
 * No three.js import: each integration wraps these plain values in its own uniforms.
 */
import { COORD_LIMIT, wallOptions, type Wall, type WallOptions } from '../core/wall.js';
import { openingsOption, type Laid } from '../library/openings.js';
import { checkBoolean, checkInteger, checkNumber, checkOptions, formatValue, isArray, ownElements } from '../core/check.js';
import { compiledDefines, compiledFor, wallParams } from '../library/settings.js';
import type { Period, TileableOf } from '../tileable/period.js';
import { parallaxOption, type ParallaxOptions } from './parallax.js';

export type { TileableOf };
import { packShading, shadingOption, type PresetName, type Shading, type ShadingChanges } from '../core/shading.js';

/** Options of the wall materials (wallMaterial, wallShaderMaterial, wallNodeMaterial); every field optional. */
export interface WallMaterialOptions extends WallOptions {
  /**
   * How the mesh carries the wall: 'uv' (its texture coordinates; default), 'world' (its
   * world position, projected along the axis nearest its normal: meshes side by side
   * meet with no seam, instances differ), 'triplanar' (the three projections blended
   * by the normal), 'box' (as 'world', in the mesh's own frame, its scale kept: each
   * face of a rotated or moving box keeps its bricks, one projection a face) or
   * 'cylinder' (round the mesh's y axis: a tileable wall's period, `tileable`, once round,
   * so the bricks keep their size and meet with no seam; `scale` sets the courses).
   */
  mapping?: WallMapping | undefined;
  /** Cell heights per unit (UV units for 'uv', world units otherwise), finite in (0, 2^20], or [along u, along v]; default 8 (a cell is shading.aspect heights wide). */
  scale?: number | readonly [number, number] | undefined;
  /** The integer cell at the mapping's (0, 0), |x|, |y| < 2^23; default [0, 0]. */
  origin?: readonly [number, number] | undefined;
  /** How sharply 'triplanar' turns from one projection to the next: the normal's components to this power, a number in [1, 64]; default 4. */
  sharpness?: number | undefined;
  /** Draw this tileable wall (createTileableWall's, or a { width, height } period built here) with the seed, colors and maxLine in force; default null: the procedural wall. */
  tileable?: { width: number; height: number } | Period | null | undefined;
  /** The look: a preset's name or Shading fields over presets.castle; default 'castle'. */
  shading?: PresetName | ShadingChanges | undefined;
  /** Filter the look over each pixel's footprint (both screen derivatives, anisotropically); default true; false point-samples it. */
  antialias?: boolean | undefined;
  /** Samples per pixel, an integer in [1, 32] (each filtered over its share of the pixel); default 1. */
  samples?: number | undefined;
  /** Most probes along a footprint seen at an angle, an integer in [1, 16] (1: its bounding box); default 8. */
  anisotropy?: number | undefined;
  /** Draw this wall laid around openings (createWall's with `openings`, of the seed, colors and maxLine in force: its holes discarded, its pieces drawn as the core cuts them; default null. With `tileable`, createTileableWall's wall of that period, laid around openings that repeat with it. */
  openings?: Wall | null | undefined;
  /** Relief in depth: each pixel shows the wall where its view ray meets the bricks' shape (parallax occlusion; docs/SHADING.md), { depth, steps } (ParallaxOptions); default null: the relief is the normal's alone. */
  parallax?: ParallaxOptions | null | undefined;
}

/** How a material lays the wall on a mesh (WallMaterialOptions.mapping). */
export type WallMapping = 'uv' | 'world' | 'triplanar' | 'box' | 'cylinder';
/** The mappings, in the order of their WALL_MAPPING values. */
export const MAPPINGS: readonly WallMapping[] = ['uv', 'world', 'triplanar', 'box', 'cylinder'];
/** WALL_MAPPING of 'cylinder'. */
export const CYLINDER = 4;

/** The option names of WallMaterialOptions. */
export const MATERIAL_KNOWN = ['seed', 'colors', 'maxLine', 'mapping', 'scale', 'origin', 'sharpness', 'shading', 'antialias', 'samples', 'anisotropy', 'tileable', 'openings', 'parallax'] as const;

/** A material's settings: what uniforms carry (params, origin, scale, shading) and what its shader is compiled for (defines). */
export interface MaterialSettings {
  /** seed, colors, maxLine as WallParams holds them (0: no limit). */
  params: [number, number, number];
  origin: [number, number];
  /** Cell heights per unit along u and v. */
  scale: [number, number];
  /** WALL_MAPPING: the index of the mapping in MAPPINGS. */
  mapping: number;
  sharpness: number;
  /** packShading of the look. */
  shading: Float32Array;
  /** The tileable wall drawn, or null. */
  period: Period | null;
  /** The wall laid around openings drawn and its table, or null. */
  openings: Laid | null;
  /** The mortar's depth below the faces (cell heights) for parallax, 0 when it is off. */
  parallax: number;
  /** WALL_DAPPING_KIND, WALL_FEATURES, WALL_ANTIALIAS (0 or 1), WALL_SAMPLES, WALL_ANISOTROPY, and WALL_PARALLAX (the march's steps) when parallax is on. */
  defines: Record<string, number>;
}

/** A scale: a number in (0, 2^20]. */
const checkScale = (name: string, value: unknown, fallback: number) => checkNumber(name, value, fallback, (v) => v > 0 && v <= 2 ** 20, `(0, ${2 ** 20}]`);

/** The scale option as cell heights per unit along u and v. */
function scaleOption(scale: unknown): [number, number] {
  if (typeof scale !== 'object' || scale === null) {
    const s = checkScale('scale', scale, 8);
    return [s, s];
  }
  const xy = ownElements('scale', scale);
  if (!xy || xy.length !== 2) throw new RangeError(`scale must be a number or [x, y], two numbers, got ${formatValue(scale)}`);
  return [checkScale('scale[0]', xy[0], NaN), checkScale('scale[1]', xy[1], NaN)];
}

/** The mapping option's index in MAPPINGS. */
function mappingOption(mapping: unknown): number {
  // Left out (undefined) is the default; null is refused, as for every option.
  const k = MAPPINGS.indexOf((mapping === undefined ? 'uv' : mapping) as WallMapping);
  if (k < 0) throw new RangeError(`mapping must be one of ${MAPPINGS.join(', ')}, got ${formatValue(mapping)}`);
  return k;
}

/** Where the wall lies on the mesh: mapping, scale, origin and look, checked (RangeError naming the field). */
export function placement(o: Partial<WallMaterialOptions>): { mapping: number; scale: [number, number]; ox: number; oy: number; look: Shading } {
  const origin = o.origin === undefined ? [0, 0] : ownElements('origin', o.origin);
  if (!origin || origin.length !== 2) throw new RangeError(`origin must be [x, y], two integers, got ${formatValue(o.origin)}`);
  const ox = checkInteger('origin[0]', origin[0], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  const oy = checkInteger('origin[1]', origin[1], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  return { mapping: mappingOption(o.mapping), scale: scaleOption(o.scale), ox, oy, look: shadingOption(o.shading) };
}

/**
 * Projection k (0: along x, 1: y, 2: z) of world point (x, y, z) as the shaders'
 * wallProject takes it (src/three/chunks.ts): its sign from the normal along k
 * (`negative`: the face looks down the axis), so that every face reads the wall
 * unmirrored from outside. Returns (u, v) in world units.
 */
export function projectWorld(k: 0 | 1 | 2, negative: boolean, x: number, y: number, z: number): [number, number] {
  return k === 0 ? [negative ? z : -z, y] : k === 1 ? [x, negative ? z : -z] : [negative ? -x : x, y];
}

/** The world point of projection k at (u, v) and coordinate `at` along axis k: projectWorld's inverse. */
export function unprojectWorld(k: 0 | 1 | 2, negative: boolean, u: number, v: number, at: number): [number, number, number] {
  return k === 0 ? [at, v, negative ? u : -u] : k === 1 ? [u, at, negative ? v : -v] : [negative ? -u : u, v, at];
}

/** The wall point (cells) at a point (u, v) of the mapping (UV or world units), as the materials place it. */
export function mappedPoint(u: number, v: number, p: { scale: [number, number]; ox: number; oy: number; look: Shading }): [number, number] {
  return [p.ox + (u * p.scale[0]) / p.look.aspect, p.oy + v * p.scale[1]];
}


/** The checked settings of `options` for the material `what`, its tileable option read by `tileable`; RangeError naming the field on bad input. */
export function materialSettings(what: string, options: WallMaterialOptions | undefined, tileable: TileableOf): MaterialSettings {
  const o = checkOptions(what, options, MATERIAL_KNOWN);
  const antialias = checkBoolean('antialias', o.antialias, true);
  const samples = checkInteger('samples', o.samples === undefined ? 1 : o.samples, 1, 32);
  const anisotropy = checkInteger('anisotropy', o.anisotropy === undefined ? 8 : o.anisotropy, 1, 16);
  const w = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const { mapping, scale, ox, oy, look } = placement(o);
  const sharpness = checkNumber('sharpness', o.sharpness, 4, (v) => v >= 1 && v <= 64, '[1, 64]');
  const period = tileable(o.tileable, w, what);
  const relief = parallaxOption(o.parallax);
  if (mapping === CYLINDER && !period) throw new RangeError(`${what}: mapping 'cylinder' lays a tileable wall's period once round: give tileable, { width: cells round, height: cells up } (even numbers), or a createTileableWall wall`);
  return {
    params: wallParams(w),
    origin: [ox, oy],
    scale,
    mapping,
    sharpness,
    shading: packShading(look),
    period,
    openings: openingsOption(o.openings, null, w, period, what),
    parallax: relief ? relief.depth : 0,
    defines: { ...compiledDefines(compiledFor({ maxLine: w.maxLine, shading: look, antialias, samples })), WALL_ANISOTROPY: anisotropy, ...(relief ? { WALL_PARALLAX: relief.steps } : {}) },
  };
}

/** The options `changes` (setWall's, checked for unknown names) over `current`; a field set to undefined goes back to its default. */
export function mergedOptions(current: WallMaterialOptions, changes: WallMaterialOptions | undefined): WallMaterialOptions {
  const next: Record<string, unknown> = { ...current, ...checkOptions('setWall', changes, MATERIAL_KNOWN) };
  for (const k of Object.keys(next)) if (next[k] === undefined) delete next[k];
  return next as WallMaterialOptions;
}

/** A copy of the `material` option (three's own parameters, checked by three): undefined or an object whose own fields can be read. */
export function materialParameters<T extends object>(params: unknown, kind: string): T {
  if (params === undefined) return {} as T;
  if (typeof params !== 'object' || params === null || isArray(params)) throw new TypeError(`material must be an object of ${kind} parameters, got ${formatValue(params)}`);
  try {
    return { ...params } as T;
  } catch (e) {
    throw new TypeError(`material could not be read: ${(e as Error).message}`);
  }
}

/** The options as JSON can keep them (three's toJSON writes them to userData.stochasticWall, Babylon's plugin to its serialization), own fields only: a tileable wall as its period, a laid wall as its openings. */
export function plainOptions(o: WallMaterialOptions): Record<string, unknown> {
  const t = Object.hasOwn(o, 'tileable') ? o.tileable : undefined;
  const laid = Object.hasOwn(o, 'openings') ? o.openings : undefined;
  return { ...o, ...(t ? { tileable: { width: t.width, height: t.height } } : {}), ...(laid ? { openings: laid.openings } : {}) };
}
