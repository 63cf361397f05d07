// The views of the wall (the lit surface of <surface>, its maps, and the diagnostics of
// the paper's figures) and supersampling that shares the structure between samples.
// View ids (WALL_VIEW_*) come from <constants>, generated from src/library/views.ts.
#ifndef WALL_SHADING_GLSL
#define WALL_SHADING_GLSL
#include <brick>
#include <surface>
#include <constants>

// A flat colour per brick from its random value (view 'bricks').
vec3 wallBrickColour(float r) {
  vec3 warm = vec3(0.62, 0.47, 0.37), cool = vec3(0.50, 0.50, 0.42);
  float tone = fract(r * 7.0);
  return mix(warm, cool, fract(r * 3.0)) * (0.72 + 0.45 * tone);
}

// Edge colours of the point's cell as triangles towards each edge (view 'structure').
vec3 wallStructure(vec4 tile, vec2 f, float colors) {
  vec2 d = f - 0.5;
  float c = abs(d.x) > abs(d.y) ? (d.x < 0.0 ? tile.z : tile.w) : (d.y < 0.0 ? tile.x : tile.y);
  float t = (c + 0.5) / colors;
  return vec3(t, 1.0 - t, 0.5 + 0.5 * sin(6.2831 * t));
}

// The colour of view `mode` (not orientation or structure) at p for a sample whose
// pixel met brick f; pixel: the sample's footprint on the wall's axes (cells).
vec3 wallFacetView(int mode, WallFacet f, vec2 p, WallShading s, vec2 pixel) {
  if (mode == WALL_VIEW_BRICKS) return wallBrickColour(f.random);
  // As WallBrick.uv and .distance (brick.glsl), from the same rectangle and point.
  vec2 d0 = p - f.rect.xy, d1 = f.rect.zw - p;
  if (mode == WALL_VIEW_UV) return vec3(clamp(d0 / (f.rect.zw - f.rect.xy), 0.0, 1.0), 0.0);
  if (mode == WALL_VIEW_DISTANCE) return vec3(clamp(max(0.0, min(min(d0.x, d1.x), min(d0.y, d1.y))) * 2.0, 0.0, 1.0));
  WallSurface o = wallSurface(f, p, s, pixel);
  if (mode == WALL_VIEW_ALBEDO) return o.albedo;
  if (mode == WALL_VIEW_HEIGHT) return vec3(o.height);
  if (mode == WALL_VIEW_NORMAL) return o.normal * 0.5 + 0.5;
  if (mode == WALL_VIEW_ROUGHNESS) return vec3(o.roughness);
  return wallLit(o, s);
}

// The colour of view `mode` at origin + local (one sample); pixel: its footprint on the
// wall's axes (cells): abs(dFdx(local)) + abs(dFdy(local)) taken before any branch, the
// cells per pixel of a flat view, or vec2(0) for a point sample.
vec3 wallView(int mode, vec2 origin, vec2 local, WallParams w, WallShading s, vec2 pixel) {
  if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) {
    vec2 fl = floor(local);
    vec4 tile = wallTile(origin + fl, w);
    if (mode == WALL_VIEW_STRUCTURE) return wallStructure(tile, local - fl, w.colors);
    // Fig. 14: vertical tiles red, horizontal yellow.
    return tile.x == tile.y ? vec3(0.85, 0.2, 0.2) : vec3(0.93, 0.8, 0.2);
  }
  return wallFacetView(mode, wallFacet(wallBrickAt(origin, local, w), local, s, pixel), local, s, pixel);
}

// Offset in [0, 1)^2 of sample s of a pixel (R2 sequence; sample 0 is the centre).
vec2 wallSampleOffset(int s) {
  return fract(vec2(0.5) + float(s) * vec2(0.7548776662, 0.5698402910));
}

// Sample i of pixel `fragment` of a grid of pixels `size` cells wide from `offset`.
vec2 wallSamplePoint(vec2 offset, vec2 fragment, vec2 size, int i) {
  return offset + (fragment + wallSampleOffset(i)) * size;
}

