// The node functions of stochastic-wall/tsl, in the style of three's examples/jsm/tsl/
// addons, for three's WebGPURenderer on both of its backends (WebGPU, and WebGL2 when
// WebGPU is missing or forceWebGL is set).
//
// The functions are native code nodes: the WGSL library (stochastic-wall/wgsl) on the
// WebGPU backend and its GLSL twin (stochastic-wall/glsl) on the WebGL2 one, picked when
// three builds the shader, so both backends run the same steps and give the core's
// bricks (docs/WGSL.md). What a uniform can carry (seed, colours, maxLine within its
// dapping kind, scale, origin, every shading field) is a uniform; what shapes the code
// (the dapping kind, the shading's features, antialias, samples, anisotropy) is fixed
// when the material is made, as wallMaterial's #defines are.
import type { Node } from 'three/webgpu';
import { code, dFdx, dFdy, Fn, glslFn, positionView, wgslFn } from 'three/tsl';
import { library as glslLibrary } from '../library/glsl.js';
import { library as wgslLibrary } from '../library/wgsl.js';
import { fixOverrides } from '../library/include.js';
import { materialSettings, type TileableOf } from '../materials/options.js';
import { packShading, presets, SHADING_FEATURES } from '../core/shading.js';

/** The vec4 slots of a packed shading (packShading): WALL_SHADING_SLOTS. */
export const SLOTS = /* @__PURE__ */ packShading(presets.castle).length / 4;
const slotNames = Array.from({ length: SLOTS }, (_, k) => `s${k}`);

/** stochastic-wall/tsl's reading of the tileable option: none, said plainly (docs/THREE.md). */
export const NO_TILEABLE: TileableOf = (input) => {
  if (input === undefined || input === null) return null;
  throw new RangeError('tileable is not available in stochastic-wall/tsl: the WGSL library has no edge map (use stochastic-wall/three on WebGLRenderer, or bake one period with bakeWallTextures)');
};

/** stochastic-wall/tsl's reading of the openings option: none yet, said plainly (docs/OPENINGS.md). */
export function refuseOpenings(m: { openings: unknown }): void {
  if (m.openings) throw new RangeError('openings are not drawn by stochastic-wall/tsl yet: the WGSL library has no openings table (draw a laid wall with wallMaterial from stochastic-wall/three on WebGLRenderer, or createWallRenderer)');
}

/** What shapes the native code: WALL_DAPPING_KIND, WALL_FEATURES, WALL_ANTIALIAS, WALL_SAMPLES, WALL_ANISOTROPY (MaterialSettings.defines). */
export type Defines = Readonly<Record<string, number>>;

/** The three node functions of one language, compiled for one set of defines. */
interface NativeFunctions {
  surface: (args: Record<string, Node>) => Node;
  brick: (args: Record<string, Node>) => Node;
  tilt: (args: Record<string, Node>) => Node;
}

