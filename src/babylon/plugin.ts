// The wall as a Babylon.js material plugin (docs/BABYLON.md): the same options, the same
// GLSL after the library (materials/fragment.ts) as stochastic-wall/three, spliced into
// StandardMaterial's or PBRMaterial's own shader at their plugin injection points, so that
// the wall's albedo, normal, roughness, occlusion and emission feed the material's
// lighting, shadows, fog and image processing as its own maps would.
import { MaterialPluginBase } from '@babylonjs/core/Materials/materialPluginBase.pure.js';
import { ShaderLanguage } from '@babylonjs/core/Materials/shaderLanguage.js';
import { RegisterClass } from '@babylonjs/core/Misc/typeStore.js';
import type { Material } from '@babylonjs/core/Materials/material.js';
import type { MaterialDefines } from '@babylonjs/core/Materials/materialDefines.js';
import type { UniformBuffer } from '@babylonjs/core/Materials/uniformBuffer.js';
import { checkOptions, formatValue } from '../core/check.js';
import { packShading, presets } from '../core/shading.js';
import { library } from '../library/glsl.js';
import { edgeMapGlsl } from '../library/maps.js';
import { constantTable, openingsGlsl } from '../library/openings.js';
import { VIEWS, type WallView } from '../library/views.js';
import { WALL_FRAGMENT } from '../materials/fragment.js';
import { Logger } from '@babylonjs/core/Misc/logger.js';
import { MATERIAL_KNOWN, materialSettings, mergedOptions, plainOptions, type MaterialSettings, type WallMaterialOptions } from '../materials/options.js';
import { constantPeriod, materialTileable } from '../tileable/option.js';

/** Options of the wall plugin: the three.js materials' options, and `view` to draw one of the renderer's views unlit instead of the lit wall. */
export interface WallPluginOptions extends WallMaterialOptions {
  /** One of VIEWS ('bricks', 'uv', 'albedo', ...) written unlit as the fragment's colour, or null (default): the material lights the wall. */
  view?: WallView | null | undefined;
}

/** The plugin's name in the material's plugin manager (`material.pluginManager.getPlugin(WALL_PLUGIN_NAME)`). */
export const WALL_PLUGIN_NAME = 'StochasticWall';

/** The materials the plugin splices into, by getClassName(): the injection points differ. */
type Host = 'StandardMaterial' | 'PBRMaterial';

/**
 * The defines the plugin owns, and their values when it draws nothing. Babylon keys its
 * compiled effects by the defines alone, never by the injected code: everything the code
 * depends on is a define, the constant arrays of a tileable wall or a laid wall included
 * (WALL_CODE, the number of that code in `constantCodes`).
 */
const DEFINES = { WALL: false, WALL_MAPPING: 0, WALL_DAPPING_KIND: 0, WALL_FEATURES: 0, WALL_ANTIALIAS: 1, WALL_SAMPLES: 1, WALL_ANISOTROPY: 8, WALL_VIEW: -1, WALL_CODE: 0, WALL_PARALLAX: false as number | boolean };

/** The constant-array GLSL of each tileable or laid wall drawn, numbered from 1 in the order first drawn (0: none). */
const constantCodes: string[] = [''];

/** The number of `code` in constantCodes, added when new. */
function codeNumber(code: string): number {
  const k = constantCodes.indexOf(code);
  return k >= 0 ? k : constantCodes.push(code) - 1;
}

/**
 * The GLSL of `m`'s tileable wall and openings as constant arrays (the plugin and the bake bind no
 * texture of its own: three's node materials on WebGL2 do the same); RangeError naming
 * the option when one is over the size a shader holds.
 */
export function constantCode(m: MaterialSettings): string {
  const what = 'wallMaterialPlugin';
  const parts: string[] = [];
  if (m.period) parts.push(edgeMapGlsl(constantPeriod(m.period, what), what));
  const table = constantTable(m.openings?.table ?? null, what);
  if (table) parts.push(openingsGlsl(table));
  return parts.join('\n');
}

