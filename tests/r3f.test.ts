// stochastic-wall/r3f in Node (no GL, no React): the element classes as react-three-fiber
// drives them, by assignment, with a fresh instance's values for removed props. (The
// scene in JSX on a real Canvas: e2e/r3f.spec.ts.)
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { createWall } from '../src/index.js';
import { WallMaterial, wallElementClass } from '../src/r3f.js';
import { WALL_PROP_DEFAULTS as MATERIAL_DEFAULTS } from '../src/r3f/element.js';
import { WallMaterial as ThreeWallMaterial, wallMaterialClass } from '../src/three.js';
import { WallNodeMaterial } from '../src/tsl.js';
import { MATERIAL_KNOWN, materialSettings } from '../src/materials/options.js';
import { materialTileable } from '../src/tileable/option.js';

/** A material's uniforms as JSON, a texture as its texels (each material makes its own). */
const uniforms = (m: { wall: object }) =>
  JSON.stringify(Object.entries(m.wall).map(([k, { value: v }]) => [k, v instanceof THREE.Texture ? [...((v.image as { data: Uint8Array }).data)] : v]));

describe('WALL_PROP_DEFAULTS', () => {
  it('every option given its default value gives the settings of no options at all', () => {
    expect(Object.keys(MATERIAL_DEFAULTS).sort()).toEqual([...MATERIAL_KNOWN].sort());
    const none = materialSettings('test', {}, materialTileable);
    expect(materialSettings('test', MATERIAL_DEFAULTS as never, materialTileable)).toEqual(none);
    // One by one too: a wrong default shows which.
    for (const name of MATERIAL_KNOWN) expect(materialSettings('test', { [name]: MATERIAL_DEFAULTS[name] } as never, materialTileable), name).toEqual(none);
  });
});

describe('WallMaterial (stochastic-wall/r3f)', () => {
  it('is the three WallMaterial: a MeshStandardMaterial, its name, its constructor taking the options', () => {
    const m = new WallMaterial({ seed: 7, shading: 'cobblestone' });
    expect(m).toBeInstanceOf(ThreeWallMaterial);
    expect(m).toBeInstanceOf(THREE.MeshStandardMaterial);
    expect(WallMaterial.name).toBe('WallMaterial');
    // react-three-fiber resets a removed prop from `new constructor()` only when the constructor declares no argument.
    expect(WallMaterial.length).toBe(0);
    expect(m.seed).toBe(7);
    expect(m.wallOptions).toEqual({ seed: 7, shading: 'cobblestone' });
    expect(wallElementClass(ThreeWallMaterial)).toBe(WallMaterial);
    expect(wallElementClass(WallMaterial)).toBe(WallMaterial);
  });

  it('a prop assigned is setWall: the same uniforms as setWall gives, a recompile only when the defines change', () => {
    const m = new WallMaterial();
    const twin = new ThreeWallMaterial();
    const wall = m.wall;
    const recompiled: string[] = [], kept: string[] = [];
    for (const [option, value] of [
      ['seed', 9],
      ['colors', 6],
      ['scale', [6, 3]],
      ['origin', [-40, 12]],
      ['shading', { jitter: 0.4, mortarWidth: 0.1 }],
      ['shading', 'magma'],
      ['maxLine', 5],
      ['mapping', 'world'],
      ['sharpness', 2],
      ['antialias', false],
      ['samples', 4],
      ['anisotropy', 2],
      ['openings', createWall({ seed: 9, colors: 6, maxLine: 5, openings: [{ x0: 2, y0: 0, x1: 4, y1: 3, kind: 'hole' }] })],
      ['openings', null],
      ['tileable', { width: 16, height: 8 }],
    ] as const) {
      const name = option === 'anisotropy' ? 'wallAnisotropy' : option;
      const version = m.version, defines = { ...m.defines };
      (m as unknown as Record<string, unknown>)[name] = value;
      twin.setWall({ [option]: value });
      expect(uniforms(m), name).toBe(uniforms(twin));
      expect(m.defines, name).toEqual(twin.defines);
      const changed = JSON.stringify(defines) !== JSON.stringify(m.defines);
      expect(m.version > version, `${name}: a recompile exactly when the defines change`).toBe(changed);
      (changed ? recompiled : kept).push(name);
      expect(m.wall, name).toBe(wall);
      expect(m[name], name).toBe(value);
    }
    // three reads `anisotropy` on any material (a standard one above 0 is lit anisotropically): not the wall's.
    expect('anisotropy' in m).toBe(false);
    expect(kept).toEqual(['seed', 'colors', 'scale', 'origin', 'shading', 'sharpness']);
    expect(recompiled).toEqual(['shading', 'maxLine', 'mapping', 'antialias', 'samples', 'wallAnisotropy', 'openings', 'openings', 'tileable']);
  });

  it("a removed prop goes back to its default, as react-three-fiber does it (a fresh instance's value)", () => {
    const fresh = new WallMaterial();
    const m = new WallMaterial({ seed: 4, maxLine: 6, shading: 'magma', mapping: 'triplanar', origin: [3, 4], scale: 2, tileable: { width: 8, height: 8 } });
    const props = MATERIAL_KNOWN.map((name) => [name, name === 'anisotropy' ? 'wallAnisotropy' : name] as const);
    for (const [, prop] of props) (m as unknown as Record<string, unknown>)[prop] = (fresh as unknown as Record<string, unknown>)[prop];
    expect(uniforms(m)).toBe(uniforms(fresh));
    expect(m.defines).toEqual(fresh.defines);
    for (const [name, prop] of props) expect((fresh as unknown as Record<string, unknown>)[prop], name).toEqual(MATERIAL_DEFAULTS[name]);
  });

  it('a bad prop is a RangeError naming it, and the material keeps what it had', () => {
    const m = new WallMaterial({ seed: 3 });
    expect(() => (m.samples = 40)).toThrow(new RangeError('samples must be an integer in [1, 32], got 40'));
    expect(() => (m.shading = 'marble' as never)).toThrow(RangeError);
    expect(m.wallOptions).toEqual({ seed: 3 });
  });

  it("other classes: the physical material's anisotropy stays its own; the node material; anything else refused", () => {
    const Physical = wallElementClass(wallMaterialClass(THREE.MeshPhysicalMaterial));
    const p = new Physical({ anisotropy: 2 });
    p.anisotropy = 0.5;
    expect(p.anisotropy).toBe(0.5);
    expect(p.wallOptions.anisotropy).toBe(2);
    p.wallAnisotropy = 4;
    expect(p.wallOptions.anisotropy).toBe(4);
    expect(p.anisotropy).toBe(0.5);
    p.seed = 12;
    expect(p.wallOptions.seed).toBe(12);
    const NodeElement = wallElementClass(WallNodeMaterial);
    const n = new NodeElement();
    n.maxLine = 4;
    expect(n.wallOptions).toEqual({ maxLine: 4 });
    expect(n).toBeInstanceOf(WallNodeMaterial);
    expect(() => wallElementClass(THREE.MeshStandardMaterial as never)).toThrow(new TypeError('wallElementClass takes a wall material class (WallMaterial, WallNodeMaterial, wallMaterialClass(Base)), got the class MeshStandardMaterial'));
    expect(() => wallElementClass(null as never)).toThrow(new TypeError('wallElementClass takes a wall material class (WallMaterial, WallNodeMaterial, wallMaterialClass(Base)), got null'));
    expect(() => wallElementClass({ prototype: {} } as never)).toThrow(/got a value of type object$/);
  });
});