// The mean of `samples` (1 to 32) samples of pixel `fragment` (integer, e.g.
// floor(gl_FragCoord.xy)) of a grid of pixels `size` cells wide from `offset` (cells,
// the origin's frame); sample 0 is the pixel's centre.
// The structure is shared: one brick query and one facet per brick the pixel meets,
// not per sample. Each round queries the brick of the first sample not yet shaded
// (the centre first), then shades every remaining sample in that brick; a pixel inside
// one brick takes one round, one on a line two, one on a corner three or four. The
// rounds are a loop whose trip count is the number of bricks: no branch around a
// query, since some GPUs (SwiftShader among them) run both sides of every branch. For
// the same reason a round shades its samples in a loop over their bits, not in a loop
// over every sample with the surface behind a select, which paid a surface for every
// sample in every round (32 samples 5.0 times 1 sample; 4.5 with the bits,
// docs/BENCHMARKS.md). A bit's index is the exponent of its float, exactly: GLSL ES
// 3.00 has no findLSB.
// The result equals wallPixelPerSample: a brick's rectangle is the same floats
// whichever of its points found it (brick.glsl), and a facet depends only on the brick
// and the centre; the sum only adds the samples in another order.
vec3 wallPixel(int mode, vec2 origin, vec2 offset, vec2 fragment, vec2 size, int samples, WallParams w, WallShading s) {
  // Each sample filters over its share of the pixel; the facet over the whole pixel.
  vec2 pixel = size * inversesqrt(float(samples));
  vec2 centre = wallSamplePoint(offset, fragment, size, 0);
  vec3 sum = vec3(0.0);
  if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) {
    for (int i = 0; i < samples; i++) sum += wallView(mode, origin, wallSamplePoint(offset, fragment, size, i), w, s, pixel);
    return sum / float(samples);
  }
  // The samples not yet shaded, one bit each.
  uint todo = samples >= 32 ? 0xffffffffu : (1u << uint(samples)) - 1u;
  vec2 p = centre;
  for (int round_ = 0; round_ < samples && todo != 0u; round_++) {
    WallFacet f = wallFacet(wallBrickAt(origin, p, w), centre, s, size);
    uint left = 0u;
    bool found = false;
    for (int i = 0; i < samples; i++) {
      uint bit = 1u << uint(i);
      vec2 q = wallSamplePoint(offset, fragment, size, i);
      bool open_ = (todo & bit) != 0u;
      bool rest = open_ && !wallInside(f.rect, q);
      left |= rest ? bit : 0u;
      p = rest && !found ? q : p;
      found = found || rest;
    }
    for (uint m = todo & ~left; m != 0u; m &= m - 1u) {
      int i = int(floatBitsToUint(float(m & (~m + 1u))) >> 23) - 127;
      sum += wallFacetView(mode, f, wallSamplePoint(offset, fragment, size, i), s, pixel);
    }
    todo = left;
  }
  return sum / float(samples);
}

// Anisotropic filtering, for a footprint seen at an angle (a ground from eye height):
// the pixel's footprint is the parallelogram its screen derivatives dx, dy (cells) span,
// and a footprint many times longer than wide, filtered as its bounding box, would be
// blurred over its length in both directions. It is split along its longer side into
// up to WALL_ANISOTROPY probes, each about as long as the footprint is wide, filtered
// over its own bounding box, and their surfaces averaged (as texture units filter
// anisotropically). A loop whose trip count varies: a pixel seen face on pays one probe.
#ifndef WALL_ANISOTROPY
#define WALL_ANISOTROPY 8
#endif

// How probe j of sample i of `samples` (R2 offsets over the parallelogram, as
// wallPixel's) lies: its point, from the pixel's centre `local`, and its footprint.
struct WallProbe { vec2 point; vec2 pixel; };
struct WallProbes { vec2 major; vec2 minor; int along; vec2 shift; };

