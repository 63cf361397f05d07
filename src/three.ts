// stochastic-wall/three: the wall on three.js meshes. `three` is an optional peer
// dependency: only this subpath imports it.
//
// The wall is drawn in the mesh's UV space: a point with texture coordinates uv lies at
// wall coordinates origin + uv * scale (cells), queried with wallBrickAt so that the
// tiling stays exact and the shading smooth far from 0 (docs/PRECISION.md). The look is
// the plain one of the renderer's 'shaded' view, lit: albedo per brick, mortar rougher
// than stone, and a normal from the brick's distance to its sides (a bevel).
import { MeshStandardMaterial, ShaderMaterial, Vector2, Vector3, type MeshStandardMaterialParameters } from 'three';
import { library } from './glsl.js';
import { COORD_LIMIT, wallOptions, type WallOptions } from './core/wall.js';
import { dappingKind } from './core/dapping.js';
import { checkInteger, checkOptions, formatValue } from './core/check.js';
import { glslMaxLine } from './render/constants.js';
import { createShading, packShading, presets, shadingFeatures, type PresetName, type Shading, type ShadingChanges } from './core/shading.js';
import { VIEWS, type WallView } from './render/views.js';

/** Options of `wallMaterial` and `wallShaderMaterial`; every field optional. */
export interface WallMaterialOptions extends WallOptions {
  /** Cells per UV unit, finite in (0, 2^20]; default 8. */
  scale?: number | undefined;
  /** The integer cell at uv (0, 0), |x|, |y| < 2^23; default [0, 0]. */
  origin?: readonly [number, number] | undefined;
  /** Mortar half-width, in cells, in [0, 0.25]; default 0.03. */
  mortar?: number | undefined;
  /** Bevel width, in cells, in (0, 0.5]: how far from its sides a brick's face is flat; default 0.15. */
  bevel?: number | undefined;
  /** Slope of the bevel (height over width), in [0, 4]; default 1. */
  relief?: number | undefined;
}

/** The uniforms a wall material reads; change `.value` to update a live material. */
export interface WallUniforms {
  wallParams: { value: Vector3 };
  wallOrigin: { value: Vector2 };
  wallScale: { value: number };
  wallMortar: { value: number };
  wallBevel: { value: number };
  wallRelief: { value: number };
}

const KNOWN = ['seed', 'colors', 'maxLine', 'scale', 'origin', 'mortar', 'bevel', 'relief'] as const;

function checkRange(name: string, value: unknown, lo: number, hi: number, fallback: number, open = false): number {
  const v = value === undefined ? fallback : value;
  if (typeof v !== 'number' || !(open ? v > lo : v >= lo) || !(v <= hi)) {
    throw new RangeError(`${name} must be a number in ${open ? '(' : '['}${lo}, ${hi}], got ${formatValue(v)}`);
  }
  return v;
}

