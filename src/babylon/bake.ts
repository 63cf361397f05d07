// The wall's maps baked into Babylon.js render target textures, on the engine a game
// already has: the same region, maps and texels as stochastic-wall/three's
// bakeWallTextures (the same options, settings and GLSL: materials/bake.ts,
// materials/fragment.ts), drawn as full-screen passes (docs/BABYLON.md).
import { EffectRenderer, EffectWrapper } from '@babylonjs/core/Materials/effectRenderer.pure.js';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture.js';
// The full-screen pass's vertex shader, registered in Babylon's shader store (else fetched from a server).
import '@babylonjs/core/Shaders/postprocess.vertex.js';
import { Constants } from '@babylonjs/core/Engines/constants.js';
import type { Scene } from '@babylonjs/core/scene.js';
import { formatValue } from '../core/check.js';
import { bakeSettings, type BakedMap, type BakeOptions } from '../materials/bake.js';
import { BAKED_GLSL } from '../materials/fragment.js';
import { materialTileable } from '../tileable/option.js';
import { constantCode, SHADING_SLOTS, wallGlsl } from './plugin.js';

/** The textures of bakeWallTextures, each a RenderTargetTexture of the scene that baked it. */
export interface BabylonBakedTextures {
  /** The albedo, no light baked in (an sRGB texture of the linear albedo); alpha 0 in the openings' holes, 1 elsewhere. */
  albedo: RenderTargetTexture;
  /** The tangent-space normal, in normalConvention (OpenGL's by default: +y up the texture). */
  normal: RenderTargetTexture;
  /** Occlusion (red, linear), roughness (green), metalness 0 (blue). */
  roughness: RenderTargetTexture;
  /** The height in [0, 1] (red, half or full floats): 0 deep in the mortar. */
  height: RenderTargetTexture;
  /** The light emitted (magma's gap, stained glass), linear half floats: it passes 1. */
  emission: RenderTargetTexture;
  /** The normal map's tilt where the region is not square in cell heights: Sx, Sy over their minimum (negative y for 'directx'). */
  normalScale: [number, number];
  /** Frees the textures. */
  dispose(): void;
}

const MAPS: readonly BakedMap[] = ['albedo', 'normal', 'roughness', 'height', 'emission'];

/** The full-screen pass that draws `map` of the wall whose constant code, features and defines are given. */
function bakeFragment(map: BakedMap, code: string, features: number, defines: Record<string, number>): string {
  const lines = Object.entries(defines).map(([k, v]) => `#define ${k} ${v}`).join('\n');
  return `precision highp float;
precision highp int;
${lines}
uniform vec3 wallParams;
uniform vec2 wallOrigin;
uniform vec2 wallScale;
uniform float wallSharpness;
uniform vec4 wallShading[${SHADING_SLOTS}];
varying vec2 vUV;
#define vWallUv vUV
${code}
${wallGlsl(features)}
void main(void) {
  WallFragment f = wallFragment();
  WallSurface o = f.surface;
  gl_FragColor = ${BAKED_GLSL[map]};
}`;
}

/**
 * Bakes the wall's maps of `cells` cells from `origin` (or one period of `tileable`) into
 * textures of `size` texels on `scene`'s engine (Babylon's WebGL2 Engine): albedo, normal,
 * occlusion-roughness-metalness, height and emission, mipmapped (but a 32-bit height),
 * wrapping as `wrap` says (wrap for a tileable wall by default), texel for texel what
 * stochastic-wall/three's bakeWallTextures gives. RangeError naming a bad option.
 */
export async function bakeWallTextures(scene: Scene, options?: BakeOptions): Promise<BabylonBakedTextures> {
  const engine = scene?.getEngine?.();
  if (!engine) throw new TypeError(`bakeWallTextures takes a Babylon.js Scene, got ${formatValue(scene)}`);
  const s = bakeSettings('bakeWallTextures', options, engine.getCaps().maxTextureSize, materialTileable);
  const m = s.material;
  const defines = { ...m.defines, WALL_MAPPING: 0, WALL_NORMAL_Y: s.normalY };
  const code = constantCode(m);
  const renderer = new EffectRenderer(engine);
  const wrap = s.wrap === 'repeat' ? Constants.TEXTURE_WRAP_ADDRESSMODE : s.wrap === 'mirror' ? Constants.TEXTURE_MIRROR_ADDRESSMODE : Constants.TEXTURE_CLAMP_ADDRESSMODE;
  const textures = {} as Record<BakedMap, RenderTargetTexture>;
  try {
    for (const map of MAPS) {
      const float = map === 'height', mipmaps = !(float && s.heightTexels === 'float');
      const type = float ? (s.heightTexels === 'float' ? Constants.TEXTURETYPE_FLOAT : Constants.TEXTURETYPE_HALF_FLOAT) : map === 'emission' ? Constants.TEXTURETYPE_HALF_FLOAT : Constants.TEXTURETYPE_UNSIGNED_BYTE;
      const format = float ? Constants.TEXTUREFORMAT_R : Constants.TEXTUREFORMAT_RGBA;
      const texture = new RenderTargetTexture(`wall ${map}`, { width: s.width, height: s.height }, scene, {
        generateMipMaps: mipmaps, type, format, generateDepthBuffer: false, samplingMode: mipmaps ? Constants.TEXTURE_TRILINEAR_SAMPLINGMODE : Constants.TEXTURE_BILINEAR_SAMPLINGMODE,
        // The albedo written linear into an sRGB texture, which encodes it (as three's bake does).
        useSRGBBuffer: map === 'albedo', gammaSpace: map === 'albedo',
      });
      texture.wrapU = texture.wrapV = wrap;
      texture.anisotropicFilteringLevel = 16;
      textures[map] = texture;
      const pass = new EffectWrapper({ engine, name: `wall ${map}`, fragmentShader: bakeFragment(map, code, m.defines.WALL_FEATURES!, defines), useShaderStore: false, uniformNames: ['wallParams', 'wallOrigin', 'wallScale', 'wallSharpness', 'wallShading'] });
      await new Promise<void>((done, fail) => {
        pass.effect.executeWhenCompiled(() => done());
        pass.effect.onErrorObservable.add((e) => fail(new Error(`bakeWallTextures: the ${map} pass did not compile: ${e.getCompilationError()}`)));
      });
      pass.onApplyObservable.add(() => {
        const e = pass.effect;
        e.setFloat3('wallParams', ...m.params);
        e.setFloat2('wallOrigin', ...m.origin);
        e.setFloat2('wallScale', ...m.scale);
        e.setFloat('wallSharpness', m.sharpness);
        e.setArray4('wallShading', m.shading as unknown as number[]);
      });
      renderer.render(pass, texture);
      if (mipmaps) engine.generateMipmaps(texture.getInternalTexture()!);
      pass.dispose();
    }
  } catch (e) {
    for (const t of Object.values(textures)) t.dispose();
    throw e;
  } finally {
    renderer.dispose();
  }
  return { ...textures, normalScale: s.normalScale, dispose: () => Object.values(textures).forEach((t) => t.dispose()) };
}
