// stochastic-wall/babylon without a GPU (Babylon's NullEngine): the plugin's options and
// errors, setWall, the library as Babylon's preprocessor must see it, and the injection
// points it needs in this Babylon's own shaders (e2e/babylon.spec.ts draws it).
import { describe, expect, it } from 'vitest';
import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import { Scene } from '@babylonjs/core/scene.js';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import { ShaderMaterial } from '@babylonjs/core/Materials/shaderMaterial.js';
import { ShaderStore } from '@babylonjs/core/Engines/shaderStore.js';
import '@babylonjs/core/Shaders/default.vertex.js';
import '@babylonjs/core/Shaders/default.fragment.js';
import '@babylonjs/core/Shaders/pbr.vertex.js';
import '@babylonjs/core/Shaders/pbr.fragment.js';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import HavokPhysics from '@babylonjs/havok';
import { HavokPlugin } from '@babylonjs/core/Physics/v2/Plugins/havokPlugin.js';
import { PhysicsBody } from '@babylonjs/core/Physics/v2/physicsBody.js';
import { PhysicsShapeSphere } from '@babylonjs/core/Physics/v2/physicsShape.js';
import { PhysicsMotionType } from '@babylonjs/core/Physics/v2/IPhysicsEnginePlugin.js';
import '@babylonjs/core/Physics/v2/physicsEngineComponent.js';
import '@babylonjs/core/Physics/joinedPhysicsEngineComponent.js';
import { TransformNode } from '@babylonjs/core/Meshes/transformNode.js';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera.js';
import { Vector3 } from '@babylonjs/core/Maths/math.vector.js';
import { createWall, door } from '../src/index.js';
import { Material } from '@babylonjs/core/Materials/material.js';
// Material.Parse reads image processing's colour curves (a side effect Babylon asks for).
import '@babylonjs/core/Materials/colorCurves.js';
import { Logger } from '@babylonjs/core/Misc/logger.js';
import { babylonLibrary, WALL_PLUGIN_NAME, WallMaterialPlugin, wallMaterialPlugin, type WallPluginOptions } from '../src/babylon/plugin.js';
import { wallPhysicsShape } from '../src/babylon/colliders.js';
import { wallWorldColliders } from '../src/materials/colliders.js';
import { SHADING_FEATURES } from '../src/core/shading.js';

const scene = new Scene(new NullEngine());

describe('wallMaterialPlugin', () => {
  it('goes on a StandardMaterial and a PBRMaterial, found by its name; anything else is a TypeError naming what it got', () => {
    for (const m of [new StandardMaterial('s', scene), new PBRMaterial('p', scene)]) {
      const plugin = wallMaterialPlugin(m, { seed: 3, shading: 'ashlar' });
      expect(m.pluginManager!.getPlugin(WALL_PLUGIN_NAME)).toBe(plugin);
      expect(plugin.wallOptions).toEqual({ seed: 3, shading: 'ashlar' });
    }
    expect(() => wallMaterialPlugin(new ShaderMaterial('x', scene, 'x', {}) as never)).toThrow(new TypeError('wallMaterialPlugin takes a Babylon.js StandardMaterial or PBRMaterial, got a ShaderMaterial'));
    expect(() => wallMaterialPlugin(null as never)).toThrow(/got null/);
  });

  it('refuses bad options with the three.js materials\' errors, and a view it has not', () => {
    const m = new StandardMaterial('s', scene);
    expect(() => wallMaterialPlugin(m, { scale: 0 })).toThrow(new RangeError('scale must be a number in (0, 1048576], got 0'));
    expect(() => wallMaterialPlugin(m, { colours: 4 } as never)).toThrow(/colours/);
    expect(() => wallMaterialPlugin(m, { view: 'wireframe' as never })).toThrow(/view must be one of shaded, .* or null, got the string "wireframe"/);
    expect(() => wallMaterialPlugin(m, { parallax: { steps: 0 } })).toThrow(new RangeError('parallax.steps must be an integer in [1, 64], got 0'));
    // Openings of another wall than the one drawn.
    const laid = createWall({ seed: 2, openings: door({ x: 0, y: 0, width: 2, height: 4 }) });
    expect(() => wallMaterialPlugin(m, { seed: 3, openings: laid })).toThrow(/laid on a wall of seed 2/);
  });

  it('setWall merges its changes, recompiles only when a define changes, and changes nothing on a bad field', () => {
    const m = new PBRMaterial('p', scene);
    const plugin = wallMaterialPlugin(m, { seed: 3, view: 'bricks' });
    let dirty = 0;
    const mark = plugin.markAllDefinesAsDirty;
    (plugin as unknown as { markAllDefinesAsDirty: () => void }).markAllDefinesAsDirty = () => void (dirty++, mark());
    plugin.setWall({ seed: 9, origin: [4, -2], scale: 3 });
    expect(plugin.wallOptions).toEqual({ seed: 9, origin: [4, -2], scale: 3, view: 'bricks' });
    expect(dirty).toBe(0);
    plugin.setWall({ mapping: 'world' });
    expect(dirty).toBe(1);
    plugin.setWall({ view: null });
    expect(dirty).toBe(2);
    plugin.setWall({ scale: undefined });
    expect(plugin.wallOptions).toEqual({ seed: 9, origin: [4, -2], mapping: 'world', view: null });
    expect(() => plugin.setWall({ maxLine: 0 })).toThrow(RangeError);
    expect(plugin.wallOptions.maxLine).toBeUndefined();
  });
});

