// The GLSL the three.js materials add to three's shaders: where the wall lies on the mesh
// (WALL_MAPPING: 0 uv, 1 world, 2 triplanar, 3 box, 4 cylinder; docs/THREE.md) and its surface there.
import { library } from '../library/glsl.js';
import { WALL_FRAGMENT } from '../materials/fragment.js';

/** Splices `add` after `anchor` in `source`; throws when three's shader lacks it. */
export function after(source: string, anchor: string, add: string): string {
  if (!source.includes(anchor)) throw new Error(`stochastic-wall/three: this three.js shader has no ${anchor}; the wall material needs it`);
  return source.replace(anchor, `${anchor}\n${add}`);
}

/** The varyings, each only where its mapping reads it (interpolating the others costs every fragment). */
const VARYINGS = `
#if WALL_MAPPING == 0
varying vec2 vWallUv;
#else
varying vec3 vWallWorld;
varying vec3 vWallNormal;
#endif
#ifdef WALL_PARALLAX
varying vec3 vWallView;
varying vec3 vWallViewNormal;
#endif
flat varying vec2 vWallInstance;`;

/** The varyings and the instanced origin, for the top of a vertex shader (after three's <common>). */
export const VERTEX_HEAD = `
${VARYINGS}
#ifdef USE_INSTANCING
attribute vec2 wallInstanceOrigin;
#endif
`;

/**
 * The vertex's wall inputs, after three's project_vertex (transformed: the object-space
 * position, transformedNormal: the view-space normal). The world position and normal
 * carry instancing and batching, so that each instance lies elsewhere on a world-mapped
 * wall; with 'uv', an instance's wallInstanceOrigin (cells, integers) offsets its origin.
 * The instance origin is flat: interpolating a constant need not give it back exactly.
 * 'box' and 'cylinder' take the world position and normal into the mesh's frame, S^-1 A^T (v - t) of
 * its model matrix [A | t] (materials/box.ts). Parallax reads the view-space position and
 * normal (towards the eye: from the point, or +z for an orthographic camera), whatever the mapping: the march needs only the ray and the
 * wall point's derivatives in one frame.
 */
export const VERTEX_BODY = `
#if WALL_MAPPING == 0
vWallUv = uv;
#else
vec4 wallWorld = vec4(transformed, 1.0);
#ifdef USE_BATCHING
wallWorld = batchingMatrix * wallWorld;
#endif
#ifdef USE_INSTANCING
wallWorld = instanceMatrix * wallWorld;
#endif
vWallWorld = (modelMatrix * wallWorld).xyz;
vWallNormal = (vec4(transformedNormal, 0.0) * viewMatrix).xyz;
#if WALL_MAPPING >= 3
mat3 wallA = mat3(modelMatrix);
vec3 wallS = vec3(length(wallA[0]), length(wallA[1]), length(wallA[2]));
vWallWorld = (transpose(wallA) * (vWallWorld - modelMatrix[3].xyz)) / wallS;
vWallNormal = (transpose(wallA) * vWallNormal) / wallS;
#endif
#endif
#ifdef WALL_PARALLAX
vWallView = mvPosition.xyz;
vWallViewNormal = transformedNormal;
#endif
// USE_INSTANCING is a vertex-shader define only: the fragment reads the varying always.
#ifdef USE_INSTANCING
vWallInstance = wallInstanceOrigin;
#else
vWallInstance = vec2(0.0);
#endif
`;

/** The uniforms, the varyings and the library, and the wall at this fragment, for the top of a fragment shader. */
export const FRAGMENT_HEAD = `
uniform vec3 wallParams;
uniform vec2 wallOrigin;
uniform vec2 wallScale;
uniform float wallSharpness;
${VARYINGS}
#ifdef WALL_PARALLAX
uniform float wallParallaxDepth;
void wallFragmentView(out vec3 position, out vec3 toEye, out vec3 normal) { position = vWallView; toEye = isOrthographic ? vec3(0.0, 0.0, 1.0) : -vWallView; normal = vWallViewNormal; }
#endif
#ifdef WALL_EDGE_MAP
uniform highp usampler2D wallEdgeMap;
uniform vec2 wallEdgeBlocks;
#endif
#ifdef WALL_OPENINGS
uniform highp sampler2D wallOpenings;
uniform int wallOpeningMask;
#endif
${library}
uniform vec4 wallShading[WALL_SHADING_SLOTS];
// The wall's origin at this fragment: an instance's offset added (integers, exact).
vec2 wallFragmentOrigin() { return wallOrigin + vWallInstance; }
${WALL_FRAGMENT}`;
