// The wall materials of stochastic-wall/three (WebGLRenderer). A wall material is a
// class extending a three.js material (MeshStandardMaterial by default; Physical,
// Lambert, Phong, Toon on request) that owns its uniforms: clone() and copy() give a
// material drawing the same wall with uniforms of its own, and a user's onBeforeCompile
// runs after the wall's instead of replacing it (docs/THREE.md).
import {
  DataTexture, Material, MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MeshToonMaterial,
  FloatType, NearestFilter, RGBAFormat, RGBAIntegerFormat, ShaderMaterial, UnsignedByteType, Vector2, Vector3,
  type MeshStandardMaterialParameters, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import { checkOptions, formatValue } from '../core/check.js';
import { MATERIAL_KNOWN as KNOWN, materialSettings, type MaterialSettings, type WallMaterialOptions } from '../materials/options.js';
import { wallClasses, type BaseClass, type WallFields } from '../materials/class.js';
import { VIEWS, type WallView } from '../library/views.js';
import type { Period } from '../tileable/period.js';
import { materialTileable, tileableOption } from '../tileable/option.js';
import { openingsDefines } from '../library/openings.js';
import type { OpeningsTable } from '../core/table.js';
import { after, FRAGMENT_HEAD, VERTEX_BODY, VERTEX_HEAD } from './chunks.js';
import { shadowsFollow } from './shadows.js';

/**
 * The uniforms a wall material reads (`material.wall`): set `.value` to change the wall
 * live, or call `setWall` (which checks, and recompiles only when it must).
 */
export interface WallUniforms {
  /** (seed, colors, maxLine; 0: no limit). */
  wallParams: { value: Vector3 };
  /** The integer cell at the mapping's (0, 0). */
  wallOrigin: { value: Vector2 };
  /** Cell heights per unit along u and v. */
  wallScale: { value: Vector2 };
  /** The triplanar blend's power. */
  wallSharpness: { value: number };
  /** Parallax: the mortar's depth below the faces, cell heights (a change of steps needs setWall). */
  wallParallaxDepth: { value: number };
  /** packShading of the look (a look with the same features: its shading features are compiled in). */
  wallShading: { value: Float32Array };
  /** A tileable wall's edge map (3 RGBA8UI texels per 2 x 2 block), or null. */
  wallEdgeMap: { value: DataTexture | null };
  /** The tileable wall's period in blocks. */
  wallEdgeBlocks: { value: Vector2 };
  /** A laid wall's openings table (RGBA32F texels, core/table.ts), or null. */
  wallOpenings: { value: DataTexture | null };
  /** The table's hash slots less one. */
  wallOpeningMask: { value: number };
}

/** What every wall material adds to its three.js class: `setWall` changes uniforms when they carry the change, and recompiles when the dapping kind, the features, the mapping or the tileable wall change. */
export type WallMaterialFields = WallFields<WallUniforms>;

/**
 * Data textures shared by the uniforms of every material drawing the same thing (a
 * tileable wall's edge map, a laid wall's openings table), each freed on the GPU when the
 * last of them lets it go (another wall, or its material's dispose()): a 4096^2 period's
 * edge map is about 48 MiB.
 */
function sharedTextures<K extends object>(make: (key: K) => DataTexture) {
  const textures = new Map<K, { texture: DataTexture; users: Set<WallUniforms> }>();
  const held = new WeakMap<WallUniforms, K>();
  /** Lets go of the texture `u` holds; the last to let go frees it. */
  function release(u: WallUniforms): void {
    const key = held.get(u);
    if (!key) return;
    held.delete(u);
    const e = textures.get(key)!;
    e.users.delete(u);
    if (e.users.size === 0) {
      e.texture.dispose();
      textures.delete(key);
    }
  }
  /** The texture of `key` held by `u` (null: none), the one it held before let go. */
  function hold(u: WallUniforms, key: K | null): DataTexture | null {
    if (held.get(u) !== key) release(u);
    if (!key) return null;
    let e = textures.get(key);
    if (!e) textures.set(key, (e = { texture: make(key), users: new Set() }));
    e.users.add(u);
    held.set(u, key);
    return e.texture;
  }
  return { hold, release };
}

/** A data texture read by texelFetch only: nearest, no mipmaps, uploaded once. */
function fetchedTexture(texture: DataTexture, internalFormat: 'RGBA8UI' | 'RGBA32F'): DataTexture {
  texture.internalFormat = internalFormat;
  texture.magFilter = texture.minFilter = NearestFilter;
  texture.generateMipmaps = false;
  texture.needsUpdate = true;
  return texture;
}

/** Each tileable wall's edge map: 3 RGBA8UI texels per 2 x 2 block. */
const edgeMaps = sharedTextures((period: Period) => {
  const b = period.blocks;
  return fetchedTexture(new DataTexture(new Uint8Array(b.buffer, b.byteOffset, b.length), (3 * period.width) / 2, period.height / 2, RGBAIntegerFormat, UnsignedByteType), 'RGBA8UI');
});

/** Each laid wall's openings table (core/table.ts): RGBA32F texels. */
const openingsMaps = sharedTextures((table: OpeningsTable) => fetchedTexture(new DataTexture(table.data, table.width, table.height, RGBAFormat, FloatType), 'RGBA32F'));

/** Lets go of the shared textures `u` holds. */
function releaseTextures(u: WallUniforms): void {
  edgeMaps.release(u);
  openingsMaps.release(u);
}

/** New uniforms holding `m`. */
function newUniforms(m: MaterialSettings): WallUniforms {
  const u: WallUniforms = {
    wallParams: { value: new Vector3() }, wallOrigin: { value: new Vector2() }, wallScale: { value: new Vector2() },
    wallSharpness: { value: 0 }, wallParallaxDepth: { value: 0 }, wallShading: { value: new Float32Array(m.shading.length) }, wallEdgeMap: { value: null }, wallEdgeBlocks: { value: new Vector2() },
    wallOpenings: { value: null }, wallOpeningMask: { value: 0 },
  };
  writeUniforms(u, m);
  return u;
}

function writeUniforms(u: WallUniforms, m: MaterialSettings): void {
  u.wallParams.value.set(...m.params);
  u.wallOrigin.value.set(...m.origin);
  u.wallScale.value.set(...m.scale);
  u.wallSharpness.value = m.sharpness;
  u.wallParallaxDepth.value = m.parallax;
  u.wallShading.value.set(m.shading);
  u.wallEdgeMap.value = edgeMaps.hold(u, m.period);
  u.wallEdgeBlocks.value.set(m.period ? m.period.width / 2 : 1, m.period ? m.period.height / 2 : 1);
  u.wallOpenings.value = openingsMaps.hold(u, m.openings?.table ?? null);
  u.wallOpeningMask.value = m.openings ? m.openings.table.slots - 1 : 0;
}

/** The defines a material compiles: the settings' and its mapping, tileable wall and openings. */
function wallDefines(m: MaterialSettings): Record<string, number> {
  return { ...m.defines, WALL_MAPPING: m.mapping, ...(m.period ? { WALL_EDGE_MAP: 1 } : {}), ...openingsDefines(m.openings) };
}

/**
 * Makes `material` say, once, that it draws nothing under three's WebGPURenderer (which
 * ignores onBeforeCompile and ShaderMaterial) and that stochastic-wall/tsl is the one to
 * use. WebGPURenderer's node builder reads every material's `contextNode` before it
 * builds; WebGLRenderer never does, so a getter there tells the two apart.
 */
function sayWhenOnWebGPU(material: Material, what: string, draws: string, instead: string): void {
  let said = false;
  Object.defineProperty(material, 'contextNode', {
    configurable: true,
    get() {
      if (!said) {
        said = true;
        console.error(`stochastic-wall/three: ${what} is for WebGLRenderer; three's WebGPURenderer draws it ${draws}. Use ${instead} from stochastic-wall/tsl (the same options, both of WebGPURenderer's backends).`);
      }
      return null;
    },
  });
}

/**
 * The wall's part of onBeforeCompile: its uniforms, and its code in three's chunks. The
 * albedo is a display (sRGB) colour, as the palette gives it: to linear for three's
 * lighting; the occlusion and the shortened mean normal dim the diffuse light as wallLit's
 * do. Roughness only where the base has it (Standard, Physical).
 */
function patchShader(material: Material & WallMaterialFields, shader: WebGLProgramParametersWithUniforms): void {
  Object.assign(shader.uniforms, material.wall);
  let v = after(shader.vertexShader, '#include <common>', VERTEX_HEAD);
  shader.vertexShader = after(v, '#include <project_vertex>', VERTEX_BODY);
  let f = after(shader.fragmentShader, '#include <common>', FRAGMENT_HEAD);
  f = after(f, '#include <map_fragment>', 'WallFragment wall = wallFragment();\ndiffuseColor.rgb *= pow(wall.surface.albedo * wall.surface.occlusion, vec3(2.2)) * wall.surface.normalLength;');
  if (f.includes('#include <roughnessmap_fragment>')) f = after(f, '#include <roughnessmap_fragment>', 'roughnessFactor *= wall.surface.roughness;');
  f = after(f, '#include <normal_fragment_maps>', 'normal = wallPerturb(normal, -vViewPosition, wall);');
  f = after(f, '#include <emissivemap_fragment>', 'totalEmissiveRadiance += pow(wall.surface.emission, vec3(2.2));');
  shader.fragmentShader = after(f, '#include <dithering_fragment>', 'if (wallInHole(wall.at)) discard;');
}

/** The user's onBeforeCompile of each wall material, run after the wall's. */
const userHooks = new WeakMap<object, Material['onBeforeCompile']>();

/** onBeforeCompile of every wall material: the wall's patch, then the user's own. */
function compileWall(this: Material & WallMaterialFields, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer): void {
  patchShader(this, shader);
  userHooks.get(this)?.call(this, shader, renderer);
}

/** The wall classes over three's materials: defines patched into three's own shaders (materials/class.ts). */
const walls = /* @__PURE__ */ wallClasses<WallUniforms>({
  what: 'wallMaterial',
  className: 'WallMaterial',
  bases: [MeshStandardMaterial, MeshPhysicalMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshToonMaterial],
  root: Material,
  enumerable: true,
  tileable: (input, kept, wall, what) => (input === undefined ? null : tileableOption(input, kept, wall, what)),
  newUniforms,
  writeUniforms,
  copyUniforms(w, u) {
    w.wallParams.value.copy(u.wallParams.value);
    w.wallOrigin.value.copy(u.wallOrigin.value);
    w.wallScale.value.copy(u.wallScale.value);
    w.wallSharpness.value = u.wallSharpness.value;
    w.wallParallaxDepth.value = u.wallParallaxDepth.value;
    w.wallShading.value.set(u.wallShading.value);
    // The edge map and the openings follow the options, which the copy already has (sharedTextures).
    w.wallEdgeBlocks.value.copy(u.wallEdgeBlocks.value);
    w.wallOpeningMask.value = u.wallOpeningMask.value;
  },
  compileKey: (m) => JSON.stringify(wallDefines(m)),
  compiledIn: (material, m) => Object.entries(wallDefines(m)).every(([k, v]) => (material as unknown as Material).defines?.[k] === v),
  compile(material, m, previous) {
    // The base's own defines (and a user's) kept, the wall's replaced.
    const mine = previous ? wallDefines(previous) : {};
    const three = material as unknown as Material;
    const kept = Object.fromEntries(Object.entries(three.defines ?? {}).filter(([k]) => !(k in mine)));
    three.defines = { ...kept, ...wallDefines(m) };
    shadowsFollow(material);
  },
  made(cls) {
    Object.defineProperty(cls.prototype, 'onBeforeCompile', {
      configurable: true,
      get: () => compileWall,
      set(this: Material, f: unknown) {
        if (f !== null && typeof f !== 'function') throw new TypeError(`onBeforeCompile must be a function, got ${formatValue(f)}`);
        if (f) userHooks.set(this, f as Material['onBeforeCompile']);
        else userHooks.delete(this);
      },
    });
    Object.defineProperty(cls.prototype, 'customProgramCacheKey', {
      configurable: true,
      writable: true,
      value(this: Material) {
        const user = userHooks.get(this);
        return `stochastic-wall ${user ? user.toString() : ''}`;
      },
    });
  },
  created(material) {
    sayWhenOnWebGPU(material as unknown as Material, 'wallMaterial', 'as a plain white material', 'wallNodeMaterial');
    (material as unknown as Material).addEventListener('dispose', () => releaseTextures(material.wall));
  },
  copied(material, source) {
    const user = userHooks.get(source);
    if (user) userHooks.set(material, user);
    else if ((source as Partial<WallMaterialFields>).isWallMaterial) userHooks.delete(material);
  },
});

/** The wall material class extending `Base` (a three.js material class), made once per base. */
export function wallMaterialClass<B extends new () => Material>(Base: B): new (options?: WallMaterialOptions & { material?: object | undefined }) => InstanceType<B> & WallMaterialFields {
  return walls.classOf(Base as unknown as BaseClass) as unknown as new (options?: WallMaterialOptions & { material?: object | undefined }) => InstanceType<B> & WallMaterialFields;
}

/** A MeshStandardMaterial lit by three.js with the wall's albedo, roughness, normal and emission; `clone()` and `copy()` keep the wall (its own uniforms). */
export const WallMaterial = /* @__PURE__ */ wallMaterialClass(MeshStandardMaterial);
/** A WallMaterial (an instance of the class). */
export type WallMaterial = InstanceType<typeof WallMaterial>;

/** Options of wallMaterial: the wall's, three's own parameters (`material`) and the class to extend (`baseMaterial`). */
export interface WallMaterialParameters<M extends Material = MeshStandardMaterial> extends WallMaterialOptions {
  /** Any other parameters of the base material (three checks them). */
  material?: MeshStandardMaterialParameters | Record<string, unknown> | undefined;
  /** The material the wall patches: MeshStandardMaterial (default), MeshPhysicalMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshToonMaterial, a subclass, or an instance whose parameters are copied. */
  baseMaterial?: (new () => M) | M | undefined;
}

/**
 * A wall material: `baseMaterial`'s class (default MeshStandardMaterial) with the wall's
 * albedo, normal, emission and, where the base has it, roughness; `material` takes any
 * other parameters of the base. The uniforms are in `material.wall`. Throws RangeError
 * naming the field on bad options, TypeError on a base it cannot patch.
 */
export function wallMaterial<M extends Material = MeshStandardMaterial>(options?: WallMaterialParameters<M>): M & WallMaterialFields {
  return walls.create(options) as unknown as M & WallMaterialFields;
}

/** The vertex shader of the unlit wall materials: three's chunks for instancing, batching and the normal, then the wall's. */
const UNLIT_VERTEX = `#include <common>
#include <batching_pars_vertex>
${VERTEX_HEAD}
void main() {
  #include <batching_vertex>
  #include <beginnormal_vertex>
  #include <defaultnormal_vertex>
  #include <begin_vertex>
  #include <project_vertex>
  ${VERTEX_BODY}
}`;

/** An unlit ShaderMaterial of the wall with settings `m`, its fragment's main body `main` (after FRAGMENT_HEAD), and `defines` added. */
export function unlitWallMaterial(m: MaterialSettings, defines: Record<string, number>, main: string): ShaderMaterial {
  const u = newUniforms(m);
  const material = new ShaderMaterial({
    uniforms: { ...u },
    defines: { ...wallDefines(m), ...defines },
    vertexShader: UNLIT_VERTEX,
    fragmentShader: `${FRAGMENT_HEAD}\nvoid main() {\n${main}\n}`,
  });
  material.addEventListener('dispose', () => releaseTextures(u));
  uniformsOf.set(material, u);
  return material;
}
const uniformsOf = new WeakMap<ShaderMaterial, WallUniforms>();

/** The bake materials kept for each renderer, by what they compile: a bake of the same kind again compiles nothing. */
const bakers = new WeakMap<object, Map<string, ShaderMaterial>>();

/**
 * The unlit material a bake on `renderer` draws one map with (as unlitWallMaterial), kept
 * with its compiled program for the next bake of the same kind: its uniforms written
 * with `m`. Its `dispose()` lets go of its shared textures only (edge map, openings), and keeps the program.
 */
export function bakeMaterial(renderer: object, m: MaterialSettings, defines: Record<string, number>, main: string): ShaderMaterial {
  let kept = bakers.get(renderer);
  if (!kept) bakers.set(renderer, (kept = new Map()));
  const key = JSON.stringify([wallDefines(m), defines, main]);
  let material = kept.get(key);
  if (!material) {
    material = unlitWallMaterial(m, defines, main);
    const u = uniformsOf.get(material)!;
    material.dispose = () => void ((u.wallEdgeMap.value = edgeMaps.hold(u, null)), (u.wallOpenings.value = openingsMaps.hold(u, null)));
    kept.set(key, material);
  } else writeUniforms(uniformsOf.get(material)!, m);
  return material;
}

/**
 * An unlit ShaderMaterial drawing one of the renderer's views (VIEWS; default 'shaded')
 * where the mapping puts the wall (the projections blended for 'triplanar'); the uniforms
 * are in `material.uniforms`.
 */
export function wallShaderMaterial(options?: WallMaterialOptions & { view?: WallView }): ShaderMaterial {
  const { view = 'shaded', ...wall } = checkOptions('wallShaderMaterial', options, [...KNOWN, 'view']);
  if (!VIEWS.includes(view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  const material = unlitWallMaterial(materialSettings('wallShaderMaterial', wall, materialTileable), { WALL_VIEW: VIEWS.indexOf(view) }, `
  WallProjections at = wallProjections();
  vec3 colour = wallViewHere(WALL_VIEW, at);
  gl_FragColor = vec4(colour, 1.0);
  if (wallInHole(at)) discard;`);
  sayWhenOnWebGPU(material, 'wallShaderMaterial', 'black', 'wallNodeViewMaterial');
  return material;
}
