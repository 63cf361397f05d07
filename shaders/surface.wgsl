// The surface of a brick (paper §3.2; docs/SHADING.md), as shaders/surface.glsl, step
// for step: albedo, height, normal, roughness and emission from one WallShading. The
// terms that vary slowly across a pixel form a WallFacet, evaluated once per pixel and
// brick; the terms that make the edges are evaluated per sample from the facet. All
// noise lives in the brick's own frame, from its corner, seeded by its random value.
// GLSL's #if on WALL_FEATURES, WALL_ANTIALIAS, WALL_STAMPS and WALL_SCRATCHES are
// overrides here (a pipeline sets them; their defaults are the GLSL's): a test on one
// folds away when the pipeline is created. The user maps of the GLSL (WALL_TONE_MAP,
// WALL_STAMP_MAP) need bindings and are not part of the WGSL library (docs/WGSL.md).
#include <brick>
#include <constants>

// The features compiled in (bits WALL_FEATURE_*).
override WALL_FEATURES: u32 = WALL_FEATURES_ALL;
// Stamps of the rock material per brick (texture bombing).
override WALL_STAMPS: i32 = 3;
// Filtering (docs/SHADING.md, "Every distance"): true box-filters every term over the
// footprint the caller passes as `pixel`; false point-samples the surface.
override WALL_ANTIALIAS: bool = true;
// Scratches per brick.
override WALL_SCRATCHES: i32 = 4;

// Whether feature bit `bit` is compiled in.
fn wallHas(bit: u32) -> bool {
  return (WALL_FEATURES & bit) != 0u;
}

struct WallSurface {
  albedo: vec3f,      // colour without light (as written to the canvas), in [0, 1]
  height: f32,        // in [0, 1]: 0 deep in the mortar, about 0.85 on a stone's top
  normal: vec3f,      // unit; z towards the viewer
  roughness: f32,     // in [0, 1]
  emission: vec3f,    // light emitted (magma mortar, stained glass), added after lighting
  stone: f32,         // 1 on a stone, 0 in the mortar; the stone's share of the footprint between
  occlusion: f32,     // ambient light reaching the point: 1 on a stone and mid-gap, less at the gap's walls
  normalLength: f32,  // length of the mean of the unit normals over the footprint, in (0, 1]
}

// A brick as one pixel sees it: what its samples in that brick share.
struct WallFacet {
  rect: vec4f,      // the brick (WallBrick.rect), in cells, relative to the origin
  cell: vec2f,      // WallBrick.cell
  random: f32,      // WallBrick.random
  centre: vec2f,    // where the pixel-rate terms were evaluated, in cells
  tone: vec3f,      // the brick's colour (towards the palette's mean as the brick nears a pixel)
  width: vec3f,     // half the gap at the centre, and its gradient (cell heights)
  joint: f32,       // the other stone's half gap, as expected from here
  relief: vec3f,    // the material's height at the centre, and its gradient
  shade: f32,       // the material's albedo factor
  scratch: f32,     // the share of the footprint the scratches cover, in [0, 1]
  glow: f32,        // the mortar's glow factor
  chip: vec3f,      // how much of the edge is broken off here, in [0, chips], and its gradient
  flake: vec4f,     // the chips' noise less its level here and its gradient, and the share of the scar's shape kept
  mortar: f32,      // the mortar's albedo factor (its own texture)
  lod: f32,         // 0: the brick spans many pixels; 1: about one (its mean is drawn)
  spread: f32,      // variance of the normal's slope filtered away (widens the roughness)
  size: vec2f,      // the brick's size (cell heights)
  invSize: vec2f,   // 1 / size
}

// The permutation polynomial (34 x + 1) x mod WALL_PERM, 289: for x < 578 every
// product stays below 2^24, so it is exact in f32 (docs/PRECISION.md).
fn wallPermute(x: f32) -> f32 {
  return wallMod((34.0 * x + 1.0) * x, WALL_PERM);
}

// The hashes (integers in [0, 288]) of the four corners (00, 10, 01, 11) of p's cell of
// the integer lattice shifted by o (integers, |o| < 2^23), and p's place in that cell.
fn wallLattice(p: vec2f, o: vec2f, f: ptr<function, vec2f>) -> vec4f {
  let i = floor(p);
  *f = p - i;
  let a = vec2f(wallMod(i.x + o.x, WALL_PERM), wallMod(i.y + o.y, WALL_PERM));
  let b = vec2f(wallShift(a.x, 1.0, WALL_PERM), wallShift(a.y, 1.0, WALL_PERM));
  let x0 = wallPermute(a.x);
  let x1 = wallPermute(b.x);
  return vec4f(wallPermute(x0 + a.y), wallPermute(x1 + a.y), wallPermute(x0 + b.y), wallPermute(x1 + b.y));
}

// Value noise in [0, 1] and its gradient (cubic fade, differentiated analytically) at p,
// on the integer lattice shifted by o.
fn wallNoise(p: vec2f, o: vec2f) -> vec3f {
  var f: vec2f;
  let h = wallLattice(p, o, &f) * (1.0 / (WALL_PERM - 1.0));
  let u = f * f * (3.0 - 2.0 * f);
  let du = 6.0 * f * (1.0 - f);
  let k = h.x - h.y - h.z + h.w;
  return vec3f(h.x + (h.y - h.x) * u.x + (h.z - h.x) * u.y + k * u.x * u.y, du * (vec2f(h.y - h.x, h.z - h.x) + k * u.yx));
}

