// The shading parameters (core/shading.ts): presets are valid complete Shadings, bad
// values are RangeErrors naming the field, the uniform layout and the generated GLSL
// (struct, reader, preset constructors, feature bits) follow the one list of fields.
import { describe, expect, it } from 'vitest';
import { createShading, presets, PALETTE_MAX, SHADING_FEATURES, SHADING_FIELDS, type Shading } from '../src/index.js';
import { packShading, SHADING_DERIVED, shadingFeatures } from '../src/core/shading.js';
import { constantsChunk } from '../src/library/constants.js';

const thrown = (f: () => unknown): Error => {
  try {
    f();
  } catch (e) {
    return e as Error;
  }
  throw new Error('no error');
};

describe('presets', () => {
  it('are the seven looks of the issue, each a complete, valid, frozen Shading', () => {
    expect(Object.keys(presets)).toEqual(['castle', 'ashlar', 'cobblestone', 'flagstone', 'magma', 'mosaic', 'stainedGlass']);
    for (const [name, p] of Object.entries(presets)) {
      expect(Object.keys(p).sort(), name).toEqual(SHADING_FIELDS.map((f) => f.name).sort());
      expect(createShading(p), name).toEqual(p);
      expect(Object.isFrozen(p) && Object.isFrozen(p.palette) && Object.isFrozen(p.palette[0]!.color), name).toBe(true);
    }
  });

  it('createShading() is castle; fields given replace those of the base, the rest stay', () => {
    expect(createShading()).toEqual(presets.castle);
    const s = createShading({ mortarWidth: 0.2, palette: [{ color: [1, 0, 0], weight: 1 }] }, presets.magma);
    expect(s).toEqual({ ...presets.magma, mortarWidth: 0.2, palette: [{ color: [1, 0, 0], weight: 1 }] });
    expect(createShading({ mortarWidth: undefined })).toEqual(presets.castle);
  });
});

describe('bad shading values', () => {
  it('are RangeErrors naming the field, its range and the value', () => {
    const cases: [Partial<Shading> | unknown, string][] = [
      [{ mortarWidth: 0.6 }, 'shading.mortarWidth must be a number in [0, 0.5], got 0.6'],
      [{ aspect: 0 }, 'shading.aspect must be a number in [0.25, 4], got 0'],
      [{ relief: NaN }, 'shading.relief must be a number in [0, 4], got NaN'],
      [{ bevel: '0.1' }, 'shading.bevel must be a number in [0.005, 0.5], got the string "0.1"'],
      [{ lightAzimuth: 181 }, 'shading.lightAzimuth must be a number in [-180, 180], got 181'],
      [{ mortarColor: [0, 0] }, 'shading.mortarColor must be an [r, g, b] array of numbers in [0, 1], got an array'],
      [{ mortarColor: [0, 0, 2] }, 'shading.mortarColor[2] must be a number in [0, 1], got 2'],
      [{ palette: [] }, 'shading.palette must be an array of 1 to 4 { color, weight } entries, got 0 entries'],
      [{ palette: Array(5).fill({ color: [0, 0, 0], weight: 1 }) }, 'shading.palette must be an array of 1 to 4 { color, weight } entries, got 5 entries'],
      [{ palette: [{ color: [0, 0, 0], weight: 0 }] }, 'shading.palette[0].weight must be a number in (0, 1000], got 0'],
      [{ palette: [{ color: [0, 0, 0], weight: 1 }, { color: [0, -1, 0], weight: 1 }] }, 'shading.palette[1].color[1] must be a number in [0, 1], got -1'],
      [{ palette: [{ color: [0, 0, 0], weight: 1, hue: 3 }] }, 'unknown option "hue": shading.palette[0] takes color, weight'],
      [{ mortar: 0.1 }, 'unknown option "mortar": createShading takes palette, mortarColor, aspect'],
    ];
    for (const [input, message] of cases) {
      const e = thrown(() => createShading(input as Partial<Shading>));
      expect(e, message).toBeInstanceOf(RangeError);
      expect(e.message).toContain(message);
    }
    expect(thrown(() => createShading(null as never)).name).toBe('TypeError');
  });
});

