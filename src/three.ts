// stochastic-wall/three: the wall on three.js meshes. `three` is an optional peer
// dependency: only this subpath imports it.
//
// The wall is drawn in the mesh's UV space: a point with texture coordinates uv lies at
// wall coordinates origin + uv * scale (cells), queried with wallBrickAt so that the
// tiling stays exact and the shading smooth far from 0 (docs/PRECISION.md). The look is
// the renderer's surface (docs/SHADING.md), one shading for both materials: three.js
// lights wallMaterial with its albedo, roughness, normal and emission.
import { MeshStandardMaterial, ShaderMaterial, Vector2, Vector3, type MeshStandardMaterialParameters } from 'three';
import { library } from './glsl.js';
import { COORD_LIMIT, wallOptions, type WallOptions } from './core/wall.js';
import { dappingKind } from './core/dapping.js';
import { checkInteger, checkOptions, formatValue, isArray, ownElements, readField } from './core/check.js';
import { glslMaxLine } from './render/constants.js';
import { packShading, shadingFeatures, shadingOption, type PresetName, type Shading, type ShadingChanges } from './core/shading.js';
import { VIEWS, type WallView } from './render/views.js';

/** Options of `wallMaterial` and `wallShaderMaterial`; every field optional. */
export interface WallMaterialOptions extends WallOptions {
  /** Cell heights per UV unit, finite in (0, 2^20]; default 8 (a cell is shading.aspect heights wide). */
  scale?: number | undefined;
  /** The integer cell at uv (0, 0), |x|, |y| < 2^23; default [0, 0]. */
  origin?: readonly [number, number] | undefined;
  /** The look: a preset's name or Shading fields over presets.castle; default 'castle'. */
  shading?: PresetName | ShadingChanges | undefined;
  /** Filter the look over each pixel's footprint (both screen derivatives, anisotropically); default true; false point-samples it. */
  antialias?: boolean | undefined;
  /** Samples per pixel, an integer in [1, 32] (each filtered over its share of the pixel); default 1. */
  samples?: number | undefined;
  /** Most probes along a footprint seen at an angle, an integer in [1, 16] (1: its bounding box); default 8. */
  anisotropy?: number | undefined;
}

/**
 * The uniforms a wall material reads; change `.value` to update a live material
 * (`wallShading.value.set(packShading(...))` for a look with the same features).
 */
export interface WallUniforms {
  wallParams: { value: Vector3 };
  wallOrigin: { value: Vector2 };
  wallScale: { value: number };
  wallShading: { value: Float32Array };
}

const KNOWN = ['seed', 'colors', 'maxLine', 'scale', 'origin', 'shading', 'antialias', 'samples', 'anisotropy'] as const;

function checkRange(name: string, value: unknown, lo: number, hi: number, fallback: number, open = false): number {
  const v = value === undefined ? fallback : value;
  if (typeof v !== 'number' || !(open ? v > lo : v >= lo) || !(v <= hi)) {
    throw new RangeError(`${name} must be a number in ${open ? '(' : '['}${lo}, ${hi}], got ${formatValue(v)}`);
  }
  return v;
}

