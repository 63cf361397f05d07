// The wall materials of stochastic-wall/three (WebGLRenderer). A wall material is a
// class extending a three.js material (MeshStandardMaterial by default; Physical,
// Lambert, Phong, Toon on request) that owns its uniforms: clone() and copy() give a
// material drawing the same wall with uniforms of its own, and a user's onBeforeCompile
// runs after the wall's instead of replacing it (docs/THREE.md).
import {
  DataTexture, Material, MeshLambertMaterial, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, MeshToonMaterial,
  NearestFilter, RGBAIntegerFormat, ShaderMaterial, UnsignedByteType, Vector2, Vector3,
  type MeshStandardMaterialParameters, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import { checkOptions, formatValue } from '../core/check.js';
import { MATERIAL_KNOWN as KNOWN, materialParameters, materialSettings, mergedOptions, type MaterialSettings, type TileableOf, type WallMaterialOptions } from '../materials/options.js';
import { VIEWS, type WallView } from '../library/views.js';
import type { Period } from '../tileable/period.js';
import { materialTileable, tileableOption } from '../tileable/option.js';
import { FRAGMENT_HEAD, VERTEX_BODY, VERTEX_HEAD } from './chunks.js';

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
  /** packShading of the look (a look with the same features: its shading features are compiled in). */
  wallShading: { value: Float32Array };
  /** A tileable wall's edge map (3 RGBA8UI texels per 2 x 2 block), or null. */
  wallEdgeMap: { value: DataTexture | null };
  /** The tileable wall's period in blocks. */
  wallEdgeBlocks: { value: Vector2 };
}

/** What every wall material adds to its three.js class. */
export interface WallMaterialFields {
  /** True on every wall material. */
  readonly isWallMaterial: true;
  /** The uniforms, its own (clone and copy make new ones). */
  readonly wall: WallUniforms;
  /** The wall options in force (setWall's merged changes). */
  readonly wallOptions: Readonly<WallMaterialOptions>;
  /** Changes the wall: `changes` over the options in force (undefined: the default); uniforms when they carry it, a recompile when the dapping kind, the features, the mapping or the tileable wall change. RangeError naming a bad field. */
  setWall(changes: WallMaterialOptions): this;
}

/** The three.js classes a wall material may extend. */
const BASES = [MeshStandardMaterial, MeshPhysicalMaterial, MeshLambertMaterial, MeshPhongMaterial, MeshToonMaterial] as const;
type BaseClass = new () => Material;

/** What a wall material owns beyond three's fields. */
interface WallState {
  options: WallMaterialOptions;
  defines: Record<string, number>;
  /** The tileable wall drawn: setWall keeps it while its period, seed, colors and maxLine stay. */
  period: Period | null;
  user: Material['onBeforeCompile'] | null;
}
const states = new WeakMap<Material, WallState>();
const stateOf = (m: Material): WallState => states.get(m)!;

/** The edge map of each tileable wall, shared by every material drawing it. */
const edgeMaps = new WeakMap<Period, DataTexture>();
function edgeMap(period: Period): DataTexture {
  let t = edgeMaps.get(period);
  if (!t) {
    const b = period.blocks;
    t = new DataTexture(new Uint8Array(b.buffer, b.byteOffset, b.length), (3 * period.width) / 2, period.height / 2, RGBAIntegerFormat, UnsignedByteType);
    t.internalFormat = 'RGBA8UI';
    t.magFilter = t.minFilter = NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    edgeMaps.set(period, t);
  }
  return t;
}

/** New uniforms holding `m`. */
function newUniforms(m: MaterialSettings): WallUniforms {
  const u: WallUniforms = {
    wallParams: { value: new Vector3() }, wallOrigin: { value: new Vector2() }, wallScale: { value: new Vector2() },
    wallSharpness: { value: 0 }, wallShading: { value: new Float32Array(m.shading.length) }, wallEdgeMap: { value: null }, wallEdgeBlocks: { value: new Vector2() },
  };
  writeUniforms(u, m);
  return u;
}

function writeUniforms(u: WallUniforms, m: MaterialSettings): void {
  u.wallParams.value.set(...m.params);
  u.wallOrigin.value.set(...m.origin);
  u.wallScale.value.set(...m.scale);
  u.wallSharpness.value = m.sharpness;
  u.wallShading.value.set(m.shading);
  u.wallEdgeMap.value = m.period && edgeMap(m.period);
  u.wallEdgeBlocks.value.set(m.period ? m.period.width / 2 : 1, m.period ? m.period.height / 2 : 1);
}

