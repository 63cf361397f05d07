// stochastic-wall/three and /tsl as games use them, in Node (no GL): classes that clone
// with uniforms of their own, a user's onBeforeCompile chained after the wall's, base
// materials, live changes, the world point of picking. (The pictures: e2e/games.spec.ts.)
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { MeshLambertNodeMaterial, MeshStandardNodeMaterial } from 'three/webgpu';
import { createTileableWall, createWall } from '../src/index.js';
import { packShading, WallMaterial, wallMeshPoint, wallMaterial, wallMaterialClass, wallPoint, wallShaderMaterial, wallShadowMaterials, wallWorldPoint } from '../src/three.js';
import { WallNodeMaterial, wallNodeMaterial, wallNodeMaterialClass, wallNodeViewMaterial } from '../src/tsl.js';
import { presets } from '../src/core/shading.js';
import { bakeSettings } from '../src/materials/bake.js';
import { materialTileable } from '../src/tileable/option.js';

/** three's own standard shader, as WebGLRenderer hands it to onBeforeCompile. */
const standardShader = () => ({ vertexShader: THREE.ShaderLib.standard.vertexShader, fragmentShader: THREE.ShaderLib.standard.fragmentShader, uniforms: {} as Record<string, { value: unknown }> });

/** A material's uniforms by name, each value as plain numbers (vectors and slot arrays as arrays). */
const uniformValues = (w: object) =>
  Object.entries(w as Record<string, { value: unknown }>).map(([k, { value: v }]) => [k, v instanceof Float32Array ? [...v] : typeof v === 'object' && v !== null && 'toArray' in v ? (v as { toArray(): number[] }).toArray() : v]);