/** Where the wall lies on the mesh: scale, origin and look, checked (RangeError naming the field). */
function placement(o: Partial<WallMaterialOptions>): { scale: number; ox: number; oy: number; look: Shading } {
  const origin = o.origin === undefined ? [0, 0] : ownElements('origin', o.origin);
  if (!origin || origin.length !== 2) throw new RangeError(`origin must be [x, y], two integers, got ${formatValue(o.origin)}`);
  const ox = checkInteger('origin[0]', origin[0], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  const oy = checkInteger('origin[1]', origin[1], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  return { scale: checkRange('scale', o.scale, 0, 2 ** 20, 8, true), ox, oy, look: shadingOption(o.shading) };
}

/** Checked uniforms, the dapping kind and the shading features for `options`; RangeError naming the field on bad input. */
function wallUniforms(what: string, options: WallMaterialOptions | undefined): { uniforms: WallUniforms; defines: Record<string, number> } {
  const o = checkOptions(what, options, KNOWN);
  if (o.antialias !== undefined && typeof o.antialias !== 'boolean') throw new RangeError(`antialias must be true or false, got ${formatValue(o.antialias)}`);
  const samples = checkInteger('samples', o.samples ?? 1, 1, 32);
  const anisotropy = checkInteger('anisotropy', o.anisotropy ?? 8, 1, 16);
  const w = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const { scale, ox, oy, look } = placement(o);
  const uniforms: WallUniforms = {
    wallParams: { value: new Vector3(w.seed, w.colors, glslMaxLine(w.maxLine)) },
    wallOrigin: { value: new Vector2(ox, oy) },
    wallScale: { value: scale },
    wallShading: { value: packShading(look) },
  };
  return { uniforms, defines: { WALL_DAPPING_KIND: dappingKind(w.maxLine), WALL_FEATURES: shadingFeatures(look), WALL_ANTIALIAS: o.antialias === false ? 0 : 1, WALL_SAMPLES: samples, WALL_ANISOTROPY: anisotropy } };
}

/** A copy of the `material` option (three's own parameters, checked by three): undefined or an object whose own fields can be read. */
function materialParameters(params: unknown): MeshStandardMaterialParameters {
  if (params === undefined) return {};
  if (typeof params !== 'object' || params === null || isArray(params)) throw new TypeError(`material must be an object of MeshStandardMaterial parameters, got ${formatValue(params)}`);
  try {
    return { ...params };
  } catch (e) {
    throw new TypeError(`material could not be read: ${(e as Error).message}`);
  }
}

/** The uniforms, the varying and the library, for the top of a fragment shader. */
const FRAGMENT_HEAD = `
uniform vec3 wallParams;
uniform vec2 wallOrigin;
uniform float wallScale;
varying vec2 vWallUv;
${library}
uniform vec4 wallShading[WALL_SHADING_SLOTS];
// This fragment's point in cells (a cell is aspect heights wide).
vec2 wallLocal(WallShading s) {
  return vWallUv * wallScale * vec2(1.0 / s.aspect, 1.0);
}
// The wall's surface at this fragment, filtered over its footprint (both screen
// derivatives of the wall point, taken first, outside any branch: derivatives are
// undefined in non-uniform control flow, an error in WGSL), and the slope of its
// relief (d height / d wall coordinates in cell heights, as the normal sees it).
struct WallFragment { WallSurface surface; vec2 slope; };
WallFragment wallFragment() {
  WallShading s = wallShadingFromSlots(wallShading);
  vec2 local = wallLocal(s);
  vec2 dx = dFdx(local), dy = dFdy(local);
  WallFragment f;
  f.surface = wallSurfaceOver(wallOrigin, local, dx, dy, WALL_SAMPLES, WallParams(wallParams.x, wallParams.y, wallParams.z), s);
  f.slope = -f.surface.normal.xy / f.surface.normal.z;
  return f;
}
// The normal tilted by a slope in wall coordinates, in view space, through the
// cotangent frame of the wall coordinates (no tangent attribute needed).
vec3 wallPerturb(vec3 normal, vec3 viewPosition, vec2 slope) {
  vec2 st = vWallUv * wallScale; // cell heights on both axes, as the slope is
  vec3 q0 = dFdx(viewPosition), q1 = dFdy(viewPosition);
  vec2 st0 = dFdx(st), st1 = dFdy(st);
  vec3 q1perp = cross(q1, normal), q0perp = cross(normal, q0);
  vec3 T = q1perp * st0.x + q0perp * st1.x;
  vec3 B = q1perp * st0.y + q0perp * st1.y;
  float det = max(dot(T, T), dot(B, B));
  float s = det == 0.0 ? 0.0 : inversesqrt(det);
  return normalize(normal - slope.x * T * s - slope.y * B * s);
}
`;

/** Splices `add` after `anchor` in `source`; throws when three's shader lacks it. */
function after(source: string, anchor: string, add: string): string {
  if (!source.includes(anchor)) throw new Error(`stochastic-wall/three: this three.js shader has no ${anchor}; the wall material needs it`);
  return source.replace(anchor, `${anchor}\n${add}`);
}

/**
 * A MeshStandardMaterial whose albedo, roughness and normal come from the wall (via
 * onBeforeCompile); `material` takes any other MeshStandardMaterial parameters. The
 * uniforms are in `material.userData.wall` (WallUniforms). Throws RangeError naming the
 * field on bad options.
 */
export function wallMaterial(options?: WallMaterialOptions & { material?: MeshStandardMaterialParameters }): MeshStandardMaterial {
  const { material: params, ...wall } = checkOptions('wallMaterial', options, [...KNOWN, 'material']);
  const { uniforms, defines } = wallUniforms('wallMaterial', wall);
  const material = new MeshStandardMaterial({ roughness: 1, metalness: 0, ...materialParameters(params) });
  material.defines = { ...material.defines, ...defines };
  material.userData.wall = uniforms;
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = after(after(shader.vertexShader, '#include <common>', 'varying vec2 vWallUv;'), '#include <uv_vertex>', 'vWallUv = uv;');
    let f = after(shader.fragmentShader, '#include <common>', FRAGMENT_HEAD);
    // The albedo is a display (sRGB) colour, as the palette gives it: to linear for three's lighting.
    // The occlusion and the shortened mean normal dim the diffuse light as wallLit's do.
    f = after(f, '#include <map_fragment>', 'WallFragment wall = wallFragment();\ndiffuseColor.rgb *= pow(wall.surface.albedo * wall.surface.occlusion, vec3(2.2)) * wall.surface.normalLength;');
    f = after(f, '#include <roughnessmap_fragment>', 'roughnessFactor *= wall.surface.roughness;');
    f = after(f, '#include <normal_fragment_maps>', 'normal = wallPerturb(normal, -vViewPosition, wall.slope);');
    f = after(f, '#include <emissivemap_fragment>', 'totalEmissiveRadiance += pow(wall.surface.emission, vec3(2.2));');
    shader.fragmentShader = f;
  };
  return material;
}


/**
 * An unlit ShaderMaterial drawing one of the renderer's views (VIEWS; default
 * 'shaded', the maps included: bake one into a render target for a game's texture) in
 * the mesh's UV space; the uniforms are in `material.uniforms`.
 */
export function wallShaderMaterial(options?: WallMaterialOptions & { view?: WallView }): ShaderMaterial {
  const { view = 'shaded', ...wall } = checkOptions('wallShaderMaterial', options, [...KNOWN, 'view']);
  if (!VIEWS.includes(view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  const { uniforms, defines } = wallUniforms('wallShaderMaterial', wall);
  return new ShaderMaterial({
    uniforms: { ...uniforms },
    defines: { ...defines, WALL_VIEW: VIEWS.indexOf(view) },
    vertexShader: 'varying vec2 vWallUv;\nvoid main() {\n  vWallUv = uv;\n  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);\n}',
    fragmentShader: `${FRAGMENT_HEAD}
void main() {
  WallShading s = wallShadingFromSlots(wallShading);
  vec2 local = wallLocal(s);
  vec2 dx = dFdx(local), dy = dFdy(local);
  gl_FragColor = vec4(wallViewOver(WALL_VIEW, wallOrigin, local, dx, dy, WALL_SAMPLES, WallParams(wallParams.x, wallParams.y, wallParams.z), s), 1.0);
}`,
  });
}

/**
 * The wall point (cells) at texture coordinates uv = { x, y } (finite numbers) of a mesh
 * drawn with these options (a material's own options object will do): for picking,
 * `wall.brickAt(...wallPoint(hit.uv, options))`. RangeError naming a bad argument.
 */
export function wallPoint(uv: { x: number; y: number }, options?: WallMaterialOptions & { view?: WallView; material?: MeshStandardMaterialParameters }): [number, number] {
  if (typeof uv !== 'object' || uv === null) throw new TypeError(`wallPoint takes uv, an { x, y } object (a three.js Vector2), got ${formatValue(uv)}`);
  const [u, v] = (['x', 'y'] as const).map((k) => {
    const value = readField(`uv.${k}`, uv, k);
    if (typeof value !== 'number' || !Number.isFinite(value)) throw new RangeError(`uv.${k} must be a finite number, got ${formatValue(value)}`);
    return value;
  }) as [number, number];
  const { scale, ox, oy, look } = placement(checkOptions('wallPoint', options, [...KNOWN, 'view', 'material']));
  return [ox + (u * scale) / look.aspect, oy + v * scale];
}
