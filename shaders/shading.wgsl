// The views of the wall (the lit surface of <surface>, its maps, and the diagnostics of
// the paper's figures), supersampling that shares the structure between samples, and
// anisotropic filtering: shaders/shading.glsl, step for step. View ids (WALL_VIEW_*)
// come from <constants>, generated from src/library/views.ts.
#include <brick>
#include <surface>
#include <constants>

// A flat colour per brick from its random value (view 'bricks').
fn wallBrickColour(r: f32) -> vec3f {
  let warm = vec3f(0.62, 0.47, 0.37);
  let cool = vec3f(0.50, 0.50, 0.42);
  let tone = fract(r * 7.0);
  return mix(warm, cool, fract(r * 3.0)) * (0.72 + 0.45 * tone);
}

// Edge colours of the point's cell as triangles towards each edge (view 'structure').
fn wallStructure(tile: vec4f, f: vec2f, colors: f32) -> vec3f {
  let d = f - 0.5;
  let c = select(select(tile.y, tile.x, d.y < 0.0), select(tile.w, tile.z, d.x < 0.0), abs(d.x) > abs(d.y));
  let t = (c + 0.5) / colors;
  return vec3f(t, 1.0 - t, 0.5 + 0.5 * sin(6.2831 * t));
}

// The colour of view `mode` (not orientation or structure) at p for a sample whose
// pixel met brick f; pixel: the sample's footprint on the wall's axes (cells).
fn wallFacetView(mode: i32, f: WallFacet, p: vec2f, s: WallShading, pixel: vec2f) -> vec3f {
  if (mode == WALL_VIEW_BRICKS) { return wallBrickColour(f.random); }
  // As WallBrick.uv and .distance (brick.wgsl), from the same rectangle and point.
  let d0 = p - f.rect.xy;
  let d1 = f.rect.zw - p;
  if (mode == WALL_VIEW_UV) { return vec3f(clamp(d0 / (f.rect.zw - f.rect.xy), vec2f(0.0), vec2f(1.0)), 0.0); }
  if (mode == WALL_VIEW_DISTANCE) { return vec3f(clamp(max(0.0, min(min(d0.x, d1.x), min(d0.y, d1.y))) * 2.0, 0.0, 1.0)); }
  let o = wallSurface(f, p, s, pixel);
  if (mode == WALL_VIEW_ALBEDO) { return o.albedo; }
  if (mode == WALL_VIEW_HEIGHT) { return vec3f(o.height); }
  if (mode == WALL_VIEW_NORMAL) { return o.normal * 0.5 + 0.5; }
  if (mode == WALL_VIEW_ROUGHNESS) { return vec3f(o.roughness); }
  return wallLit(o, s);
}

// The colour of view `mode` at origin + local (one sample); pixel: its footprint on the
// wall's axes (cells): abs(dpdx(local)) + abs(dpdy(local)) taken in uniform control
// flow, the cells per pixel of a flat view, or vec2f(0) for a point sample.
fn wallView(mode: i32, origin: vec2f, local: vec2f, w: WallParams, s: WallShading, pixel: vec2f) -> vec3f {
  if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) {
    let fl = floor(local);
    let tile = wallTile(origin + fl, w);
    if (mode == WALL_VIEW_STRUCTURE) { return wallStructure(tile, local - fl, w.colors); }
    // Fig. 14: vertical tiles red, horizontal yellow.
    return select(vec3f(0.93, 0.8, 0.2), vec3f(0.85, 0.2, 0.2), tile.x == tile.y);
  }
  return wallFacetView(mode, wallFacet(wallBrickAt(origin, local, w), local, s, pixel), local, s, pixel);
}

// Offset in [0, 1)^2 of sample s of a pixel (R2 sequence; sample 0 is the centre).
fn wallSampleOffset(s: i32) -> vec2f {
  return fract(vec2f(0.5) + f32(s) * vec2f(0.7548776662, 0.5698402910));
}

// Sample i of pixel `fragment` of a grid of pixels `size` cells wide from `offset`.
fn wallSamplePoint(offset: vec2f, fragment: vec2f, size: vec2f, i: i32) -> vec2f {
  return offset + (fragment + wallSampleOffset(i)) * size;
}

// The mean of `samples` (1 to 32) samples of pixel `fragment` (integer) of a grid of
// pixels `size` cells wide from `offset` (cells, the origin's frame); sample 0 is the
// pixel's centre. One brick query and one facet per brick the pixel meets, not per
// sample (shading.glsl); the result equals wallPixelPerSample.
fn wallPixel(mode: i32, origin: vec2f, offset: vec2f, fragment: vec2f, size: vec2f, samples: i32, w: WallParams, s: WallShading) -> vec3f {
  // Each sample filters over its share of the pixel; the facet over the whole pixel.
  let pixel = size * inverseSqrt(f32(samples));
  let centre = wallSamplePoint(offset, fragment, size, 0);
  var sum = vec3f(0.0);
  if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) {
    for (var i = 0; i < samples; i++) { sum += wallView(mode, origin, wallSamplePoint(offset, fragment, size, i), w, s, pixel); }
    return sum / f32(samples);
  }
  // The samples not yet shaded, one bit each.
  var todo = select((1u << u32(samples)) - 1u, 0xffffffffu, samples >= 32);
  var p = centre;
  for (var round_ = 0; round_ < samples && todo != 0u; round_++) {
    let f = wallFacet(wallBrickAt(origin, p, w), centre, s, size);
    var left = 0u;
    var found = false;
    for (var i = 0; i < samples; i++) {
      let bit = 1u << u32(i);
      let q = wallSamplePoint(offset, fragment, size, i);
      let open_ = (todo & bit) != 0u;
      let rest = open_ && !wallInside(f.rect, q);
      left |= select(0u, bit, rest);
      p = select(p, q, rest && !found);
      found = found || rest;
    }
    // The samples in this brick, by their bits (shading.glsl says why).
    for (var m = todo & ~left; m != 0u; m &= m - 1u) {
      sum += wallFacetView(mode, f, wallSamplePoint(offset, fragment, size, i32(firstTrailingBit(m))), s, pixel);
    }
    todo = left;
  }
  return sum / f32(samples);
}

