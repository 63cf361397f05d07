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
import { DataTexture, FloatType, NearestFilter, RGBAFormat, type Node } from 'three/webgpu';
import { code, dFdx, dFdy, Fn, glslFn, int, positionView, texture, wgslFn } from 'three/tsl';
import { library as glslLibrary } from '../library/glsl.js';
import { library as wgslLibrary } from '../library/wgsl.js';
import { fixOverrides } from '../library/include.js';
import { threadParameter, withOpenings, withTileable } from '../library/wgsl.js';
import { edgeMapGlsl } from '../library/maps.js';
import { checkPeriod, constantPeriod } from '../tileable/option.js';
import type { Period } from '../tileable/period.js';
import { constantTable, openingsGlsl } from '../library/openings.js';
import type { OpeningsTable } from '../core/table.js';
import { materialSettings } from '../materials/options.js';
import { VIEWS, type WallView } from '../library/views.js';
import { formatValue } from '../core/check.js';
import { packShading, presets, SHADING_FEATURES } from '../core/shading.js';

/** The vec4 slots of a packed shading (packShading): WALL_SHADING_SLOTS. */
export const SLOTS = /* @__PURE__ */ packShading(presets.castle).length / 4;
const slotNames = Array.from({ length: SLOTS }, (_, k) => `s${k}`);


/** What shapes the native code: WALL_DAPPING_KIND, WALL_FEATURES, WALL_ANTIALIAS, WALL_SAMPLES, WALL_ANISOTROPY (MaterialSettings.defines). */
export type Defines = Readonly<Record<string, number>>;

/** The node functions of one language, compiled for one set of defines. */
interface NativeFunctions {
  surface: (args: Record<string, Node>) => Node;
  brick: (args: Record<string, Node>) => Node;
  tilt: (args: Record<string, Node>) => Node;
  view: (args: Record<string, Node>) => Node;
  tilted: (args: Record<string, Node>) => Node;
  parallax: (args: Record<string, Node>) => Node;
}