describe('WallMaterial (stochastic-wall/three)', () => {
  it("a bake's wrap: 'clamp' by default, 'repeat' for a tileable wall, as asked otherwise; anything else a RangeError", () => {
    expect(bakeSettings('bakeWallTextures', {}, 4096, materialTileable).wrap).toBe('clamp');
    expect(bakeSettings('bakeWallTextures', { tileable: { width: 8, height: 8 } }, 4096, materialTileable).wrap).toBe('repeat');
    for (const wrap of ['repeat', 'clamp', 'mirror'] as const) expect(bakeSettings('bakeWallTextures', { wrap, tileable: { width: 8, height: 8 } }, 4096, materialTileable).wrap).toBe(wrap);
    expect(() => bakeSettings('bakeWallTextures', { wrap: 'tile' as never }, 4096, materialTileable)).toThrow(new RangeError(`wrap must be 'repeat', 'clamp' or 'mirror', got the string "tile"`));
  });

  it('parallax: { depth, steps } checked, a uniform and a define; setWall moves the depth by the uniform alone; shadows and bakes leave it out; wallNodeMaterial the same', () => {
    const m = wallMaterial({ seed: 2, parallax: { depth: 0.25, steps: 12 } });
    expect(m.defines!.WALL_PARALLAX).toBe(12);
    expect(m.wall.wallParallaxDepth.value).toBe(0.25);
    expect(wallMaterial({ parallax: {} }).defines!.WALL_PARALLAX).toBe(8);
    expect(wallMaterial({ parallax: {} }).wall.wallParallaxDepth.value).toBe(0.1);
    expect(wallMaterial({ parallax: null }).defines!.WALL_PARALLAX).toBeUndefined();
    expect(wallMaterial().defines!.WALL_PARALLAX).toBeUndefined();
    const program = m.customProgramCacheKey();
    m.setWall({ parallax: { depth: 0.5, steps: 12 } });
    expect([m.wall.wallParallaxDepth.value, m.defines!.WALL_PARALLAX, m.customProgramCacheKey()]).toEqual([0.5, 12, program]);
    expect(wallShadowMaterials(m).customDepthMaterial.defines!.WALL_PARALLAX).toBeUndefined();
    m.setWall({ parallax: null });
    expect(m.defines!.WALL_PARALLAX).toBeUndefined();
    expect(m.wall.wallParallaxDepth.value).toBe(0);
    const baked = bakeSettings('bakeWallTextures', { parallax: { depth: 0.3 } }, 4096, materialTileable).material;
    expect([baked.parallax, baked.defines.WALL_PARALLAX]).toEqual([0, undefined]);
    const node = wallNodeMaterial({ parallax: { depth: 0.2, steps: 4 } });
    expect(node.wall.parallaxDepth.value).toBe(0.2);
    for (const make of [wallMaterial, wallNodeMaterial, wallShaderMaterial] as ((o: object) => unknown)[]) {
      expect(() => make({ parallax: { depth: 0 } })).toThrow(new RangeError('parallax.depth must be a number in (0, 1], got 0'));
      expect(() => make({ parallax: { depth: 1.5 } })).toThrow(new RangeError('parallax.depth must be a number in (0, 1], got 1.5'));
      expect(() => make({ parallax: { steps: 0 } })).toThrow(new RangeError('parallax.steps must be an integer in [1, 64], got 0'));
      expect(() => make({ parallax: { steps: 2.5 } })).toThrow(new RangeError('parallax.steps must be an integer in [1, 64], got 2.5'));
      expect(() => make({ parallax: { height: 1 } })).toThrow(/unknown option "height": parallax takes depth, steps/);
      expect(() => make({ parallax: 0.1 })).toThrow(new RangeError('parallax must be { depth, steps } or null, got 0.1'));
    }
  });

  it('wallShadowMaterials: depth materials that read the wall\'s uniforms and defines, compile again on a change of defines, and refuse what is not a wall material', () => {
    const laid = createWall({ seed: 5, openings: [{ x0: 1, y0: 0, x1: 2, y1: 2, kind: 'hole' }] });
    const m = wallMaterial({ seed: 5, mapping: 'world' });
    const { customDepthMaterial: depth, customDistanceMaterial: distance } = wallShadowMaterials(m);
    expect(depth).toBeInstanceOf(THREE.MeshDepthMaterial);
    expect(distance).toBeInstanceOf(THREE.MeshDistanceMaterial);
    // Depth packed as three's own shadow pass packs it (RGBA before r182).
    expect(depth.depthPacking).toBe(Number(THREE.REVISION) >= 182 ? THREE.BasicDepthPacking : THREE.RGBADepthPacking);
    const walls = (d: Record<string, unknown>) => Object.fromEntries(Object.entries(d).filter(([k]) => k.startsWith('WALL_')));
    expect(depth.defines).toEqual(walls(m.defines!));
    expect(depth.defines!.WALL_MAPPING).toBe(1);
    expect(depth.defines!.WALL_OPENINGS).toBeUndefined();
    // The depth shader, patched: the wall's uniforms (the material's own objects) and the hole discarded.
    for (const [target, lib] of [[depth, THREE.ShaderLib.depth], [distance, THREE.ShaderLib.distance ?? (THREE.ShaderLib as unknown as Record<string, { vertexShader: string; fragmentShader: string }>).distanceRGBA]] as const) {
      const shader = { vertexShader: lib!.vertexShader, fragmentShader: lib!.fragmentShader, uniforms: {} as Record<string, { value: unknown }> };
      target.onBeforeCompile(shader as never, undefined as never);
      expect(shader.uniforms.wallParams).toBe(m.wall.wallParams);
      expect(shader.fragmentShader).toContain('if (wallInHole(wallProjections())) discard;');
      expect(shader.vertexShader).toContain('#include <defaultnormal_vertex>');
    }
    const [v0, v1] = [depth.version, distance.version];
    m.setWall({ openings: laid });
    expect(depth.defines!.WALL_OPENINGS).toBe(1);
    expect(depth.customProgramCacheKey()).toContain('WALL_OPENINGS');
    expect([depth.version, distance.version]).toEqual([v0 + 1, v1 + 1]);
    // A change of uniforms only compiles nothing.
    m.setWall({ origin: [3, 4] });
    expect([depth.version, distance.version]).toEqual([v0 + 1, v1 + 1]);
    expect(() => wallShadowMaterials(new THREE.MeshStandardMaterial())).toThrow(new TypeError('wallShadowMaterials takes a wall material (wallMaterial, or a class of wallMaterialClass), got an object'));
    expect(() => wallShadowMaterials(null as never)).toThrow(TypeError);
  });

  it('clones and copies with uniforms of its own, the live values, the defines and the options', () => {
    const m = wallMaterial({ seed: 4, scale: [3, 2], mapping: 'world', shading: 'magma', material: { roughness: 0.7 } });
    m.wall.wallOrigin.value.set(5, 6); // by hand: the clone takes the live value
    m.wall.wallSharpness.value = 7;
    const c = m.clone();
    expect(c).toBeInstanceOf(WallMaterial);
    expect(c).toBeInstanceOf(THREE.MeshStandardMaterial);
    expect(c.isWallMaterial).toBe(true);
    expect(c.wall).not.toBe(m.wall);
    expect(c.wall.wallParams.value).not.toBe(m.wall.wallParams.value);
    expect(c.wall.wallShading.value).not.toBe(m.wall.wallShading.value);
    expect(c.wall.wallOrigin.value.toArray()).toEqual([5, 6]);
    expect(c.wall.wallScale.value.toArray()).toEqual([3, 2]);
    expect([...c.wall.wallShading.value]).toEqual([...packShading(presets.magma)]);
    expect(c.defines).toEqual(m.defines);
    expect(c.defines).toMatchObject({ STANDARD: '', WALL_MAPPING: 1 });
    expect(c.roughness).toBe(0.7);
    expect(c.wallOptions).toEqual(m.wallOptions);
    // Every uniform holds the source's value in an object of its own.
    expect(uniformValues(c.wall)).toEqual(uniformValues(m.wall));
    c.setWall({ seed: 8 });
    expect(c.wall.wallParams.value.x).toBe(8);
    expect(m.wall.wallParams.value.x).toBe(4);
    const copied = new WallMaterial().copy(m);
    expect(copied.wall.wallOrigin.value.toArray()).toEqual([5, 6]);
    // toJSON writes the options, plain.
    const json = JSON.parse(JSON.stringify(m.toJSON())) as { type: string; userData: { stochasticWall: object } };
    expect(json.type).toBe('MeshStandardMaterial');
    expect(json.userData.stochasticWall).toEqual({ seed: 4, scale: [3, 2], mapping: 'world', shading: 'magma' });
  });

  it("comes back from three's MaterialLoader: the loaded base as baseMaterial, its userData.stochasticWall as the options", () => {
    const m = wallMaterial({ baseMaterial: THREE.MeshLambertMaterial, seed: 4, colors: 5, maxLine: 3, scale: [3, 2], mapping: 'triplanar', sharpness: 6, shading: 'magma', tileable: { width: 8, height: 6 }, material: { color: 0xff8800 } });
    const loaded = new THREE.MaterialLoader().parse(JSON.parse(JSON.stringify(m.toJSON())));
    expect(loaded).toBeInstanceOf(THREE.MeshLambertMaterial);
    const back = wallMaterial({ baseMaterial: loaded, ...(loaded.userData.stochasticWall as object) });
    expect(back).toBeInstanceOf(THREE.MeshLambertMaterial);
    expect((back as unknown as THREE.MeshLambertMaterial).color.getHex()).toBe(0xff8800);
    expect(back.wallOptions).toEqual(m.wallOptions);
    expect(back.defines).toEqual(m.defines);
    const edges = (w: typeof m.wall) => (w.wallEdgeMap.value as THREE.DataTexture).image.data;
    expect(uniformValues(back.wall).filter(([k]) => k !== 'wallEdgeMap')).toEqual(uniformValues(m.wall).filter(([k]) => k !== 'wallEdgeMap'));
    expect(edges(back.wall)).toEqual(edges(m.wall));
  });

  it("runs the wall's patch, then the user's onBeforeCompile, and keys programs by both", () => {
    const m = wallMaterial({ seed: 2 });
    const key = m.customProgramCacheKey();
    const shader = standardShader();
    m.onBeforeCompile(shader as never, null as never);
    expect(shader.fragmentShader).toContain('WallFragment wall = wallFragment();');
    expect(shader.uniforms.wallParams).toBe(m.wall.wallParams);
    const seen: unknown[] = [];
    m.onBeforeCompile = function (this: unknown, s) {
      seen.push(this, s.fragmentShader.includes('wallFragment()'));
      s.fragmentShader += '\n// the user';
    };
    const second = standardShader();
    m.onBeforeCompile(second as never, null as never);
    expect(seen).toEqual([m, true]);
    expect(second.fragmentShader.endsWith('// the user')).toBe(true);
    expect(m.customProgramCacheKey()).not.toBe(key);
    // Its clone keeps the user's function.
    const c = m.clone(), third = standardShader();
    c.onBeforeCompile(third as never, null as never);
    expect(third.fragmentShader.endsWith('// the user')).toBe(true);
    expect(() => (m.onBeforeCompile = 3 as never)).toThrow('onBeforeCompile must be a function, got 3');
  });

  it('extends other bases: class or instance (its parameters kept), roughness only where the base has it', () => {
    const lambert = wallMaterial({ baseMaterial: THREE.MeshLambertMaterial, seed: 3 });
    expect(lambert).toBeInstanceOf(THREE.MeshLambertMaterial);
    expect(lambert.clone()).toBeInstanceOf(THREE.MeshLambertMaterial);
    const lambertShader = { vertexShader: THREE.ShaderLib.lambert.vertexShader, fragmentShader: THREE.ShaderLib.lambert.fragmentShader, uniforms: {} };
    lambert.onBeforeCompile(lambertShader as never, null as never);
    expect(lambertShader.fragmentShader).toContain('normal = wallPerturb(normal, -vViewPosition, wall);');
    expect(lambertShader.fragmentShader).not.toContain('wall.surface.roughness');
    const phong = wallMaterial({ baseMaterial: new THREE.MeshPhongMaterial({ color: 0xff0000, shininess: 12 }), material: { shininess: 40 } });
    expect([phong.color.getHex(), phong.shininess, phong.type]).toEqual([0xff0000, 40, 'MeshPhongMaterial']);
    expect(wallMaterial({ baseMaterial: THREE.MeshPhysicalMaterial }).defines).toMatchObject({ STANDARD: '', PHYSICAL: '' });
    for (const bad of [THREE.MeshBasicMaterial, new THREE.ShaderMaterial(), 3, 'MeshStandardMaterial']) {
      expect(() => wallMaterial({ baseMaterial: bad as never })).toThrow(/^baseMaterial must be MeshStandardMaterial, MeshPhysicalMaterial, MeshLambertMaterial, MeshPhongMaterial or MeshToonMaterial \(a class or an instance\), got /);
    }
  });

  it('takes a wall material as its base: a wall class is its own, a wall instance gives its parameters and takes the wall asked for', () => {
    expect(wallMaterialClass(WallMaterial)).toBe(WallMaterial);
    const Sub = class extends WallMaterial {};
    expect(wallMaterialClass(Sub)).toBe(Sub);
    expect(wallMaterial({ baseMaterial: WallMaterial, seed: 3 }).wall.wallParams.value.x).toBe(3);
    const base = wallMaterial({ seed: 3, mapping: 'world', shading: 'magma', material: { color: 0xff0000, roughness: 0.4 } });
    const m = wallMaterial({ baseMaterial: base, seed: 5, mapping: 'triplanar' });
    expect(m).toBeInstanceOf(WallMaterial);
    expect((m as unknown as THREE.MeshStandardMaterial).color.getHex()).toBe(0xff0000);
    expect((m as unknown as THREE.MeshStandardMaterial).roughness).toBe(0.4);
    expect(m.wall.wallParams.value.x).toBe(5);
    expect(m.wallOptions).toEqual({ seed: 5, mapping: 'triplanar' });
    expect([...m.wall.wallShading.value]).toEqual([...packShading(presets.castle)]);
    expect(m.defines).toMatchObject({ STANDARD: '', WALL_MAPPING: 2 });
    expect(base.wall.wallParams.value.x).toBe(3);
    const lambert = wallMaterialClass(THREE.MeshLambertMaterial);
    expect(wallMaterialClass(lambert)).toBe(lambert);
    expect(wallMaterial({ baseMaterial: new lambert({ seed: 2 }), seed: 6 }).wall.wallParams.value.x).toBe(6);
  });

  it('setWall changes uniforms, and recompiles only when the defines change', () => {
    const m = wallMaterial({ seed: 1, maxLine: 3 });
    const v = m.version;
    m.setWall({ seed: 9, colors: 6, origin: [7, 7], scale: [4, 5], sharpness: 8, shading: { mortarWidth: 0.1 } });
    expect(m.version).toBe(v);
    expect(m.wall.wallParams.value.toArray()).toEqual([9, 6, 3]);
    m.setWall({ shading: 'magma' });
    expect(m.version).toBe(v + 1);
    m.setWall({ mapping: 'triplanar' });
    expect(m.defines!.WALL_MAPPING).toBe(2);
    m.setWall({ mapping: undefined });
    expect(m.defines!.WALL_MAPPING).toBe(0);
    expect(m.wallOptions).toEqual({ seed: 9, colors: 6, maxLine: 3, origin: [7, 7], scale: [4, 5], sharpness: 8, shading: 'magma' });
    expect(() => m.setWall({ mapping: 'cube' as never })).toThrow("mapping must be one of uv, world, triplanar, box, cylinder, got the string \"cube\"");
    expect(() => m.setWall({ sharpness: 0 })).toThrow('sharpness must be a number in [1, 64], got 0');
    expect(() => m.setWall({ material: {} } as never)).toThrow('unknown option "material": setWall takes');
    // A refused change leaves the material as it was.
    expect(m.wall.wallParams.value.x).toBe(9);
  });

  it('takes a tileable wall: its edge map and period, and the WALL_EDGE_MAP define', () => {
    const m = wallShaderMaterial({ seed: 3, tileable: { width: 8, height: 6 } });
    expect(m.defines).toMatchObject({ WALL_EDGE_MAP: 1 });
    expect(m.uniforms.wallEdgeBlocks!.value.toArray()).toEqual([4, 3]);
    expect((m.uniforms.wallEdgeMap!.value as THREE.DataTexture).image).toMatchObject({ width: 12, height: 3 });
    expect(() => wallMaterial({ tileable: { width: 7, height: 6 } })).toThrow('tileable.width must be an even integer');
    // setWall keeps the period (and its edge map) while nothing it depends on changes.
    const w = wallMaterial({ seed: 3, tileable: { width: 8, height: 6 } });
    const map = w.wall.wallEdgeMap.value;
    w.setWall({ shading: 'magma', scale: 3 });
    expect(w.wall.wallEdgeMap.value).toBe(map);
    w.setWall({ seed: 4 });
    expect(w.wall.wallEdgeMap.value).not.toBe(map);
    const c = w.clone();
    expect([c.wall.wallEdgeMap.value, c.wall.wallEdgeBlocks.value.toArray(), c.defines!.WALL_EDGE_MAP]).toEqual([w.wall.wallEdgeMap.value, [4, 3], 1]);
    w.setWall({ tileable: undefined });
    expect([w.wall.wallEdgeMap.value, w.defines!.WALL_EDGE_MAP]).toEqual([null, undefined]);
  });

  it('takes a wall laid around openings: its table shared and freed with the last material, the defines, JSON as its rectangles; a wall of other options refused', () => {
    const laid = createWall({ seed: 3, colors: 5, maxLine: 3, openings: [{ x0: 1.5, y0: 0.5, x1: 2.75, y1: 3 }, { x0: 4, y0: 1, x1: 6, y1: 1.5, kind: 'stone' }] });
    const m = wallMaterial({ seed: 3, colors: 5, maxLine: 3, openings: laid });
    const table = m.wall.wallOpenings.value as THREE.DataTexture;
    expect(table.image).toMatchObject({ width: 1024 });
    expect([table.internalFormat, table.type, table.minFilter, table.generateMipmaps]).toEqual(['RGBA32F', THREE.FloatType, THREE.NearestFilter, false]);
    expect(m.defines).toMatchObject({ WALL_OPENINGS: 1 });
    expect(m.defines!.WALL_OPENING_PROBES).toBeGreaterThanOrEqual(1);
    expect(m.wall.wallOpeningMask.value + 1).toBeGreaterThanOrEqual(2);
    // One texture for every material drawing the wall; freed when the last lets it go.
    const c = m.clone(), s = wallShaderMaterial({ seed: 3, colors: 5, maxLine: 3, openings: laid });
    expect([c.wall.wallOpenings.value, s.uniforms.wallOpenings!.value, c.wall.wallOpeningMask.value, c.defines!.WALL_OPENINGS]).toEqual([table, table, m.wall.wallOpeningMask.value, 1]);
    let freed = 0;
    table.addEventListener('dispose', () => freed++);
    m.dispose();
    s.dispose();
    expect(freed).toBe(0);
    c.setWall({ openings: null });
    expect([freed, c.wall.wallOpenings.value, c.defines!.WALL_OPENINGS]).toEqual([1, null, undefined]);
    // JSON keeps the rectangles as laid; createWall lays them again.
    const json = JSON.parse(JSON.stringify(wallMaterial({ seed: 3, colors: 5, maxLine: 3, openings: laid }).toJSON())) as { userData: { stochasticWall: { openings: object[] } } };
    expect(json.userData.stochasticWall.openings).toEqual(JSON.parse(JSON.stringify(laid.openings)));
    // A wall laid around none draws as none.
    expect(wallMaterial({ openings: createWall({ openings: [] }) }).defines!.WALL_OPENINGS).toBeUndefined();
    expect(() => wallMaterial({ seed: 4, colors: 5, maxLine: 3, openings: laid })).toThrow('openings was laid on a wall of seed 3, colors 5, maxLine 3, but wallMaterial draws seed 4, colors 5, maxLine 3: lay it with the same options');
    expect(() => wallMaterial({ openings: { openings: [] } as never })).toThrow(/^openings takes a wall createWall laid around openings .*, got an object$/);
    // On a tileable wall the openings repeat: createTileableWall lays them, with the period drawn.
    expect(() => wallShaderMaterial({ seed: 3, colors: 5, maxLine: 3, openings: laid, tileable: { width: 8, height: 6 } })).toThrow('openings on a tileable wall of 8 x 6 cells repeat with it: lay them with createTileableWall({ width: 8, height: 6, seed, colors, maxLine, openings }) and pass that wall as openings (and as tileable)');
    const tile = createTileableWall({ width: 8, height: 6, seed: 3, colors: 5, maxLine: 3, openings: [{ x0: 1, y0: 1, x1: 2.5, y1: 3 }] });
    const tiled = wallShaderMaterial({ seed: 3, colors: 5, maxLine: 3, openings: tile, tileable: tile });
    expect(tiled.defines).toMatchObject({ WALL_EDGE_MAP: 1, WALL_OPENINGS: 1 });
    expect(() => wallShaderMaterial({ seed: 3, colors: 5, maxLine: 3, openings: tile, tileable: { width: 8, height: 8 } })).toThrow('openings on a tileable wall of 8 x 8 cells repeat with it');
    expect(() => wallShaderMaterial({ seed: 3, colors: 5, maxLine: 3, openings: tile })).toThrow('openings was laid on a tileable wall (8 x 6 cells), but wallShaderMaterial draws the unbounded one: pass that wall as tileable too');
    // In TSL the table goes into the shader (three binds no texture of ours); the holes are three's mask.
    const node = wallNodeMaterial({ seed: 3, colors: 5, maxLine: 3, openings: laid });
    expect(node.maskNode).not.toBeNull();
    expect(node.setWall({ openings: null }).maskNode).toBeNull();
  });
});