/** Checked uniforms and the dapping kind for `options`; RangeError naming the field on bad input. */
function wallUniforms(what: string, options: WallMaterialOptions | undefined): { uniforms: WallUniforms; kind: number } {
  const o = checkOptions(what, options, KNOWN);
  const w = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const origin = o.origin === undefined ? [0, 0] : o.origin;
  if (!Array.isArray(origin) || origin.length !== 2) throw new RangeError(`origin must be [x, y], two integers, got ${formatValue(origin)}`);
  const ox = checkInteger('origin[0]', origin[0], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  const oy = checkInteger('origin[1]', origin[1], -COORD_LIMIT + 1, COORD_LIMIT - 1);
  const uniforms: WallUniforms = {
    wallParams: { value: new Vector3(w.seed, w.colors, glslMaxLine(w.maxLine)) },
    wallOrigin: { value: new Vector2(ox, oy) },
    wallScale: { value: checkRange('scale', o.scale, 0, 2 ** 20, 8, true) },
    wallMortar: { value: checkRange('mortar', o.mortar, 0, 0.25, 0.03) },
    wallBevel: { value: checkRange('bevel', o.bevel, 0, 0.5, 0.15, true) },
    wallRelief: { value: checkRange('relief', o.relief, 0, 4, 1) },
  };
  return { uniforms, kind: dappingKind(w.maxLine) };
}

/** The uniforms, the varying and the library, for the top of a fragment shader. */
const FRAGMENT_HEAD = `
uniform vec3 wallParams;
uniform vec2 wallOrigin;
uniform float wallScale;
uniform float wallMortar;
uniform float wallBevel;
uniform float wallRelief;
varying vec2 vWallUv;
${library}
// The wall at this fragment: its brick, mortar mask, albedo, and the slope of its bevel
// (d height / d cell coordinates), from the distance to the nearest side.
struct WallFragment { WallBrick brick; float mortar; vec3 albedo; vec2 slope; };
WallFragment wallFragment() {
  WallFragment f;
  vec2 local = vWallUv * wallScale;
  f.brick = wallBrickAt(wallOrigin, local, WallParams(wallParams.x, wallParams.y, wallParams.z));
  float pixel = length(fwidth(local));
  f.mortar = 1.0 - smoothstep(wallMortar - pixel, wallMortar + pixel, f.brick.distance);
  f.albedo = mix(wallBrickColour(f.brick.random), vec3(0.23, 0.21, 0.2), f.mortar);
  // The nearest side's inward direction, and how steep the bevel is at this distance.
  vec2 d0 = local - f.brick.rect.xy, d1 = f.brick.rect.zw - local;
  float m = min(min(d0.x, d1.x), min(d0.y, d1.y));
  vec2 inward = m == d0.x ? vec2(1.0, 0.0) : m == d1.x ? vec2(-1.0, 0.0) : m == d0.y ? vec2(0.0, 1.0) : vec2(0.0, -1.0);
  float t = clamp((f.brick.distance - wallMortar) / wallBevel, 0.0, 1.0);
  f.slope = (1.0 - f.mortar) * wallRelief * 6.0 * t * (1.0 - t) * inward;
  return f;
}
// The normal tilted by a slope in wall coordinates, in view space, through the
// cotangent frame of the wall coordinates (no tangent attribute needed).
vec3 wallPerturb(vec3 normal, vec3 viewPosition, vec2 slope) {
  vec2 st = vWallUv * wallScale;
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
  const { uniforms, kind } = wallUniforms('wallMaterial', wall);
  const material = new MeshStandardMaterial({ roughness: 0.8, metalness: 0, ...params });
  material.defines = { ...material.defines, WALL_DAPPING_KIND: kind };
  material.userData.wall = uniforms;
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = after(after(shader.vertexShader, '#include <common>', 'varying vec2 vWallUv;'), '#include <uv_vertex>', 'vWallUv = uv;');
    let f = after(shader.fragmentShader, '#include <common>', FRAGMENT_HEAD);
    f = after(f, '#include <map_fragment>', 'WallFragment wall = wallFragment();\ndiffuseColor.rgb *= wall.albedo;');
    f = after(f, '#include <roughnessmap_fragment>', 'roughnessFactor = mix(roughnessFactor, 1.0, wall.mortar);');
    f = after(f, '#include <normal_fragment_maps>', 'normal = wallPerturb(normal, -vViewPosition, wall.slope);');
    shader.fragmentShader = f;
  };
  return material;
}

/** A shading option (a preset's name or fields over presets.castle) as a Shading; RangeError on a bad one. */
function shadingOf(input: PresetName | ShadingChanges | undefined): Shading {
  if (typeof input !== 'string') return createShading(input);
  if (!Object.hasOwn(presets, input)) throw new RangeError(`shading must be one of ${Object.keys(presets).join(', ')} or an object of Shading fields, got ${formatValue(input)}`);
  return presets[input as PresetName];
}

/**
 * An unlit ShaderMaterial drawing one of the renderer's views (VIEWS; default
 * 'shaded', the maps included) in the mesh's UV space with a shading (a preset's name
 * or fields over presets.castle); the uniforms are in `material.uniforms`
 * (`wallShading.value`: packShading of the look).
 */
export function wallShaderMaterial(options?: WallMaterialOptions & { view?: WallView; shading?: PresetName | ShadingChanges }): ShaderMaterial {
  const { view = 'shaded', shading, ...wall } = checkOptions('wallShaderMaterial', options, [...KNOWN, 'view', 'shading']);
  if (!VIEWS.includes(view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  const { uniforms, kind } = wallUniforms('wallShaderMaterial', wall);
  const look = shadingOf(shading);
  return new ShaderMaterial({
    uniforms: { ...uniforms, wallShading: { value: packShading(look) } },
    defines: { WALL_DAPPING_KIND: kind, WALL_VIEW: VIEWS.indexOf(view), WALL_FEATURES: shadingFeatures(look) },
    vertexShader: 'varying vec2 vWallUv;\nvoid main() {\n  vWallUv = uv;\n  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);\n}',
    fragmentShader: `${FRAGMENT_HEAD}
uniform vec4 wallShading[WALL_SHADING_SLOTS];
void main() {
  WallShading s = wallShadingFromSlots(wallShading);
  // wallScale cells per UV unit vertically; a cell is s.aspect heights wide.
  vec2 local = vWallUv * wallScale * vec2(1.0 / s.aspect, 1.0);
  gl_FragColor = vec4(wallView(WALL_VIEW, wallOrigin, local, WallParams(wallParams.x, wallParams.y, wallParams.z), s, fwidth(local.y)), 1.0);
}`,
  });
}

/** The wall point (cells) at texture coordinates (u, v) of a mesh drawn with these options: for picking, `wall.brickAt(...wallPoint(hit.uv, options))`. */
export function wallPoint(uv: { x: number; y: number }, options?: Pick<WallMaterialOptions, 'scale' | 'origin'> & { shading?: PresetName | ShadingChanges }): [number, number] {
  const scale = options?.scale ?? 8, [ox, oy] = options?.origin ?? [0, 0];
  return [ox + (uv.x * scale) / shadingOf(options?.shading).aspect, oy + uv.y * scale];
}