// WallSurface and WallBrick are packed into a mat4 (column by column), the one aggregate
// both of three's native-function parsers return.
const WGSL_FUNCTIONS = (samples: number, steps: number) => [
  `fn wallNodeSurface(origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, params: vec3f, ${slotNames.map((n) => `${n}: vec4f`).join(', ')}) -> mat4x4f {
  let o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotNames.join(', ')})));
  return mat4x4f(vec4f(o.albedo, o.height), vec4f(o.normal, o.roughness), vec4f(o.emission, o.stone), vec4f(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `fn wallNodeBrick(origin: vec2f, local: vec2f, params: vec3f) -> mat4x4f {
  let k = wallBrickAt(origin, local, WallParams(params.x, params.y, params.z));
  return mat4x4f(k.rect, vec4f(k.cell, k.random, k.distance), vec4f(k.uv, k.corner), vec4f(k.kind, 0.0, 0.0, 0.0));
}`,
  `fn wallNodeTilt(normal: vec3f, q0: vec3f, q1: vec3f, st0: vec2f, st1: vec2f, slope: vec2f) -> vec3f {
  return wallTiltNormal(normal, q0, q1, st0, st1, slope);
}`,
  `fn wallNodeSurfaceTilted(origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, params: vec3f, ${slotNames.map((n) => `${n}: vec4f`).join(', ')}, normal: vec3f, q0: vec3f, q1: vec3f, st0: vec2f, st1: vec2f) -> mat4x4f {
  let o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotNames.join(', ')})));
  let n = wallTiltNormal(normal, q0, q1, st0, st1, -o.normal.xy / o.normal.z);
  return mat4x4f(vec4f(o.albedo, o.height), vec4f(n, o.roughness), vec4f(o.emission, o.stone), vec4f(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `fn wallNodeView(mode: i32, origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, params: vec3f, ${slotNames.map((n) => `${n}: vec4f`).join(', ')}) -> vec3f {
  return wallViewOver(mode, origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotNames.join(', ')})));
}`,
  `fn wallNodeParallax(origin: vec2f, local: vec2f, shift: vec2f, params: vec3f, ${slotNames.map((n) => `${n}: vec4f`).join(', ')}) -> vec2f {
  return wallParallax(origin, local, shift, ${steps}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(${slotNames.join(', ')})));
}`,
];
const GLSL_FUNCTIONS = (samples: number, steps: number) => [
  `mat4 wallNodeSurface(vec2 origin, vec2 local, vec2 dx, vec2 dy, vec3 params, ${slotNames.map((n) => `vec4 ${n}`).join(', ')}) {
  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](${slotNames.join(', ')});
  WallSurface o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(s));
  return mat4(vec4(o.albedo, o.height), vec4(o.normal, o.roughness), vec4(o.emission, o.stone), vec4(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `mat4 wallNodeBrick(vec2 origin, vec2 local, vec3 params) {
  WallBrick k = wallBrickAt(origin, local, WallParams(params.x, params.y, params.z));
  return mat4(k.rect, vec4(k.cell, k.random, k.distance), vec4(k.uv, k.corner), vec4(k.kind, 0.0, 0.0, 0.0));
}`,
  `vec3 wallNodeTilt(vec3 normal, vec3 q0, vec3 q1, vec2 st0, vec2 st1, vec2 slope) {
  return wallTiltNormal(normal, q0, q1, st0, st1, slope);
}`,
  `mat4 wallNodeSurfaceTilted(vec2 origin, vec2 local, vec2 dx, vec2 dy, vec3 params, ${slotNames.map((n) => `vec4 ${n}`).join(', ')}, vec3 normal, vec3 q0, vec3 q1, vec2 st0, vec2 st1) {
  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](${slotNames.join(', ')});
  WallSurface o = wallSurfaceOver(origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(s));
  vec3 n = wallTiltNormal(normal, q0, q1, st0, st1, -o.normal.xy / o.normal.z);
  return mat4(vec4(o.albedo, o.height), vec4(n, o.roughness), vec4(o.emission, o.stone), vec4(o.occlusion, o.normalLength, 0.0, 0.0));
}`,
  `vec3 wallNodeView(int mode, vec2 origin, vec2 local, vec2 dx, vec2 dy, vec3 params, ${slotNames.map((n) => `vec4 ${n}`).join(', ')}) {
  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](${slotNames.join(', ')});
  return wallViewOver(mode, origin, local, dx, dy, ${samples}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(s));
}`,
  `vec2 wallNodeParallax(vec2 origin, vec2 local, vec2 shift, vec3 params, ${slotNames.map((n) => `vec4 ${n}`).join(', ')}) {
  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](${slotNames.join(', ')});
  return wallParallax(origin, local, shift, ${steps}, WallParams(params.x, params.y, params.z), wallShadingFromSlots(s));
}`,
];

/** The node functions made, by the openings' table or else the tileable wall they draw (none: null), then by language and defines. */
const natives = new Map<string, NativeFunctions>();
const drawnNatives = new WeakMap<OpeningsTable | Period, Map<string, NativeFunctions>>();

/** What a material's node functions are compiled for: its defines, the table of the wall laid around openings it draws and the tileable wall (null: none). */
export interface Compile {
  defines: Defines;
  openings: OpeningsTable | null;
  tileable: Period | null;
}

/** Each laid wall's openings table as a texture (RGBA32F texels, read by textureLoad only). */
const tableTextures = new WeakMap<OpeningsTable, DataTexture>();
function tableTexture(table: OpeningsTable): DataTexture {
  let t = tableTextures.get(table);
  if (!t) {
    t = new DataTexture(table.data, table.width, table.height, RGBAFormat, FloatType);
    t.magFilter = t.minFilter = NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    tableTextures.set(table, t);
  }
  return t;
}

/**
 * The WGSL library and its node functions drawing a wall laid around openings: the table
 * is a texture three binds (a texture node), passed down to every function that reads it
 * as a parameter (threadParameter), since three lays out the bind groups itself; so the
 * table may be of any size, as stochastic-wall/three's. Its mask and probes are constants.
 */
function wgslOpenings(wgsl: string, table: OpeningsTable, functions: string[]): { library: string; functions: string[]; takers: Set<string> } {
  const laid = withOpenings(wgsl, { group: 0, binding: 0 })
    .replace('override WALL_OPENING_MASK: i32 = 1;', `const WALL_OPENING_MASK: i32 = ${table.slots - 1};`)
    .replace('override WALL_OPENING_PROBES: i32 = 1;', `const WALL_OPENING_PROBES: i32 = ${table.probes};`);
  const threaded = threadParameter(laid, 'wallOpenings', 'texture_2d<f32>');
  const callers = functions.map((text) => threadParameter(text, 'wallOpenings', 'texture_2d<f32>', threaded.takers));
  return { library: threaded.text, functions: callers.map((c) => c.text), takers: new Set(callers.flatMap((c) => [...c.takers])) };
}

/**
 * The node functions of `language` for `c`, made once per set (three then emits each
 * once per shader). A wall laid around openings has its table bound as a texture on
 * WebGPU (wgslOpenings) and written into the library as a constant array on WebGL2
 * (openingsGlsl, at most CONSTANT_TABLE_MAX texels), where three binds no texture of ours.
 */
function nativeFunctions(language: 'wgsl' | 'glsl', c: Compile): NativeFunctions {
  const key = `${language} ${JSON.stringify(c.defines)}`;
  // A laid tileable wall's table is its period's, so the table alone names what is drawn.
  const drawn = c.openings ?? c.tileable;
  let kept = natives;
  if (drawn) {
    let m = drawnNatives.get(drawn);
    if (!m) drawnNatives.set(drawn, (m = new Map()));
    kept = m;
  }
  let f = kept.get(key);
  if (!f) {
    const { WALL_SAMPLES: samples = 1, WALL_PARALLAX: steps = 1, ...compile } = c.defines;
    let wgsl = fixOverrides(wgslLibrary, { ...compile, WALL_ANTIALIAS: compile.WALL_ANTIALIAS !== 0 });
    if (c.tileable) wgsl = withTileable(wgsl, { wall: c.tileable });
    let texts = (language === 'wgsl' ? WGSL_FUNCTIONS : GLSL_FUNCTIONS)(samples, steps), takers = new Set<string>(), library: Node;
    if (language === 'wgsl' && c.openings) {
      const laid = wgslOpenings(wgsl, c.openings, texts);
      texts = laid.functions;
      takers = laid.takers;
      library = code(laid.library, [], 'wgsl');
    } else if (language === 'wgsl') library = code(wgsl, [], 'wgsl');
    else {
      const table = c.openings ? constantTable(c.openings, 'stochastic-wall/tsl on WebGL2')! : null;
      library = code(`${Object.entries(compile).map(([k, v]) => `#define ${k} ${v}`).join('\n')}\n${c.tileable ? `${edgeMapGlsl(c.tileable, 'stochastic-wall/tsl')}\n` : ''}${table ? `${openingsGlsl(table)}\n` : ''}${glslLibrary}`, [], 'glsl');
    }
    const make = language === 'wgsl' ? wgslFn : glslFn;
    const map = c.openings && takers.size ? texture(tableTexture(c.openings)) : null;
    const [surface, brick, tilt, tilted, view, parallax] = texts.map((text) => {
      const fn = make(text, [library]) as unknown as (args: Record<string, Node>) => Node;
      const name = /\bfn (\w+)\(/.exec(text)?.[1];
      return map && name && takers.has(name) ? (args: Record<string, Node>) => fn({ ...args, wallOpenings: map as unknown as Node }) : fn;
    });
    f = { surface, brick, tilt, tilted, view, parallax } as unknown as NativeFunctions;
    kept.set(key, f);
  }
  return f;
}

/** Calls `pick(functions)` for the backend three is building for: WGSL on WebGPU, GLSL on the WebGL2 fallback. */
function onBackend(c: Compile, pick: (f: NativeFunctions) => Node): Node {
  const choose = Fn((builder: { renderer: { backend: { isWebGPUBackend?: boolean } } }) => pick(nativeFunctions(builder.renderer.backend.isWebGPUBackend ? 'wgsl' : 'glsl', c))) as unknown as () => Node;
  return choose();
}

/** The compile settings of node function inputs: their defines (default DEFAULT_DEFINES), openings and tileable wall. */
const compileOf = (i: WallCompile): Compile => ({
  defines: i.defines ?? DEFAULT_DEFINES,
  openings: i.openings ?? null,
  tileable: i.tileable === undefined || i.tileable === null ? null : constantPeriod(checkPeriod('tileable', i.tileable), 'stochastic-wall/tsl'),
});

/** The defines of the node functions' default: every feature compiled in, filtered, 1 sample, anisotropy 8, the dapping kind read from maxLine (none fixed). */
const DEFAULT_DEFINES: Defines = /* @__PURE__ */ (() => {
  const { WALL_DAPPING_KIND: _, ...defaults } = materialSettings('wallSurface', undefined, () => null).defines;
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
  /** The table of a wall laid around openings (openingsTable(wall)): a texture on WebGPU, written into the shader on WebGL2 (at most 4096 texels there): its bricks are the core's pieces, WallBrick.kind says hole and fill; default none. */
  openings?: OpeningsTable | null | undefined;
  /** A tileable wall (createTileableWall's, at most 128 x 128 cells a period), its edge map written into the shader: its bricks repeat with the period; the params must be its seed, colors and maxLine; default none. */
  tileable?: Period | null | undefined;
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
 * distance), [2] (uv.x, uv.y, corner.x, corner.y), [3] (kind, 0, 0, 0), as WallBrick; bit
 * for bit the core's brickAt (laid around `openings`, where given).
 */
export function wallBrick(inputs: WallBrickInputs): Node<'mat4'> {
  const { origin, local, params } = inputs;
  return onBackend(compileOf(inputs), (f) => f.brick({ origin, local, params })) as Node<'mat4'>;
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
  const { origin, local, dx, dy, params, shading } = inputs;
  if (shading.length !== SLOTS) throw new RangeError(`shading must be ${SLOTS} vec4 nodes (packShading's slots), got ${shading.length}`);
  const slots = Object.fromEntries(slotNames.map((n, k) => [n, shading[k]!]));
  return onBackend(compileOf(inputs), (f) => f.surface({ origin, local, dx, dy, params, ...slots })) as Node<'mat4'>;
}

