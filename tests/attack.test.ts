// Every exported function of the core and of stochastic-wall/three, against the same
// attack values: NaN, infinities, -0, huge and fractional numbers, strings, null,
// booleans, bigints, symbols, objects (a valueOf included), arrays, functions, getters
// that throw, Proxies whose traps throw, and `__proto__` keys. Each argument and each
// option field either takes the value (it is valid there) or refuses it with an Error
// naming the argument; no function answers for a value it coerced. Options are read as
// own properties only, so a polluted Object.prototype changes no default; the exported
// tables are frozen. (The renderer's methods and the element are held to the same in
// the browser tests; stochastic-wall/internals is not API and checks nothing.)
import { afterEach, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { colourOffset, createShading, createTileableWall, createWall, createWallPath, door, presets, SHADING_FEATURES, SHADING_FIELDS, type Wall } from '../src/index.js';
import { wallMaterial, wallPathColliders, wallPathGeometry, wallPathMesh, wallPoint, wallShaderMaterial, wallShadowMaterials, wallWorldColliders } from '../src/three.js';
import { VIEWS } from '../src/library/views.js';
import { DAPPING_KINDS, ALTERNATIVES } from '../src/internals.js';
import { chunks, libraryChunks } from '../src/glsl.js';
import { ATTACKS, NOT_OBJECTS, arrayProxy, is, isBelow, isInt, or, probe, protoKey, revoked, throwing, trapProxy } from './attacks.js';

/** probe(), as a test: nothing may go wrong. */
function attack(name: string, call: (v: unknown) => unknown, valid: (v: unknown) => boolean, values: unknown[] = ATTACKS): void {
  const wrong = probe(name, call, valid, values);
  expect(wrong, wrong.join('\n')).toEqual([]);
}

/** What `f` did: ok, or the error's message. */
function outcome(f: () => unknown): { ok: true } | { ok: false; message: string } {
  try {
    f();
    return { ok: true };
  } catch (e) {
    return { ok: false, message: (e as Error).message };
  }
}

const L = 2 ** 23;

describe('the core refuses every attack value, naming the argument', () => {
  const wall = createWall({ seed: 1 });
  const tileable = createTileableWall({ width: 8, height: 8 });
  for (const [label, w] of [['createWall', wall], ['createTileableWall', tileable]] as [string, Wall][]) {
    it(`${label}'s queries: h, v, tile, brick, brickAt, brickInto, bricksIn`, () => {
      for (const m of ['h', 'v', 'tile'] as const) {
        attack('i', (v) => w[m](v as number, 0), isInt(-L, L));
        attack('j', (v) => w[m](0, v as number), isInt(-L, L));
      }
      attack('i', (v) => w.brick(v as number, 0), isInt(-L - 1, L - 1));
      attack('j', (v) => w.brick(0, v as number), isInt(-L - 1, L - 1));
      attack('x', (v) => w.brickAt(v as number, 0.5), isBelow(L));
      attack('y', (v) => w.brickAt(0.5, v as number), isBelow(L));
      const out = w.brickAt(0, 0);
      attack('x', (v) => w.brickInto(v as number, 0.5, out), isBelow(L));
      // out: any object not frozen whose properties can be written (not a revoked Proxy, nor one whose traps throw).
      const writable = (v: unknown) => typeof v === 'object' && v !== null && v !== trapProxy && v !== revoked && !Object.isFrozen(v);
      // (Fresh objects: brickInto writes into the ones it takes.)
      const outs = [...ATTACKS.filter((v) => typeof v !== 'object' || v === null || v === trapProxy || v === revoked), {}, [], new Date(0), Object.create(null), Object.freeze(w.brickAt(0, 0)), Object.seal(w.brickAt(0, 0))];
      attack('out', (v) => w.brickInto(0.5, 0.5, v as never), writable, outs);
      // The region's corners: each in the domain, and x0 <= x1, y0 <= y1 (the others at 0, 0, 2, 2).
      for (const [k, name] of ['x0', 'y0', 'x1', 'y1'].entries()) {
        const call = (v: unknown) => w.bricksIn(...([0, 0, 2, 2].map((a, n) => (n === k ? v : a)) as [number, number, number, number]));
        const ordered = (v: unknown) => isBelow(L)(v) && (k < 2 ? (v as number) <= 2 && (v as number) > -1000 : (v as number) >= 0);
        attack(name, call, ordered, ATTACKS.filter((v) => !(typeof v === 'number' && Math.abs(v) >= 1000 && Number.isFinite(v))));
      }
      expect(() => w.bricksIn(2, 0, 1, 1)).toThrow('bricksIn needs x0 <= x1 and y0 <= y1');
    });
  }

  it('createWall and createTileableWall: the options object and each option', () => {
    attack('createWall', (v) => createWall(v as never), is(undefined), NOT_OBJECTS);
    for (const v of [{}, Object.create(null), Object.create({ maxLine: 9, seed: 7 })]) expect(createWall(v)).toMatchObject({ seed: 0, colors: 4, maxLine: 2 });
    expect(() => createWall(protoKey)).toThrow('unknown option "__proto__": createWall takes seed, colors, maxLine, openings, minPiece');
    attack('minPiece', (v) => createWall({ minPiece: v as number }), (v) => v === undefined || (typeof v === 'number' && v >= 0 && v <= 1));
    attack('openings', (v) => createWall({ openings: v as never }), (v) => v === undefined || (v !== trapProxy && v !== revoked && v !== arrayProxy && Array.isArray(v) && v.length === 0), NOT_OBJECTS.filter((v) => v !== undefined));
    for (const field of ['x0', 'y0', 'x1', 'y1'] as const) {
      const at = { x0: -5, y0: -5, x1: 5, y1: 5 };
      const inOrder = (v: unknown) => isBelow(2 ** 23)(v) && (field.endsWith('0') ? (v as number) < 5 : (v as number) > -5);
      attack(`openings[0].${field}`, (v) => createWall({ openings: [{ ...at, [field]: v }] }), inOrder);
    }
    attack('openings[0].kind', (v) => createWall({ openings: [{ x0: 0, y0: 0, x1: 1, y1: 1, kind: v as never }] }), is(undefined, 'hole', 'stone'));
    for (const field of ['x', 'y', 'width', 'height'] as const) {
      const ok = field === 'x' || field === 'y' ? isBelow(2 ** 23 - 4) : (v: unknown) => typeof v === 'number' && v > 0 && v <= 2 ** 20;
      attack(field, (v) => door({ x: 0, y: 0, width: 1, height: 2, [field]: v }), ok, ATTACKS.filter((v) => !(typeof v === 'number' && Math.abs(v) > 2 ** 22 && Math.abs(v) < 2 ** 23)));
    }
    expect(() => createWall(throwing as never)).toThrow('createWall: seed could not be read: boom');
    expect(() => createWall(trapProxy as never)).toThrow('createWall takes an options object; its keys could not be read: trap');
    expect(() => createWall(revoked as never)).toThrow(/createWall takes an options object; its keys could not be read/);
    attack('seed', (v) => createWall({ seed: v as number }), or(is(undefined), isInt(0, 2 ** 20)));
    attack('colors', (v) => createWall({ colors: v as number }), or(is(undefined), isInt(3, 64)));
    attack('maxLine', (v) => createWall({ maxLine: v as number }), or(is(undefined, Infinity), isInt(1, 2 ** 20)));
    attack('width', (v) => createTileableWall({ width: v as number, height: 8 }), (v) => isInt(4, 4096)(v) && (v as number) % 2 === 0);
    attack('height', (v) => createTileableWall({ width: 8, height: v as number }), (v) => isInt(4, 4096)(v) && (v as number) % 2 === 0);
    attack('maxLine', (v) => createTileableWall({ width: 8, height: 8, maxLine: v as number }), or(is(undefined, Infinity), isInt(1, 2 ** 20)));
    attack('createTileableWall', (v) => createTileableWall(v as never), () => false, NOT_OBJECTS.filter((v) => v !== undefined));
  });

  it('colourOffset', () => {
    attack('c', (v) => colourOffset(v as number, 4), isInt(0, 3));
    attack('colors', (v) => colourOffset(0, v as number), isInt(3, 64));
    expect(colourOffset(2, 4)).toBe(0.6);
  });

  it('createShading: the changes, every field, and the base', () => {
    attack('createShading', (v) => createShading(v as never), is(undefined), NOT_OBJECTS);
    for (const spec of SHADING_FIELDS) {
      const valid = spec.floats === 1 ? or(is(undefined), (v) => typeof v === 'number' && v >= spec.min && v <= spec.max) : is(undefined);
      attack(`shading.${spec.name}`, (v) => createShading({ [spec.name]: v }), valid);
    }
    attack('shading.palette[0]', (v) => createShading({ palette: [v as never] }), () => false);
    attack('shading.palette[0].color', (v) => createShading({ palette: [{ color: v as never, weight: 1 }] }), () => false);
    attack('shading.palette[0].weight', (v) => createShading({ palette: [{ color: [0, 0, 0], weight: v as number }] }), (v) => typeof v === 'number' && v > 0 && v <= 1000);
    attack('shading.mortarColor[1]', (v) => createShading({ mortarColor: [0, v as number, 0] }), (v) => typeof v === 'number' && v >= 0 && v <= 1);
    // A hole in a colour is not filled from Array.prototype.
    (Array.prototype as unknown as Record<number, number>)[1] = 0.5;
    try {
      // eslint-disable-next-line no-sparse-arrays
      expect(() => createShading({ mortarColor: [0, , 0] as never })).toThrow('shading.mortarColor[1] must be a number in [0, 1], got undefined');
    } finally {
      delete (Array.prototype as unknown as Record<number, number>)[1];
    }
    // A base that is no Shading: not an object, or one whose fields are missing, throw or trap.
    attack('base', (v) => createShading({}, v as never), () => false, [...ATTACKS.filter((v) => (typeof v !== 'object' || v === null) && v !== undefined), trapProxy, revoked]);
    attack('base.palette', (v) => createShading({}, v as never), () => false, [{}, [], new Date(0), protoKey]);
    expect(() => createShading({}, { ...presets.castle, jitter: 7 })).toThrow('base.jitter must be a number in [0, 1], got 7');
    expect(createShading({}, undefined)).toEqual(presets.castle);
  });

  it('takes any value fast-check makes where a number belongs only when it is one in range (property test)', () => {
    fc.assert(fc.property(fc.anything({ withBigInt: true, withDate: true, withMap: true, withSet: true, withTypedArray: true, withSparseArray: true, withNullPrototype: true }), (v) => {
      const r = outcome(() => wall.brickAt(v as number, 0.25));
      expect(r.ok).toBe(isBelow(L)(v));
      if (!r.ok) expect(r.message).toContain('x must be a finite number');
      const s = outcome(() => createWall({ colors: v as number }));
      expect(s.ok).toBe(v === undefined || isInt(3, 64)(v));
    }), { numRuns: 2000 });
  });
});

const scaleOk = (v: unknown) => typeof v === 'number' && v > 0 && v <= 2 ** 20;

describe('stochastic-wall/three refuses every attack value, naming the argument', () => {
  it('wallMaterial, wallShaderMaterial and wallPoint: each option', () => {
    for (const [name, make] of [['wallMaterial', wallMaterial], ['wallShaderMaterial', wallShaderMaterial]] as const) {
      attack(name, (v) => make(v as never), () => false, NOT_OBJECTS.filter((v) => v !== undefined));
      attack('scale', (v) => make({ scale: v as number }), or(is(undefined), scaleOk, (v) => v !== arrayProxy && v !== revoked && Array.isArray(v) && v.length === 2 && v.every(scaleOk)));
      attack('origin', (v) => make({ origin: v as never }), (v) => v === undefined || (v !== revoked && v !== arrayProxy && Array.isArray(v) && v.length === 2));
      attack('origin[0]', (v) => make({ origin: [v as number, 0] }), isInt(-L + 1, L - 1));
      attack('seed', (v) => make({ seed: v as number }), or(is(undefined), isInt(0, 2 ** 20)));
      // An object of no fields is the default look (an own-keyless object, a Date included); the rest are refused.
      attack('shading', (v) => make({ shading: v as never }), (v) => v === undefined || (typeof v === 'object' && v !== null && v !== revoked && v !== trapProxy && !Array.isArray(v) && Object.keys(v).length === 0));
    }
    // three's own parameters: any object whose fields can be read (three checks them).
    attack('material', (v) => wallMaterial({ material: v as never }), (v) => v === undefined || (typeof v === 'object' && v !== null && v !== trapProxy && v !== revoked && v !== throwing && !Array.isArray(v)), ATTACKS.filter((v) => v !== protoKey));
    attack('view', (v) => wallShaderMaterial({ view: v as never }), is(undefined));
    attack('wall material', (v) => wallShadowMaterials(v as never), () => false);
    const laid = createWall({ seed: 1 }), box = { min: { x: 0, y: 0, z: 0 }, max: { x: 1, y: 1, z: 1 } };
    attack('box', (v) => wallWorldColliders(laid, v as never, { mapping: 'world' }), () => false);
    attack('box.min', (v) => wallWorldColliders(laid, { min: v as never, max: box.max }, { mapping: 'world' }), () => false);
    attack('faces', (v) => wallWorldColliders(laid, box, { mapping: 'world', faces: v as never }), is(undefined));
    attack('uv', (v) => wallPoint(v as never), () => false, ATTACKS.filter((v) => typeof v !== 'object' || v === null));
    attack('uv.x', (v) => wallPoint(v as never), () => false, [{}, [], trapProxy, revoked]);
    attack('uv.x', (v) => wallPoint({ x: v as number, y: 0 }), (v) => typeof v === 'number' && Number.isFinite(v));
    attack('uv.y', (v) => wallPoint({ x: 0, y: v as number }), (v) => typeof v === 'number' && Number.isFinite(v));
    attack('scale', (v) => wallPoint({ x: 0.5, y: 0.5 }, { scale: v as number }), or(is(undefined), scaleOk, (v) => v !== arrayProxy && v !== revoked && Array.isArray(v) && v.length === 2 && v.every(scaleOk)));
    attack('origin', (v) => wallPoint({ x: 0.5, y: 0.5 }, { origin: v as never }), (v) => v === undefined || (v !== revoked && v !== arrayProxy && Array.isArray(v) && v.length === 2));
    expect(wallPoint({ x: 0.5, y: 0.25 }, { scale: 8, origin: [3, -2], seed: 4, maxLine: 3 })).toEqual([7, 0]);
  });
});

describe('walls along a path refuse every attack value, naming the argument', () => {
  const square = [[0, 0], [4, 0], [4, 4], [0, 4]] as [number, number][];
  const size = { height: 2, thickness: 0.4 };
  it('createWallPath: the path, each point, each option; the mesh and colliders of what is no wall path', () => {
    attack('path', (v) => createWallPath(v as never, size), () => false);
    attack('path[1]', (v) => createWallPath([[0, 0], v as never], size), (v) => v !== revoked && v !== arrayProxy && Array.isArray(v) && v.length === 2);
    attack('path[1][0]', (v) => createWallPath([[0, 0], [v as number, 1]], size), (v) => typeof v === 'number' && Math.abs(v) < 1e5);
    attack('createWallPath', (v) => createWallPath(square, v as never), () => false, NOT_OBJECTS);
    attack('height', (v) => createWallPath(square, { ...size, height: v as number }), (v) => typeof v === 'number' && v > 0 && v <= 1000);
    attack('thickness', (v) => createWallPath(square, { ...size, thickness: v as number }), (v) => typeof v === 'number' && v > 0 && v <= 1.5);
    attack('scale', (v) => createWallPath(square, { ...size, scale: v as number }), (v) => v === undefined || (typeof v === 'number' && v >= 0.5 && v <= 64));
    attack('closed', (v) => createWallPath(square, { ...size, closed: v as boolean }), is(undefined, true, false));
    attack('top', (v) => createWallPath(square, { ...size, top: v as never }), is(undefined));
    attack('openings', (v) => createWallPath(square, { ...size, openings: v as never }), (v) => v === undefined || (v !== revoked && v !== arrayProxy && Array.isArray(v) && v.length === 0));
    attack('openings[0]', (v) => createWallPath(square, { ...size, openings: [{ at: v as number, width: 1, top: 1 }] }), (v) => typeof v === 'number' && ((v >= 0.5 && v <= 3.3) || (v >= 4.7 && v <= 7.3) || (v >= 8.7 && v <= 11.5)));
    attack('wallPathMesh', (v) => wallPathMesh(v as never), () => false);
    attack('wallPathGeometry', (v) => wallPathGeometry(v as never), () => false);
    attack('wallPathColliders', (v) => wallPathColliders(v as never), () => false);
    attack('depth', (v) => wallPathColliders(createWallPath(square, size), { depth: v as number }), (v) => v === undefined || (typeof v === 'number' && v > 0 && v <= 0.4));
  });
});

describe('a polluted Object.prototype changes no default', () => {
  const polluted = { seed: 7, colors: 9, maxLine: Infinity, mortarWidth: 0.49, width: 6, height: 6, scale: 3, origin: [5, 5], shading: 'magma', view: 'uv', toneMap: 1, tileable: { width: 4, height: 4 }, mapping: 'world', sharpness: 9, baseMaterial: 1, depth: 3, gap: 1, mergeRows: true };
  afterEach(() => {
    for (const k of Object.keys(polluted)) delete (Object.prototype as Record<string, unknown>)[k];
  });
  it('createWall, createTileableWall, createShading and the three.js materials read own options only', () => {
    const before = { wall: createWall(), shading: createShading({}), material: wallShaderMaterial(), point: wallPoint({ x: 1, y: 1 }) };
    Object.assign(Object.prototype, polluted);
    expect(createWall()).toMatchObject({ seed: 0, colors: 4, maxLine: 2 });
    expect(createWall({})).toMatchObject({ seed: 0, colors: 4, maxLine: 2 });
    expect(createShading({})).toEqual(before.shading);
    expect(createShading({}).mortarWidth).toBe(presets.castle.mortarWidth);
    expect(createTileableWall({ width: 8, height: 8 })).toMatchObject({ seed: 0, colors: 4, maxLine: 2, width: 8, height: 8 });
    expect(() => createTileableWall({} as never)).toThrow('width must be an even integer');
    const m = wallShaderMaterial();
    expect([m.uniforms.wallScale!.value, m.uniforms.wallParams!.value.toArray(), m.defines]).toEqual([before.material.uniforms.wallScale!.value, before.material.uniforms.wallParams!.value.toArray(), before.material.defines]);
    expect(wallPoint({ x: 1, y: 1 })).toEqual(before.point);
  });
});

describe('exported tables are frozen', () => {
  it('SHADING_FIELDS, SHADING_FEATURES, presets, VIEWS, DAPPING_KINDS, ALTERNATIVES and the GLSL chunk tables cannot be changed', () => {
    for (const t of [SHADING_FIELDS, ...SHADING_FIELDS, SHADING_FEATURES, presets, presets.castle, presets.castle.palette, VIEWS, DAPPING_KINDS, ALTERNATIVES, ...ALTERNATIVES, chunks, libraryChunks]) expect(Object.isFrozen(t)).toBe(true);
    expect(() => ((SHADING_FIELDS[5] as { max: number }).max = 100)).toThrow(TypeError);
    expect(() => (SHADING_FIELDS as unknown[]).push({})).toThrow(TypeError);
    expect(() => createShading({ mortarWidth: 50 })).toThrow('shading.mortarWidth must be a number in [0, 0.5], got 50');
  });
});

describe('stochastic-wall/wgsl refuses every attack value, naming the argument', () => {
  it('withTileable: its options, and the wall in them', async () => {
    const { library, withTileable } = await import('../src/wgsl.js');
    attack('withTileable', (v) => withTileable(library, v as never), () => false);
    attack('wall', (v) => withTileable(library, { wall: v as never }), () => false);
    const wall = createTileableWall({ width: 8, height: 8 });
    attack('group', (v) => withTileable(library, { wall, group: v as number, binding: 0 }), isInt(0, 1023));
  });
});
