/**
 * The shading parameters of the look of §3.2 (docs/SHADING.md): one flat, typed list of
 * fields with their ranges and groups, the presets, and the check that turns any input
 * into a valid, frozen Shading. The GLSL struct WallShading, its uniform layout and the
 * presets' GLSL constructors are generated from SHADING_FIELDS and PRESETS
 * (src/library/constants.ts), so the two languages cannot drift apart.
 */
import { checkOptions, checkUnitArray, deepFreeze, formatValue, isArray, ownElements, readField } from './check.js';

/** A linear RGB colour, each channel in [0, 1]. */
export type Rgb = readonly [number, number, number];

/** One colour of a palette and its weight, in (0, 1000]: a brick takes it with probability weight / total. */
export interface PaletteEntry {
  readonly color: Rgb;
  readonly weight: number;
}

/** Every parameter of the surface; distances are in cell heights (a cell is aspect x 1). */
export interface Shading {
  /** Cell width over height, in [0.25, 4]. */
  readonly aspect: number;
  /** 1 to 4 colours a brick draws its tone from, by weight. */
  readonly palette: readonly PaletteEntry[];
  /** Per-brick brightness variation, in [0, 1]. */
  readonly jitter: number;
  /** Tone falling off from a brick's centre to its sides (the gradations of Fig. 19), in [0, 1]. */
  readonly gradient: number;
  /** Gap between two stones, in [0, 0.5] cell heights. */
  readonly mortarWidth: number;
  /** How much the gap's width varies along an edge (noise), in [0, 1]. */
  readonly mortarNoise: number;
  /** Mortar colour. */
  readonly mortarColor: Rgb;
  /** Light the mortar emits (magma), in [0, 8]. */
  readonly mortarGlow: number;
  /** Corner radius of the polar parameterisation of Fig. 10, in [0, 0.5] cell heights. */
  readonly cornerRadius: number;
  /** Width of the sloped rim of a stone, in [0.005, 0.5] cell heights. */
  readonly bevel: number;
  /** Chips bitten out of the edges, in [0, 1]. */
  readonly chips: number;
  /** Painted highlight along the edges, in [0, 1]. */
  readonly highlight: number;
  /** Scratches running in from the edges, in [0, 1]. */
  readonly scratches: number;
  /** Strength of the texture-bombed stamps (the rock material), in [0, 1]. */
  readonly stamps: number;
  /** Stamp size, in [0.05, 1] cell heights. */
  readonly stampSize: number;
  /** Fine grain of the material, in [0, 1]. */
  readonly grain: number;
  /** How far each stone sits up or down and leans its own way, in [0, 1]. */
  readonly tilt: number;
  /** Height of the relief as the normal sees it, in [0, 4]. */
  readonly relief: number;
  /** Roughness of the stone (the mortar's is 0.95), in [0, 1]. */
  readonly roughness: number;
  /** Light the stones emit in their own tone (stained glass), in [0, 4]. */
  readonly glass: number;
  /** Direction the light comes from in the wall's plane, in degrees [-180, 180] (0: from +x, 90: from +y). */
  readonly lightAzimuth: number;
  /** Light's height above the wall's plane, in degrees [0, 90]. */
  readonly lightElevation: number;
}

/** Some fields of a Shading; a field left out or undefined keeps its value. */
export type ShadingChanges = { readonly [K in keyof Shading]?: Shading[K] | undefined };

/** Names of Shading's fields. */
export type ShadingField = keyof Shading;

/** A group of fields, as the playground and docs/SHADING.md show them. */
export type ShadingGroup = 'cell' | 'colour' | 'mortar' | 'corner' | 'edges' | 'material' | 'relief';

/** One field: its GLSL size in floats (1 number, 3 colour, 16 palette), range and group. */
export interface ShadingFieldSpec {
  readonly name: ShadingField;
  readonly floats: 1 | 3 | 16;
  readonly min: number;
  readonly max: number;
  readonly group: ShadingGroup;
}

const f = (name: ShadingField, min: number, max: number, group: ShadingGroup, floats: 1 | 3 | 16 = 1): ShadingFieldSpec => ({ name, floats, min, max, group });

