// The GLSL of the wall materials after the library, shared by stochastic-wall/three and
// stochastic-wall/babylon (docs/THREE.md, docs/BABYLON.md): where the wall lies on the
// mesh (WALL_MAPPING: 0 uv, 1 world, 2 triplanar, 3 box, 4 cylinder) and its surface there.
// Each host declares before it what it reads: vWallUv (uv) or vWallWorld and vWallNormal
// (world, triplanar: a right-handed world; box, cylinder: the same in the mesh's frame,
// materials/box.ts; cylinder also the period, wallEdgeBlocks), the uniforms wallParams, wallScale, wallSharpness and
// wallShading, and `vec2 wallFragmentOrigin()`, the wall's origin at the fragment.

import type { BakedMap } from './bake.js';
import { PARALLAX_MIN_COS } from './parallax.js';

/**
 * The wall's functions: wallProjections, wallFragment, wallViewHere (view `view` of VIEWS
 * here, the projections' views blended by weight), wallInHole, wallPerturb. For 'box' the
 * host gives the point and normal in the mesh's frame, and the world's projection follows.
 * 'cylinder' goes round that frame's y axis: the angle from +z towards +x (so the wall
 * reads unmirrored from outside), the period's width once round (cells, times the aspect:
 * cell heights); the angle's derivatives from the position's, (z dx - x dz) / (x^2 + z^2),
 * with no jump where the angle wraps, so no seam in the footprint. With WALL_PARALLAX
 * (steps; the host gives wallFragmentView: the point, the way to the eye and the normal,
 * in one frame; and the uniform wallParallaxDepth) each
 * projection's point moves where the view ray meets the bricks' shape (wallRelieve;
 * docs/SHADING.md, "Relief in depth"): the ray's step across the surface per unit depth
 * (its lateral part over its part along the normal, that part at least PARALLAX_MIN_COS),
 * into wall coordinates by their gradients on the surface (the cotangent frame of
 * wallTiltNormal, which also measures the depth: a cell height is 1 / the larger
 * gradient, as the tilt takes it). Every later use of the point follows: the surface,
 * the views, the holes. (Comments inside the string ship with it: they are kept out here.)
 */