/** The defines a material compiles: the settings' and its mapping and tileable wall. */
function wallDefines(m: MaterialSettings): Record<string, number> {
  return { ...m.defines, WALL_MAPPING: m.mapping, ...(m.period ? { WALL_EDGE_MAP: 1 } : {}) };
}

/** The options as JSON can keep them (toJSON writes them to userData.stochasticWall): a tileable wall as its period. */
function plainOptions(o: WallMaterialOptions): WallMaterialOptions {
  const t = o.tileable;
  return t ? { ...o, tileable: { width: t.width, height: t.height } } : { ...o };
}

/**
 * Makes `material` say, once, that it draws nothing under three's WebGPURenderer (which
 * ignores onBeforeCompile and ShaderMaterial) and that stochastic-wall/tsl is the one to
 * use. WebGPURenderer's node builder reads every material's `contextNode` before it
 * builds; WebGLRenderer never does, so a getter there tells the two apart.
 */
function sayWhenOnWebGPU(material: Material, what: string, draws: string): void {
  let said = false;
  Object.defineProperty(material, 'contextNode', {
    configurable: true,
    get() {
      if (!said) {
        said = true;
        console.error(`stochastic-wall/three: ${what} is for WebGLRenderer; three's WebGPURenderer draws it ${draws}. Use wallNodeMaterial from stochastic-wall/tsl (the same options, both of WebGPURenderer's backends).`);
      }
      return null;
    },
  });
}

/** Splices `add` after `anchor` in `source`; throws when three's shader lacks it. */
function after(source: string, anchor: string, add: string): string {
  if (!source.includes(anchor)) throw new Error(`stochastic-wall/three: this three.js shader has no ${anchor}; the wall material needs it`);
  return source.replace(anchor, `${anchor}\n${add}`);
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
  shader.fragmentShader = after(f, '#include <emissivemap_fragment>', 'totalEmissiveRadiance += pow(wall.surface.emission, vec3(2.2));');
}

/** onBeforeCompile of every wall material: the wall's patch, then the user's own. */
function compileWall(this: Material & WallMaterialFields, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer): void {
  patchShader(this, shader);
  stateOf(this).user?.call(this, shader, renderer);
}

/** The wall classes made so far, one per base class. */
const classes = new WeakMap<BaseClass, BaseClass>();

/** The class of `base` or an instance's class, checked to be one the wall can patch. */
function baseClass(base: unknown): BaseClass {
  const cls = typeof base === 'function' ? base : base instanceof Material ? base.constructor : null;
  if (typeof cls !== 'function' || !BASES.some((b) => cls === b || cls.prototype instanceof b)) {
    throw new TypeError(`baseMaterial must be MeshStandardMaterial, MeshPhysicalMaterial, MeshLambertMaterial, MeshPhongMaterial or MeshToonMaterial (a class or an instance), got ${formatValue(base)}`);
  }
  return cls as BaseClass;
}