/** Every field in uniform order: the one definition of the GLSL struct and its layout (frozen, as every exported table). */
export const SHADING_FIELDS: readonly ShadingFieldSpec[] = /* @__PURE__ */ deepFreeze([
  f('palette', 0, 1, 'colour', 16),
  f('mortarColor', 0, 1, 'mortar', 3),
  f('aspect', 0.25, 4, 'cell'),
  f('jitter', 0, 1, 'colour'),
  f('gradient', 0, 1, 'colour'),
  f('mortarWidth', 0, 0.5, 'mortar'),
  f('mortarNoise', 0, 1, 'mortar'),
  f('mortarGlow', 0, 8, 'mortar'),
  f('cornerRadius', 0, 0.5, 'corner'),
  f('bevel', 0.005, 0.5, 'edges'),
  f('chips', 0, 1, 'edges'),
  f('highlight', 0, 1, 'edges'),
  f('scratches', 0, 1, 'edges'),
  f('stamps', 0, 1, 'material'),
  f('stampSize', 0.05, 1, 'material'),
  f('grain', 0, 1, 'material'),
  f('tilt', 0, 1, 'relief'),
  f('relief', 0, 4, 'relief'),
  f('roughness', 0, 1, 'relief'),
  f('glass', 0, 4, 'relief'),
  f('lightAzimuth', -180, 180, 'relief'),
  f('lightElevation', 0, 90, 'relief'),
]);

/** Most palette entries, and the largest weight. */
export const PALETTE_MAX = 4;
export const WEIGHT_MAX = 1000;

/**
 * Features the renderer compiles out when their field is 0 (a preset pays only for what
 * it shows); the GLSL ids WALL_FEATURE_* are generated from this list.
 */
export const SHADING_FEATURES = /* @__PURE__ */ deepFreeze(['mortarNoise', 'cornerRadius', 'chips', 'highlight', 'scratches', 'stamps', 'grain', 'gradient', 'mortarGlow', 'glass', 'tilt'] as const);

/** The bit mask of SHADING_FEATURES whose field is not 0 in `s`. */
export function shadingFeatures(s: Shading): number {
  return SHADING_FEATURES.reduce((mask, name, bit) => (s[name] !== 0 ? mask | (1 << bit) : mask), 0);
}