describe('the uniform layout and the generated GLSL', () => {
  it('packShading lays every field out in SHADING_FIELDS order, then the derived light vectors', () => {
    const s = createShading({ aspect: 1.5, mortarColor: [0.25, 0.5, 0.75], palette: [{ color: [0.1, 0.2, 0.3], weight: 2 }], lightAzimuth: 90, lightElevation: 30 });
    const p = packShading(s);
    const floats = [...SHADING_FIELDS, ...SHADING_DERIVED].reduce((n, f) => n + f.floats, 0);
    expect(p.length).toBe(Math.ceil(floats / 4) * 4);
    expect([...p.slice(0, 8)]).toEqual([0.1, 0.2, 0.3, 2, 0, 0, 0, 0].map(Math.fround));
    expect([...p.slice(16, 20)]).toEqual([0.25, 0.5, 0.75, 1.5]);
    // light from +y at 30 degrees: (0, cos 30, sin 30); halfway: normalised light + (0, 0, 1).
    const at = SHADING_FIELDS.reduce((n, f) => n + f.floats, 0);
    expect([...p.slice(at, at + 3)].map((v) => +v.toFixed(6))).toEqual([0, +Math.cos(Math.PI / 6).toFixed(6), 0.5]);
    const h = [0, Math.cos(Math.PI / 6), 1.5], n = Math.hypot(...h);
    expect([...p.slice(at + 3, at + 6)].map((v) => +v.toFixed(6))).toEqual(h.map((v) => +(v / n).toFixed(6)));
    expect(p[at + 6]).toBe(Math.fround(1 / s.bevel));
  });

  it('packs the palette mean by weight (distance LOD) and 1 / the light on a flat face (colours kept)', () => {
    const s = createShading({ palette: [{ color: [1, 0, 0.5], weight: 3 }, { color: [0, 1, 0.5], weight: 1 }], lightElevation: 30 });
    const p = packShading(s);
    const at = SHADING_FIELDS.reduce((n, f) => n + f.floats, 0) + 3 + 3 + 1 + 1;
    expect([...p.slice(at, at + 3)]).toEqual([0.75, 0.25, 0.5]);
    expect(p[at + 3]).toBe(Math.fround(1 / (0.3 + 0.85 * Math.sin(Math.PI / 6))));
  });

  it('<constants> declares one WallShading member per field, reads each from its slot, and constructs every preset from its packed floats', () => {
    const text = constantsChunk();
    const slots = packShading(presets.castle).length / 4;
    expect(text).toContain(`#define WALL_SHADING_SLOTS ${slots}`);
    for (const f of SHADING_FIELDS) expect(text).toContain(f.floats === 16 ? `vec4 ${f.name}[${PALETTE_MAX}];` : `${f.floats === 3 ? 'vec3' : 'float'} ${f.name};`);
    for (const [name, p] of Object.entries(presets)) {
      const fn = new RegExp(`WallShading wallPreset${name[0]!.toUpperCase()}${name.slice(1)}\\(\\) \\{\\n  vec4 s\\[WALL_SHADING_SLOTS\\] = vec4\\[WALL_SHADING_SLOTS\\]\\(([\\s\\S]*?)\\);`).exec(text);
      expect(fn, name).not.toBeNull();
      // Each literal reads back as exactly the float32 packShading uploads.
      const literals = fn![1]!.replace(/vec4\(|\)/g, '').split(',').map((v) => Math.fround(Number(v.trim())));
      expect(literals, name).toEqual([...packShading(p)]);
    }
    SHADING_FEATURES.forEach((f, bit) => expect(text).toMatch(new RegExp(`#define WALL_FEATURE_[A-Z_]+ ${1 << bit}\\n`)));
  });

  it('a feature is compiled in exactly when its field is not 0', () => {
    expect(shadingFeatures(presets.castle)).toBe(SHADING_FEATURES.reduce((m, f, bit) => (presets.castle[f] ? m | (1 << bit) : m), 0));
    expect(shadingFeatures(presets.castle) & (1 << SHADING_FEATURES.indexOf('glass'))).toBe(0);
    expect(shadingFeatures(presets.stainedGlass) & (1 << SHADING_FEATURES.indexOf('glass'))).not.toBe(0);
    expect(shadingFeatures(createShading({ stamps: 0 })) & (1 << SHADING_FEATURES.indexOf('stamps'))).toBe(0);
  });
});