/** What wallView draws: wallSurface's inputs and one of VIEWS. */
export interface WallViewInputs extends WallSurfaceInputs {
  view: WallView;
}

/**
 * One of the views of stochastic-wall/three's wallShaderMaterial over a pixel (TSL node
 * function; wallViewOver of the libraries, filtered as wallSurface): a vec3 node in
 * display (sRGB) values, as the renderer and wallShaderMaterial write them; 'bricks' gives
 * each brick the colour of its random value, the core's.
 */
export function wallView(inputs: WallViewInputs): Node<'vec3'> {
  const { origin, local, dx, dy, params, shading, view } = inputs;
  const mode = VIEWS.indexOf(view);
  if (mode < 0) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  if (shading.length !== SLOTS) throw new RangeError(`shading must be ${SLOTS} vec4 nodes (packShading's slots), got ${shading.length}`);
  const slots = Object.fromEntries(slotNames.map((n, k) => [n, shading[k]!]));
  return onBackend(compileOf(inputs), (f) => f.view({ mode: int(mode), origin, local, dx, dy, params, ...slots })) as Node<'vec3'>;
}

/** What wallTiltNormal tilts: a view-space normal (vec3), st the wall point in cell heights on both axes (vec2), slope d height / d st (vec2: -normal.xy / normal.z of the surface's). */
export interface WallTiltInputs extends WallCompile {
  normal: Node<'vec3'>;
  st: Node<'vec2'>;
  slope: Node<'vec2'>;
}