describe('the wall point of picking', () => {
  it('wallWorldPoint projects along the axis nearest the normal, as the world mapping does', () => {
    const o = { scale: [4, 2] as [number, number], origin: [10, -3] as [number, number], shading: 'castle' as const };
    const a = presets.castle.aspect;
    // Each face of a box, both ways: the plane's point (u, v), its u signed by the normal.
    const faces: [{ x: number; y: number; z: number }, [number, number]][] = [
      [{ x: 0, y: 0, z: 1 }, [1, 2]],
      [{ x: 0.2, y: 0.1, z: -0.9 }, [-1, 2]],
      [{ x: 0.9, y: 0.1, z: 0.2 }, [-3, 2]],
      [{ x: -0.9, y: 0.1, z: 0.2 }, [3, 2]],
      [{ x: 0.1, y: 0.9, z: 0.2 }, [1, -3]],
      [{ x: 0.1, y: -0.9, z: 0.2 }, [1, 3]],
    ];
    for (const [n, [u, v]] of faces) expect(wallWorldPoint({ x: 1, y: 2, z: 3 }, n, o)).toEqual([10 + (u * 4) / a, -3 + v * 2]);
    expect(() => wallPoint({ x: 0, y: 0 }, { mapping: 'world' })).toThrow('wallPoint maps uv, but mapping is the string "world": use wallWorldPoint(point, normal, options)');
    expect(() => wallWorldPoint({ x: 0, y: 0, z: NaN }, { x: 0, y: 0, z: 1 })).toThrow('point.z must be a finite number, got NaN');
    // The core's brick there is the one picking names.
    const wall = createWall({ seed: 5 });
    expect(wall.brickAt(...wallWorldPoint({ x: 0.3, y: 0.6, z: 0 }, { x: 0, y: 0, z: 1 }, { seed: 5 })).id).toBe(wall.brickAt(...wallPoint({ x: 0.3, y: 0.6 }, { seed: 5 })).id);
  });

  it("wallMeshPoint takes a mesh's rotation and position off and keeps its scale: a point on a moved, turned, scaled box maps where the same point of the box at rest does under 'world'", () => {
    const o = { scale: [4, 2] as [number, number], origin: [10, -3] as [number, number], mapping: 'box' as const };
    const rest = { ...o, mapping: 'world' as const };
    // mulberry32: a seeded stream in [0, 1).
    let seed = 7;
    const random = () => {
      let t = (seed = (seed + 0x6d2b79f5) | 0);
      t = Math.imul(t ^ (t >>> 15), t | 1);
      t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
    for (let k = 0; k < 200; k++) {
      const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(6 * random(), 6 * random(), 6 * random()));
      const size = new THREE.Vector3(0.2 + 3 * random(), 0.2 + 3 * random(), 0.2 + 3 * random());
      const mesh = new THREE.Object3D();
      mesh.position.set(100 * random() - 50, 100 * random() - 50, 100 * random() - 50);
      mesh.quaternion.copy(q);
      mesh.scale.copy(size);
      mesh.updateMatrixWorld();
      // A point of the unit box's face (a random one of six), its normal, and the same at rest scaled.
      const axis = k % 3, sign = k % 6 < 3 ? 1 : -1;
      const local = new THREE.Vector3(random() - 0.5, random() - 0.5, random() - 0.5).setComponent(axis, 0.5 * sign);
      const normal = new THREE.Vector3().setComponent(axis, sign);
      const world = local.clone().applyMatrix4(mesh.matrixWorld), worldNormal = normal.clone().applyQuaternion(q);
      const got = wallMeshPoint(world, worldNormal, mesh.matrixWorld, o);
      const want = wallWorldPoint(local.clone().multiply(size), normal, rest);
      expect(got[0]).toBeCloseTo(want[0], 9);
      expect(got[1]).toBeCloseTo(want[1], 9);
      // The matrix as its elements, or as a Babylon Matrix's m, gives the same.
      expect(wallMeshPoint(world, worldNormal, mesh.matrixWorld.elements, o)).toEqual(got);
      expect(wallMeshPoint(world, worldNormal, { m: Float64Array.from(mesh.matrixWorld.elements) }, o)).toEqual(got);
    }
    // At rest, 'box' is 'world'.
    expect(wallMeshPoint({ x: 1, y: 2, z: 3 }, { x: 0.2, y: 0.1, z: -0.9 }, new THREE.Matrix4(), o)).toEqual(wallWorldPoint({ x: 1, y: 2, z: 3 }, { x: 0.2, y: 0.1, z: -0.9 }, rest));
    // Each function says which one a mapping takes.
    expect(() => wallWorldPoint({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 1 }, o)).toThrow('wallWorldPoint maps world points, but mapping is the string "box": use wallMeshPoint(point, normal, mesh.matrixWorld, options)');
    expect(() => wallPoint({ x: 0, y: 0 }, o)).toThrow('use wallMeshPoint(point, normal, mesh.matrixWorld, options)');
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 1 }, new THREE.Matrix4(), rest)).toThrow("wallMeshPoint maps the mesh's frame of mapping 'box' or 'cylinder', but mapping is the string \"world\": use wallWorldPoint(point, normal, options)");
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 1 }, [1, 2, 3] as never, o)).toThrow('wallMeshPoint: matrixWorld must be a world matrix (a three.js Matrix4, a Babylon Matrix, or 16 finite numbers, column-major), got');
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 1 }, new THREE.Matrix4().makeScale(1, 0, 1), o)).toThrow("wallMeshPoint: matrixWorld's column 1 is 0: a mesh scaled to nothing has no frame");
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 0 }, { x: 0, y: NaN, z: 1 }, new THREE.Matrix4(), o)).toThrow('normal.y must be a finite number, got NaN');
  });

  it("wallMeshPoint with mapping 'cylinder' lays the period once round the mesh's y axis: the angle from +z towards +x, its ends a period apart, so one brick either side of them", () => {
    const o = { mapping: 'cylinder' as const, scale: 3, origin: [5, -2] as [number, number], tileable: { width: 20, height: 12 }, seed: 4 };
    const mesh = new THREE.Object3D();
    mesh.position.set(1, 2, 3);
    mesh.rotation.set(0.2, -0.7, 0.1);
    mesh.scale.set(1.5, 2, 1.5);
    mesh.updateMatrixWorld();
    // A point of the column (radius 0.8 in the geometry) at angle t from +z towards +x, and height h.
    const at = (t: number, h: number) => {
      const local = new THREE.Vector3(0.8 * Math.sin(t), h, 0.8 * Math.cos(t));
      return wallMeshPoint(local.applyMatrix4(mesh.matrixWorld), new THREE.Vector3(0, 0, 1), mesh.matrixWorld, o);
    };
    const [x0, y0] = at(0, 0.25);
    expect(x0).toBeCloseTo(5, 12);
    // The height in the frame (the scale kept: 2 x 0.25) times scale.
    expect(y0).toBeCloseTo(-2 + 0.5 * 3, 12);
    expect(at(Math.PI / 2, 0)[0]).toBeCloseTo(5 + 5, 9);
    // Either side of the back, a period apart: the tileable wall's same brick.
    const [a, b] = [at(Math.PI - 1e-9, 0.4)[0], at(-Math.PI + 1e-9, 0.4)[0]];
    expect(a - b).toBeCloseTo(20, 6);
    const wall = createTileableWall({ width: 20, height: 12, seed: 4 });
    const [ba, bb] = [wall.brickAt(a, 1), wall.brickAt(b, 1)];
    expect([ba.x0 - 20, ba.x1 - 20, ba.y0]).toEqual([bb.x0, bb.x1, bb.y0].map((v, k) => (k < 2 ? expect.closeTo(v, 9) : v)));
    // The mapping needs its period, in the materials and here.
    expect(() => wallMaterial({ mapping: 'cylinder' })).toThrow("mapping 'cylinder' lays a tileable wall's period once round: give tileable, { width: cells round, height: cells up } (even numbers), or a createTileableWall wall");
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 1 }, { x: 0, y: 0, z: 1 }, new THREE.Matrix4(), { mapping: 'cylinder' })).toThrow("wallMeshPoint: mapping 'cylinder' lays a tileable wall's period once round: give the material's tileable option");
    expect(() => wallMeshPoint({ x: 0, y: 0, z: 1 }, { x: 0, y: 0, z: 1 }, new THREE.Matrix4(), { ...o, tileable: { width: 7, height: 4 } })).toThrow('tileable.width');
  });
});

