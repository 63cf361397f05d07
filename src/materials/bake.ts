// What both bakeWallTextures take (stochastic-wall/three on WebGLRenderer,
// stochastic-wall/tsl on WebGPURenderer): the options, checked once for both, and what a
// bake of them draws. No three.js import (docs/THREE.md, "Baked maps").
import { checkInteger, checkNumber, checkOptions, formatValue, ownElements } from '../core/check.js';
import { MATERIAL_KNOWN, materialSettings, placement, type MaterialSettings, type TileableOf, type WallMaterialOptions } from './options.js';

/** Options of bakeWallTextures: the wall's (no mapping, scale or sharpness: the textures map the region onto UV [0, 1]^2) and the textures'. */
export interface BakeOptions extends Omit<WallMaterialOptions, 'mapping' | 'scale' | 'sharpness'> {
  /** Texels across and up, integers in [1, the renderer's largest texture], or one number for both; default 512. */
  size?: number | readonly [number, number] | undefined;
  /** Cells across and up from origin, numbers in (0, 2^20]; default 16 x 16, and one period (its only value) for a tileable wall. */
  cells?: readonly [number, number] | undefined;
  /** The normal map's green axis: 'opengl' (+y up the texture, three's; default) or 'directx' (flipped). */
  normalConvention?: 'opengl' | 'directx' | undefined;
  /** The height texture's texels: 'half' (16-bit float, mipmapped; default) or 'float' (32-bit, not mipmapped). */
  height?: 'half' | 'float' | undefined;
  /**
   * How the textures wrap past [0, 1]: 'repeat', 'clamp' or 'mirror'; default 'repeat' for
   * a tileable wall, 'clamp' otherwise. Set it here: a baked texture is a render target's,
   * whose wrapping three sets once (docs/THREE.md, "Wrapping").
   */
  wrap?: BakeWrap | undefined;
}

/** How a baked texture wraps. */
export type BakeWrap = 'repeat' | 'clamp' | 'mirror';

function sizeOption(size: unknown, max: number): [number, number] {
  if (size === undefined || typeof size === 'number') {
    const s = checkInteger('size', size ?? 512, 1, max);
    return [s, s];
  }
  const wh = ownElements('size', size);
  if (!wh || wh.length !== 2) throw new RangeError(`size must be an integer or [width, height], got ${formatValue(size)}`);
  return [checkInteger('size[0]', wh[0], 1, max), checkInteger('size[1]', wh[1], 1, max)];
}

function cellsOption(cells: unknown, period: { width: number; height: number } | null): [number, number] {
  if (cells === undefined) return period ? [period.width, period.height] : [16, 16];
  const wh = ownElements('cells', cells);
  if (!wh || wh.length !== 2) throw new RangeError(`cells must be [width, height], two numbers, got ${formatValue(cells)}`);
  const c = wh.map((v, k) => checkNumber(`cells[${k}]`, v, undefined, (x) => x > 0 && x <= 2 ** 20, '(0, 1048576]')) as [number, number];
  if (period && (c[0] !== period.width || c[1] !== period.height)) throw new RangeError(`cells must be the tileable wall's period [${period.width}, ${period.height}] (one period tiles seamlessly), got ${formatValue(cells)}`);
  return c;
}

/** A bake's checked settings: the texture size, the wall's settings with the quad's UVs spanning the region, the normal's green sign, the height's texels, and three's normalScale for the region. */
export interface BakeSettings {
  width: number;
  height: number;
  material: MaterialSettings;
  /** 1 for 'opengl', -1 for 'directx'. */
  normalY: number;
  heightTexels: 'half' | 'float';
  /**
   * What three's normal map needs to tilt as much as the wall's relief where the region
   * is not square in cell heights: (Sx, Sy) over their minimum, y negated for 'directx'.
   */
  normalScale: [number, number];
  wrap: BakeWrap;
}

/** The options a bake takes: the material's but the mapping's, and the textures'. */
const BAKE_KNOWN = [...MATERIAL_KNOWN.filter((k) => k !== 'mapping' && k !== 'scale' && k !== 'sharpness'), 'size', 'cells', 'normalConvention', 'height', 'wrap'];

