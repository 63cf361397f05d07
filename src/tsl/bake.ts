// bakeWallTextures for WebGPURenderer (both backends): the maps of stochastic-wall/three's
// bakeWallTextures, with the same options and textures, drawn by the node functions into
// render targets of the renderer passed in; a tileable wall's period too, seamless.
import {
  ClampToEdgeWrapping, FloatType, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, Mesh, MeshBasicNodeMaterial, MirroredRepeatWrapping, NoBlending, NoColorSpace, OrthographicCamera, PlaneGeometry,
  RedFormat, RenderTarget, RepeatWrapping, Scene, SRGBColorSpace, Vector2, type Node, type RenderTargetOptions, type Texture, type WebGPURenderer,
} from 'three/webgpu';
import { float, normalize, pow, select, vec3, vec4 } from 'three/tsl';
import { formatValue } from '../core/check.js';
import { bakeAsyncOptions, bakeInSlices, bakeNow, bakeSettings, targetOptions, type BakeAsyncOptions, type BakedMap, type BakeOptions, type BakeParts, type BakeRenderer } from '../materials/bake.js';
import { glSettled } from '../materials/settled.js';
import type { MaterialSettings } from '../materials/options.js';
import type { BakedWallTextures } from '../three/bake.js';
import { compileKey, newUniforms, tslTileable, wallSurfaceNodes, writeUniforms, type WallNodeUniforms, type WallSurfaceNodes } from './material.js';

export type { BakeAsyncOptions, BakeOptions, BakedWallTextures };

const TSL_CONSTANTS = { LinearFilter, LinearMipmapLinearFilter, RedFormat, FloatType, HalfFloatType, SRGBColorSpace, NoColorSpace, RepeatWrapping, ClampToEdgeWrapping, MirroredRepeatWrapping };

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

/** The node materials a bake on a renderer draws with, by what they compile, and their uniforms: a bake of the same kind again builds and compiles nothing. */
const bakers = new WeakMap<object, Map<string, { uniforms: WallNodeUniforms; materials: Partial<Record<BakedMap, MeshBasicNodeMaterial>> }>>();

/** The node material drawing `map` of settings `m` on `renderer`, kept for the next bake of the same kind, its uniforms written with `m`; its dispose() keeps it. */
function bakeMaterial(renderer: object, m: MaterialSettings, normalY: number, map: BakedMap): MeshBasicNodeMaterial {
  let kept = bakers.get(renderer);
  if (!kept) bakers.set(renderer, (kept = new Map()));
  const key = `${compileKey(m)} ${normalY}`;
  let baker = kept.get(key);
  if (!baker) kept.set(key, (baker = { uniforms: newUniforms(m), materials: {} }));
  else writeUniforms(baker.uniforms, m);
  let material = baker.materials[map];
  if (!material) {
    material = baker.materials[map] = new MeshBasicNodeMaterial();
    const surface = wallSurfaceNodes(baker.uniforms, m);
    const colour = MAPS[map](surface, normalY) as Node<'vec3'>;
    // A wall's holes are alpha 0 in the albedo (as stochastic-wall/three's bake): written as is, not blended, not made opaque.
    if (map === 'albedo' && surface.hole) {
      material.colorNode = vec4(colour, select(surface.hole, float(0), float(1)));
      material.transparent = true;
      material.blending = NoBlending;
    } else material.colorNode = colour;
    material.toneMapped = false;
    material.fog = false;
    material.dispose = () => {};
  }
  return material;
}

/** What three's WebGPURenderer keeps of its backend, read by a bake: the device (WebGPU) or the context (WebGL2). */
interface Backend {
  isWebGPUBackend?: boolean;
  device?: { queue: { onSubmittedWorkDone(): Promise<void> }; lost: Promise<unknown> };
  gl?: WebGL2RenderingContext;
}

/** The devices a bake has seen lost: three flags no device destroyed, nor any where a game replaced its onDeviceLost. */
const lostDevices = new WeakSet<object>(), watched = new WeakSet<object>();

/** Whether `backend`'s device or context is lost as far as is known now (three's flag `lost`, a loss seen since a bake first watched the device). */
function isLost(backend: Backend, lost: boolean | undefined): boolean {
  const device = backend.device;
  if (device && !watched.has(device)) {
    watched.add(device);
    void device.lost.then(() => lostDevices.add(device));
  }
  return lost === true || (device !== undefined && lostDevices.has(device)) || backend.gl?.isContextLost() === true;
}

