/**
 * The options a wall material takes, checked, for both three.js integrations
 * (stochastic-wall/three on WebGLRenderer, stochastic-wall/tsl on WebGPURenderer): one
 * definition, so that the two take exactly the same options and give the same errors.
 * No three.js import: each integration wraps these plain values in its own uniforms.
 */
import { COORD_LIMIT, wallOptions, type WallOptions } from '../core/wall.js';
import { dappingKind } from '../core/dapping.js';
import { checkInteger, checkOptions, formatValue, isArray, ownElements } from '../core/check.js';
import { glslMaxLine } from './constants.js';
import { packShading, shadingFeatures, shadingOption, type PresetName, type Shading, type ShadingChanges } from '../core/shading.js';

/** Options of the wall materials (wallMaterial, wallShaderMaterial, wallNodeMaterial); every field optional. */
export interface WallMaterialOptions extends WallOptions {
  /** Cell heights per UV unit, finite in (0, 2^20]; default 8 (a cell is shading.aspect heights wide). */
  scale?: number | undefined;
  /** The integer cell at uv (0, 0), |x|, |y| < 2^23; default [0, 0]. */
  origin?: readonly [number, number] | undefined;
  /** The look: a preset's name or Shading fields over presets.castle; default 'castle'. */
  shading?: PresetName | ShadingChanges | undefined;
  /** Filter the look over each pixel's footprint (both screen derivatives, anisotropically); default true; false point-samples it. */
  antialias?: boolean | undefined;
  /** Samples per pixel, an integer in [1, 32] (each filtered over its share of the pixel); default 1. */
  samples?: number | undefined;
  /** Most probes along a footprint seen at an angle, an integer in [1, 16] (1: its bounding box); default 8. */
  anisotropy?: number | undefined;
}

/** The option names of WallMaterialOptions. */
export const MATERIAL_KNOWN = ['seed', 'colors', 'maxLine', 'scale', 'origin', 'shading', 'antialias', 'samples', 'anisotropy'] as const;

/** A material's settings: what uniforms carry (params, origin, scale, shading) and what its shader is compiled for (defines). */
export interface MaterialSettings {
  /** seed, colors, maxLine as WallParams holds them (0: no limit). */
  params: [number, number, number];
  origin: [number, number];
  scale: number;
  /** packShading of the look. */
  shading: Float32Array;
  /** WALL_DAPPING_KIND, WALL_FEATURES, WALL_ANTIALIAS (0 or 1), WALL_SAMPLES, WALL_ANISOTROPY. */
  defines: Record<string, number>;
}

function checkRange(name: string, value: unknown, lo: number, hi: number, fallback: number): number {
  const v = value === undefined ? fallback : value;
  if (typeof v !== 'number' || !(v > lo) || !(v <= hi)) throw new RangeError(`${name} must be a number in (${lo}, ${hi}], got ${formatValue(v)}`);
  return v;
}

/** Where the wall lies on the mesh: scale, origin and look, checked (RangeError naming the field). */
export function placement(o: Partial<WallMaterialOptions>): { scale: number; ox: number; oy: number; look: Shading } {
  const origin = o.origin === undefined ? [0, 0] : ownElements('origin', o.origin);
  if (!origin || origin.length !== 2) throw new RangeError(`origin must be [x, y], two integers, got ${formatValue(o.origin)}`);
  const ox = checkInteger('origin[0]', origin[0], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  const oy = checkInteger('origin[1]', origin[1], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  return { scale: checkRange('scale', o.scale, 0, 2 ** 20, 8), ox, oy, look: shadingOption(o.shading) };
}

/** The checked settings of `options` for the material `what`; RangeError naming the field on bad input. */
export function materialSettings(what: string, options: WallMaterialOptions | undefined): MaterialSettings {
  const o = checkOptions(what, options, MATERIAL_KNOWN);
  if (o.antialias !== undefined && typeof o.antialias !== 'boolean') throw new RangeError(`antialias must be true or false, got ${formatValue(o.antialias)}`);
  const samples = checkInteger('samples', o.samples ?? 1, 1, 32);
  const anisotropy = checkInteger('anisotropy', o.anisotropy ?? 8, 1, 16);
  const w = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const { scale, ox, oy, look } = placement(o);
  return {
    params: [w.seed, w.colors, glslMaxLine(w.maxLine)],
    origin: [ox, oy],
    scale,
    shading: packShading(look),
    defines: { WALL_DAPPING_KIND: dappingKind(w.maxLine), WALL_FEATURES: shadingFeatures(look), WALL_ANTIALIAS: o.antialias === false ? 0 : 1, WALL_SAMPLES: samples, WALL_ANISOTROPY: anisotropy },
  };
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