/** The checked settings of a bake of `options`, textures at most `maxTexture` texels a side; RangeError naming a bad option. */
export function bakeSettings(what: string, options: BakeOptions | undefined, maxTexture: number, tileable: TileableOf): BakeSettings {
  const { size, cells, normalConvention = 'opengl', height = 'half', wrap, ...wall } = checkOptions(what, options, BAKE_KNOWN);
  if (wrap !== undefined && wrap !== 'repeat' && wrap !== 'clamp' && wrap !== 'mirror') throw new RangeError(`wrap must be 'repeat', 'clamp' or 'mirror', got ${formatValue(wrap)}`);
  if (normalConvention !== 'opengl' && normalConvention !== 'directx') throw new RangeError(`normalConvention must be 'opengl' or 'directx', got ${formatValue(normalConvention)}`);
  if (height !== 'half' && height !== 'float') throw new RangeError(`height must be 'half' or 'float', got ${formatValue(height)}`);
  const [w, h] = sizeOption(size, maxTexture);
  // A bake draws the wall's maps face on: a view's parallax (checked) has nothing to move there.
  const { defines: { WALL_PARALLAX: _, ...defines }, ...settings } = materialSettings(what, wall, tileable);
  const m = { ...settings, parallax: 0, defines };
  const [cw, ch] = cellsOption(cells, m.period);
  // The quad's UVs [0, 1]^2 span the region: cell heights per UV unit.
  const sx = cw * placement(wall).look.aspect, sy = ch, least = Math.min(sx, sy), normalY = normalConvention === 'opengl' ? 1 : -1;
  return { width: w, height: h, material: { ...m, scale: [sx, sy] }, normalY, heightTexels: height, normalScale: [sx / least, (normalY * sy) / least], wrap: wrap ?? (m.period ? 'repeat' : 'clamp') };
}

/** The maps a bake draws, in order. */
const BAKED_MAPS = ['albedo', 'normal', 'roughness', 'height', 'emission'] as const;
/** One of BAKED_MAPS. */
export type BakedMap = (typeof BAKED_MAPS)[number];

/** three's texture constants a bake's targets take: both 'three' and 'three/webgpu' export these, each for its renderer. */
export interface TargetConstants {
  LinearFilter: number;
  LinearMipmapLinearFilter: number;
  RedFormat: number;
  FloatType: number;
  HalfFloatType: number;
  SRGBColorSpace: string;
  NoColorSpace: string;
  RepeatWrapping: number;
  ClampToEdgeWrapping: number;
  MirroredRepeatWrapping: number;
}

/**
 * The render target options of `map`: mipmapped (but a 32-bit float height, which
 * WebGL2 cannot filter) and anisotropic (`anisotropy`: the renderer's most); the height
 * in one float channel; the emission in half floats, linear (magma's glow passes 1); the
 * albedo in an sRGB target, the rest linear; wrapping as `wrap` says.
 */
export function targetOptions(map: BakedMap, s: Pick<BakeSettings, 'heightTexels' | 'wrap'>, anisotropy: number, c: TargetConstants) {
  const float = map === 'height', mipmaps = !(float && s.heightTexels === 'float');
  const wrap = s.wrap === 'repeat' ? c.RepeatWrapping : s.wrap === 'mirror' ? c.MirroredRepeatWrapping : c.ClampToEdgeWrapping;
  return {
    depthBuffer: false,
    wrapS: wrap,
    wrapT: wrap,
    anisotropy,
    generateMipmaps: mipmaps,
    minFilter: mipmaps ? c.LinearMipmapLinearFilter : c.LinearFilter,
    magFilter: c.LinearFilter,
    ...(float ? { format: c.RedFormat, type: s.heightTexels === 'float' ? c.FloatType : c.HalfFloatType } : {}),
    ...(map === 'emission' ? { type: c.HalfFloatType } : {}),
    colorSpace: map === 'albedo' ? c.SRGBColorSpace : c.NoColorSpace,
  };
}

/** A three.js renderer of either kind, as a bake uses it (this module imports no three.js). */
export interface BakeRenderer<T> {
  getRenderTarget(): T | null;
  setRenderTarget(target: T | null): void;
  render(scene: never, camera: never): void;
  autoClear: boolean;
  compileAsync(scene: never, camera: never): Promise<unknown>;
}

/** A render target as a bake draws into it: its texture, its scissor rectangle, and a dispose. */
export interface BakeTarget<X> {
  texture: X;
  scissor: { set(x: number, y: number, width: number, height: number): unknown };
  scissorTest: boolean;
  dispose(): void;
}