// Gradient noise (Perlin's) in about [-1, 1] and its gradient, on the same exact
// lattice as wallNoise: each corner's gradient is two permutations of its hash.
fn wallGradientNoise(p: vec2f, o: vec2f) -> vec3f {
  var f: vec2f;
  let h = wallLattice(p, o, &f);
  let u = f * f * (3.0 - 2.0 * f);
  let du = 6.0 * f * (1.0 - f);
  let hy = vec4f(wallPermute(h.x), wallPermute(h.y), wallPermute(h.z), wallPermute(h.w));
  const k = 2.0 / (WALL_PERM - 1.0);
  let g00 = vec2f(h.x, hy.x) * k - 1.0;
  let g10 = vec2f(h.y, hy.y) * k - 1.0;
  let g01 = vec2f(h.z, hy.z) * k - 1.0;
  let g11 = vec2f(h.w, hy.w) * k - 1.0;
  let n00 = dot(g00, f);
  let n10 = dot(g10, f - vec2f(1.0, 0.0));
  let n01 = dot(g01, f - vec2f(0.0, 1.0));
  let n11 = dot(g11, f - 1.0);
  let c = n00 - n10 - n01 + n11;
  let gc = g00 - g10 - g01 + g11;
  let n = n00 + u.x * (n10 - n00) + u.y * (n01 - n00) + u.x * u.y * c;
  let d = g00 + u.x * (g10 - g00) + u.y * (g01 - g00) + u.x * u.y * gc + du * (vec2f(n10 - n00, n01 - n00) + c * u.yx);
  return vec3f(n, d);
}

// smoothstep(0, 1, t) of a clamped t and its derivative in t.
fn wallSmooth(x: f32) -> vec2f {
  let t = clamp(x, 0.0, 1.0);
  return vec2f(t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t));
}

// The integral of wallSmooth(t).x from 0 to x: t^3 - t^4 / 2 on [0, 1], then linear.
fn wallSmoothIntegral(x: f32) -> f32 {
  let t = clamp(x, 0.0, 1.0);
  return t * t * t * (1.0 - 0.5 * t) + max(x - 1.0, 0.0);
}

// wallSmooth box-filtered over [x - h, x + h] (h >= 0, in t's units): the mean value,
// and the mean derivative. Below h = 1e-3 the point values.
fn wallSmoothBox(x: f32, h: f32) -> vec2f {
  let k = max(h, 1e-3);
  let inv = 0.5 / k;
  let box = vec2f(wallSmoothIntegral(x + k) - wallSmoothIntegral(x - k), wallSmooth(x + k).x - wallSmooth(x - k).x) * inv;
  return select(wallSmooth(x), box, h > 1e-3);
}

// The mean of wallSmooth(t).y^2 (the squared slope of the rim) over [x - h, x + h].
fn wallSmoothSquareIntegral(x: f32) -> f32 {
  let t = clamp(x, 0.0, 1.0);
  return 36.0 * t * t * t * (1.0 / 3.0 - t * (0.5 - 0.2 * t));
}
fn wallSmoothSquareBox(x: f32, h: f32) -> f32 {
  let k = max(h, 1e-3);
  let d = wallSmooth(x).y;
  return select(d * d, (wallSmoothSquareIntegral(x + k) - wallSmoothSquareIntegral(x - k)) * (0.5 / k), h > 1e-3);
}

// The share of [t - h, t + h] that the gaps cover, for gaps [k L - a, k L + b] (every
// integer k; a, b >= 0): the mortar along one axis of a brick of size L, filtered as a
// grid line is. h = 0 is a point sample.
fn wallGapIntegral(u: f32, period: f32, width: f32) -> f32 {
  let k = floor(u / period);
  return k * width + min(u - k * period, width);
}
fn wallGap(t: f32, h: f32, period: f32, a: f32, b: f32) -> f32 {
  let width = min(a + b, period);
  let u = t + a;
  let k = max(h, 1e-5);
  let box = (wallGapIntegral(u + k, period, width) - wallGapIntegral(u - k, period, width)) * (0.5 / k);
  let point = select(0.0, 1.0, u - floor(u / period) * period < width);
  return select(point, box, h > 1e-5);
}

// How much of a detail of `period` (cell heights) a footprint `fp` keeps: 1 while the
// pixel is under a quarter of the period, 0 from one period on.
fn wallBand(fp: f32, period: f32) -> f32 {
  return 1.0 - smoothstep(0.25, 1.0, fp / period);
}

// A brick's brightness factor from jitter and the low bits of its random value.
fn wallJitter(r: f32, s: WallShading) -> f32 {
  return 1.0 + s.jitter * 0.8 * (fract(r * 4096.0) - 0.5);
}