/** The normal tilted by the relief's slope through the cotangent frame of st: no tangent attribute needed (TSL node function; vec3, view space). */
export function wallTiltNormal(inputs: WallTiltInputs): Node<'vec3'> {
  const { normal, st, slope } = inputs;
  return tiltAlong(normal, dFdx(st), dFdy(st), slope, compileOf(inputs));
}

/** wallTiltNormal given st's screen derivatives (a world projection's, projected rather than differentiated). */
export function tiltAlong(normal: Node<'vec3'>, st0: Node<'vec2'>, st1: Node<'vec2'>, slope: Node<'vec2'>, c: Compile): Node<'vec3'> {
  return onBackend(c, (f) => f.tilt({ normal, q0: dFdx(positionView), q1: dFdy(positionView), st0, st1, slope })) as Node<'vec3'>;
}

/**
 * wallSurface with its normal tilted as wallTiltNormal tilts `normal` (a view normal, by
 * the screen derivatives q0, q1 of the view position and st0, st1 of the wall point in
 * cell heights): the mat4 of wallSurface, its column 1 holding the tilted view normal
 * (xyz) and the roughness, so that a weighted sum of them over projections is the
 * material's normal and colour at once (the triplanar loop of tsl/material.ts).
 */
export function wallSurfaceTilted(inputs: WallSurfaceInputs & { normal: Node<'vec3'>; q0: Node<'vec3'>; q1: Node<'vec3'>; st0: Node<'vec2'>; st1: Node<'vec2'> }): Node<'mat4'> {
  const { origin, local, dx, dy, params, shading, normal, q0, q1, st0, st1 } = inputs;
  const slots = Object.fromEntries(slotNames.map((n, k) => [n, shading[k]!]));
  return onBackend(compileOf(inputs), (f) => f.tilted({ origin, local, dx, dy, params, ...slots, normal, q0, q1, st0, st1 })) as Node<'mat4'>;
}

/**
 * Where the view ray entering the wall at origin + local (cells) first meets the bricks'
 * shape, moving by `shift` (cells) from the face down to the mortar's floor, in the
 * defines' WALL_PARALLAX steps (wallParallax of the libraries; docs/SHADING.md): a vec2
 * node, relative to origin. For the materials' parallax (tsl/material.ts), not exported.
 */
export function wallParallaxPoint(inputs: WallBrickInputs & { shift: Node<'vec2'>; shading: readonly Node<'vec4'>[] }): Node<'vec2'> {
  const { origin, local, shift, params, shading } = inputs;
  const slots = Object.fromEntries(slotNames.map((n, k) => [n, shading[k]!]));
  return onBackend(compileOf(inputs), (f) => f.parallax({ origin, local, shift, params, ...slots })) as Node<'vec2'>;
}

/** Column k (a vec4) of a mat4 node, as wallBrick and wallSurface pack their results. */
export function column(m: Node<'mat4'>, k: number): Node<'vec4'> {
  return (m as unknown as { element(i: number): Node<'vec4'> }).element(k);
}