/** What a bake draws with on one renderer: each map's target and material (its uniforms written), and the renderer's way to hold a target's mipmaps until its last slice. */
export interface BakeParts<T, V> {
  view: { scene: object; camera: object; quad: { material: unknown; geometry: { dispose(): void } } };
  target(map: BakedMap): T;
  /** The material of `map`, uniforms written for this bake (called before each slice: a bake of the same kind may have drawn between two). */
  material(map: BakedMap): { dispose(): void };
  /** Whether the texture's mipmaps are made after the next draw (only the last slice of a map makes them). */
  mipmaps(target: T, last: boolean): void;
  /** A refusal when the renderer can draw nothing (a lost context or device); null when it can. */
  lost(): string | null;
  normalScale: V;
  /** The wall has holes (openings): the albedo's alpha is 0 there, and `parameters` alpha-tests it. */
  holes: boolean;
}

/** What a bake yields between slices: the share of its texels drawn, and, where it has just set a map's material, a compileAsync of its programs for that map's target (the next slice would compile them, blocking). */
export interface BakeStep {
  done: number;
  compile: (() => Promise<unknown>) | null;
}

/** Throws the renderer's refusal where it can draw nothing. */
function refuseLost(parts: { lost(): string | null }): void {
  const lost = parts.lost();
  if (lost) throw new Error(lost);
}

/** What a bake returns (BakedWallTextures in stochastic-wall/three's words). */
export type Baked<T, X, V> = Record<BakedMap, X> & {
  normalScale: V;
  parameters: { map: X; normalMap: X; normalScale: V; roughnessMap: X; aoMap: X; emissiveMap: X; emissive: number; roughness: number; metalness: number; alphaTest: number };
  targets: Record<BakedMap, T>;
  dispose(): void;
};

/**
 * The slices of a bake: each map drawn into its target in bands of rows (a row in runs of
 * texels when `texels()` is under a row), `texels()` asked before each slice (Infinity:
 * a whole map, with no scissor). The quad covers the whole target in every slice, so a
 * texel's UV and derivatives, and so its value, do not depend on the slices. The
 * renderer's own target is put back after each slice (a game renders between them); a
 * lost renderer is refused before each. A bake that fails or is abandoned (return())
 * frees the targets it made; the quad's geometry is freed at the end either way.
 */
export function* bakeSlices<T extends BakeTarget<X>, X, V>(renderer: BakeRenderer<T>, size: [number, number], parts: BakeParts<T, V>, texels: () => number): Generator<BakeStep, Baked<T, X, V>, void> {
  const [w, h] = size, all = w * h * BAKED_MAPS.length;
  const targets: Partial<Record<BakedMap, T>> = {};
  let finished = false;
  try {
    for (const [k, map] of BAKED_MAPS.entries()) {
      const t = (targets[map] = parts.target(map));
      refuseLost(parts);
      parts.view.quad.material = parts.material(map);
      const compile = () => {
        const previous = renderer.getRenderTarget();
        // Compiled for the target it draws into (its colour space and format are in the program).
        renderer.setRenderTarget(t);
        try {
          return renderer.compileAsync(parts.view.scene as never, parts.view.camera as never);
        } finally {
          renderer.setRenderTarget(previous);
        }
      };
      yield { done: (k * w * h) / all, compile };
      for (let x = 0, y = 0; y < h; ) {
        refuseLost(parts);
        const n = Math.max(1, Math.floor(texels()));
        const rows = x === 0 && n >= w ? Math.min(h - y, Math.floor(n / w)) : 0;
        const [sx, sy, sw, sh] = rows > 0 ? [0, y, w, rows] : [x, y, Math.min(w - x, n), 1];
        t.scissor.set(sx, sy, sw, sh);
        t.scissorTest = sw < w || sh < h;
        [x, y] = sx + sw < w ? [sx + sw, sy] : [0, sy + sh];
        const m = parts.material(map);
        parts.view.quad.material = m;
        const previous = renderer.getRenderTarget(), clear = renderer.autoClear;
        try {
          renderer.setRenderTarget(t);
          parts.mipmaps(t, y >= h);
          // WebGPU clears a whole target at a pass's start, scissor or not: the slices drawn before would go.
          renderer.autoClear = false;
          renderer.render(parts.view.scene as never, parts.view.camera as never);
        } finally {
          renderer.autoClear = clear;
          renderer.setRenderTarget(previous);
        }
        if (y >= h) {
          t.scissorTest = false;
          m.dispose();
        }
        yield { done: ((k * h + y) * w + x) / all, compile: null };
      }
    }
    const textures = Object.fromEntries(BAKED_MAPS.map((map) => [map, targets[map]!.texture])) as Record<BakedMap, X>;
    const { albedo, normal, roughness, emission } = textures;
    const made = targets as Record<BakedMap, T>;
    finished = true;
    return {
      ...textures, normalScale: parts.normalScale,
      parameters: { map: albedo, normalMap: normal, normalScale: parts.normalScale, roughnessMap: roughness, aoMap: roughness, emissiveMap: emission, emissive: 0xffffff, roughness: 1, metalness: 0, alphaTest: parts.holes ? 0.5 : 0 },
      targets: made,
      dispose: () => Object.values(made).forEach((t) => t.dispose()),
    };
  } finally {
    if (!finished) (Object.values(targets) as T[]).forEach((t) => t.dispose());
    parts.view.quad.geometry.dispose();
  }
}