/** The parts of a bake of `options` on `renderer` (a WebGPURenderer, checked and initialised), and its texture size. */
function bakeParts(what: string, renderer: WebGPURenderer, options: BakeOptions | undefined) {
  const r = renderer as { isWebGPURenderer?: boolean; initialized?: boolean; _isDeviceLost?: boolean; backend?: Backend } | null;
  if (typeof r !== 'object' || r === null || r.isWebGPURenderer !== true) throw new TypeError(`${what} takes renderer, a three.js WebGPURenderer (WebGLRenderer bakes with stochastic-wall/three), got ${formatValue(renderer)}`);
  if (r.initialized !== true) throw new Error(`${what}: the WebGPURenderer is not initialised yet: await renderer.init() first`);
  const settings = bakeSettings(what, options, MAX_TEXTURE, (input, wall, who) => tslTileable(input, null, wall, who));
  const { width: w, height: h, material: m, normalY, normalScale: [nx, ny] } = settings;
  // As stochastic-wall/three's: the renderer's most (16 on WebGPU).
  const anisotropy = (renderer as { getMaxAnisotropy?: () => number }).getMaxAnisotropy?.() ?? 16;
  // WebGPURenderer samples a render target's texture with its rows from the top (as
  // WebGPU counts them), on both backends: drawn from the top, the region then reads
  // upright at the UVs that sample it. Measured: upright, the baked plane was the
  // material's picture upside down.
  const geometry = new PlaneGeometry(2, 2);
  const uvs = geometry.getAttribute('uv');
  for (let k = 0; k < uvs.count; k++) uvs.setY(k, 1 - uvs.getY(k));
  const quad = new Mesh(geometry);
  const backend = r.backend ?? {};
  const parts: BakeParts<RenderTarget, Vector2> = {
    view: { scene: new Scene().add(quad), camera: new OrthographicCamera(-1, 1, 1, -1, 0, 1), quad },
    target: (map) => new RenderTarget(w, h, targetOptions(map, settings, anisotropy, TSL_CONSTANTS) as RenderTargetOptions),
    material: (map) => bakeMaterial(renderer, m, normalY, map),
    mipmaps: (t, last) => void (t.texture.mipmapsAutoUpdate = last),
    lost: () => (isLost(backend, r._isDeviceLost) ? `${what}: the renderer's GPU device is lost, so nothing can be drawn: bake again on a new WebGPURenderer` : null),
    normalScale: new Vector2(nx, ny),
    holes: m.openings !== null,
  };
  const settled = () => (backend.isWebGPUBackend && backend.device ? backend.device.queue.onSubmittedWorkDone() : backend.gl ? glSettled(backend.gl) : Promise.resolve());
  return { parts, size: [w, h] as [number, number], settled };
}

/**
 * Bakes the wall's maps of `cells` cells from `origin` into textures of `size` texels on
 * `renderer` (a WebGPURenderer, initialised: await renderer.init() first), now,
 * mipmapped: the textures and `parameters` of stochastic-wall/three's bakeWallTextures,
 * for a MeshStandardNodeMaterial or any node material. RangeError naming a bad option;
 * an Error on a lost device.
 */
export function bakeWallTextures(renderer: WebGPURenderer, options?: BakeOptions): BakedWallTextures {
  const { parts, size } = bakeParts('bakeWallTextures', renderer, options);
  return bakeNow<RenderTarget, Texture, Vector2>(renderer as unknown as BakeRenderer<RenderTarget>, size, parts);
}

/**
 * bakeWallTextures' textures, the same texel for texel, drawn in slices of about
 * `sliceMs` of GPU work each, waited for between slices (docs/THREE.md, "Baking without
 * a pause"). Rejects with a RangeError naming a bad option, or an Error on a lost device.
 */
export async function bakeWallTexturesAsync(renderer: WebGPURenderer, options?: BakeOptions & BakeAsyncOptions): Promise<BakedWallTextures> {
  const { slicing, rest } = bakeAsyncOptions('bakeWallTexturesAsync', options);
  const { parts, size, settled } = bakeParts('bakeWallTexturesAsync', renderer, rest);
  return bakeInSlices<RenderTarget, Texture, Vector2>(renderer as unknown as BakeRenderer<RenderTarget>, size, parts, settled, slicing);
}