const rgb = (hex: number): Rgb => [((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255];
const palette = (...entries: [number, number][]): PaletteEntry[] => entries.map(([hex, weight]) => ({ color: rgb(hex), weight }));

const CASTLE: Shading = {
  aspect: 1,
  palette: palette([0x9c8a70, 3], [0x7f7466, 2], [0xb09a78, 2], [0x6f7a80, 1]),
  jitter: 0.35,
  gradient: 0.15,
  mortarWidth: 0.07,
  mortarNoise: 0.6,
  mortarColor: rgb(0x2e2822),
  mortarGlow: 0,
  cornerRadius: 0.12,
  bevel: 0.12,
  chips: 0.5,
  highlight: 0.55,
  scratches: 0.45,
  stamps: 0.6,
  stampSize: 0.35,
  grain: 0.35,
  tilt: 0.6,
  relief: 1.2,
  roughness: 0.8,
  glass: 0,
  lightAzimuth: 135,
  lightElevation: 45,
};

/**
 * Named looks, each a complete Shading: copy one and edit it. `castle` (the default) is
 * the painted wall of Fig. 1; `magma`, `mosaic` and `stainedGlass` are those of Fig. 19.
 */
export const presets = /* @__PURE__ */ deepFreeze({
  castle: CASTLE,
  ashlar: {
    ...CASTLE,
    aspect: 2,
    palette: palette([0xc8b99a, 4], [0xbcae92, 3], [0xd2c5a8, 2]),
    jitter: 0.15, gradient: 0.05, mortarWidth: 0.035, mortarNoise: 0.1, mortarColor: rgb(0xa59c8a),
    cornerRadius: 0.02, bevel: 0.05, chips: 0.15, highlight: 0.25, scratches: 0.15, stamps: 0.3, stampSize: 0.5, grain: 0.5, relief: 0.7, roughness: 0.7,
  },
  cobblestone: {
    ...CASTLE,
    palette: palette([0x6d6a66, 3], [0x57534e, 2], [0x7e7465, 2], [0x4a4e52, 1]),
    jitter: 0.45, gradient: 0.35, mortarWidth: 0.08, mortarNoise: 0.5, mortarColor: rgb(0x4d4336),
    cornerRadius: 0.22, bevel: 0.22, chips: 0.3, highlight: 0.35, scratches: 0.1, stamps: 0.45, stampSize: 0.3, grain: 0.6, relief: 2, roughness: 0.6, lightAzimuth: 120, lightElevation: 55,
  },
  flagstone: {
    ...CASTLE,
    aspect: 1.5,
    palette: palette([0x8a8478, 3], [0x9b8c74, 2], [0x6e7470, 2], [0xa08060, 1]),
    jitter: 0.3, gradient: 0.1, mortarWidth: 0.1, mortarNoise: 0.9, mortarColor: rgb(0x4c5a3a),
    cornerRadius: 0.06, bevel: 0.06, chips: 0.8, highlight: 0.2, scratches: 0.3, stamps: 0.7, stampSize: 0.6, grain: 0.45, relief: 0.8, roughness: 0.85, lightAzimuth: 60, lightElevation: 60,
  },
  magma: {
    ...CASTLE,
    palette: palette([0x2b2522, 3], [0x3a2e28, 2], [0x1e1b1a, 2]),
    jitter: 0.4, gradient: 0.3, mortarWidth: 0.14, mortarNoise: 1, mortarColor: rgb(0xe04a08), mortarGlow: 1.3,
    cornerRadius: 0.2, bevel: 0.15, chips: 0.7, highlight: 0, scratches: 0.6, stamps: 0.8, stampSize: 0.3, grain: 0.5, relief: 1.5, roughness: 0.9,
  },
  mosaic: {
    ...CASTLE,
    palette: palette([0x1f5fa8, 3], [0xe0b030, 2], [0xc8402a, 2], [0xf0ece0, 3]),
    jitter: 0.15, gradient: 0, mortarWidth: 0.1, mortarNoise: 0.25, mortarColor: rgb(0xd8d2c4),
    cornerRadius: 0.05, bevel: 0.05, chips: 0.2, highlight: 0.3, scratches: 0, stamps: 0, stampSize: 0.3, grain: 0.2, relief: 0.6, roughness: 0.3,
  },
  stainedGlass: {
    ...CASTLE,
    palette: palette([0xc0202a, 2], [0x2050c0, 3], [0xe8b020, 2], [0x208040, 2]),
    jitter: 0.2, gradient: 0.8, mortarWidth: 0.09, mortarNoise: 0.2, mortarColor: rgb(0x101010),
    cornerRadius: 0.08, bevel: 0.03, chips: 0, highlight: 0.15, scratches: 0, stamps: 0.5, stampSize: 0.8, grain: 0.15, relief: 0.4, roughness: 0.1, glass: 0.9,
  },
} satisfies Record<string, Shading>);

/** The name of a preset. */
export type PresetName = keyof typeof presets;

const NAMES = SHADING_FIELDS.map((s) => s.name);

function checkNumber(name: string, value: unknown, min: number, max: number, open = false): number {
  if (typeof value !== 'number' || !(open ? value > min : value >= min) || !(value <= max)) {
    throw new RangeError(`${name} must be a number in ${open ? '(' : '['}${min}, ${max}], got ${formatValue(value)}`);
  }
  return value;
}

function checkRgb(name: string, value: unknown): Rgb {
  return checkUnitArray(name, value, 3, 'an [r, g, b] array of numbers in [0, 1]') as unknown as Rgb;
}

function checkPalette(name: string, value: unknown): PaletteEntry[] {
  const v = ownElements(name, value);
  if (!v || v.length < 1 || v.length > PALETTE_MAX) {
    throw new RangeError(`${name} must be an array of 1 to ${PALETTE_MAX} { color, weight } entries, got ${v ? `${v.length} entries` : formatValue(value)}`);
  }
  return v.map((e: unknown, k) => {
    const o = checkOptions(`${name}[${k}]`, e as PaletteEntry, ['color', 'weight'], 'a { color: [r, g, b], weight } entry');
    return { color: checkRgb(`${name}[${k}].color`, o.color), weight: checkNumber(`${name}[${k}].weight`, o.weight, 0, WEIGHT_MAX, true) };
  });
}

/**
 * A complete, valid, frozen Shading: `base` (default presets.castle) with the fields of
 * `changes` that are not undefined. Throws a RangeError naming the first bad field.
 */
export function createShading(changes?: ShadingChanges, base: Shading = presets.castle): Shading {
  return shadingFrom('createShading', changes, base);
}

/** createShading, its messages naming `what` (createShading, or a renderer's shading option). */
function shadingFrom(what: string, changes: ShadingChanges | undefined, base: Shading): Shading {
  const o = checkOptions(what, changes, NAMES, 'an object of Shading fields');
  if (typeof base !== 'object' || base === null) throw new TypeError(`createShading: base must be a Shading (a preset, or what createShading returned), got ${formatValue(base)}`);
  const out: Record<string, unknown> = {};
  for (const spec of SHADING_FIELDS) {
    // The base's own fields only: a field on Object.prototype is no default. A bad value
    // is named where it came from: the changes (shading.x) or the base (base.x).
    const fromBase = o[spec.name] === undefined;
    const name = `${fromBase ? 'base' : 'shading'}.${spec.name}`;
    const v = fromBase ? readField(`createShading: base.${spec.name}`, base, spec.name) : o[spec.name];
    out[spec.name] = spec.floats === 16 ? checkPalette(name, v) : spec.floats === 3 ? checkRgb(name, v) : checkNumber(name, v, spec.min, spec.max);
  }
  return deepFreeze(out as unknown as Shading);
}

/**
 * Values derived from the fields, packed after them so that no shader computes them
 * per pixel: unit vectors towards the light and halfway between it and the viewer,
 * 1 / bevel and 1 / stampSize (a division costs a CPU rasteriser several multiplications),
 * the palette's mean tone by weight (distance LOD) and 1 / the light on a flat face.
 */
export const SHADING_DERIVED: readonly { readonly name: string; readonly floats: 1 | 3 }[] = /* @__PURE__ */ deepFreeze([
  { name: 'light', floats: 3 },
  { name: 'halfway', floats: 3 },
  { name: 'invBevel', floats: 1 },
  { name: 'invStampSize', floats: 1 },
  { name: 'meanTone', floats: 3 },
  { name: 'invFlat', floats: 1 },
]);

function derived(s: Shading): number[] {
  const az = (s.lightAzimuth * Math.PI) / 180, el = (s.lightElevation * Math.PI) / 180;
  const l = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
  const h = [l[0]!, l[1]!, l[2]! + 1];
  const n = Math.hypot(...h);
  // The palette's mean by weight (what a pixel over many bricks averages), and the
  // light's factor on a flat face inverted, so that a flat lit face shows its albedo.
  const total = s.palette.reduce((t, e) => t + e.weight, 0);
  const mean = [0, 1, 2].map((c) => s.palette.reduce((t, e) => t + e.color[c]! * e.weight, 0) / total);
  return [...l, ...h.map((v) => v / n), 1 / s.bevel, 1 / s.stampSize, ...mean, 1 / (0.3 + 0.85 * l[2]!)];
}

/** The shading packed as the uniform vec4 array WallShading is read from (SHADING_FIELDS, then SHADING_DERIVED). */
export function packShading(s: Shading): Float32Array {
  const out: number[] = [];
  for (const spec of SHADING_FIELDS) {
    const v = s[spec.name];
    if (spec.floats === 16) {
      const p = v as readonly PaletteEntry[];
      for (let k = 0; k < PALETTE_MAX; k++) out.push(...(p[k]?.color ?? [0, 0, 0]), p[k]?.weight ?? 0);
    } else if (spec.floats === 3) out.push(...(v as Rgb));
    else out.push(v as number);
  }
  out.push(...derived(s));
  while (out.length % 4) out.push(0);
  return new Float32Array(out);
}

/**
 * The shading an option asks for: undefined keeps `base`, a preset's name is that
 * preset, an object gives fields over `base`; anything else is a RangeError. The
 * renderer's, the element's and the three.js materials' `shading` option.
 */
export function shadingOption(input: PresetName | ShadingChanges | undefined, base: Shading = presets.castle): Shading {
  if (input === undefined) return base;
  if (typeof input === 'string' && Object.hasOwn(presets, input)) return presets[input as PresetName];
  if (typeof input !== 'object' || input === null || isArray(input)) {
    throw new RangeError(`shading must be one of ${Object.keys(presets).join(', ')} or an object of Shading fields, got ${formatValue(input)}`);
  }
  return shadingFrom('shading', input, base);
}