/** The wall material class extending `Base`, made once per base. */
export function wallMaterialClass<B extends BaseClass>(Base: B): new (options?: WallMaterialOptions & { material?: object | undefined }) => InstanceType<B> & WallMaterialFields {
  baseClass(Base);
  let cls = classes.get(Base);
  if (!cls) {
    const name = (Base as BaseClass) === MeshStandardMaterial ? 'WallMaterial' : `WallMaterial(${Base.name})`;
    const Wall = class extends (Base as BaseClass) {
      declare readonly isWallMaterial: true;
      declare readonly wall: WallUniforms;
      constructor(options?: WallMaterialOptions & { material?: object | undefined }) {
        super();
        const { material: params, ...wall } = checkOptions('wallMaterial', options, [...KNOWN, 'material']);
        const m = materialSettings('wallMaterial', wall, materialTileable);
        Object.defineProperty(this, 'wall', { value: newUniforms(m), enumerable: true });
        states.set(this, { options: {}, defines: {}, period: null, user: null });
        applySettings(this as unknown as Material & WallMaterialFields, wall, m);
        const defaults = 'roughness' in this ? { roughness: 1, metalness: 0 } : {};
        this.setValues({ ...defaults, ...materialParameters<object>(params, Base.name) } as Record<string, unknown>);
        sayWhenOnWebGPU(this, 'wallMaterial', 'as a plain white material');
      }
      get wallOptions(): Readonly<WallMaterialOptions> {
        return stateOf(this).options;
      }
      setWall(changes: WallMaterialOptions): this {
        const { options, period } = stateOf(this);
        const next = mergedOptions(options, changes);
        // A period built again only when something it depends on changed.
        const keep: TileableOf = (input, wall, what) => (input === undefined ? null : tileableOption(input, period, wall, what));
        applySettings(this as unknown as Material & WallMaterialFields, next, materialSettings('setWall', next, keep));
        return this;
      }
      override copy(source: Material): this {
        super.copy(source);
        const from = states.get(source);
        const me = stateOf(this);
        if (from) {
          const u = (source as Material & WallMaterialFields).wall, w = this.wall;
          // The live values, whether setWall or a hand on `.value` put them there.
          w.wallParams.value.copy(u.wallParams.value);
          w.wallOrigin.value.copy(u.wallOrigin.value);
          w.wallScale.value.copy(u.wallScale.value);
          w.wallSharpness.value = u.wallSharpness.value;
          w.wallShading.value.set(u.wallShading.value);
          w.wallEdgeMap.value = u.wallEdgeMap.value;
          w.wallEdgeBlocks.value.copy(u.wallEdgeBlocks.value);
          me.options = { ...from.options };
          me.defines = { ...from.defines };
          me.period = from.period;
          me.user = from.user;
        }
        // Three's copy resets defines (Standard, Physical): the wall's go back on top.
        this.defines = { ...this.defines, ...me.defines };
        this.userData.stochasticWall = plainOptions(me.options);
        return this;
      }
      override customProgramCacheKey(): string {
        const user = stateOf(this).user;
        return `stochastic-wall ${user ? user.toString() : ''}`;
      }
    };
    Object.defineProperty(Wall, 'name', { value: name });
    Object.defineProperty(Wall.prototype, 'isWallMaterial', { value: true });
    Object.defineProperty(Wall.prototype, 'onBeforeCompile', {
      configurable: true,
      get: () => compileWall,
      set(this: Material, f: unknown) {
        if (f !== null && typeof f !== 'function') throw new TypeError(`onBeforeCompile must be a function, got ${formatValue(f)}`);
        stateOf(this).user = (f as Material['onBeforeCompile'] | null) ?? null;
      },
    });
    cls = Wall as unknown as BaseClass;
    classes.set(Base, cls);
  }
  return cls as unknown as new (options?: WallMaterialOptions & { material?: object | undefined }) => InstanceType<B> & WallMaterialFields;
}

/** Writes checked settings `m` of options `o` into `material`; a recompile when its defines change. */
function applySettings(material: Material & WallMaterialFields, o: WallMaterialOptions, m: MaterialSettings): void {
  const s = stateOf(material);
  writeUniforms(material.wall, m);
  const defines = wallDefines(m);
  if (JSON.stringify(defines) !== JSON.stringify(s.defines)) {
    const kept = Object.fromEntries(Object.entries(material.defines ?? {}).filter(([k]) => !(k in s.defines)));
    material.defines = { ...kept, ...defines };
    material.needsUpdate = true;
  }
  s.options = o;
  s.defines = defines;
  s.period = m.period;
  material.userData.stochasticWall = plainOptions(o);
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
  const { baseMaterial, material: params, ...wall } = checkOptions('wallMaterial', options, [...KNOWN, 'material', 'baseMaterial']);
  const Cls = wallMaterialClass(baseMaterial === undefined ? MeshStandardMaterial : baseClass(baseMaterial));
  const material = new Cls({ ...wall, material: params }) as unknown as M & WallMaterialFields;
  if (baseMaterial instanceof Material) {
    // The instance's parameters, then the `material` option's over them.
    material.copy(baseMaterial);
    material.setValues(materialParameters<object>(params, Cls.name));
  }
  return material;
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
  return new ShaderMaterial({
    uniforms: { ...newUniforms(m) },
    defines: { ...wallDefines(m), ...defines },
    vertexShader: UNLIT_VERTEX,
    fragmentShader: `${FRAGMENT_HEAD}\nvoid main() {\n${main}\n}`,
  });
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
  WallShading s = wallShadingFromSlots(wallShading);
  WallParams p = WallParams(wallParams.x, wallParams.y, wallParams.z);
  vec2 origin = wallFragmentOrigin(), cells = wallCells(s);
  WallProjections at = wallProjections();
#if WALL_PROJECTIONS == 1
  vec3 colour = wallViewOver(WALL_VIEW, origin, at.st[0] * cells, at.dx[0] * cells, at.dy[0] * cells, WALL_SAMPLES, p, s);
#else
  vec3 colour = vec3(0.0);
  for (int i = 0; i < at.count; i++) colour += at.weight[i] * wallViewOver(WALL_VIEW, origin, at.st[i] * cells, at.dx[i] * cells, at.dy[i] * cells, WALL_SAMPLES, p, s);
#endif
  gl_FragColor = vec4(colour, 1.0);`);
  sayWhenOnWebGPU(material, 'wallShaderMaterial', 'black');
  return material;
}