// A brick's tone: a palette entry picked by weight with its random value, its
// brightness varied by jitter with the value's low bits (exact: r * 4096 is).
fn wallTone(r: f32, s: WallShading) -> vec3f {
  let p0 = s.palette[0];
  let p1 = s.palette[1];
  let p2 = s.palette[2];
  let p3 = s.palette[3];
  let u = r * (p0.w + p1.w + p2.w + p3.w);
  var start = p0.w;
  var c = p0.rgb;
  c = select(c, p1.rgb, u >= start && p1.w > 0.0);
  start += p1.w;
  c = select(c, p2.rgb, u >= start && p2.w > 0.0);
  start += p2.w;
  c = select(c, p3.rgb, u >= start && p3.w > 0.0);
  return c * wallJitter(r, s);
}

// A colour kept below 1 without changing its hue: up to 0.9 as it is, above that the
// largest channel rolls off towards 1 (a Reinhard shoulder), the others keep their ratio.
fn wallShoulder(c: vec3f) -> vec3f {
  let m = max(max(c.r, c.g), max(c.b, 1e-6));
  let x = max(m - 0.9, 0.0);
  let t = select(m, 0.9 + 0.1 * x / (x + 0.1), m > 0.9);
  return c * (t / m);
}

// The footprint a term is filtered over: the one given, or none (a point) when the
// override WALL_ANTIALIAS is false.
fn wallFiltered(footprint: vec2f) -> vec2f {
  return select(vec2f(0.0), footprint, WALL_ANTIALIAS);
}

// The chips' gap, reach, depth and flank (WALL_CHIP_*), the grain's octaves and every
// other number of the features below are named in <constants> (library/surface-constants.ts).

// The brick's tone as a pixel with footprint fp (the brick's frame, cell heights) sees
// it, invSize its inverse size: its share of what the pixel averages, the rest the
// palette's mean (surface.glsl: 1 / (1 + r min(r / 2, 1) / 2) per axis).
fn wallFacetTone(k: WallBrick, fp: vec2f, invSize: vec2f, s: WallShading) -> vec3f {
  let r = fp * invSize;
  let bricks = 1.0 + 0.5 * r * min(0.5 * r, vec2f(1.0));
  return mix(s.meanTone, wallTone(k.random, s), 1.0 / (bricks.x * bricks.y));
}

// Each stone sits at its own height and leans its own way (bits of its random value):
// the height at q and its gradient, for a brick of this size.
fn wallFacetTilt(random: f32, q: vec2f, size: vec2f, invSize: vec2f, s: WallShading) -> vec3f {
  let tilt = s.tilt * (vec3f(fract(random * 64.0), fract(random * 512.0), fract(random * 32768.0)) - 0.5);
  var relief = vec3f(WALL_TILT_RISE * tilt.x, WALL_TILT_LEAN * tilt.yz * min(invSize.x, invSize.y));
  relief.x += dot(relief.yz, q - 0.5 * size);
  return relief;
}

// Irregular gaps (Fig. 9 c): how much the half gap widens at q (and its gradient), and
// the mortar's glow factor (.w).
fn wallFacetMortarNoise(q: vec2f, lanes: vec2f, fpMax: f32, s: WallShading) -> vec4f {
  let bandN = wallBand(fpMax, 1.0 / WALL_MORTAR_NOISE_FREQ);
  let n = wallNoise(q * WALL_MORTAR_NOISE_FREQ, lanes);
  return vec4f(bandN * 0.5 * s.mortarWidth * s.mortarNoise * vec3f(2.0 * n.x - 1.0, (2.0 * WALL_MORTAR_NOISE_FREQ) * n.yz), 1.0 + bandN * s.mortarNoise * (n.x - 0.5));
}

// Chips: a two-octave noise bites the stone's edge back, band-limited towards its mean
// bite WALL_CHIP_MEAN (surface.glsl): .edge how much of the edge is broken off at q, in
// [0, chips], and its gradient; .flake the noise less WALL_CHIP_LEVEL, its gradient and
// the coarse octave's band, which shape the scar inside the stone.
struct WallChips { edge: vec3f, flake: vec4f }
fn wallFacetChips(q: vec2f, lanes: vec2f, fpMax: f32, s: WallShading) -> WallChips {
  let bandFine = wallBand(fpMax, 1.0 / WALL_CHIP_FINE_FREQ);
  var m = wallNoise(q * WALL_CHIP_FREQ, lanes.yx) * vec3f(1.0, WALL_CHIP_FREQ, WALL_CHIP_FREQ);
  m += (wallNoise(q * WALL_CHIP_FINE_FREQ, vec2f(lanes.x, lanes.x + lanes.y)) - vec3f(0.5, 0.0, 0.0)) * vec3f(WALL_CHIP_FINE, WALL_CHIP_FINE_SLOPE, WALL_CHIP_FINE_SLOPE) * bandFine;
  let bite = wallSmoothBox((m.x - WALL_CHIP_LEVEL) * (1.0 / WALL_CHIP_SOFTNESS), 0.5 * fpMax * WALL_NOISE_SLOPE * (WALL_CHIP_FREQ + WALL_CHIP_FINE_SLOPE * bandFine) * (1.0 / WALL_CHIP_SOFTNESS));
  let bandCoarse = wallBand(fpMax, 1.0 / WALL_CHIP_FREQ);
  return WallChips(s.chips * vec3f(mix(WALL_CHIP_MEAN, bite.x, bandCoarse), bandCoarse * bite.y * (1.0 / WALL_CHIP_SOFTNESS) * m.yz), vec4f(m.x - WALL_CHIP_LEVEL, m.yz, bandCoarse));
}

