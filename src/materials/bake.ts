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
}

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
}

/** The checked settings of a bake of `options`, textures at most `maxTexture` texels a side; RangeError naming a bad option. */
export function bakeSettings(options: BakeOptions | undefined, maxTexture: number, tileable: TileableOf): BakeSettings {
  const known = MATERIAL_KNOWN.filter((k) => k !== 'mapping' && k !== 'scale' && k !== 'sharpness');
  const { size, cells, normalConvention = 'opengl', height = 'half', ...wall } = checkOptions('bakeWallTextures', options, [...known, 'size', 'cells', 'normalConvention', 'height']);
  if (normalConvention !== 'opengl' && normalConvention !== 'directx') throw new RangeError(`normalConvention must be 'opengl' or 'directx', got ${formatValue(normalConvention)}`);
  if (height !== 'half' && height !== 'float') throw new RangeError(`height must be 'half' or 'float', got ${formatValue(height)}`);
  const [w, h] = sizeOption(size, maxTexture);
  const m = materialSettings('bakeWallTextures', wall, tileable);
  const [cw, ch] = cellsOption(cells, m.period);
  // The quad's UVs [0, 1]^2 span the region: cell heights per UV unit.
  const sx = cw * placement(wall).look.aspect, sy = ch, least = Math.min(sx, sy), normalY = normalConvention === 'opengl' ? 1 : -1;
  return { width: w, height: h, material: { ...m, scale: [sx, sy] }, normalY, heightTexels: height, normalScale: [sx / least, (normalY * sy) / least] };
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
}

/**
 * The render target options of `map`: mipmapped (but a 32-bit float height, which
 * WebGL2 cannot filter); the height in one float channel; the emission in half floats,
 * linear (magma's glow passes 1); the albedo in an sRGB target, the rest linear.
 */
export function targetOptions(map: BakedMap, heightTexels: 'half' | 'float', c: TargetConstants) {
  const float = map === 'height', mipmaps = !(float && heightTexels === 'float');
  return {
    depthBuffer: false,
    generateMipmaps: mipmaps,
    minFilter: mipmaps ? c.LinearMipmapLinearFilter : c.LinearFilter,
    magFilter: c.LinearFilter,
    ...(float ? { format: c.RedFormat, type: heightTexels === 'float' ? c.FloatType : c.HalfFloatType } : {}),
    ...(map === 'emission' ? { type: c.HalfFloatType } : {}),
    colorSpace: map === 'albedo' ? c.SRGBColorSpace : c.NoColorSpace,
  };
}

/** A three.js renderer of either kind, as a bake uses it (this module imports no three.js). */
export interface BakeRenderer<T> {
  getRenderTarget(): T | null;
  setRenderTarget(target: T | null): void;
  render(scene: never, camera: never): void;
}

/**
 * Draws each of BAKED_MAPS with `material(map)` on `quad` into `target(map)`, the
 * renderer's own target restored after (and the quad's geometry freed); the maps'
 * textures, their normalScale, the MeshStandardMaterial parameters that draw them, the
 * targets by map, and a dispose of them. A failed bake frees the targets it made.
 */
export function drawMaps<T extends { texture: X; dispose(): void }, X, V>(
  renderer: BakeRenderer<T>,
  view: { scene: object; camera: object; quad: { material: unknown; geometry: { dispose(): void } } },
  target: (map: BakedMap) => T,
  material: (map: BakedMap) => { dispose(): void },
  normalScale: V,
) {
  const previous = renderer.getRenderTarget();
  const targets: Partial<Record<BakedMap, T>> = {};
  const made = () => Object.values(targets) as T[];
  try {
    const textures = Object.fromEntries(BAKED_MAPS.map((map) => {
      const t = (targets[map] = target(map)), m = material(map);
      view.quad.material = m;
      renderer.setRenderTarget(t);
      renderer.render(view.scene as never, view.camera as never);
      m.dispose();
      return [map, t.texture];
    })) as Record<BakedMap, X>;
    const { albedo, normal, roughness, emission } = textures;
    return {
      ...textures, normalScale,
      parameters: { map: albedo, normalMap: normal, normalScale, roughnessMap: roughness, aoMap: roughness, emissiveMap: emission, emissive: 0xffffff, roughness: 1, metalness: 0 },
      targets: targets as Record<BakedMap, T>,
      dispose: () => made().forEach((t) => t.dispose()),
    };
  } catch (e) {
    made().forEach((t) => t.dispose());
    throw e;
  } finally {
    renderer.setRenderTarget(previous);
    view.quad.geometry.dispose();
  }
}
