// bakeWallTextures: the wall's maps drawn into textures on the renderer a game already
// has (no second context), for a MeshStandardMaterial or any engine's material: albedo,
// normal, occlusion-roughness, height and emission of a region of cells, or of exactly
// one period of a tileable wall (seamless under RepeatWrapping). docs/THREE.md.
import {
  ClampToEdgeWrapping, FloatType, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, Mesh, NoColorSpace, OrthographicCamera, PlaneGeometry, RedFormat,
  RepeatWrapping, Scene, SRGBColorSpace, Vector2, WebGLRenderTarget, type RenderTarget, type RenderTargetOptions, type Texture, type WebGLRenderer,
} from 'three';
import { formatValue } from '../core/check.js';
import { bakeSettings, drawMaps, targetOptions, type BakedMap, type BakeOptions } from '../materials/bake.js';
import { bakeMaterial } from './material.js';
import { materialTileable } from '../tileable/option.js';

export type { BakeOptions };

const THREE_CONSTANTS = { LinearFilter, LinearMipmapLinearFilter, RedFormat, FloatType, HalfFloatType, SRGBColorSpace, NoColorSpace };

/** The textures of bakeWallTextures, each the texture of a render target on the renderer that baked it. */
export interface BakedWallTextures {
  /** The albedo, no light baked in (sRGB texels of three's linear albedo: what wallMaterial's diffuse colour is before occlusion). */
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
  /** MeshStandardMaterial parameters that draw the textures: map, normalMap, normalScale, roughnessMap, aoMap, emissiveMap, emissive white. */
  parameters: { map: Texture; normalMap: Texture; normalScale: Vector2; roughnessMap: Texture; aoMap: Texture; emissiveMap: Texture; emissive: number; roughness: number; metalness: number };
  /** The render targets the maps were drawn into, by map: read one back (readRenderTargetPixels) to save its map as a file. */
  targets: Record<BakedMap, RenderTarget>;
  /** Frees the render targets behind the textures. */
  dispose(): void;
}

/**
 * What each map writes, from the fragment's blended surface o. The albedo is written
 * linear (pow 2.2, as wallMaterial converts it) into an sRGB target, which encodes it;
 * the occlusion as wallMaterial dims the light (its display value to linear, and the
 * shortened mean normal), for three's aoMap.
 */
const MAPS: Record<BakedMap, string> = {
  albedo: 'vec4(pow(o.albedo, vec3(2.2)), 1.0)',
  normal: 'vec4(normalize(o.normal) * vec3(0.5, 0.5 * float(WALL_NORMAL_Y), 0.5) + 0.5, 1.0)',
  roughness: 'vec4(pow(o.occlusion, 2.2) * o.normalLength, o.roughness, 0.0, 1.0)',
  height: 'vec4(o.height, 0.0, 0.0, 1.0)',
  emission: 'vec4(pow(o.emission, vec3(2.2)), 1.0)',
};

/**
 * Bakes the wall's maps of `cells` cells from `origin` (or one period of `tileable`)
 * into textures of `size` texels on `renderer` (a WebGLRenderer): mipmapped, anisotropic,
 * RepeatWrapping for a tileable wall. `parameters` dresses a MeshStandardMaterial on a
 * mesh whose UVs span [0, 1]^2 over the region. RangeError naming a bad option.
 */
export function bakeWallTextures(renderer: WebGLRenderer, options?: BakeOptions): BakedWallTextures {
  if (typeof renderer !== 'object' || renderer === null || (renderer as { isWebGLRenderer?: boolean }).isWebGLRenderer !== true) {
    throw new TypeError(`bakeWallTextures takes renderer, a three.js WebGLRenderer (WebGPURenderer draws stochastic-wall/tsl), got ${formatValue(renderer)}`);
  }
  const { width: w, height: h, material: m, normalY, heightTexels: height, normalScale: [nx, ny] } = bakeSettings(options, renderer.capabilities.maxTextureSize, materialTileable);
  if (renderer.getContext().isContextLost()) throw new Error('bakeWallTextures: the renderer\'s WebGL context is lost, so nothing can be drawn: bake again once the browser restores it (webglcontextrestored)');
  const wrap = m.period ? RepeatWrapping : ClampToEdgeWrapping;
  const anisotropy = renderer.capabilities.getMaxAnisotropy();
  const quad = new Mesh(new PlaneGeometry(2, 2));
  const view = { scene: new Scene().add(quad), camera: new OrthographicCamera(-1, 1, 1, -1, 0, 1), quad };
  return drawMaps<WebGLRenderTarget, Texture, Vector2>(
    renderer,
    view,
    (map) => new WebGLRenderTarget(w, h, { ...(targetOptions(map, height, THREE_CONSTANTS) as RenderTargetOptions), wrapS: wrap, wrapT: wrap, anisotropy }),
    (map) => bakeMaterial(renderer, m, { WALL_NORMAL_Y: normalY }, `  WallFragment f = wallFragment();\n  WallSurface o = f.surface;\n  gl_FragColor = ${MAPS[map]};`),
    new Vector2(nx, ny),
  );
}