// A mark of the rock material (a dab, a scratch) placed by one word of the brick's hash
// stream: its place in the brick, its direction and the fraction its size, sign and
// presence are read from (surface.glsl).
struct WallMark { d: vec2f, axis: vec2f, mixed: f32 }
fn wallMark(word: vec2f, q: vec2f, size: vec2f) -> WallMark {
  let u = fract(word * (1.0 / 64.0)) - (31.5 / 64.0);
  return WallMark(q - word * vec2f(1.0 / WALL_P, 1.0 / WALL_Q) * size, u * inverseSqrt(dot(u, u)), fract(word.x * word.y * (1.0 / 4096.0)));
}

// Texture bombing [6]: WALL_STAMPS soft, elongated dabs per brick, each a mark of the
// brick's hash stream (wallMark): their height at q and its gradient, summed.
fn wallFacetStamps(q: vec2f, size: vec2f, lanes: vec2f, fpMax: f32, s: WallShading) -> vec3f {
  var st = lanes;
  var dabs = vec3f(0.0);
  for (var i = 0; i < WALL_STAMPS; i++) {
    st = wallHashNext(st);
    let m = wallMark(st, q, size);
    let d = m.d;
    let axis = m.axis;
    let mixed = m.mixed;
    let inv = vec2f(1.0, WALL_STAMP_ELONGATION) * (s.invStampSize / (WALL_STAMP_SIZE_MIN + WALL_STAMP_SIZE_RANGE * fract(mixed * 2.0)));
    let e = vec2f(dot(d, axis), dot(d, vec2f(-axis.y, axis.x))) * inv;
    let lobe = select(-1.0, 1.0, mixed < 0.5) * wallBand(fpMax, 2.0 / inv.y);
    let v = max(0.0, 1.0 - dot(e, e));
    dabs += lobe * vec3f(v * v, -4.0 * v * (e.x * inv.x * axis + e.y * inv.y * vec2f(-axis.y, axis.x)));
  }
  return dabs;
}

// What the fine grain leaves of a facet's relief, shade and mortar, and the variance of
// the normal's slope it filters away.
struct WallGrain { relief: vec3f, shade: f32, mortar: f32, spread: f32 }

// Fine grain in WALL_GRAIN_OCTAVES octaves, each faded out as its lattice passes the
// pixel, over a facet's relief, shade and mortar; the octaves a pixel would fade
// entirely are not computed (a loop whose trip count varies, not a branch), their share
// of the normal's slope widens the roughness (.spread).
fn wallFacetGrain(q: vec2f, lanes: vec2f, fpMax: f32, s: WallShading, relief: vec3f, shade: f32, mortar: f32) -> WallGrain {
  var g = WallGrain(relief, shade, mortar, 0.0);
  let octaves = i32(clamp(floor(log2(1.0 / (WALL_GRAIN_FREQ * max(fpMax, 1e-6)))) + 1.0, 0.0, WALL_GRAIN_OCTAVES));
  var freq = WALL_GRAIN_FREQ;
  var amp = 1.0;
  for (var i = 0; i < octaves; i++) {
    let band = wallBand(fpMax, 1.0 / freq);
    let n = 0.5 * wallGradientNoise(q * freq, vec2f(lanes.x + lanes.y + f32(i) * WALL_GRAIN_SEED_STEP, lanes.y));
    g.relief += s.grain * WALL_GRAIN_RELIEF * amp * band * vec3f(n.x, freq * n.yz);
    g.shade *= 1.0 + s.grain * WALL_GRAIN_SHADE * amp * band * n.x;
    g.mortar *= 1.0 + s.grain * select(WALL_GRAIN_MORTAR, WALL_GRAIN_MORTAR_SECOND, i == 1) * band * n.x;
    freq *= 2.0;
    amp *= 0.5;
  }
  var lost = 0.0;
  for (var i = 0.0; i < WALL_GRAIN_OCTAVES; i += 1.0) { lost += 1.0 - wallBand(fpMax, exp2(-WALL_GRAIN_FREQ_LOG2 - i)); }
  g.spread = lost * (WALL_RELIEF_SLOPE * WALL_GRAIN_RELIEF * WALL_GRAIN_FREQ * 0.5) * (WALL_RELIEF_SLOPE * WALL_GRAIN_RELIEF * WALL_GRAIN_FREQ * 0.5) * s.grain * s.grain * s.relief * s.relief;
  return g;
}