// WallSurface and WallBrick are packed into a mat4 (column by column), the one aggregate
// both of three's native-function parsers return.
const WGSL_FUNCTIONS = (samples: number) => [
  `fn wallNodeSurface(origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, params: vec3f, ${slotNames.map((n) => `${n}: vec4f`).join(', ')}) -> mat4x4f {
  let o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotNames.join(', ')})));
  return mat4x4f(vec4f(o.albedo, o.height), vec4f(o.normal, o.roughness), vec4f(o.emission, o.stone), vec4f(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `fn wallNodeBrick(origin: vec2f, local: vec2f, params: vec3f) -> mat4x4f {
  let k = wallBrickAt(origin, local, WallParams(params.x, params.y, params.z));
  return mat4x4f(k.rect, vec4f(k.cell, k.random, k.distance), vec4f(k.uv, k.corner), vec4f(0.0));
}`,
  `fn wallNodeTilt(normal: vec3f, q0: vec3f, q1: vec3f, st0: vec2f, st1: vec2f, slope: vec2f) -> vec3f {
  return wallTiltNormal(normal, q0, q1, st0, st1, slope);
}`,
];
const GLSL_FUNCTIONS = (samples: number) => [
  `mat4 wallNodeSurface(vec2 origin, vec2 local, vec2 dx, vec2 dy, vec3 params, ${slotNames.map((n) => `vec4 ${n}`).join(', ')}) {
  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](${slotNames.join(', ')});
  WallSurface o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(s));
  return mat4(vec4(o.albedo, o.height), vec4(o.normal, o.roughness), vec4(o.emission, o.stone), vec4(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `mat4 wallNodeBrick(vec2 origin, vec2 local, vec3 params) {
  WallBrick k = wallBrickAt(origin, local, WallParams(params.x, params.y, params.z));
  return mat4(k.rect, vec4(k.cell, k.random, k.distance), vec4(k.uv, k.corner), vec4(0.0));
}`,
  `vec3 wallNodeTilt(vec3 normal, vec3 q0, vec3 q1, vec2 st0, vec2 st1, vec2 slope) {
  return wallTiltNormal(normal, q0, q1, st0, st1, slope);
}`,
];

const natives = new Map<string, NativeFunctions>();

/** The node functions of `language` for `defines`, made once per set (three then emits each once per shader). */
function nativeFunctions(language: 'wgsl' | 'glsl', defines: Defines): NativeFunctions {
  const key = `${language} ${JSON.stringify(defines)}`;
  let f = natives.get(key);
  if (!f) {
    const { WALL_SAMPLES: samples = 1, ...compile } = defines;
    const library = language === 'wgsl'
      ? code(fixOverrides(wgslLibrary, { ...compile, WALL_ANTIALIAS: compile.WALL_ANTIALIAS !== 0 }), [], 'wgsl')
      : code(`${Object.entries(compile).map(([k, v]) => `#define ${k} ${v}`).join('\n')}\n${glslLibrary}`, [], 'glsl');
    const make = language === 'wgsl' ? wgslFn : glslFn;
    const [surface, brick, tilt] = (language === 'wgsl' ? WGSL_FUNCTIONS : GLSL_FUNCTIONS)(samples).map((text) => make(text, [library]));
    f = { surface, brick, tilt } as unknown as NativeFunctions;
    natives.set(key, f);
  }
  return f;
}

/** Calls `pick(functions)` for the backend three is building for: WGSL on WebGPU, GLSL on the WebGL2 fallback. */
function onBackend(defines: Defines, pick: (f: NativeFunctions) => Node): Node {
  const choose = Fn((builder: { renderer: { backend: { isWebGPUBackend?: boolean } } }) => pick(nativeFunctions(builder.renderer.backend.isWebGPUBackend ? 'wgsl' : 'glsl', defines))) as unknown as () => Node;
  return choose();
}

/** The defines of the node functions' default: every feature compiled in, filtered, 1 sample, anisotropy 8, the dapping kind read from maxLine (none fixed). */
const DEFAULT_DEFINES: Defines = /* @__PURE__ */ (() => {
  const { WALL_DAPPING_KIND: _, ...defaults } = materialSettings('wallSurface', undefined, NO_TILEABLE).defines;
  return { ...defaults, WALL_FEATURES: (1 << SHADING_FEATURES.length) - 1 };
})();

/**
 * How the wall's node functions are compiled: WALL_DAPPING_KIND, WALL_FEATURES,
 * WALL_ANTIALIAS (0, 1), WALL_SAMPLES, WALL_ANISOTROPY; default: any maxLine, every
 * feature, filtered, 1 sample, anisotropy 8. The functions of one material must share
 * one set: the library is included once per set.
 */
export interface WallCompile {
  defines?: Defines | undefined;
}

/** The query of wallBrick: origin an integer-valued vec2 (|origin| <= 2^23), local a small vec2 offset (cells), params vec3 (seed, colors, maxLine; 0: no limit). */
export interface WallBrickInputs extends WallCompile {
  origin: Node<'vec2'>;
  local: Node<'vec2'>;
  params: Node<'vec3'>;
}

/**
 * The brick containing origin + local (TSL node function). Returns a mat4 node, column
 * by column: [0] rect (x0, y0, x1, y1) relative to origin, [1] (cell.x, cell.y, random,
 * distance), [2] (uv.x, uv.y, corner.x, corner.y), as WallBrick; bit for bit the core's brickAt.
 */
export function wallBrick(inputs: WallBrickInputs): Node<'mat4'> {
  const { origin, local, params, defines = DEFAULT_DEFINES } = inputs;
  return onBackend(defines, (f) => f.brick({ origin, local, params })) as Node<'mat4'>;
}

/** What wallSurface filters over. */
export interface WallSurfaceInputs extends WallBrickInputs {
  /** dFdx(local) and dFdy(local), taken in uniform control flow (straight-line code). */
  dx: Node<'vec2'>;
  dy: Node<'vec2'>;
  /** The packed shading, WALL_SHADING_SLOTS vec4 nodes (packShading of a Shading). */
  shading: readonly Node<'vec4'>[];
}

/**
 * The wall's surface over a pixel (TSL node function; wallSurfaceOver of the libraries:
 * filtered anisotropically over the footprint dx, dy). Returns a mat4 node, column by
 * column: [0] (albedo, height), [1] (normal, roughness), [2] (emission, stone), [3]
 * (occlusion, normalLength, 0, 0); albedo and emission in display (sRGB) values, as the
 * palette gives them; the normal in wall coordinates, z out of the wall.
 */
export function wallSurface(inputs: WallSurfaceInputs): Node<'mat4'> {
  const { origin, local, dx, dy, params, shading, defines = DEFAULT_DEFINES } = inputs;
  if (shading.length !== SLOTS) throw new RangeError(`shading must be ${SLOTS} vec4 nodes (packShading's slots), got ${shading.length}`);
  const slots = Object.fromEntries(slotNames.map((n, k) => [n, shading[k]!]));
  return onBackend(defines, (f) => f.surface({ origin, local, dx, dy, params, ...slots })) as Node<'mat4'>;
}

/** What wallTiltNormal tilts: a view-space normal (vec3), st the wall point in cell heights on both axes (vec2), slope d height / d st (vec2: -normal.xy / normal.z of the surface's). */
export interface WallTiltInputs extends WallCompile {
  normal: Node<'vec3'>;
  st: Node<'vec2'>;
  slope: Node<'vec2'>;
}

/** The normal tilted by the relief's slope through the cotangent frame of st: no tangent attribute needed (TSL node function; vec3, view space). */
export function wallTiltNormal(inputs: WallTiltInputs): Node<'vec3'> {
  const { normal, st, slope, defines = DEFAULT_DEFINES } = inputs;
  return tiltAlong(normal, dFdx(st), dFdy(st), slope, defines);
}

/** wallTiltNormal given st's screen derivatives (a world projection's, projected rather than differentiated). */
export function tiltAlong(normal: Node<'vec3'>, st0: Node<'vec2'>, st1: Node<'vec2'>, slope: Node<'vec2'>, defines: Defines): Node<'vec3'> {
  return onBackend(defines, (f) => f.tilt({ normal, q0: dFdx(positionView), q1: dFdy(positionView), st0, st1, slope })) as Node<'vec3'>;
}

/** Column k (a vec4) of a mat4 node, as wallBrick and wallSurface pack their results. */
export function column(m: Node<'mat4'>, k: number): Node<'vec4'> {
  return (m as unknown as { element(i: number): Node<'vec4'> }).element(k);
}