describe('WallNodeMaterial (stochastic-wall/tsl)', () => {
  it('clones with uniforms and nodes of its own, the live values kept', () => {
    const m = wallNodeMaterial({ seed: 4, scale: [3, 2], mapping: 'triplanar', material: { roughness: 0.6 } });
    m.wall.origin.value.set(5, 6);
    m.wall.sharpness.value = 7;
    m.wall.shading[3]!.value.set(1, 2, 3, 4);
    const c = m.clone();
    expect(c).toBeInstanceOf(WallNodeMaterial);
    expect(c).toBeInstanceOf(MeshStandardNodeMaterial);
    expect(c.wall).not.toBe(m.wall);
    expect(c.wall.params).not.toBe(m.wall.params);
    expect(c.colorNode).not.toBe(m.colorNode);
    expect(c.wall.origin.value.toArray()).toEqual([5, 6]);
    expect(c.wall.scale.value.toArray()).toEqual([3, 2]);
    expect(c.roughness).toBe(0.6);
    // Every uniform holds the source's live value.
    const values = ({ shading, ...rest }: typeof m.wall) => uniformValues(rest).concat(shading.map((u, k) => [`shading ${k}`, u.value.toArray()]));
    expect(values(c.wall)).toEqual(values(m.wall));
    c.setWall({ seed: 8 });
    expect(c.wall.params.value.x).toBe(8);
    expect(m.wall.params.value.x).toBe(4);
  });

  it('takes a wall node material as its base, as /three does', () => {
    expect(wallNodeMaterialClass(WallNodeMaterial)).toBe(WallNodeMaterial);
    expect(wallNodeMaterial({ baseMaterial: WallNodeMaterial, seed: 3 }).wall.params.value.x).toBe(3);
    const base = wallNodeMaterial({ seed: 3, shading: 'magma', material: { roughness: 0.4 } });
    const m = wallNodeMaterial({ baseMaterial: base, seed: 5 });
    expect(m).toBeInstanceOf(WallNodeMaterial);
    expect((m as unknown as MeshStandardNodeMaterial).roughness).toBe(0.4);
    expect(m.wall.params.value.x).toBe(5);
    expect(m.wall).not.toBe(base.wall);
    expect(m.wallOptions).toEqual({ seed: 5 });
  });

  it('rebuilds its nodes when the features, the mapping or the tileable wall change, not for uniforms; other bases; a period too large to write in refused', () => {
    const m = wallNodeMaterial({ seed: 1 });
    const node = m.colorNode;
    m.setWall({ seed: 5, scale: 3 });
    expect(m.colorNode).toBe(node);
    m.setWall({ mapping: 'world' });
    expect(m.colorNode).not.toBe(node);
    const lambert = wallNodeMaterial({ baseMaterial: MeshLambertNodeMaterial });
    expect(lambert).toBeInstanceOf(MeshLambertNodeMaterial);
    expect(lambert.clone()).toBeInstanceOf(MeshLambertNodeMaterial);
    expect(() => wallNodeMaterial({ baseMaterial: THREE.MeshStandardMaterial as never })).toThrow(/^baseMaterial must be MeshStandardNodeMaterial/);
    // A tileable wall's edge map is written into the shader: a period of its own compiles nodes of its own, the same one none.
    const tiled = wallNodeMaterial({ seed: 2, tileable: { width: 8, height: 8 } });
    const tiledNode = tiled.colorNode;
    expect(tiledNode).not.toBe(wallNodeMaterial({ seed: 2 }).colorNode);
    tiled.setWall({ scale: 2 });
    expect(tiled.colorNode).toBe(tiledNode);
    tiled.setWall({ tileable: { width: 8, height: 12 } });
    expect(tiled.colorNode).not.toBe(tiledNode);
    expect(() => wallNodeMaterial({ tileable: { width: 130, height: 128 } })).toThrow('stochastic-wall/tsl: a 130 x 128 period has 4160 blocks, over the 4096 (a 128 x 128-cell period) an edge map written into the shader holds');
  });
});