// Scratches: WALL_SCRATCHES thin strokes per brick from its hash stream, each drawn as
// its coverage of the footprint, widest at its middle, and a groove up close
// (surface.glsl): .x the share of the footprint they cover, in [0, 1]; .yzw the grooves'
// coverage summed, and its gradient.
fn wallFacetScratches(q: vec2f, size: vec2f, lanes: vec2f, fp: vec2f, s: WallShading) -> vec4f {
  var sc = lanes.yx;
  var groove = vec3f(0.0);
  for (var i = 0; i < WALL_SCRATCHES; i++) {
    sc = wallHashNext(sc);
    let m = wallMark(sc, q, size);
    let d = m.d;
    let axis = m.axis;
    let across_ = vec2f(-axis.y, axis.x);
    let mixed = m.mixed;
    let half_ = (WALL_SCRATCH_LENGTH_MIN + WALL_SCRATCH_LENGTH_RANGE * fract(mixed * 4.0)) * min(size.x, size.y);
    let along = dot(d, axis) / half_;
    let dAlong = axis / half_;
    let l = max(0.0, 1.0 - along * along);
    let dL = select(vec2f(0.0), -2.0 * along * dAlong, l > 0.0);
    let bend = (fract(mixed * 16.0) - 0.5) * WALL_SCRATCH_BEND * half_;
    let side = dot(d, across_) - bend * along * along;
    let dOff = select(1.0, -1.0, side < 0.0) * (across_ - 2.0 * bend * along * dAlong);
    let off = abs(side);
    let widest = WALL_SCRATCH_WIDTH_MIN + WALL_SCRATCH_WIDTH_RANGE * fract(mixed * 64.0);
    let thin = widest * (0.35 + 0.65 * l);
    let dThin = widest * 0.65 * dL;
    let seen = 0.5 * dot(abs(across_), fp);
    let wide = thin >= seen;
    let reach = max(thin, seen);
    let dReach = select(vec2f(0.0), dThin, wide);
    let a = thin / reach;
    let dA = select(dThin / reach, vec2f(0.0), wide);
    let x = off / reach;
    let dX = (dOff * reach - off * dReach) / (reach * reach);
    let t = max(0.0, 1.0 - x * x);
    let dT = select(vec2f(0.0), -2.0 * x * dX, t > 0.0);
    let on = select(0.0, 15.0 / 16.0, fract(mixed * 256.0) < s.scratches);
    groove += on * vec3f(a * t * t * l * l, (dA * t * l + 2.0 * a * (dT * l + t * dL)) * t * l);
  }
  return vec4f(min(groove.x, 1.0), groove);
}

// The pixel-rate terms of brick k seen from a pixel centred at c (cells, the origin's
// frame); footprint: the pixel's extent on the wall's axes (cells), vec2f(0) for a
// point. Each feature compiled in adds its terms (the functions above).
fn wallFacet(k: WallBrick, c: vec2f, s: WallShading, footprint: vec2f) -> WallFacet {
  let pixel = wallFiltered(footprint);
  var f: WallFacet;
  f.rect = k.rect;
  f.cell = k.cell;
  f.random = k.random;
  f.centre = c;
  let asp = vec2f(s.aspect, 1.0);
  let q = (c - k.rect.xy) * asp;
  let size = (k.rect.zw - k.rect.xy) * asp;
  let fp = pixel * asp;
  let fpMax = max(fp.x, fp.y);
  f.size = size;
  f.invSize = 1.0 / size;
  // Distance LOD: as the brick shrinks towards a pixel, what the pixel averages.
  f.lod = smoothstep(0.3, 1.2, fpMax * max(f.invSize.x, f.invSize.y));
  // The two lanes of the brick's hash (random = (a * 4096 + b) / 2^24, exactly).
  let la = floor(k.random * 4096.0);
  let lanes = vec2f(la, k.random * 16777216.0 - la * 4096.0);
  f.tone = wallFacetTone(k, fp, f.invSize, s);
  // A fill (openings: a sliver given as mortar, docs/OPENINGS.md) is mortar all over: its
  // half gap wider than any brick. Every other brick keeps the look's.
  f.width = vec3f(select(0.5 * s.mortarWidth, 1024.0, k.kind == 2.0), 0.0, 0.0);
  f.glow = 1.0;
  f.mortar = 1.0;
  f.chip = vec3f(0.0);
  f.flake = vec4f(0.0);
  f.shade = 1.0;
  f.scratch = 0.0;
  f.spread = 0.0;
  f.relief = vec3f(0.0);
  if (wallHas(WALL_FEATURE_TILT)) {
    f.relief = wallFacetTilt(k.random, q, size, f.invSize, s);
  }
  if (wallHas(WALL_FEATURE_MORTAR_NOISE)) {
    let noise = wallFacetMortarNoise(q, lanes, fpMax, s);
    f.width += noise.xyz;
    f.glow = noise.w;
  }
  // The other stone of a joint is not seen from here: its edge is expected at the
  // plain half gap plus its chips' mean bite.
  f.joint = 0.5 * s.mortarWidth;
  if (wallHas(WALL_FEATURE_CHIPS)) {
    f.joint += s.chips * WALL_CHIP_GAP * WALL_CHIP_MEAN;
    let chips = wallFacetChips(q, lanes, fpMax, s);
    f.chip = chips.edge;
    f.flake = chips.flake;
    f.width += WALL_CHIP_GAP * f.chip;
  }
  if (wallHas(WALL_FEATURE_STAMPS)) {
    let dabs = wallFacetStamps(q, size, lanes, fpMax, s);
    f.relief += s.stamps * WALL_STAMP_RELIEF * dabs;
    f.shade += s.stamps * WALL_STAMP_SHADE * dabs.x;
  }
  if (wallHas(WALL_FEATURE_GRAIN)) {
    let grain = wallFacetGrain(q, lanes, fpMax, s, f.relief, f.shade, f.mortar);
    f.relief = grain.relief;
    f.shade = grain.shade;
    f.mortar = grain.mortar;
    f.spread += grain.spread;
  }
  if (wallHas(WALL_FEATURE_SCRATCHES)) {
    let marks = wallFacetScratches(q, size, lanes, fp, s);
    f.scratch = marks.x;
    f.relief -= WALL_SCRATCH_DEPTH * marks.yzw;
  }
  return f;
}