// Anisotropic filtering (shading.glsl): the footprint spanned by dx, dy (cells) split
// along its longer side into up to WALL_ANISOTROPY probes, each filtered over its own
// bounding box; a loop whose trip count varies, so a pixel seen face on pays one probe.
override WALL_ANISOTROPY: i32 = 8;

// How probe j of sample i lies: its point, from the pixel's centre, and its footprint.
struct WallProbe { point: vec2f, pixel: vec2f }
struct WallProbes { major: vec2f, minor: vec2f, along: i32, shift: vec2f }

// The split of the footprint (dx, dy) of one of `samples` samples: its longer side, its
// other side, and how many probes go along the longer one (1 when point-sampled).
fn wallProbes(dx: vec2f, dy: vec2f, samples: i32, s: WallShading) -> WallProbes {
  let asp = vec2f(s.aspect, 1.0);
  let k = inverseSqrt(f32(samples));
  let xMajor = dot(dx * asp, dx * asp) >= dot(dy * asp, dy * asp);
  var p: WallProbes;
  p.major = select(dy, dx, xMajor) * k;
  p.minor = select(dx, dy, xMajor) * k;
  // The parallelogram's length over its width: |major|^2 / |det|.
  let a = p.major * asp;
  let b = p.minor * asp;
  let ratio = dot(a, a) / max(abs(a.x * b.y - a.y * b.x), 1e-30);
  p.along = select(1, i32(clamp(ceil(ratio - 0.25), 1.0, f32(WALL_ANISOTROPY))), WALL_ANTIALIAS);
  // The mean of the samples' offsets, taken off each (the first R2 points are not centred).
  p.shift = vec2f(0.0);
  for (var i = 0; i < samples; i++) { p.shift += wallSampleOffset(i) - 0.5; }
  p.shift /= f32(samples);
  return p;
}

fn wallProbe(local: vec2f, dx: vec2f, dy: vec2f, samples: i32, p: WallProbes, i: i32, j: i32) -> WallProbe {
  let o = wallSampleOffset(i) - 0.5 - p.shift;
  var q: WallProbe;
  q.point = local + dx * o.x + dy * o.y + p.major * ((f32(j) + 0.5) / f32(p.along) - 0.5);
  q.pixel = abs(p.major) / f32(p.along) + abs(p.minor);
  return q;
}

// The surface over a pixel whose centre is at origin + local and whose footprint is
// spanned by dx, dy (cells; dpdx and dpdy of local, taken in uniform control flow): the
// mean of `samples` (1 to 32) samples, each filtered anisotropically.
fn wallSurfaceOver(origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, samples: i32, w: WallParams, s: WallShading) -> WallSurface {
  let p = wallProbes(dx, dy, samples, s);
  var sum = WallSurface(vec3f(0.0), 0.0, vec3f(0.0), 0.0, vec3f(0.0), 0.0, 0.0, 0.0);
  for (var i = 0; i < samples; i++) {
    for (var j = 0; j < p.along; j++) {
      let q = wallProbe(local, dx, dy, samples, p, i, j);
      let o = wallSurfaceAt(wallBrickAt(origin, q.point, w), q.point, s, q.pixel);
      sum.albedo += o.albedo;
      sum.height += o.height;
      sum.normal += o.normal * o.normalLength;
      sum.roughness += o.roughness;
      sum.emission += o.emission;
      sum.stone += o.stone;
      sum.occlusion += o.occlusion;
    }
  }
  let n = 1.0 / f32(samples * p.along);
  return WallSurface(sum.albedo * n, sum.height * n, normalize(sum.normal), sum.roughness * n, sum.emission * n, sum.stone * n, sum.occlusion * n, length(sum.normal) * n);
}

// View `mode` over a pixel as wallSurfaceOver takes it: the mean of its probes' views.
fn wallViewOver(mode: i32, origin: vec2f, local: vec2f, dx: vec2f, dy: vec2f, samples: i32, w: WallParams, s: WallShading) -> vec3f {
  let p = wallProbes(dx, dy, samples, s);
  var sum = vec3f(0.0);
  for (var i = 0; i < samples; i++) {
    for (var j = 0; j < p.along; j++) {
      let q = wallProbe(local, dx, dy, samples, p, i, j);
      sum += wallView(mode, origin, q.point, w, s, q.pixel);
    }
  }
  return sum / f32(samples * p.along);
}

// wallPixel with a brick query and a facet for every sample: the reference it equals.
fn wallPixelPerSample(mode: i32, origin: vec2f, offset: vec2f, fragment: vec2f, size: vec2f, samples: i32, w: WallParams, s: WallShading) -> vec3f {
  let pixel = size * inverseSqrt(f32(samples));
  let centre = wallSamplePoint(offset, fragment, size, 0);
  var sum = vec3f(0.0);
  for (var i = 0; i < samples; i++) {
    let p = wallSamplePoint(offset, fragment, size, i);
    if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) { sum += wallView(mode, origin, p, w, s, pixel); }
    else { sum += wallFacetView(mode, wallFacet(wallBrickAt(origin, p, w), centre, s, size), p, s, pixel); }
  }
  return sum / f32(samples);
}
