// stochastic-wall/three: the wall on three.js meshes. `three` is an optional peer
// dependency: only this subpath imports it.
//
// The wall is drawn in the mesh's UV space: a point with texture coordinates uv lies at
// wall coordinates origin + uv * scale (cells), queried with wallBrickAt so that the
// tiling stays exact and the shading smooth far from 0 (docs/PRECISION.md). The look is
// the renderer's surface (docs/SHADING.md), one shading for both materials: three.js
// lights wallMaterial with its albedo, roughness, normal and emission.
import { MeshStandardMaterial, ShaderMaterial, Vector2, Vector3, type Material, type MeshStandardMaterialParameters } from 'three';
import { library } from './glsl.js';
import { checkOptions, formatValue, readField } from './core/check.js';
import { MATERIAL_KNOWN as KNOWN, materialParameters, materialSettings, placement, type WallMaterialOptions } from './render/material.js';
import { VIEWS, type WallView } from './render/views.js';

/** Options of `wallMaterial` and `wallShaderMaterial` (and of stochastic-wall/tsl's `wallNodeMaterial`); every field optional. */
export type { WallMaterialOptions };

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

/** Checked uniforms, the dapping kind and the shading features for `options`; RangeError naming the field on bad input. */
function wallUniforms(what: string, options: WallMaterialOptions | undefined): { uniforms: WallUniforms; defines: Record<string, number> } {
  const m = materialSettings(what, options);
  const uniforms: WallUniforms = {
    wallParams: { value: new Vector3(...m.params) },
    wallOrigin: { value: new Vector2(...m.origin) },
    wallScale: { value: m.scale },
    wallShading: { value: m.shading },
  };
  return { uniforms, defines: m.defines };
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
// The normal tilted by a slope in wall coordinates, in view space (wallTiltNormal).
vec3 wallPerturb(vec3 normal, vec3 viewPosition, vec2 slope) {
  vec2 st = vWallUv * wallScale; // cell heights on both axes, as the slope is
  return wallTiltNormal(normal, dFdx(viewPosition), dFdy(viewPosition), dFdx(st), dFdy(st), slope);
}
`;

/**
 * Makes `material` say, once, that it draws nothing under three's WebGPURenderer (which
 * ignores onBeforeCompile and ShaderMaterial) and that stochastic-wall/tsl is the one to
 * use. WebGPURenderer's node builder reads every material's `contextNode` before it
 * builds; WebGLRenderer never does, so a getter there tells the two apart.
 */
function sayWhenOnWebGPU(material: Material, what: string): void {
  let said = false;
  Object.defineProperty(material, 'contextNode', {
    configurable: true,
    get() {
      if (!said) {
        said = true;
        console.error(`stochastic-wall/three: ${what} is for WebGLRenderer; three's WebGPURenderer draws it ${what === 'wallMaterial' ? 'as a plain white MeshStandardMaterial' : 'black'}. Use wallNodeMaterial from stochastic-wall/tsl (the same options, both of WebGPURenderer's backends).`);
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
 * A MeshStandardMaterial whose albedo, roughness and normal come from the wall (via
 * onBeforeCompile); `material` takes any other MeshStandardMaterial parameters. The
 * uniforms are in `material.userData.wall` (WallUniforms). Throws RangeError naming the
 * field on bad options.
 */
export function wallMaterial(options?: WallMaterialOptions & { material?: MeshStandardMaterialParameters }): MeshStandardMaterial {
  const { material: params, ...wall } = checkOptions('wallMaterial', options, [...KNOWN, 'material']);
  const { uniforms, defines } = wallUniforms('wallMaterial', wall);
  const material = new MeshStandardMaterial({ roughness: 1, metalness: 0, ...materialParameters<MeshStandardMaterialParameters>(params, 'MeshStandardMaterial') });
  material.defines = { ...material.defines, ...defines };
  material.userData.wall = uniforms;
  sayWhenOnWebGPU(material, 'wallMaterial');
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
  const material = new ShaderMaterial({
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
  sayWhenOnWebGPU(material, 'wallShaderMaterial');
  return material;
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