// The surface at p (cells, the origin's frame) of a sample whose pixel met brick f;
// footprint: the sample's extent on the wall's axes (cells), vec2f(0) for a point.
fn wallSurface(f: WallFacet, p: vec2f, s: WallShading, footprint: vec2f) -> WallSurface {
  let pixel = wallFiltered(footprint);
  let asp = vec2f(s.aspect, 1.0);
  let d0 = (p - f.rect.xy) * asp;
  let d1 = (f.rect.zw - p) * asp;
  let v = min(d0, d1);
  let toward = vec2f(select(-1.0, 1.0, d0.x < d1.x), select(-1.0, 1.0, d0.y < d1.y));
  let side = select(vec2f(0.0, toward.y), vec2f(toward.x, 0.0), v.x < v.y);
  var dist = min(v.x, v.y);
  var grad = side;
  if (wallHas(WALL_FEATURE_CORNER_RADIUS)) {
    // The polar parameterisation of Fig. 10 near a corner; the Cartesian one elsewhere.
    let radius = min(s.cornerRadius, 0.5 * min(d0.x + d1.x, d0.y + d1.y));
    let e = radius - v;
    let len = length(max(e, vec2f(0.0)));
    dist = radius - len - min(max(e.x, e.y), 0.0);
    grad = select(side, e / len * toward, e.x > 0.0 && e.y > 0.0 && len > 0.0);
  }
  // Half the footprint along each axis, and across the nearest side (cell heights).
  let h = 0.5 * pixel * asp;
  let across = dot(abs(side), h);
  // The pixel-rate terms, carried to the sample by their gradients.
  let dp = (p - f.centre) * asp;
  let width = f.width;
  let w = max(width.x + dot(width.yz, dp), 0.0);
  let wn = f.joint;
  let edge = dist - w;
  var o: WallSurface;
  // The mortar as coverage: each axis's gaps filtered over the footprint.
  o.stone = (1.0 - wallGap(v.x, h.x, f.size.x, wn, w)) * (1.0 - wallGap(v.y, h.y, f.size.y, wn, w));
  if (wallHas(WALL_FEATURE_CORNER_RADIUS)) {
    let k = max(across, 1e-5);
    let rounded = clamp(edge * (0.5 / k) + 0.5, 0.0, 1.0);
    let square = clamp((min(v.x, v.y) - w) * (0.5 / k) + 0.5, 0.0, 1.0);
    let point = select(0.0, 1.0, edge > 0.0);
    o.stone *= select(point, select(1.0, min(rounded / square, 1.0), square > 0.0), across > 1e-5);
  }
  let rim = wallSmoothBox(edge * s.invBevel, across * s.invBevel);
  let flat_ = 1.0 - f.lod;
  var top = 0.4 + 0.45 * rim.x + f.relief.x + dot(f.relief.yz, dp);
  var rise = 0.45 * rim.y * s.invBevel * (grad - width.yz) + f.relief.yz;
  var scar = 0.0;
  if (wallHas(WALL_FEATURE_CHIPS)) {
    // The scar of a flake broken off: its flank the noise's contour, its floor a
    // conchoidal bowl with ripples along the flank; a far wall the mean bite (surface.glsl).
    let dEdge = grad - width.yz;
    let noise = f.flake.x + dot(f.flake.yz, dp);
    let x = (noise - WALL_CHIP_TAPER * (1.0 / WALL_CHIP_REACH) * edge) * (1.0 / WALL_CHIP_SCAR_SOFT);
    let dx = (f.flake.yz - WALL_CHIP_TAPER * (1.0 / WALL_CHIP_REACH) * dEdge) * (1.0 / WALL_CHIP_SCAR_SOFT);
    let inward = select(0.0, 1.0, edge > 0.0 && edge < WALL_CHIP_REACH);
    let u = clamp(edge * (1.0 / WALL_CHIP_REACH), 0.0, 1.0);
    let toFlank = noise * (WALL_CHIP_REACH / WALL_CHIP_TAPER) - edge;
    let dFlank = f.flake.yz * (WALL_CHIP_REACH / WALL_CHIP_TAPER) - dEdge;
    let wave = toFlank * (WALL_CHIP_RIPPLES / WALL_CHIP_REACH);
    let phase = fract(wave);
    let crest = wallSmooth(abs(phase - 0.5) * 2.0);
    let ripple = WALL_CHIP_RIPPLE * wallBand(2.0 * across, WALL_CHIP_REACH / WALL_CHIP_RIPPLES);
    let shell = 1.0 - WALL_CHIP_SHELL * u * u + ripple * (crest.x - 0.5);
    let dShell = -2.0 * WALL_CHIP_SHELL * u * inward * (1.0 / WALL_CHIP_REACH) * dEdge + ripple * crest.y * select(2.0, -2.0, phase < 0.5) * (WALL_CHIP_RIPPLES / WALL_CHIP_REACH) * dFlank;
    // Near and far in one filtered step (surface.glsl).
    let kept = f.flake.w;
    let xFar = (WALL_CHIP_REACH + WALL_CHIP_WALL - edge) * (1.0 / WALL_CHIP_WALL);
    let dxAt = mix(-dEdge * (1.0 / WALL_CHIP_WALL), dx, kept);
    let bite = wallSmoothBox(mix(xFar, x, kept), mix(across * (1.0 / WALL_CHIP_WALL), max(h.x, h.y) * WALL_CHIP_SCAR_SWEEP, kept));
    let depth = mix(WALL_CHIP_MEAN, shell, kept);
    scar = s.chips * bite.x * depth;
    top -= WALL_CHIP_DEPTH * scar;
    rise -= WALL_CHIP_DEPTH * s.chips * (bite.y * depth * dxAt + bite.x * kept * dShell);
  }
  o.height = o.stone * top;
  let slope = o.stone * flat_ * rise;
  o.normal = normalize(vec3f(-WALL_RELIEF_SLOPE * s.relief * slope, 1.0));
  // A fresh break is lighter than the weathered face.
  var albedo = f.tone * f.shade * (1.0 + 0.25 * scar);
  if (wallHas(WALL_FEATURE_GRADIENT)) {
    // Gradations (Fig. 19): the tone falls off from the brick's centre to its sides.
    let uv = d0 * f.invSize;
    let fall = 1.0 - sqrt(clamp(16.0 * uv.x * (1.0 - uv.x) * uv.y * (1.0 - uv.y), 0.0, 1.0));
    albedo *= 1.0 - s.gradient * 0.6 * mix(fall, 1.0 - 0.61685, f.lod);
  }
  if (wallHas(WALL_FEATURE_HIGHLIGHT)) {
    // The rim is the stone's alone: its mean over the stone's part of the footprint
    // (surface.glsl, "The highlight is the stone's alone" in docs/SHADING.md).
    let rimIn = 1.5 * s.bevel;
    let x1 = max(edge - across, 0.0);
    let x2 = max(edge + across, 0.0);
    var near = select(1.0 - wallSmooth(edge / rimIn).x, 1.0 - rimIn * (wallSmoothIntegral(x2 / rimIn) - wallSmoothIntegral(x1 / rimIn)) / (x2 - x1), x2 - x1 > 1e-6);
    let band = 0.75 * s.bevel;
    let beyond = (1.0 - wallGap(v.x, h.x, f.size.x, wn + band, w + band)) * (1.0 - wallGap(v.y, h.y, f.size.y, wn + band, w + band));
    near = mix(near, clamp((o.stone - beyond) / max(o.stone, 1e-4), 0.0, 1.0), max(f.lod, smoothstep(0.25, 1.0, across / rimIn)));
    albedo = mix(albedo, 1.0 - (1.0 - albedo) * 0.55, s.highlight * near);
  }
  var rough = s.roughness;
  // The spread of the normal's slope over the footprint (Toksvig) widens the roughness
  // and shortens the mean normal (normalLength).
  let kn = WALL_RELIEF_SLOPE * s.relief;
  let rimSlope = 0.45 * s.invBevel * length(grad - width.yz) * o.stone * flat_;
  let bevelSlope = kn * 0.45 * 1.5 * s.invBevel;
  let spread = kn * kn * rimSlope * rimSlope * max(wallSmoothSquareBox(edge * s.invBevel, across * s.invBevel) - rim.y * rim.y, 0.0)
    + f.spread + f.lod * min(s.bevel * 4.0 * min(f.invSize.x, f.invSize.y), 1.0) * bevelSlope * bevelSlope * 0.5;
  let mean2 = kn * kn * dot(slope, slope);
  o.normalLength = sqrt((1.0 + mean2) / (1.0 + mean2 + spread));
  if (wallHas(WALL_FEATURE_SCRATCHES)) {
    albedo = mix(albedo, 1.0 - (1.0 - albedo) * 0.45, 0.8 * f.scratch);
    rough *= 1.0 - 0.4 * f.scratch;
  }
  o.albedo = clamp(mix(s.mortarColor * f.mortar, albedo, o.stone), vec3f(0.0), vec3f(1.0));
  o.roughness = mix(0.95, min(sqrt(rough * rough + spread), 1.0), o.stone);
  // The gap's walls shade the mortar near the stones; its middle keeps the mortar's colour.
  let thin = smoothstep(0.5, 2.0, across / max(w, 1e-4));
  let wall_ = 1.0 - clamp(-edge / max(w, 1e-4), 0.0, 1.0);
  o.occlusion = mix(1.0, mix(1.0 - 0.45 * wall_ * wall_, 0.85, thin), 1.0 - o.stone);
  o.emission = vec3f(0.0);
  // Emission is tone-mapped where it is emitted, before the coverage mix (surface.glsl).
  if (wallHas(WALL_FEATURE_MORTAR_GLOW)) {
    let gap = s.mortarColor * f.mortar * o.occlusion;
    o.emission += (1.0 - o.stone) * (wallShoulder(gap + s.mortarGlow * s.mortarColor * f.glow * (0.35 + 0.65 * mix(1.0 - wall_, 0.5, thin))) - wallShoulder(gap));
  }
  if (wallHas(WALL_FEATURE_GLASS)) {
    let pane = clamp(albedo, vec3f(0.0), vec3f(1.0));
    o.emission += o.stone * (wallShoulder(pane * (1.0 + s.glass)) - wallShoulder(pane));
  }
  return o;
}