// The split of the footprint (dx, dy) of one of `samples` samples: its longer side, its
// other side, and how many probes go along the longer one (1 when point-sampled).
WallProbes wallProbes(vec2 dx, vec2 dy, int samples, WallShading s) {
  vec2 asp = vec2(s.aspect, 1.0);
  float k = inversesqrt(float(samples));
  bool xMajor = dot(dx * asp, dx * asp) >= dot(dy * asp, dy * asp);
  WallProbes p;
  p.major = (xMajor ? dx : dy) * k;
  p.minor = (xMajor ? dy : dx) * k;
  // The parallelogram's length over its width: |major|^2 / |det|.
  vec2 a = p.major * asp, b = p.minor * asp;
  float ratio = dot(a, a) / max(abs(a.x * b.y - a.y * b.x), 1e-30);
  p.along = WALL_ANTIALIAS == 0 ? 1 : int(clamp(ceil(ratio - 0.25), 1.0, float(WALL_ANISOTROPY)));
  // The mean of the samples' offsets, taken off each: the first few points of the R2
  // sequence are not centred on the pixel (4 of them by about 0.14 pixel), and a filter
  // off its pixel's centre shifts every edge.
  p.shift = vec2(0.0);
  for (int i = 0; i < samples; i++) p.shift += wallSampleOffset(i) - 0.5;
  p.shift /= float(samples);
  return p;
}

WallProbe wallProbe(vec2 local, vec2 dx, vec2 dy, int samples, WallProbes p, int i, int j) {
  vec2 o = wallSampleOffset(i) - 0.5 - p.shift;
  WallProbe q;
  q.point = local + dx * o.x + dy * o.y + p.major * ((float(j) + 0.5) / float(p.along) - 0.5);
  q.pixel = abs(p.major) / float(p.along) + abs(p.minor);
  return q;
}

// The surface over a pixel whose centre is at origin + local and whose footprint is
// spanned by dx, dy (cells; dFdx and dFdy of local, taken before any branch): the mean
// of `samples` (1 to 32) samples, each filtered anisotropically. The normal is the mean
// of the probes' mean normals, its length the normalLength.
WallSurface wallSurfaceOver(vec2 origin, vec2 local, vec2 dx, vec2 dy, int samples, WallParams w, WallShading s) {
  WallProbes p = wallProbes(dx, dy, samples, s);
  WallSurface sum = WallSurface(vec3(0.0), 0.0, vec3(0.0), 0.0, vec3(0.0), 0.0, 0.0, 0.0);
  for (int i = 0; i < samples; i++) for (int j = 0; j < p.along; j++) {
    WallProbe q = wallProbe(local, dx, dy, samples, p, i, j);
    WallSurface o = wallSurfaceAt(wallBrickAt(origin, q.point, w), q.point, s, q.pixel);
    sum.albedo += o.albedo;
    sum.height += o.height;
    sum.normal += o.normal * o.normalLength;
    sum.roughness += o.roughness;
    sum.emission += o.emission;
    sum.stone += o.stone;
    sum.occlusion += o.occlusion;
  }
  float n = 1.0 / float(samples * p.along);
  WallSurface o = WallSurface(sum.albedo * n, sum.height * n, normalize(sum.normal), sum.roughness * n, sum.emission * n, sum.stone * n, sum.occlusion * n, length(sum.normal) * n);
  return o;
}

// View `mode` over a pixel as wallSurfaceOver takes it: the mean of its probes' views.
vec3 wallViewOver(int mode, vec2 origin, vec2 local, vec2 dx, vec2 dy, int samples, WallParams w, WallShading s) {
  WallProbes p = wallProbes(dx, dy, samples, s);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < samples; i++) for (int j = 0; j < p.along; j++) {
    WallProbe q = wallProbe(local, dx, dy, samples, p, i, j);
    sum += wallView(mode, origin, q.point, w, s, q.pixel);
  }
  return sum / float(samples * p.along);
}

// wallPixel with a brick query and a facet for every sample: the reference it equals.
vec3 wallPixelPerSample(int mode, vec2 origin, vec2 offset, vec2 fragment, vec2 size, int samples, WallParams w, WallShading s) {
  vec2 pixel = size * inversesqrt(float(samples));
  vec2 centre = wallSamplePoint(offset, fragment, size, 0);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < samples; i++) {
    vec2 p = wallSamplePoint(offset, fragment, size, i);
    if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) sum += wallView(mode, origin, p, w, s, pixel);
    else sum += wallFacetView(mode, wallFacet(wallBrickAt(origin, p, w), centre, s, size), p, s, pixel);
  }
  return sum / float(samples);
}
#endif