/** The library's shading feature bits by macro name (`#define WALL_FEATURE_GRAIN 64`, ...). */
const FEATURE_BITS: ReadonlyMap<string, number> = /* @__PURE__ */ new Map([...library.matchAll(/^#define (WALL_FEATURE_\w+) (\d+)$/gm)].map((m) => [m[1]!, Number(m[2])]));

/** The library for Babylon, by the features it compiles. */
const libraries = new Map<number, string>();

/**
 * The library with its feature tests decided for `features` (WALL_FEATURES). Babylon
 * evaluates every #if itself before the GPU's compiler sees the code, and it has no
 * bitwise operators: it reads `(WALL_FEATURES & WALL_FEATURE_GRAIN) != 0` as false, and
 * would compile every feature out. Each test is written as `1 == 1` or `0 == 1` instead
 * (a function of the defines still, as Babylon's effect cache needs); an #if it could not
 * read that is left is an error, not a wall drawn without its features.
 */
export function babylonLibrary(features: number): string {
  let text = libraries.get(features);
  if (text) return text;
  text = library.replace(/\(WALL_FEATURES & (WALL_FEATURE_\w+)\) != 0/g, (_, name: string) => {
    const bit = FEATURE_BITS.get(name);
    if (bit === undefined) throw new Error(`stochastic-wall/babylon: the library tests ${name}, which it does not define`);
    return (features & bit) !== 0 ? '1 == 1' : '0 == 1';
  });
  const unread = text.split('\n').find((line) => /^\s*#(el)?if\b/.test(line) && /[^&]&[^&]|[^|]\|[^|]|[+*/%]/.test(line));
  if (unread) throw new Error(`stochastic-wall/babylon: Babylon's preprocessor cannot evaluate this line of the library: ${unread.trim()}`);
  libraries.set(features, text);
  return text;
}

/** The library (its feature tests decided for `features`), the wall's origin (no instance offset on Babylon) and the wall's functions: what the plugin and the bake write after their declarations. */
export function wallGlsl(features: number): string {
  return `${babylonLibrary(features)}
vec2 wallFragmentOrigin() { return wallOrigin; }
${WALL_FRAGMENT}`;
}

/**
 * The wall's vertex code: the mesh's UV for 'uv'; for 'box' and 'cylinder', Babylon's world position and
 * normal in the mesh's frame, S^-1 A^T (v - t) of finalWorld [A | t] (materials/box.ts:
 * an instance's own world matrix, as an InstancedMesh is a mesh of its own); 'world' and
 * 'triplanar' read Babylon's own vPositionW and vNormalW.
 */
const VERTEX = {
  CUSTOM_VERTEX_DEFINITIONS: `#if defined(WALL) && WALL_MAPPING == 0
varying vec2 vWallUv;
#elif defined(WALL) && WALL_MAPPING >= 3
varying vec3 vWallBox;
varying vec3 vWallBoxNormal;
#endif`,
  CUSTOM_VERTEX_MAIN_END: `#if defined(WALL) && WALL_MAPPING == 0
vWallUv = uvUpdated;
#elif defined(WALL) && WALL_MAPPING >= 3
mat3 wallA = mat3(finalWorld);
vec3 wallS = vec3(length(wallA[0]), length(wallA[1]), length(wallA[2]));
vWallBox = (transpose(wallA) * (vPositionW - finalWorld[3].xyz)) / wallS;
vWallBoxNormal = (transpose(wallA) * vNormalW) / wallS;
#endif`,
};

/**
 * The fragment's declarations: the constant arrays, the varyings, the library and the
 * wall's functions. Parallax (materials/fragment.ts) marches along the view ray in
 * Babylon's world: towards the camera's position, or for an orthographic projection
 * (projection[3][3] is 1) against the camera's forward axis, +z of its view space (-z
 * right-handed). The wall reads a right-handed world (materials/fragment.ts): in a
 * left-handed scene (Babylon's default) x is mirrored, so that a face reads unmirrored
 * from outside there too.
 */
function definitions(code: string, features: number): string {
  return `#ifdef WALL
${code}
#if WALL_MAPPING == 0
varying vec2 vWallUv;
#else
#if WALL_MAPPING >= 3
varying vec3 vWallBox;
varying vec3 vWallBoxNormal;
#define WALL_AT vWallBox
#define WALL_NORMAL vWallBoxNormal
#else
#define WALL_AT vPositionW
#define WALL_NORMAL vNormalW
#endif
#ifdef RIGHT_HANDED
#define vWallWorld WALL_AT
#define vWallNormal WALL_NORMAL
#else
#define vWallWorld (WALL_AT * vec3(-1.0, 1.0, 1.0))
#define vWallNormal (WALL_NORMAL * vec3(-1.0, 1.0, 1.0))
#endif
#endif
#ifdef WALL_PARALLAX
void wallFragmentView(out vec3 position, out vec3 toEye, out vec3 normal) {
  position = vPositionW;
  normal = vNormalW;
#ifdef RIGHT_HANDED
  vec3 back = vec3(0.0, 0.0, 1.0);
#else
  vec3 back = vec3(0.0, 0.0, -1.0);
#endif
  toEye = projection[3][3] == 1.0 ? transpose(mat3(view)) * back : vEyePosition.xyz - vPositionW;
}
#endif
${wallGlsl(features)}
// The world normal tilted by the relief. wallPerturb builds its frame with cross products,
// which take a right-handed world: a left-handed one is mirrored into it and back.
vec3 wallPerturbHanded(vec3 normal, WallFragment wall) {
#ifdef RIGHT_HANDED
  return wallPerturb(normal, vPositionW, wall);
#else
  vec3 m = vec3(-1.0, 1.0, 1.0);
  return m * wallPerturb(m * normal, m * vPositionW, wall);
#endif
}
#endif`;
}

/**
 * What the fragment does at each injection point of `host`. The wall is read at the top of
 * main, where control flow is uniform (its derivatives); a view, when asked for, replaces
 * the colour last; a hole of the openings is discarded last.
 */
function fragmentPoints(host: Host): Record<string, string> {
  const at = (body: string) => `#ifdef WALL\n${body}\n#endif`;
  const top = at(`#if WALL_VIEW >= 0
WallProjections wallAt = wallProjections();
vec3 wallColour = wallViewHere(WALL_VIEW, wallAt);
#else
WallFragment wall = wallFragment();
WallProjections wallAt = wall.at;
#endif`);
  const lit = (body: string) => at(`#if WALL_VIEW < 0\n${body}\n#endif`);
  const colour = host === 'PBRMaterial' ? 'finalColor' : 'color';
  const last = at(`#if WALL_VIEW >= 0
${colour} = vec4(wallColour, 1.0);
#endif
if (wallInHole(wallAt)) discard;`);
  if (host === 'PBRMaterial') {
    return {
      CUSTOM_FRAGMENT_MAIN_BEGIN: top,
      // The albedo is a display (sRGB) colour, as the palette gives it: to linear for
      // PBR; the occlusion and the shortened mean normal dim it as wallLit's do.
      CUSTOM_FRAGMENT_UPDATE_ALPHA: lit('surfaceAlbedo *= pow(wall.surface.albedo * wall.surface.occlusion, vec3(2.2)) * wall.surface.normalLength;\nnormalW = wallPerturbHanded(normalW, wall);'),
      // After the reflectivity block, before anything reads the roughness.
      // (A regular expression: the match is replaced, so the declaration is written again.)
      '!float roughness=reflectivityOut\\.roughness;': `float roughness = reflectivityOut.roughness;\n${lit('roughness *= wall.surface.roughness;\nmicroSurface = 1.0 - roughness;')}`,
      CUSTOM_FRAGMENT_BEFORE_FINALCOLORCOMPOSITION: lit('finalEmissive += pow(wall.surface.emission, vec3(2.2));'),
      CUSTOM_FRAGMENT_BEFORE_FRAGCOLOR: last,
    };
  }
  return {
    CUSTOM_FRAGMENT_MAIN_BEGIN: top,
    // StandardMaterial lights display colours as they are: the albedo is not linearised,
    // and the normal's dimming (linear light) is taken to the display's power.
    CUSTOM_FRAGMENT_UPDATE_DIFFUSE: lit('baseColor.rgb *= wall.surface.albedo * wall.surface.occlusion * pow(wall.surface.normalLength, 1.0 / 2.2);\nnormalW = wallPerturbHanded(normalW, wall);'),
    CUSTOM_FRAGMENT_BEFORE_FOG: lit('color.rgb += wall.surface.emission;'),
    CUSTOM_FRAGMENT_BEFORE_FRAGCOLOR: last,
  };
}

/** The vec4 slots of a look (packShading's length over 4: the same for every look). */
export const SHADING_SLOTS = /* @__PURE__ */ packShading(presets.castle).length / 4;

/** The options the plugin takes. */
const KNOWN = [...MATERIAL_KNOWN, 'view'] as const;

/** `view` checked: null (the lit wall) or the index of one of VIEWS. */
function viewIndex(view: unknown): number {
  if (view === undefined || view === null) return -1;
  if (!VIEWS.includes(view as WallView)) throw new RangeError(`view must be one of ${VIEWS.join(', ')} or null, got ${formatValue(view)}`);
  return VIEWS.indexOf(view as WallView);
}

/** What a plugin draws: its options, their settings and the view. */
interface Drawn {
  options: WallPluginOptions;
  settings: MaterialSettings;
  view: number;
  code: number;
}

/** `options` read and checked (RangeError or TypeError naming the field). */
function drawn(options: WallPluginOptions): Drawn {
  const { view, ...wall } = checkOptions('wallMaterialPlugin', options, KNOWN);
  const settings = materialSettings('wallMaterialPlugin', wall, materialTileable);
  return { options, settings, view: viewIndex(view), code: codeNumber(constantCode(settings)) };
}

/**
 * The wall on a Babylon.js StandardMaterial or PBRMaterial (WebGL2 Engine): its albedo,
 * normal, occlusion, emission and (PBR) roughness into the material's own inputs. Make
 * one with wallMaterialPlugin; `setWall` changes it, recompiling only when a define changes.
 */
export class WallMaterialPlugin extends MaterialPluginBase {
  // Set after super(), which asks getCustomCode for its injection points first.
  private drawn!: Drawn;

  constructor(material: Material, options: WallPluginOptions | undefined) {
    const host = material?.getClassName?.();
    if (host !== 'StandardMaterial' && host !== 'PBRMaterial') {
      throw new TypeError(`wallMaterialPlugin takes a Babylon.js StandardMaterial or PBRMaterial, got ${host ? `a ${host}` : formatValue(material)}`);
    }
    if (material.shaderLanguage !== ShaderLanguage.GLSL) {
      throw new Error(`wallMaterialPlugin: the material "${material.name}" is compiled to WGSL (WebGPUEngine); stochastic-wall/babylon draws on Babylon's WebGL2 Engine (docs/BABYLON.md)`);
    }
    const d = drawn(options ?? {});
    super(material, WALL_PLUGIN_NAME, 200, { ...DEFINES });
    this.drawn = d;
    this._enable(true);
    // material.clone() and Material.Parse make a plugin by its registered name, then parse or copy into it.
    RegisterClass('BABYLON.WallMaterialPlugin', WallMaterialPlugin);
  }

  /** The wall options in force (setWall's merged changes). */
  get wallOptions(): Readonly<WallPluginOptions> {
    return this.drawn.options;
  }

  /** Changes the wall: `changes` over the options in force (undefined: the default); RangeError naming a bad field, and nothing changed. */
  setWall(changes: WallPluginOptions): this {
    const { view: kept, ...current } = this.drawn.options;
    const { view, ...wall } = checkOptions('setWall', changes, KNOWN);
    const next: WallPluginOptions = mergedOptions(current, wall);
    const shown = Object.hasOwn(changes, 'view') ? view : kept;
    if (shown !== undefined) next.view = shown;
    const before = this.drawn;
    this.drawn = drawn(next);
    if (JSON.stringify(definesOf(before)) !== JSON.stringify(definesOf(this.drawn))) this.markAllDefinesAsDirty();
    return this;
  }

  override getClassName(): string {
    return 'WallMaterialPlugin';
  }

  /** Makes `plugin` (a clone's) draw what this one draws: the same options, checked already. */
  override copyTo(plugin: MaterialPluginBase): void {
    if (!(plugin instanceof WallMaterialPlugin)) return;
    plugin.drawn = this.drawn;
    plugin.markAllDefinesAsDirty();
  }

  /** The options as JSON keeps them (a tileable wall as its period, a laid wall as its openings), for Babylon's scene files. */
  override serialize(): { name: string; options: Record<string, unknown> } {
    const options = plainOptions(this.drawn.options);
    serialized.set(options, this.drawn.options);
    return { name: WALL_PLUGIN_NAME, options };
  }

  /** Draws what `serialize` wrote, but a laid wall's openings (a warning says to set them again). */
  override parse(source: { options?: Record<string, unknown> }): void {
    if (!source?.options) return;
    // Babylon's clone() parses what serialize() gave it, never written as JSON: the options themselves.
    const live = serialized.get(source.options);
    if (live) {
      this.drawn = drawn(live);
      this.markAllDefinesAsDirty();
      return;
    }
    const o = { ...source.options } as WallPluginOptions & { openings?: unknown };
    // JSON writes an unlimited maxLine (Infinity) as null.
    if ((o.maxLine as unknown) === null) o.maxLine = Infinity;
    // A laid wall is a computed thing JSON keeps only as its openings: parse lays none (a clone
    // copies it after, copyTo); a scene file's material gets it back through setWall({ openings }).
    if (o.openings !== undefined && o.openings !== null) {
      Logger.Warn(`stochastic-wall/babylon: the material's wall was laid around ${Array.isArray(o.openings) ? o.openings.length : 'some'} openings, which a parsed material does not lay again: call setWall({ openings: createWall({ ..., openings }) })`);
      delete o.openings;
    }
    this.drawn = drawn(o);
    this.markAllDefinesAsDirty();
  }

  override isCompatible(shaderLanguage: ShaderLanguage): boolean {
    return shaderLanguage === ShaderLanguage.GLSL;
  }

  override prepareDefinesBeforeAttributes(defines: MaterialDefines): void {
    // The wall reads the mesh's UV for 'uv', its world normal for the others and for parallax.
    const d = defines as unknown as Record<string, unknown>;
    if (this.drawn.settings.mapping === 0) d._needUVs = true;
    if (this.drawn.settings.mapping !== 0 || this.drawn.settings.parallax) d._needNormals = true;
  }

  override prepareDefines(defines: MaterialDefines): void {
    Object.assign(defines, definesOf(this.drawn));
  }

  override getUniforms(): { ubo: Array<{ name: string; size: number; type: string; arraySize?: number }> } {
    return {
      ubo: [
        { name: 'wallParams', size: 3, type: 'vec3' },
        { name: 'wallOrigin', size: 2, type: 'vec2' },
        { name: 'wallScale', size: 2, type: 'vec2' },
        { name: 'wallSharpness', size: 1, type: 'float' },
        { name: 'wallParallaxDepth', size: 1, type: 'float' },
        { name: 'wallShading', size: 4, type: 'vec4', arraySize: SHADING_SLOTS },
      ],
    };
  }

  override bindForSubMesh(uniformBuffer: UniformBuffer): void {
    const m = this.drawn.settings;
    uniformBuffer.updateFloat3('wallParams', ...m.params);
    uniformBuffer.updateFloat2('wallOrigin', ...m.origin);
    uniformBuffer.updateFloat2('wallScale', ...m.scale);
    uniformBuffer.updateFloat('wallSharpness', m.sharpness);
    uniformBuffer.updateFloat('wallParallaxDepth', m.parallax);
    uniformBuffer.updateFloatArray('wallShading', m.shading);
  }

  override getCustomCode(shaderType: string): Record<string, string> | null {
    if (shaderType === 'vertex') return VERTEX;
    // The code is a function of the defines (WALL_CODE names the constant arrays), as the effect cache needs.
    // super() asks for the injection points before the options are read: the code then is only their names'.
    const d = this.drawn;
    return { CUSTOM_FRAGMENT_DEFINITIONS: d ? definitions(constantCodes[d.code]!, d.settings.defines.WALL_FEATURES!) : '', ...fragmentPoints(this._material.getClassName() as Host) };
  }
}

/** The options each serialization written by serialize() stands for, while it is held (clone() parses it at once). */
const serialized = new WeakMap<object, WallPluginOptions>();

/** The defines `d` compiles. */
function definesOf(d: Drawn): Record<string, number | boolean> {
  return { WALL: true, WALL_PARALLAX: false, ...d.settings.defines, WALL_MAPPING: d.settings.mapping, WALL_VIEW: d.view, WALL_CODE: d.code };
}

/**
 * Puts the wall on `material` (a Babylon.js StandardMaterial or PBRMaterial, on the WebGL2
 * Engine) with `options`, the three.js materials' own (seed, colors, maxLine, shading,
 * mapping, scale, origin, antialias, tileable, openings...) and `view`. Throws RangeError
 * naming a bad field, TypeError on another material.
 */
export function wallMaterialPlugin(material: Material, options?: WallPluginOptions): WallMaterialPlugin {
  return new WallMaterialPlugin(material, options);
}