/** A bake drawn now, one slice a map: bakeWallTextures. */
export function bakeNow<T extends BakeTarget<X>, X, V>(renderer: BakeRenderer<T>, size: [number, number], parts: BakeParts<T, V>): Baked<T, X, V> {
  const slices = bakeSlices<T, X, V>(renderer, size, parts, () => Infinity);
  for (;;) {
    const s = slices.next();
    if (s.done) return s.value;
  }
}

/** What bakeWallTexturesAsync takes besides bakeWallTextures' options. */
export interface BakeAsyncOptions {
  /** Milliseconds of GPU work a slice aims at, in (0, 1000]; default 8: a frame drawn between two slices waits at most about that long for the bake. */
  sliceMs?: number | undefined;
  /** Aborting it stops the bake after the slice in flight: the promise rejects with the signal's reason and the targets made so far are freed. */
  signal?: AbortSignal | undefined;
  /** Called after each slice with the share of the texels drawn, in (0, 1]. */
  onProgress?: ((done: number) => void) | undefined;
}

/** The first slice's texels: small enough for any GPU, so the bake learns the GPU's pace before it draws much. */
const FIRST_SLICE = 64 * 64;

/** `options` split into bakeWallTexturesAsync's own fields, checked, and the bake's options. */
export function bakeAsyncOptions(what: string, options: (BakeOptions & BakeAsyncOptions) | undefined): { slicing: BakeAsyncOptions & { sliceMs: number }; rest: BakeOptions } {
  const { sliceMs, signal, onProgress, ...rest } = checkOptions(what, options, [...BAKE_KNOWN, 'sliceMs', 'signal', 'onProgress']);
  const ms = checkNumber('sliceMs', sliceMs, 8, (v) => v > 0 && v <= 1000, '(0, 1000]');
  if (signal !== undefined && (typeof signal !== 'object' || signal === null || typeof (signal as { aborted?: unknown }).aborted !== 'boolean')) throw new TypeError(`signal must be an AbortSignal, got ${formatValue(signal)}`);
  if (onProgress !== undefined && typeof onProgress !== 'function') throw new TypeError(`onProgress must be a function, got ${formatValue(onProgress)}`);
  return { slicing: { sliceMs: ms, signal, onProgress }, rest };
}

/**
 * A bake drawn in slices, each waited for on the GPU (`settled`) before the next, so a
 * frame the game draws meanwhile waits for one slice at most: each slice's texels are the
 * last one's scaled by sliceMs over the time it took (at most doubled), from FIRST_SLICE.
 * A map's programs compile with compileAsync, which blocks no frame where the browser
 * compiles in parallel. bakeWallTexturesAsync.
 */
export async function bakeInSlices<T extends BakeTarget<X>, X, V>(
  renderer: BakeRenderer<T>, size: [number, number], parts: BakeParts<T, V>, settled: () => Promise<void>, slicing: BakeAsyncOptions & { sliceMs: number },
): Promise<Baked<T, X, V>> {
  let texels = FIRST_SLICE;
  const slices = bakeSlices<T, X, V>(renderer, size, parts, () => texels);
  try {
    for (;;) {
      if (slicing.signal?.aborted) throw slicing.signal.reason;
      const start = performance.now();
      const s = slices.next();
      if (s.done) return s.value;
      if (s.value.compile) {
        await s.value.compile();
        continue;
      }
      await settled();
      const ms = Math.max(performance.now() - start, 0.05);
      texels = Math.max(64, Math.min(2 * texels, Math.round((texels * slicing.sliceMs) / ms)));
      slicing.onProgress?.(s.value.done);
    }
  } finally {
    slices.return(undefined as never);
  }
}