describe('a wall material cloned and saved', () => {
  it('clone() gives the clone a plugin of its own drawing the same wall; setWall on it leaves the original', () => {
    for (const m of [new StandardMaterial('s', scene), new PBRMaterial('p', scene)]) {
      const plugin = wallMaterialPlugin(m, { seed: 5, shading: 'magma', mapping: 'world' });
      const copy = m.clone('copy')!;
      const theirs = copy.pluginManager!.getPlugin(WALL_PLUGIN_NAME) as WallMaterialPlugin;
      expect(theirs).toBeInstanceOf(WallMaterialPlugin);
      expect(theirs).not.toBe(plugin);
      expect(theirs.wallOptions).toEqual({ seed: 5, shading: 'magma', mapping: 'world' });
      theirs.setWall({ seed: 6 });
      expect(plugin.wallOptions.seed).toBe(5);
    }
  });

  it('serialize() and Material.Parse keep the options through JSON (a tileable wall as its period, no limit as no limit); a laid wall\'s openings are dropped with a warning; clone() keeps them', () => {
    const openings = door({ x: 1, y: 0, width: 2, height: 4 });
    const parsed = (o: WallPluginOptions) => {
      const m = new PBRMaterial('p', scene);
      wallMaterialPlugin(m, o);
      const json = Material.Parse(JSON.parse(JSON.stringify(m.serialize())), scene, '')!;
      const copy = m.clone('copy')!;
      return [json, copy].map((x) => (x.pluginManager!.getPlugin(WALL_PLUGIN_NAME) as WallMaterialPlugin).wallOptions);
    };
    const plain = { seed: 3, maxLine: Infinity, scale: [2, 4] as [number, number], view: 'bricks' as const, tileable: { width: 8, height: 8 } };
    expect(parsed(plain)).toEqual([plain, plain]);
    const warned: string[] = [];
    const warn = Logger.Warn;
    Logger.Warn = (m: string | unknown[]) => void warned.push(String(m));
    try {
      const laid = createWall({ seed: 2, openings });
      const [json, copy] = parsed({ seed: 2, openings: laid });
      expect(json).toEqual({ seed: 2 });
      expect(warned).toEqual([expect.stringMatching(/laid around \d+ openings, which a parsed material does not lay again: call setWall/)]);
      expect(copy!.openings).toBe(laid);
      expect(warned).toHaveLength(1);
    } finally {
      Logger.Warn = warn;
    }
  });
});

