// bakeWallTextures: the wall's maps drawn into textures on the renderer a game already
// has (no second context), for a MeshStandardMaterial or any engine's material: albedo,
// normal, occlusion-roughness, height and emission of a region of cells, or of exactly
// one period of a tileable wall (seamless under RepeatWrapping). docs/THREE.md.
import {
  ClampToEdgeWrapping, FloatType, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, Mesh, MirroredRepeatWrapping, NoColorSpace, OrthographicCamera, PlaneGeometry, RedFormat,
  RepeatWrapping, Scene, SRGBColorSpace, Vector2, WebGLRenderTarget, type RenderTarget, type RenderTargetOptions, type Texture, type WebGLRenderer,
} from 'three';
import { formatValue } from '../core/check.js';
import { bakeAsyncOptions, bakeInSlices, bakeNow, bakeSettings, targetOptions, type BakeAsyncOptions, type BakedMap, type BakeOptions, type BakeParts } from '../materials/bake.js';
import { glSettled } from '../materials/settled.js';
import { bakeMaterial } from './material.js';
import { BAKED_GLSL as MAPS } from '../materials/fragment.js';
import { materialTileable } from '../tileable/option.js';

export type { BakeAsyncOptions, BakeOptions };

const THREE_CONSTANTS = { LinearFilter, LinearMipmapLinearFilter, RedFormat, FloatType, HalfFloatType, SRGBColorSpace, NoColorSpace, RepeatWrapping, ClampToEdgeWrapping, MirroredRepeatWrapping };

/** The textures of bakeWallTextures, each the texture of a render target on the renderer that baked it. */
export interface BakedWallTextures {
  /** The albedo, no light baked in (sRGB texels of three's linear albedo: what wallMaterial's diffuse colour is before occlusion); alpha 0 in the openings' holes, 1 elsewhere. */
  albedo: Texture;
  /** The tangent-space normal, in normalConvention. */
  normal: Texture;
  /** Occlusion (red, linear: as wallMaterial dims the light), roughness (green), metalness 0 (blue): three's aoMap and roughnessMap, glTF's occlusion-roughness-metallic. */
  roughness: Texture;
  /** The height in [0, 1] (red): 0 deep in the mortar. */
  height: Texture;
  /** The light emitted (magma's gap, stained glass), linear half floats: it passes 1. */
  emission: Texture;
  /** What three's normal map needs to tilt as much as wallMaterial's relief where the region is not square: Sx, Sy over their minimum (negative y for 'directx'). */
  normalScale: Vector2;
  /** MeshStandardMaterial parameters that draw the textures: map, normalMap, normalScale, roughnessMap, aoMap, emissiveMap, emissive white; alphaTest 0.5 where the wall has holes (0 where not). */
  parameters: { map: Texture; normalMap: Texture; normalScale: Vector2; roughnessMap: Texture; aoMap: Texture; emissiveMap: Texture; emissive: number; roughness: number; metalness: number; alphaTest: number };
  /** The render targets the maps were drawn into, by map: read one back (readRenderTargetPixels) to save its map as a file. */
  targets: Record<BakedMap, RenderTarget>;
  /** Frees the render targets behind the textures. */
  dispose(): void;
}

/** The parts of a bake of `options` on `renderer` (a WebGLRenderer, checked), and its texture size. */
function bakeParts(what: string, renderer: WebGLRenderer, options: BakeOptions | undefined) {
  if (typeof renderer !== 'object' || renderer === null || (renderer as { isWebGLRenderer?: boolean }).isWebGLRenderer !== true) {
    throw new TypeError(`${what} takes renderer, a three.js WebGLRenderer (WebGPURenderer draws stochastic-wall/tsl), got ${formatValue(renderer)}`);
  }
  const settings = bakeSettings(what, options, renderer.capabilities.maxTextureSize, materialTileable);
  const { width: w, height: h, material: m, normalY, normalScale: [nx, ny] } = settings;
  const anisotropy = renderer.capabilities.getMaxAnisotropy();
  const quad = new Mesh(new PlaneGeometry(2, 2));
  const parts: BakeParts<WebGLRenderTarget, Vector2> = {
    view: { scene: new Scene().add(quad), camera: new OrthographicCamera(-1, 1, 1, -1, 0, 1), quad },
    target: (map) => new WebGLRenderTarget(w, h, targetOptions(map, settings, anisotropy, THREE_CONSTANTS) as RenderTargetOptions),
    material: (map) => bakeMaterial(renderer, m, { WALL_NORMAL_Y: normalY }, `  WallFragment f = wallFragment();\n  WallSurface o = f.surface;\n  gl_FragColor = ${MAPS[map]};`),
    // Set once the target is allocated (with its levels), so only the last slice makes them: three r160 has no mipmapsAutoUpdate.
    mipmaps: (t, last) => void (t.texture.generateMipmaps = last && t.texture.minFilter === LinearMipmapLinearFilter),
    lost: () => (renderer.getContext().isContextLost() ? `${what}: the renderer's WebGL context is lost, so nothing can be drawn: bake again once the browser restores it (webglcontextrestored)` : null),
    normalScale: new Vector2(nx, ny),
    holes: m.openings !== null,
  };
  return { parts, size: [w, h] as [number, number] };
}

/**
 * Bakes the wall's maps of `cells` cells from `origin` (or one period of `tileable`)
 * into textures of `size` texels on `renderer` (a WebGLRenderer), now, in one draw a map:
 * mipmapped, anisotropic, wrapping as `wrap` says (RepeatWrapping for a tileable wall by
 * default). `parameters` dresses a
 * MeshStandardMaterial on a mesh whose UVs span [0, 1]^2 over the region. RangeError
 * naming a bad option; an Error on a lost context.
 */
export function bakeWallTextures(renderer: WebGLRenderer, options?: BakeOptions): BakedWallTextures {
  const { parts, size } = bakeParts('bakeWallTextures', renderer, options);
  return bakeNow<WebGLRenderTarget, Texture, Vector2>(renderer, size, parts);
}

/**
 * bakeWallTextures' textures, the same texel for texel, drawn in slices of about
 * `sliceMs` of GPU work each, waited for between slices: the game's frames go on while
 * a large bake draws (docs/THREE.md, "Baking without a pause"). Rejects with a
 * RangeError naming a bad option, or an Error on a lost context.
 */
export async function bakeWallTexturesAsync(renderer: WebGLRenderer, options?: BakeOptions & BakeAsyncOptions): Promise<BakedWallTextures> {
  const { slicing, rest } = bakeAsyncOptions('bakeWallTexturesAsync', options);
  const { parts, size } = bakeParts('bakeWallTexturesAsync', renderer, rest);
  return bakeInSlices<WebGLRenderTarget, Texture, Vector2>(renderer, size, parts, () => glSettled(renderer.getContext() as WebGL2RenderingContext), slicing);
}