export const WALL_FRAGMENT = `
// Projection k (along x, y, z) of a world point p, in world units, its sign taken from
// the normal n so that every face reads the wall unmirrored from outside.
vec2 wallProject(int k, vec3 p, vec3 n) {
  if (k == 0) return vec2(n.x < 0.0 ? p.z : -p.z, p.y);
  if (k == 1) return vec2(p.x, n.y < 0.0 ? p.z : -p.z);
  return vec2(n.z < 0.0 ? -p.x : p.x, p.y);
}
// Where this fragment lies on the wall: for each projection drawn (one for 'uv' and
// 'world', up to three for 'triplanar'), the wall point in cell heights, its screen
// derivatives and its weight. WALL_PROJECTIONS, the most drawn, is 1 unless triplanar,
// and then the callers draw that one projection as straight code, not as a weighted sum
// over a loop: measured on SwiftShader, the loop of one made the uv mapping's frame about
// 25% slower (three.js bench, wallMaterial against the same scene before the mappings).
#if WALL_MAPPING == 2
#define WALL_PROJECTIONS 3
#else
#define WALL_PROJECTIONS 1
#endif
struct WallProjections {
  int count;
  vec2 st[WALL_PROJECTIONS], dx[WALL_PROJECTIONS], dy[WALL_PROJECTIONS];
  float weight[WALL_PROJECTIONS];
};
// The scale from cell heights to cells (a cell is aspect heights wide).
vec2 wallCells(WallShading s) { return vec2(1.0 / s.aspect, 1.0); }
#ifdef WALL_PARALLAX
void wallRelieve(inout WallProjections r, vec3 toEye, vec3 normal, vec3 q0, vec3 q1) {
  vec3 v = normalize(toEye);
  vec3 face = cross(q0, q1);
  face = dot(face, v) < 0.0 ? -face : face;
  vec3 n = normalize(normal);
  n = dot(n, face) < 0.0 ? -n : n;
  float vn = dot(v, n);
  vec3 away = (vn * n - v) / max(vn, ${PARALLAX_MIN_COS.toFixed(2)});
  vec3 c1 = cross(q1, n), c0 = cross(n, q0);
  float d = sign(dot(q0, c1)) * wallParallaxDepth;
  WallShading s = wallShadingFromSlots(wallShading);
  WallParams p = WallParams(wallParams.x, wallParams.y, wallParams.z);
  vec2 origin = wallFragmentOrigin(), cells = wallCells(s);
  for (int i = 0; i < r.count; i++) {
    vec3 gs = c1 * r.dx[i].x + c0 * r.dy[i].x, gt = c1 * r.dx[i].y + c0 * r.dy[i].y;
    float g = max(length(gs), length(gt));
    vec2 shift = g > 0.0 ? vec2(dot(gs, away), dot(gt, away)) * (d / g) : vec2(0.0);
    r.st[i] = wallParallax(origin, r.st[i] * cells, shift * cells, WALL_PARALLAX, p, s) / cells;
  }
}
#endif
// The derivatives are taken first, outside any branch: they are undefined in non-uniform
// control flow (an error in WGSL). World mappings project the world position's
// derivatives rather than differentiate the projection: no seam where it changes.
WallProjections wallProjections() {
#ifdef WALL_PARALLAX
  vec3 position, toEye, normal;
  wallFragmentView(position, toEye, normal);
  vec3 q0 = dFdx(position), q1 = dFdy(position);
#endif
  WallProjections r;
  r.count = 1;
  r.weight[0] = 1.0;
#if WALL_MAPPING == 0
  r.st[0] = vWallUv * wallScale; r.dx[0] = dFdx(r.st[0]); r.dy[0] = dFdy(r.st[0]);
#else
  vec3 n = normalize(vWallNormal), q = vWallWorld, qx = dFdx(q), qy = dFdy(q);
#if WALL_MAPPING == 1 || WALL_MAPPING == 3
  // The axis nearest the normal.
  vec3 a = abs(n);
  int k = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  r.st[0] = wallProject(k, q, n) * wallScale; r.dx[0] = wallProject(k, qx, n) * wallScale; r.dy[0] = wallProject(k, qy, n) * wallScale;
#elif WALL_MAPPING == 4
  float round_ = 2.0 * wallEdgeBlocks.x * wallShadingFromSlots(wallShading).aspect * 0.15915494309189535;
  float inv = round_ / max(q.x * q.x + q.z * q.z, 1e-20);
  r.st[0] = vec2(atan(q.x, q.z) * round_, q.y * wallScale.y);
  r.dx[0] = vec2((q.z * qx.x - q.x * qx.z) * inv, qx.y * wallScale.y);
  r.dy[0] = vec2((q.z * qy.x - q.x * qy.z) * inv, qy.y * wallScale.y);
#else
  // The normal's components to the power sharpness, those under 2% of the sum dropped,
  // so that the loops below run over the projections that weigh, not over branches (a
  // rasteriser that runs both sides of every branch then pays only for those).
  vec3 w = pow(abs(n), vec3(wallSharpness));
  w *= step(0.02 * (w.x + w.y + w.z), w);
  w /= w.x + w.y + w.z;
  r.count = 0;
  for (int k = 0; k < 3; k++) {
    if (w[k] > 0.0) {
      r.st[r.count] = wallProject(k, q, n) * wallScale; r.dx[r.count] = wallProject(k, qx, n) * wallScale; r.dy[r.count] = wallProject(k, qy, n) * wallScale;
      r.weight[r.count] = w[k];
      r.count++;
    }
  }
#endif
#endif
#ifdef WALL_PARALLAX
  wallRelieve(r, toEye, normal, q0, q1);
#endif
  return r;
}
// What a fragment draws: the surface (the projections' surfaces blended by weight) and,
// for each projection, the relief's slope (d height / d wall coordinates, as the normal sees it).
struct WallFragment {
  WallSurface surface;
  WallProjections at;
  vec2 slope[WALL_PROJECTIONS];
};
WallFragment wallFragment() {
  WallShading s = wallShadingFromSlots(wallShading);
  WallParams p = WallParams(wallParams.x, wallParams.y, wallParams.z);
  vec2 origin = wallFragmentOrigin(), cells = wallCells(s);
  WallFragment f;
  f.at = wallProjections();
#if WALL_PROJECTIONS == 1
  f.surface = wallSurfaceOver(origin, f.at.st[0] * cells, f.at.dx[0] * cells, f.at.dy[0] * cells, WALL_SAMPLES, p, s);
  f.slope[0] = -f.surface.normal.xy / f.surface.normal.z;
#else
  f.surface = WallSurface(vec3(0.0), 0.0, vec3(0.0), 0.0, vec3(0.0), 0.0, 0.0, 0.0);
  for (int i = 0; i < f.at.count; i++) {
    WallSurface o = wallSurfaceOver(origin, f.at.st[i] * cells, f.at.dx[i] * cells, f.at.dy[i] * cells, WALL_SAMPLES, p, s);
    float t = f.at.weight[i];
    f.surface.albedo += t * o.albedo; f.surface.height += t * o.height; f.surface.normal += t * o.normal;
    f.surface.roughness += t * o.roughness; f.surface.emission += t * o.emission; f.surface.stone += t * o.stone;
    f.surface.occlusion += t * o.occlusion; f.surface.normalLength += t * o.normalLength;
    f.slope[i] = -o.normal.xy / o.normal.z;
  }
#endif
  return f;
}
// Whether this fragment lies in a hole of the openings (docs/OPENINGS.md): decided at the
// fragment's centre, where the projection that weighs most puts it, as the core's brickAt
// there says. The material discards it last, after every derivative has been taken.
bool wallInHole(WallProjections at) {
#ifdef WALL_OPENINGS
  int k = 0;
  for (int i = 1; i < at.count; i++) k = at.weight[i] > at.weight[k] ? i : k;
  WallShading s = wallShadingFromSlots(wallShading);
  return wallBrickAt(wallFragmentOrigin(), at.st[k] * wallCells(s), WallParams(wallParams.x, wallParams.y, wallParams.z)).kind == 1.0;
#else
  return false;
#endif
}
// The mesh's normal (view space) tilted by each projection's relief (wallTiltNormal),
// blended by weight; the view position's derivatives taken in uniform control flow.
vec3 wallPerturb(vec3 normal, vec3 viewPosition, WallFragment f) {
  vec3 q0 = dFdx(viewPosition), q1 = dFdy(viewPosition);
#if WALL_PROJECTIONS == 1
  return wallTiltNormal(normal, q0, q1, f.at.dx[0], f.at.dy[0], f.slope[0]);
#else
  vec3 sum = vec3(0.0);
  for (int i = 0; i < f.at.count; i++) sum += f.at.weight[i] * wallTiltNormal(normal, q0, q1, f.at.dx[i], f.at.dy[i], f.slope[i]);
  return normalize(sum);
#endif
}
vec3 wallViewHere(int view, WallProjections at) {
  WallShading s = wallShadingFromSlots(wallShading);
  WallParams p = WallParams(wallParams.x, wallParams.y, wallParams.z);
  vec2 origin = wallFragmentOrigin(), cells = wallCells(s);
#if WALL_PROJECTIONS == 1
  return wallViewOver(view, origin, at.st[0] * cells, at.dx[0] * cells, at.dy[0] * cells, WALL_SAMPLES, p, s);
#else
  vec3 colour = vec3(0.0);
  for (int i = 0; i < at.count; i++) colour += at.weight[i] * wallViewOver(view, origin, at.st[i] * cells, at.dx[i] * cells, at.dy[i] * cells, WALL_SAMPLES, p, s);
  return colour;
#endif
}
`;

/**
 * What each map of a bake writes (three's and Babylon's), from the fragment's blended surface o
 * (`WallFragment f = wallFragment(); WallSurface o = f.surface;`). The albedo is written
 * linear (pow 2.2, as wallMaterial converts it) into an sRGB target, which encodes it;
 * the occlusion as wallMaterial dims the light (its display value to linear, and the
 * shortened mean normal), for three's aoMap.
 */
export const BAKED_GLSL: Readonly<Record<BakedMap, string>> = {
  albedo: 'vec4(pow(o.albedo, vec3(2.2)), wallInHole(f.at) ? 0.0 : 1.0)',
  normal: 'vec4(normalize(o.normal) * vec3(0.5, 0.5 * float(WALL_NORMAL_Y), 0.5) + 0.5, 1.0)',
  roughness: 'vec4(pow(o.occlusion, 2.2) * o.normalLength, o.roughness, 0.0, 1.0)',
  height: 'vec4(o.height, 0.0, 0.0, 1.0)',
  emission: 'vec4(pow(o.emission, vec3(2.2)), 1.0)',
};