// The surface of brick k at p, everything evaluated at p (one sample per pixel).
fn wallSurfaceAt(k: WallBrick, p: vec2f, s: WallShading, footprint: vec2f) -> WallSurface {
  return wallSurface(wallFacet(k, p, s, footprint), p, s, footprint);
}

// A mesh's normal tilted by the relief's slope through the cotangent frame of the wall
// coordinates (surface.glsl); the derivatives taken by the caller in uniform control flow.
fn wallTiltNormal(normal: vec3f, q0: vec3f, q1: vec3f, st0: vec2f, st1: vec2f, slope: vec2f) -> vec3f {
  let q1perp = cross(q1, normal);
  let q0perp = cross(normal, q0);
  let T = q1perp * st0.x + q0perp * st1.x;
  let B = q1perp * st0.y + q0perp * st1.y;
  let det = max(dot(T, T), dot(B, B));
  let s = select(inverseSqrt(det), 0.0, det == 0.0);
  return normalize(normal - slope.x * T * s - slope.y * B * s);
}

// The surface lit from the shading's light direction, seen from above (surface.glsl).
fn wallLit(o: WallSurface, s: WallShading) -> vec3f {
  let diffuse = max(dot(o.normal, s.light), 0.0) * o.normalLength;
  let gloss = 1.0 - o.roughness;
  let g2 = gloss * gloss;
  let shininess = 4.0 + 1020.0 * g2 * g2;
  let specular = g2 * exp2(shininess * 1.442695 * (max(dot(o.normal, s.halfway), 0.0) - 1.0));
  return wallShoulder(o.albedo * (0.3 + 0.85 * diffuse) * s.invFlat * o.occlusion + 0.5 * specular + o.emission);
}

