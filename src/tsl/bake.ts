// bakeWallTextures for WebGPURenderer (both backends): the maps of stochastic-wall/three's
// bakeWallTextures, with the same options and textures, drawn by the node functions into
// render targets of the renderer passed in. No tileable wall: the WGSL library has no
// edge map (docs/THREE.md).
import {
  ClampToEdgeWrapping, FloatType, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, Mesh, MeshBasicNodeMaterial, NoColorSpace, OrthographicCamera, PlaneGeometry,
  RedFormat, RenderTarget, Scene, SRGBColorSpace, Vector2, type Node, type RenderTargetOptions, type Texture, type WebGPURenderer,
} from 'three/webgpu';
import { float, normalize, pow, vec3 } from 'three/tsl';
import { formatValue } from '../core/check.js';
import { bakeSettings, drawMaps, targetOptions, type BakedMap, type BakeOptions } from '../materials/bake.js';
import type { BakedWallTextures } from '../three/bake.js';
import { newUniforms, wallSurfaceNodes, type WallSurfaceNodes } from './material.js';
import { NO_TILEABLE } from './nodes.js';

export type { BakeOptions, BakedWallTextures };

const TSL_CONSTANTS = { LinearFilter, LinearMipmapLinearFilter, RedFormat, FloatType, HalfFloatType, SRGBColorSpace, NoColorSpace };

/** What each map writes (as stochastic-wall/three's bake: docs/THREE.md, "Baked maps"); the renderer encodes the sRGB target's output. */
const MAPS: Record<BakedMap, (s: WallSurfaceNodes, y: number) => Node> = {
  albedo: ({ columns: [c0] }: WallSurfaceNodes) => pow(c0.xyz, vec3(2.2)),
  normal: ({ columns: [, c1] }: WallSurfaceNodes, y: number) => normalize(c1.xyz).mul(vec3(0.5, 0.5 * y, 0.5)).add(0.5),
  roughness: ({ columns: [, c1, , c3] }: WallSurfaceNodes) => vec3(pow(c3.x, float(2.2)).mul(c3.y), c1.w, 0),
  height: ({ columns: [c0] }: WallSurfaceNodes) => vec3(c0.w, 0, 0),
  emission: ({ columns: [, , c2] }: WallSurfaceNodes) => pow(c2.xyz, vec3(2.2)),
};

/** The largest texture side WebGPU guarantees (maxTextureDimension2D), which WebGL2 devices also reach. */
const MAX_TEXTURE = 8192;

/**
 * Bakes the wall's maps of `cells` cells from `origin` into textures of `size` texels on
 * `renderer` (a WebGPURenderer, initialised: await renderer.init() first), mipmapped:
 * the textures and `parameters` of stochastic-wall/three's bakeWallTextures, for a
 * MeshStandardNodeMaterial or any node material. RangeError naming a bad option.
 */
export function bakeWallTextures(renderer: WebGPURenderer, options?: BakeOptions): BakedWallTextures {
  const r = renderer as { isWebGPURenderer?: boolean; initialized?: boolean } | null;
  if (typeof r !== 'object' || r === null || r.isWebGPURenderer !== true) throw new TypeError(`bakeWallTextures takes renderer, a three.js WebGPURenderer (WebGLRenderer bakes with stochastic-wall/three), got ${formatValue(renderer)}`);
  if (r.initialized !== true) throw new Error('bakeWallTextures: the WebGPURenderer is not initialised yet: await renderer.init() first');
  const { width: w, height: h, material: m, normalY, heightTexels, normalScale: [nx, ny] } = bakeSettings(options, MAX_TEXTURE, NO_TILEABLE);
  const surface = wallSurfaceNodes(newUniforms(m), m);
  // WebGPURenderer samples a render target's texture with its rows from the top (as
  // WebGPU counts them), on both backends: drawn from the top, the region then reads
  // upright at the UVs that sample it. Measured: upright, the baked plane was the
  // material's picture upside down.
  const geometry = new PlaneGeometry(2, 2);
  const uvs = geometry.getAttribute('uv');
  for (let k = 0; k < uvs.count; k++) uvs.setY(k, 1 - uvs.getY(k));
  const quad = new Mesh(geometry);
  const view = { scene: new Scene().add(quad), camera: new OrthographicCamera(-1, 1, 1, -1, 0, 1), quad };
  return drawMaps<RenderTarget, Texture, Vector2>(
    renderer,
    view,
    (map) => new RenderTarget(w, h, { ...(targetOptions(map, heightTexels, TSL_CONSTANTS) as RenderTargetOptions), wrapS: ClampToEdgeWrapping, wrapT: ClampToEdgeWrapping }),
    (map) => {
      const material = new MeshBasicNodeMaterial();
      material.colorNode = MAPS[map](surface, normalY) as Node<'vec3'>;
      material.toneMapped = false;
      material.fog = false;
      return material;
    },
    new Vector2(nx, ny),
  );
}