describe('wallNodeViewMaterial', () => {
  it("draws a view with the wall's uniforms, and refuses a view it does not have and options it does not take, naming them", () => {
    const m = wallNodeViewMaterial({ seed: 6, view: 'bricks', mapping: 'world' });
    expect(m.wall.params.value.x).toBe(6);
    expect(m.colorNode).not.toBe(null);
    expect(m.maskNode ?? null).toBe(null);
    expect(wallNodeViewMaterial({ openings: createWall({ openings: [{ x0: 0, y0: 0, x1: 1, y1: 1 }] }) }).maskNode).not.toBe(null);
    expect(() => wallNodeViewMaterial({ view: 'lit' as never })).toThrow('view must be one of shaded, orientation, structure, bricks, uv, distance, albedo, height, normal, roughness, got the string "lit"');
    expect(() => wallNodeViewMaterial({ material: {} } as never)).toThrow('unknown option "material": wallNodeViewMaterial takes');
    expect(() => wallNodeViewMaterial({ seed: -1 })).toThrow(/^seed must be/);
  });
});

describe("what a game's code does to a wall material (three and TSL)", () => {
  /** What the tests below use of a wall material, either backend's. */
  type Made = { userData: Record<string, unknown>; clone(): { userData: Record<string, unknown> }; setWall(changes: object): { userData: Record<string, unknown> } };
  const factories: [string, (options?: object) => Made][] = [['wallMaterial', wallMaterial as (options?: object) => Made], ['wallNodeMaterial', wallNodeMaterial as (options?: object) => Made]];

  it("keeps the wall's defines when three's own parameters bring defines, and setWall puts them back", () => {
    const m = wallMaterial({ mapping: 'world', material: { defines: { FOO: 1 } } });
    expect(m.defines).toMatchObject({ FOO: 1, WALL_MAPPING: 1, WALL_ANTIALIAS: 1 });
    m.defines = { BAR: 2 };
    m.setWall({ seed: 3 });
    expect(m.defines).toMatchObject({ BAR: 2, WALL_MAPPING: 1, WALL_SAMPLES: 1 });
    const lambert = wallMaterial({ baseMaterial: THREE.MeshLambertMaterial, mapping: 'triplanar', material: { defines: { BAZ: 3 } } });
    expect(lambert.defines).toMatchObject({ BAZ: 3, WALL_MAPPING: 2 });
  });

  it('refuses null for samples, anisotropy and mapping, as for every option, in both factories and both setWalls', () => {
    for (const [name, make] of factories) {
      for (const field of ['samples', 'anisotropy', 'mapping'] as const) {
        const message = field === 'mapping' ? /mapping must be one of uv, world, triplanar, box, cylinder, got null/ : new RegExp(`${field} must be an integer in \\[1, ${field === 'samples' ? 32 : 16}\\], got null`);
        expect(() => make({ [field]: null } as never), `${name} ${field}`).toThrow(message);
        expect(() => make().setWall({ [field]: null } as never), `${name}.setWall ${field}`).toThrow(message);
      }
    }
  });

  it('writes no field of a polluted Object.prototype into its options, its JSON, its clone or its setWall', () => {
    const proto = Object.prototype as Record<string, unknown>;
    proto.tileable = { width: 8, height: 8 };
    try {
      for (const [, make] of factories) {
        const m = make({ seed: 2 });
        expect(m.userData.stochasticWall).toEqual({ seed: 2 });
        expect(Object.hasOwn(m.userData.stochasticWall as object, 'tileable')).toBe(false);
        expect(Object.hasOwn(m.clone().userData.stochasticWall as object, 'tileable')).toBe(false);
        expect(Object.hasOwn(m.setWall({ seed: 4 }).userData.stochasticWall as object, 'tileable')).toBe(false);
      }
      expect((wallMaterial({ seed: 2 }).wall.wallEdgeMap.value)).toBeNull();
    } finally {
      delete proto.tileable;
    }
  });

  it('copy() of what is not a material is a TypeError that says so', () => {
    expect(() => wallMaterial().copy(null as never)).toThrow(new TypeError('WallMaterial.copy takes a Material, got null'));
    expect(() => wallMaterial().copy({} as never)).toThrow(/WallMaterial\.copy takes a Material, got an object/);
    expect(() => wallNodeMaterial().copy(null as never)).toThrow(new TypeError('WallNodeMaterial.copy takes a NodeMaterial, got null'));
  });
});
