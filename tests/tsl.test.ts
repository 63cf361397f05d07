// stochastic-wall/tsl in Node: the options wallMaterial takes, checked the same way; the
// uniforms a material starts with; the WGSL overrides fixed as constants. (The pictures
// and the shader counts are in e2e/tsl.spec.ts.)
import { describe, expect, it } from 'vitest';
import { wallMaterial } from '../src/three.js';
import { wallNodeMaterial, wallSurface } from '../src/tsl.js';
import { library, withConstants } from '../src/wgsl.js';
import { packShading, presets } from '../src/core/shading.js';
import { uniform } from 'three/tsl';
import { Vector4 } from 'three/webgpu';

const message = (f: () => unknown) => {
  try {
    f();
    return 'no error';
  } catch (e) {
    return `${(e as Error).name}: ${(e as Error).message}`;
  }
};

describe('wallNodeMaterial', () => {
  it("takes exactly wallMaterial's options and refuses the same bad values with the same errors", () => {
    const bad = [{ scale: 0 }, { shading: { mortarWidth: 1 } }, { shading: 'marble' }, { origin: [0.5, 0] }, { colours: 4 }, { seed: null }, { antialias: 'no' }, { samples: 0 }, { anisotropy: 17 }, { samples: 2.5 }, { material: 3 }];
    for (const o of bad) {
      const node = message(() => wallNodeMaterial(o as never)), gl = message(() => wallMaterial(o as never));
      expect(node, JSON.stringify(o)).toMatch(/^(RangeError|TypeError): /);
      expect(node.replace('wallNodeMaterial', 'wallMaterial').replace('MeshStandardNodeMaterial', 'MeshStandardMaterial'), JSON.stringify(o)).toBe(gl);
    }
  });

  it('starts its uniforms at the options: params, origin, scale and the packed shading', () => {
    const m = wallNodeMaterial({ seed: 9, colors: 6, maxLine: Infinity, scale: 3, origin: [5, -7], shading: 'magma', material: { roughness: 0.5 } });
    const u = m.wall;
    expect(u.params.value.toArray()).toEqual([9, 6, 0]);
    expect(u.origin.value.toArray()).toEqual([5, -7]);
    expect(u.scale.value.toArray()).toEqual([3, 3]);
    expect(u.shading.flatMap((s) => s.value.toArray())).toEqual([...packShading(presets.magma)]);
    expect(m.roughness).toBe(0.5);
    expect(m.isMeshStandardNodeMaterial).toBe(true);
  });

  it('wallSurface takes the packed shading as its 13 slots, and says so', () => {
    const v = uniform(new Vector4());
    expect(() => wallSurface({ origin: v.xy, local: v.xy, dx: v.xy, dy: v.xy, params: v.xyz, shading: [v] })).toThrow(/shading must be 13 vec4 nodes \(packShading's slots\), got 1/);
  });
});

describe('withConstants (stochastic-wall/wgsl)', () => {
  it('turns the named overrides into constants of their types', () => {
    const text = withConstants(library, { WALL_FEATURES: 5, WALL_ANTIALIAS: false, WALL_DAPPING_KIND: 2, WALL_ANISOTROPY: 4 });
    expect(text).toContain('const WALL_FEATURES: u32 = 5u;');
    expect(text).toContain('const WALL_ANTIALIAS: bool = false;');
    expect(text).toContain('const WALL_DAPPING_KIND: f32 = 2.0;');
    expect(text).toContain('const WALL_ANISOTROPY: i32 = 4;');
    expect(text).not.toMatch(/^override WALL_(FEATURES|ANTIALIAS|DAPPING_KIND|ANISOTROPY):/m);
    expect(text).toMatch(/^override WALL_STAMPS: i32 = 3;/m);
  });
  it('throws naming an override the library lacks, or a value its type cannot hold', () => {
    expect(() => withConstants(library, { WALL_NOPE: 1 })).toThrow('the WGSL has no override WALL_NOPE');
    expect(() => withConstants(library, { WALL_FEATURES: -1 })).toThrow('override WALL_FEATURES is u32, got -1');
    expect(() => withConstants(library, { WALL_ANTIALIAS: 1 })).toThrow('override WALL_ANTIALIAS is bool, got 1');
  });
});
