// Shadows with the holes open (docs/THREE.md, "Shadows"). three draws a mesh into a shadow
// map with a depth material of its own (a MeshDepthMaterial, or a MeshDistanceMaterial for
// a point light), which knows nothing of the wall: a wall laid around a door casts the
// shadow of a wall with no door. These depth materials discard the holes as the wall
// material does, reading its uniforms and its defines, so that they follow setWall.
import { BasicDepthPacking, Material, MeshDepthMaterial, MeshDistanceMaterial, REVISION, RGBADepthPacking } from 'three';
import { formatValue } from '../core/check.js';
import { after, FRAGMENT_HEAD, VERTEX_BODY, VERTEX_HEAD } from './chunks.js';

/**
 * The vertex's normal, which a depth shader does not compute, for the world and
 * triplanar mappings (their projection follows it): three's own chunks, as a lit
 * material runs them.
 */
const NORMAL = `#if WALL_MAPPING != 0
#include <beginnormal_vertex>
#include <morphnormal_vertex>
#include <skinnormal_vertex>
#include <defaultnormal_vertex>
#endif`;

/** The shadow materials made for each wall material. */
const following = new WeakMap<object, Material[]>();

/** The wall's defines on a wall material (its base's left out), but parallax: a shadow's holes are where the light sees them, with no view ray to march. */
const wallDefinesOf = (m: Material): Record<string, unknown> => Object.fromEntries(Object.entries(m.defines ?? {}).filter(([k]) => k.startsWith('WALL_') && k !== 'WALL_PARALLAX'));

/** `shadow` made to discard `wall`'s holes: its uniforms, its defines read live, its program keyed by them. */
function follow<T extends Material>(shadow: T, wall: Material & { wall: object }): T {
  Object.defineProperty(shadow, 'defines', { configurable: true, get: () => wallDefinesOf(wall), set: () => {} });
  shadow.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, wall.wall);
    const v = after(shader.vertexShader, '#include <common>', VERTEX_HEAD);
    shader.vertexShader = after(v, '#include <project_vertex>', `${NORMAL}\n${VERTEX_BODY}`);
    const f = after(shader.fragmentShader, '#include <common>', FRAGMENT_HEAD);
    shader.fragmentShader = after(f, '#include <clipping_planes_fragment>', 'if (wallInHole(wallProjections())) discard;');
  };
  shadow.customProgramCacheKey = () => `stochastic-wall shadow ${JSON.stringify(wallDefinesOf(wall))}`;
  following.set(wall, [...(following.get(wall) ?? []), shadow]);
  return shadow;
}

/**
 * A wall material's shadow with its holes open: `Object.assign(mesh, wallShadowMaterials(material))`
 * sets the mesh's customDepthMaterial (directional and spot lights) and
 * customDistanceMaterial (point lights). They read the material's uniforms and follow
 * its setWall; dispose them with it.
 */
export function wallShadowMaterials(material: Material): { customDepthMaterial: MeshDepthMaterial; customDistanceMaterial: MeshDistanceMaterial } {
  const wall = material as Material & { wall?: object; isWallMaterial?: boolean };
  let isWall = false;
  try {
    isWall = wall?.isWallMaterial === true && typeof wall.wall === 'object';
  } catch {
    // A proxy that throws, or a revoked one: not a wall material.
  }
  if (!isWall) throw new TypeError(`wallShadowMaterials takes a wall material (wallMaterial, or a class of wallMaterialClass), got ${formatValue(material)}`);
  // three's own shadow depth material packs depth into RGBA before r182 and writes it plain since.
  const depthPacking = Number.parseInt(REVISION, 10) >= 182 ? BasicDepthPacking : RGBADepthPacking;
  return {
    customDepthMaterial: follow(new MeshDepthMaterial({ depthPacking }), wall as Material & { wall: object }),
    customDistanceMaterial: follow(new MeshDistanceMaterial(), wall as Material & { wall: object }),
  };
}

/** After a change of a wall material's defines (setWall), its shadow materials compile again. */
export function shadowsFollow(material: object): void {
  for (const s of following.get(material) ?? []) s.needsUpdate = true;
}