// The height of the bricks' shape alone at p in brick k (surface.glsl): 0 in the mortar, up to 0.85 on a face.
fn wallShapeHeight(k: WallBrick, p: vec2f, s: WallShading) -> f32 {
  let asp = vec2f(s.aspect, 1.0);
  let d0 = (p - k.rect.xy) * asp;
  let d1 = (k.rect.zw - p) * asp;
  let v = min(d0, d1);
  var dist = min(v.x, v.y);
  if (wallHas(WALL_FEATURE_CORNER_RADIUS)) {
    let radius = min(s.cornerRadius, 0.5 * min(d0.x + d1.x, d0.y + d1.y));
    let e = radius - v;
    dist = radius - length(max(e, vec2f(0.0))) - min(max(e.x, e.y), 0.0);
  }
  let edge = dist - select(0.5 * s.mortarWidth, 1024.0, k.kind == 2.0);
  return select(0.0, 0.4 + 0.45 * wallSmooth(edge * s.invBevel).x, edge > 0.0);
}

// Parallax occlusion (surface.glsl): where the view ray entering at p first meets the
// shape's height, moving by `shift` (cells) from the face down to the mortar's floor;
// the first step below the surface halved WALL_PARALLAX_HALVINGS times, then
// interpolated; a brick looked up only where the point has left the one in hand.
fn wallParallax(origin: vec2f, p: vec2f, shift: vec2f, steps: i32, w: WallParams, s: WallShading) -> vec2f {
  let dt = 1.0 / f32(steps);
  // No brick in hand yet; at the face the ray is taken to be above a stone's top (surface.glsl).
  var k = WallBrick(vec4f(0.0), vec2f(0.0), vec2f(0.0), 0.0, vec2f(0.0), 0.0, 0.0);
  var before = k;
  var t = 0.0;
  var above = 0.15;
  var next = 0.0;
  var ahead = above;
  for (var i = 1; i <= steps; i++) {
    next = f32(i) * dt;
    let q = p + next * shift;
    before = k;
    for (var j = select(0, 1, wallInside(k.rect, q)); j < 1; j++) {
      k = wallBrickAt(origin, q, w);
    }
    ahead = 1.0 - wallShapeHeight(k, q, s) - next;
    if (ahead <= 0.0) {
      break;
    }
    t = next;
    above = ahead;
  }
  for (var i = 0; i < i32(WALL_PARALLAX_HALVINGS); i++) {
    let mid = 0.5 * (t + next);
    let q = p + mid * shift;
    var m = k;
    if (wallInside(before.rect, q)) {
      m = before;
    }
    for (var j = select(0, 1, wallInside(m.rect, q)); j < 1; j++) {
      m = wallBrickAt(origin, q, w);
    }
    let at = 1.0 - wallShapeHeight(m, q, s) - mid;
    if (at <= 0.0) {
      next = mid;
      ahead = at;
      k = m;
    } else {
      t = mid;
      above = at;
      before = m;
    }
  }
  return p + (t + (next - t) * above / max(above - ahead, 1e-6)) * shift;
}