describe('the library as Babylon sees it', () => {
  it('has each shading feature\'s tests decided for the features compiled, and no #if Babylon\'s preprocessor cannot read', () => {
    for (let bit = 0; bit < SHADING_FEATURES.length; bit++) {
      const text = babylonLibrary(1 << bit);
      const tests = text.split('\n').filter((l) => /^\s*#(el)?if\b/.test(l));
      expect(tests.filter((l) => /[^&]&[^&]/.test(l))).toEqual([]);
      // Exactly this feature's blocks are on.
      const on = text.split('\n').filter((l) => l.trim() === '#if 1 == 1').length;
      expect(on, SHADING_FEATURES[bit]).toBeGreaterThan(0);
      expect(babylonLibrary(0).split('\n').filter((l) => l.trim() === '#if 1 == 1')).toEqual([]);
    }
  });

  it('finds every injection point it writes to in this Babylon\'s StandardMaterial and PBRMaterial shaders', () => {
    for (const [m, name] of [[new StandardMaterial('s', scene), 'default'], [new PBRMaterial('p', scene), 'pbr']] as const) {
      const plugin = wallMaterialPlugin(m, {});
      for (const type of ['vertex', 'fragment'] as const) {
        const source = ShaderStore.ShadersStore[`${name}${type === 'vertex' ? 'VertexShader' : 'PixelShader'}`]!;
        expect(source, `${name} ${type}`).toBeTruthy();
        for (const point of Object.keys(plugin.getCustomCode(type)!)) {
          if (point.startsWith('!')) expect(source.match(new RegExp(point.slice(1), 'g')), `${name} ${type}: ${point}`).toHaveLength(1);
          else expect(source, `${name} ${type}: #define ${point}`).toContain(`#define ${point}`);
        }
      }
    }
  });
});

describe('wallPhysicsShape', () => {
  it('gives Havok a box under each brick: a ball dropped on a brick rests on it, left- and right-handed, and one dropped where the mirror would put it falls', async () => {
    const wasm = readFileSync(createRequire(import.meta.url).resolve('@babylonjs/havok/lib/esm/HavokPhysics.wasm'));
    const hk = await HavokPhysics({ wasmBinary: new Uint8Array(wasm).buffer });
    const wall = createWall({ seed: 4, maxLine: 3 });
    for (const rightHanded of [false, true]) {
      const world = new Scene(new NullEngine());
      world.useRightHandedSystem = rightHanded;
      // A fixed step of 1/60 s a frame (false: not the engine's clock); a camera to render with.
      world.enablePhysics(new Vector3(0, -9.81, 0), new HavokPlugin(false, hk));
      new FreeCamera('camera', new Vector3(0, 2, -5), world);
      // A floor's top face (world mapping, 2 cell heights a metre), one brick's box only, well off x = 0.
      const all = wallWorldColliders(wall, { min: { x: -3, y: -0.5, z: -3 }, max: { x: 3, y: 0, z: 3 } }, { mapping: 'world', scale: 2, faces: ['+y'], depth: 0.5 });
      const brick = all.find((c) => Math.abs(c.center[0]) > c.halfExtents[0] + 0.2 && c.halfExtents[0] > 0.2 && c.halfExtents[2] > 0.2)!;
      const floor = new PhysicsBody(new TransformNode('floor', world), PhysicsMotionType.STATIC, false, world);
      floor.shape = wallPhysicsShape([brick], world);
      const mirror = rightHanded ? 1 : -1;
      const drop = (x: number) => {
        const node = new TransformNode('ball', world);
        node.position.set(x, 1, brick.center[2]);
        const body = new PhysicsBody(node, PhysicsMotionType.DYNAMIC, false, world);
        body.shape = new PhysicsShapeSphere(Vector3.Zero(), 0.05, world);
        return node;
      };
      const on = drop(mirror * brick.center[0]), off = drop(-mirror * brick.center[0]);
      for (let k = 0; k < 180; k++) world.render();
      const top = brick.center[1] + brick.halfExtents[1];
      expect(on.position.y, `${rightHanded ? 'right' : 'left'}-handed`).toBeCloseTo(top + 0.05, 2);
      expect(off.position.y).toBeLessThan(top - 1);
      world.dispose();
    }
    expect(() => wallPhysicsShape({} as never, scene)).toThrow(TypeError);
    expect(() => wallPhysicsShape([{ center: [0, 0, 0], halfExtents: [1, 0, 1], bricks: [] }], scene)).toThrow(/colliders\[0\] must have a centre and positive half extents/);
  });
});
