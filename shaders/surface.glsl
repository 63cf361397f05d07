// The surface of a brick (paper §3.2; docs/SHADING.md): albedo, height, normal,
// roughness and emission from one WallShading. The terms that vary slowly across a
// pixel (a brick's tone, the noise of its edges, its rock material) form a WallFacet,
// evaluated once per pixel and brick at the pixel's centre with their gradients; the
// terms that make the edges (the distance to the rounded rectangle, the mortar mask,
// the bevel) are evaluated per sample from the facet. So supersampling pays for a
// brick query and a facet only where a pixel meets another brick (wallPixel), and the
// result equals evaluating everything per sample (wallPixelPerSample).
// All noise lives in the brick's own frame, from its corner, seeded by its random
// value: it stays exact and smooth at any distance from the origin.
#ifndef WALL_SURFACE_GLSL
#define WALL_SURFACE_GLSL
#include <brick>
#include <constants>

// The features compiled in (bits WALL_FEATURE_*); the renderer defines the set a
// shading uses, so a preset pays only for what it shows.
#ifndef WALL_FEATURES
#define WALL_FEATURES WALL_FEATURES_ALL
#endif
// User maps: with WALL_TONE_MAP a brick's tone is wallToneMap under its centre, the map
// repeating every wallToneMapCells cells (an integer in [1, 4096]); with
// WALL_STAMP_MAP a dab's shape is wallStampMap's red channel over the dab's square
// instead of the procedural one. The program declares those uniforms before this
// chunk (view.glsl does), so that the library itself declares none.
// Stamps of the rock material per brick (texture bombing).
#ifndef WALL_STAMPS
#define WALL_STAMPS 3
#endif

// Filtering (docs/SHADING.md, "Every distance"): with WALL_ANTIALIAS 1 (the default)
// every term is box-filtered over the pixel's footprint, which the caller passes as
// `pixel` (its extent on the wall's two axes, in cells); with 0 the surface is point
// sampled (hard mortar edges, every detail at full strength), for comparison.
#ifndef WALL_ANTIALIAS
#define WALL_ANTIALIAS 1
#endif
// Scratches per brick.
#ifndef WALL_SCRATCHES
#define WALL_SCRATCHES 4
#endif

struct WallSurface {
  vec3 albedo;     // colour without light (as written to the canvas), in [0, 1]
  float height;    // in [0, 1]: 0 deep in the mortar, about 0.85 on a stone's top
  vec3 normal;     // unit; z towards the viewer
  float roughness; // in [0, 1]
  vec3 emission;   // light emitted (magma mortar, stained glass), added after lighting
  float stone;     // 1 on a stone, 0 in the mortar; the stone's share of the footprint between
  float occlusion; // ambient light reaching the point: 1 on a stone and mid-gap, less at the gap's walls
  float normalLength; // length of the mean of the unit normals over the footprint, in (0, 1]: 1 where the relief is smooth at the pixel
};

// A brick as one pixel sees it: what its samples in that brick share.
struct WallFacet {
  vec4 rect;      // the brick (WallBrick.rect), in cells, relative to the origin
  vec2 cell;      // WallBrick.cell
  float random;   // WallBrick.random
  vec2 centre;    // where the pixel-rate terms were evaluated, in cells
  vec3 tone;      // the brick's colour (towards the palette's mean as the brick nears a pixel)
  vec3 width;     // half the gap at the centre, and its gradient (cell heights)
  float joint;    // the other stone's half gap, as expected from here (its noise and chips unseen)
  vec3 relief;    // the material's height at the centre, and its gradient
  float shade;    // the material's albedo factor
  float scratch;  // the share of the footprint the scratches cover, in [0, 1]
  float glow;     // the mortar's glow factor
  vec3 chip;      // how much of the edge is broken off here, in [0, chips], and its gradient
  vec4 flake;     // the chips' noise less its level here and its gradient, and the share of the scar's shape kept (wallFacetChips)
  float mortar;   // the mortar's albedo factor (its own texture)
  float lod;      // 0: the brick spans many pixels; 1: about one (its mean is drawn)
  float spread;   // variance of the normal's slope filtered away (widens the roughness)
  vec2 size;      // the brick's size (cell heights)
  vec2 invSize;   // 1 / size
};

// The permutation polynomial (34 x + 1) x mod WALL_PERM, 289 (Gustavson's value-noise
// lattice): for x < 578 every product stays below 2^24, so it is exact in float32
// (docs/PRECISION.md).
float wallPermute(float x) {
  return wallMod((34.0 * x + 1.0) * x, WALL_PERM);
}

// The hashes (integers in [0, 288]) of the four corners (00, 10, 01, 11) of p's cell of
// the integer lattice shifted by o (integers, |o| < 2^23), and p's place in that cell.
vec4 wallLattice(vec2 p, vec2 o, out vec2 f) {
  vec2 i = floor(p);
  f = p - i;
  vec2 a = vec2(wallMod(i.x + o.x, WALL_PERM), wallMod(i.y + o.y, WALL_PERM));
  vec2 b = vec2(wallShift(a.x, 1.0, WALL_PERM), wallShift(a.y, 1.0, WALL_PERM));
  float x0 = wallPermute(a.x), x1 = wallPermute(b.x);
  return vec4(wallPermute(x0 + a.y), wallPermute(x1 + a.y), wallPermute(x0 + b.y), wallPermute(x1 + b.y));
}

// Value noise in [0, 1] and its gradient (cubic fade, differentiated analytically: the
// height stays C1, all a normal needs) at p, on the integer lattice shifted by o.
vec3 wallNoise(vec2 p, vec2 o) {
  vec2 f;
  vec4 h = wallLattice(p, o, f) * (1.0 / (WALL_PERM - 1.0));
  vec2 u = f * f * (3.0 - 2.0 * f);
  vec2 du = 6.0 * f * (1.0 - f);
  float k = h.x - h.y - h.z + h.w;
  return vec3(h.x + (h.y - h.x) * u.x + (h.z - h.x) * u.y + k * u.x * u.y, du * (vec2(h.y - h.x, h.z - h.x) + k * u.yx));
}

// Gradient noise (Perlin's) in about [-1, 1] and its gradient, on the same exact
// lattice as wallNoise: each corner's gradient is two permutations of its hash, a point
// of [-1, 1]^2. Unlike value noise it has little energy below its lattice's frequency,
// so once faded out past the pixel (wallBand) what a box filter would have kept of it
// is small: the grain is made of it.
vec3 wallGradientNoise(vec2 p, vec2 o) {
  vec2 f;
  vec4 h = wallLattice(p, o, f);
  vec2 u = f * f * (3.0 - 2.0 * f);
  vec2 du = 6.0 * f * (1.0 - f);
  vec4 hy = vec4(wallPermute(h.x), wallPermute(h.y), wallPermute(h.z), wallPermute(h.w));
  const float k = 2.0 / (WALL_PERM - 1.0);
  vec2 g00 = vec2(h.x, hy.x) * k - 1.0, g10 = vec2(h.y, hy.y) * k - 1.0, g01 = vec2(h.z, hy.z) * k - 1.0, g11 = vec2(h.w, hy.w) * k - 1.0;
  float n00 = dot(g00, f), n10 = dot(g10, f - vec2(1.0, 0.0)), n01 = dot(g01, f - vec2(0.0, 1.0)), n11 = dot(g11, f - 1.0);
  float c = n00 - n10 - n01 + n11;
  vec2 gc = g00 - g10 - g01 + g11;
  float n = n00 + u.x * (n10 - n00) + u.y * (n01 - n00) + u.x * u.y * c;
  vec2 d = g00 + u.x * (g10 - g00) + u.y * (g01 - g00) + u.x * u.y * gc + du * (vec2(n10 - n00, n01 - n00) + c * u.yx);
  return vec3(n, d);
}

// smoothstep(0, 1, t) of a clamped t and its derivative in t.
vec2 wallSmooth(float x) {
  float t = clamp(x, 0.0, 1.0);
  return vec2(t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t));
}

// The integral of wallSmooth(t).x from 0 to x: t^3 - t^4 / 2 on [0, 1], then linear.
float wallSmoothIntegral(float x) {
  float t = clamp(x, 0.0, 1.0);
  return t * t * t * (1.0 - 0.5 * t) + max(x - 1.0, 0.0);
}

// wallSmooth box-filtered over [x - h, x + h] (h >= 0, in t's units): the mean value,
// and the mean derivative (a difference quotient of the value: exact for a box).
// Below h = 1e-3 the point values (the cancellation would cost more than the filter gains).
vec2 wallSmoothBox(float x, float h) {
  float k = max(h, 1e-3);
  float inv = 0.5 / k;
  vec2 box = vec2(wallSmoothIntegral(x + k) - wallSmoothIntegral(x - k), wallSmooth(x + k).x - wallSmooth(x - k).x) * inv;
  return h > 1e-3 ? box : wallSmooth(x);
}

// The mean of wallSmooth(t).y^2 (the squared slope of the rim) over [x - h, x + h]:
// the integral of 36 t^2 (1 - t)^2 is 36 (t^3 / 3 - t^4 / 2 + t^5 / 5), constant outside [0, 1].
float wallSmoothSquareIntegral(float x) {
  float t = clamp(x, 0.0, 1.0);
  return 36.0 * t * t * t * (1.0 / 3.0 - t * (0.5 - 0.2 * t));
}
float wallSmoothSquareBox(float x, float h) {
  float k = max(h, 1e-3);
  float d = wallSmooth(x).y;
  return h > 1e-3 ? (wallSmoothSquareIntegral(x + k) - wallSmoothSquareIntegral(x - k)) * (0.5 / k) : d * d;
}

// The share of [t - h, t + h] that the gaps cover, for gaps [k L - a, k L + b] (every
// integer k; a, b >= 0): the mortar along one axis of a brick of size L, seen as the
// periodic pulse a filtered grid line is, so that a gap thinner than a pixel fades by
// its area share instead of flickering, and a pixel wider than the brick sees the
// mortar's mean share b + a over L. h = 0 is a point sample.
float wallGapIntegral(float u, float period, float width) {
  float k = floor(u / period);
  return k * width + min(u - k * period, width);
}
float wallGap(float t, float h, float period, float a, float b) {
  float width = min(a + b, period);
  float u = t + a;
  float k = max(h, 1e-5);
  float box = (wallGapIntegral(u + k, period, width) - wallGapIntegral(u - k, period, width)) * (0.5 / k);
  float point = u - floor(u / period) * period < width ? 1.0 : 0.0;
  return h > 1e-5 ? box : point;
}

// How much of a detail of `period` (cell heights) a footprint `fp` keeps: 1 while the
// pixel is under a quarter of the period, 0 from one period on (its box filter's first
// zero), so a detail fades to its mean as it passes the pixel rather than aliasing.
float wallBand(float fp, float period) {
  return 1.0 - smoothstep(0.25, 1.0, fp / period);
}

// A brick's brightness factor from jitter and the low bits of its random value.
float wallJitter(float r, WallShading s) {
  return 1.0 + s.jitter * 0.8 * (fract(r * 4096.0) - 0.5);
}

// A brick's tone: a palette entry picked by weight with its random value, its
// brightness varied by jitter with the value's low bits (exact: r * 4096 is).
vec3 wallTone(float r, WallShading s) {
  vec4 p0 = s.palette[0], p1 = s.palette[1], p2 = s.palette[2], p3 = s.palette[3];
  float u = r * (p0.w + p1.w + p2.w + p3.w);
  // Unrolled by hand: an indexed array would live in memory on some compilers.
  float start = p0.w;
  vec3 c = p0.rgb;
  c = u >= start && p1.w > 0.0 ? p1.rgb : c;
  start += p1.w;
  c = u >= start && p2.w > 0.0 ? p2.rgb : c;
  start += p2.w;
  c = u >= start && p3.w > 0.0 ? p3.rgb : c;
  return c * wallJitter(r, s);
}

// A colour kept below 1 without changing its hue: up to 0.9 as it is, above that the
// largest channel rolls off towards 1 (a Reinhard shoulder) and the others keep their
// ratio to it; so emission and glass saturate softly instead of clipping to primaries.
vec3 wallShoulder(vec3 c) {
  float m = max(max(c.r, c.g), max(c.b, 1e-6));
  float x = max(m - 0.9, 0.0);
  float t = m > 0.9 ? 0.9 + 0.1 * x / (x + 0.1) : m;
  return c * (t / m);
}

// The footprint a term is filtered over: the one given, or none (a point) when
// WALL_ANTIALIAS is 0.
vec2 wallFiltered(vec2 footprint) {
#if WALL_ANTIALIAS == 0
  return vec2(0.0);
#else
  return footprint;
#endif
}

// The chips' gap, reach, depth and flank (WALL_CHIP_*), the grain's octaves and every
// other number of the features below are named in <constants> (library/surface-constants.ts).

// The brick's tone as a pixel with footprint fp (the brick's frame, cell heights) sees
// it, invSize its inverse size.
vec3 wallFacetTone(WallBrick k, vec2 fp, vec2 invSize, WallShading s) {
#ifdef WALL_TONE_MAP
  // The map under the brick's centre: from its exact cell (wallMod keeps it exact at
  // any distance) plus the centre's offset from that cell.
  vec2 mid = 0.5 * (k.rect.xy + k.rect.zw) - floor(k.rect.xy);
  vec2 toneAt = vec2(wallMod(k.cell.x, wallToneMapCells), wallMod(k.cell.y, wallToneMapCells)) + mid;
  return textureLod(wallToneMap, toneAt / wallToneMapCells, 0.0).rgb * wallJitter(k.random, s);
#else
  // The brick's share of what a pixel averages: the rest of a footprint r times the
  // brick's size (per axis) lies on bricks this query does not see, whose expected tone
  // is the palette's mean. The share is 1 / (1 + r min(r / 2, 1) / 2) per axis: about
  // 2 / r once the footprint spans bricks, and 1 - r^2 / 4 while it is small (a pixel
  // near the middle of a brick sees only it; the linear start 1 - r / 2 of a uniformly
  // placed footprint was measured to do worse, near and far). So the tone goes to the
  // mean smoothly as the bricks shrink, with no threshold.
  vec2 r = fp * invSize;
  vec2 bricks = 1.0 + 0.5 * r * min(0.5 * r, 1.0);
  return mix(s.meanTone, wallTone(k.random, s), 1.0 / (bricks.x * bricks.y));
#endif
}

// Each stone sits at its own height and leans its own way (bits of its random value,
// exact), so that the relief is not one extruded plateau: the height at q and its
// gradient, for a brick of this size.
vec3 wallFacetTilt(float random, vec2 q, vec2 size, vec2 invSize, WallShading s) {
  vec3 tilt = s.tilt * (vec3(fract(random * 64.0), fract(random * 512.0), fract(random * 32768.0)) - 0.5);
  vec3 relief = vec3(WALL_TILT_RISE * tilt.x, WALL_TILT_LEAN * tilt.yz * min(invSize.x, invSize.y));
  relief.x += dot(relief.yz, q - 0.5 * size);
  return relief;
}

// Irregular gaps (Fig. 9 c): how much the half gap widens at q (and its gradient), and
// the mortar's glow factor (.w), by noise seeded by the brick's hash lanes.
vec4 wallFacetMortarNoise(vec2 q, vec2 lanes, float fpMax, WallShading s) {
  float bandN = wallBand(fpMax, 1.0 / WALL_MORTAR_NOISE_FREQ);
  vec3 n = wallNoise(q * WALL_MORTAR_NOISE_FREQ, lanes);
  return vec4(bandN * 0.5 * s.mortarWidth * s.mortarNoise * vec3(2.0 * n.x - 1.0, (2.0 * WALL_MORTAR_NOISE_FREQ) * n.yz), 1.0 + bandN * s.mortarNoise * (n.x - 0.5));
}

// Chips: where a two-octave noise is high the stone's edge is bitten back, with a steep
// flank (broken edges, not melted ones). .edge: how much of the edge is broken off at q,
// in [0, chips], and its gradient; .flake: the noise less WALL_CHIP_LEVEL and its
// gradient, which shape the scar inside the stone (wallSurface), and .w how much of that
// shape the footprint keeps (the coarse octave's band). Band-limited towards the mean:
// the finer octave fades to its mean, then the bite to its own mean over the noise,
// WALL_CHIP_MEAN (by simulation of this noise; docs/SHADING.md), so a far wall keeps the
// mortar's share the chips give it. The bite is a smoothstep of the noise, box-filtered
// over the range the noise sweeps on the footprint: the footprint times the noise's mean
// slope per lattice step, a constant over the brick, so that the bite's derivative stays
// the derivative of its value (the normal agrees with the height).
struct WallChips { vec3 edge; vec4 flake; };
WallChips wallFacetChips(vec2 q, vec2 lanes, float fpMax, WallShading s) {
  float bandFine = wallBand(fpMax, 1.0 / WALL_CHIP_FINE_FREQ);
  vec3 m = wallNoise(q * WALL_CHIP_FREQ, lanes.yx) * vec3(1.0, WALL_CHIP_FREQ, WALL_CHIP_FREQ);
  m += (wallNoise(q * WALL_CHIP_FINE_FREQ, vec2(lanes.x, lanes.x + lanes.y)) - vec3(0.5, 0.0, 0.0)) * vec3(WALL_CHIP_FINE, WALL_CHIP_FINE_SLOPE, WALL_CHIP_FINE_SLOPE) * bandFine;
  vec2 bite = wallSmoothBox((m.x - WALL_CHIP_LEVEL) * (1.0 / WALL_CHIP_SOFTNESS), 0.5 * fpMax * WALL_NOISE_SLOPE * (WALL_CHIP_FREQ + WALL_CHIP_FINE_SLOPE * bandFine) * (1.0 / WALL_CHIP_SOFTNESS));
  float bandCoarse = wallBand(fpMax, 1.0 / WALL_CHIP_FREQ);
  return WallChips(s.chips * vec3(mix(WALL_CHIP_MEAN, bite.x, bandCoarse), bandCoarse * bite.y * (1.0 / WALL_CHIP_SOFTNESS) * m.yz), vec4(m.x - WALL_CHIP_LEVEL, m.yz, bandCoarse));
}

// A mark of the rock material (a dab, a scratch) placed by one word of the brick's hash
// stream (wallHashNext, the exact hash): its lanes (a, b) place it in the brick; their
// low 6 bits give its direction (a point of the square around 0, never 0: the offsets
// are odd halves; no trigonometry), and a * b a fraction the mark's size, sign and
// presence are read from (every step exact: integers below 2^24, power-of-two scalings).
struct WallMark { vec2 d; vec2 axis; float mixed; };
WallMark wallMark(vec2 word, vec2 q, vec2 size) {
  vec2 u = fract(word * (1.0 / 64.0)) - (31.5 / 64.0);
  return WallMark(q - word * vec2(1.0 / WALL_P, 1.0 / WALL_Q) * size, u * inversesqrt(dot(u, u)), fract(word.x * word.y * (1.0 / 4096.0)));
}

// Texture bombing [6]: WALL_STAMPS soft, elongated dabs per brick, each a mark of the
// brick's hash stream (wallMark), its size and sign from the mark's fraction. The dabs'
// height at q and its gradient, summed.
vec3 wallFacetStamps(vec2 q, vec2 size, vec2 lanes, float fpMax, WallShading s) {
  vec2 st = lanes;
  vec3 dabs = vec3(0.0);
  for (int i = 0; i < WALL_STAMPS; i++) {
    st = wallHashNext(st);
    WallMark m = wallMark(st, q, size);
    vec2 d = m.d, axis = m.axis;
    float mixed = m.mixed;
    vec2 inv = vec2(1.0, WALL_STAMP_ELONGATION) * (s.invStampSize / (WALL_STAMP_SIZE_MIN + WALL_STAMP_SIZE_RANGE * fract(mixed * 2.0))); // 1 / the dab's radii
    vec2 e = vec2(dot(d, axis), dot(d, vec2(-axis.y, axis.x))) * inv;
    float lobe = (mixed < 0.5 ? 1.0 : -1.0) * wallBand(fpMax, 2.0 / inv.y);
#ifdef WALL_STAMP_MAP
    // The map over the dab's square (e in [-1, 1]^2), its slope by central differences
    // of one texel, carried to the brick's frame as the procedural dab's is.
    vec2 uvs = e * 0.5 + 0.5;
    vec2 texel = 1.0 / vec2(textureSize(wallStampMap, 0));
    float in_ = abs(e.x) < 1.0 && abs(e.y) < 1.0 ? 1.0 : 0.0;
    vec2 slope = vec2(textureLod(wallStampMap, uvs + vec2(texel.x, 0.0), 0.0).r - textureLod(wallStampMap, uvs - vec2(texel.x, 0.0), 0.0).r,
                      textureLod(wallStampMap, uvs + vec2(0.0, texel.y), 0.0).r - textureLod(wallStampMap, uvs - vec2(0.0, texel.y), 0.0).r) * (0.25 / texel);
    dabs += lobe * in_ * vec3(textureLod(wallStampMap, uvs, 0.0).r, slope.x * inv.x * axis + slope.y * inv.y * vec2(-axis.y, axis.x));
#else
    float v = max(0.0, 1.0 - dot(e, e));
    dabs += lobe * vec3(v * v, -4.0 * v * (e.x * inv.x * axis + e.y * inv.y * vec2(-axis.y, axis.x)));
#endif
  }
  return dabs;
}

// What the fine grain leaves of a facet's relief, shade and mortar, and the variance of
// the normal's slope it filters away.
struct WallGrain { vec3 relief; float shade; float mortar; float spread; };

// Fine grain in WALL_GRAIN_OCTAVES octaves, each faded out as its lattice passes the
// pixel (towards its mean: the height's 0, the albedo's 1), over a facet's relief, shade
// and mortar. The octaves a pixel would fade entirely are not computed: a loop whose
// trip count varies, not a branch. What they would have added to the normal's slope
// widens the roughness instead (.spread).
WallGrain wallFacetGrain(vec2 q, vec2 lanes, float fpMax, WallShading s, vec3 relief, float shade, float mortar) {
  WallGrain g = WallGrain(relief, shade, mortar, 0.0);
  int octaves = int(clamp(floor(log2(1.0 / (WALL_GRAIN_FREQ * max(fpMax, 1e-6)))) + 1.0, 0.0, WALL_GRAIN_OCTAVES));
  float freq = WALL_GRAIN_FREQ, amp = 1.0;
  for (int i = 0; i < octaves; i++) {
    float band = wallBand(fpMax, 1.0 / freq);
    vec3 n = 0.5 * wallGradientNoise(q * freq, vec2(lanes.x + lanes.y + float(i) * WALL_GRAIN_SEED_STEP, lanes.y));
    g.relief += s.grain * WALL_GRAIN_RELIEF * amp * band * vec3(n.x, freq * n.yz);
    g.shade *= 1.0 + s.grain * WALL_GRAIN_SHADE * amp * band * n.x;
    g.mortar *= 1.0 + s.grain * (i == 1 ? WALL_GRAIN_MORTAR_SECOND : WALL_GRAIN_MORTAR) * band * n.x;
    freq *= 2.0;
    amp *= 0.5;
  }
  float lost = 0.0;
  for (float i = 0.0; i < WALL_GRAIN_OCTAVES; i++) lost += 1.0 - wallBand(fpMax, exp2(-WALL_GRAIN_FREQ_LOG2 - i));
  g.spread = lost * (WALL_RELIEF_SLOPE * WALL_GRAIN_RELIEF * WALL_GRAIN_FREQ * 0.5) * (WALL_RELIEF_SLOPE * WALL_GRAIN_RELIEF * WALL_GRAIN_FREQ * 0.5) * s.grain * s.grain * s.relief * s.relief;
  return g;
}

// Scratches (the highlights and scratches of Fig. 9 c): WALL_SCRATCHES thin strokes per
// brick from its hash stream, each of its own direction, length and bend (a parabola
// along it), present with probability `scratches`. A stroke is drawn as its coverage of
// the footprint: a profile (1 - x^2)^2 across it, x over the larger of its half width
// and the footprint's, scaled so that its area stays the stroke's (so a stroke thinner
// than a pixel fades, never widens), and (1 - along^2)^2 along it; it is widest at its
// middle, 0.35 of that at its ends. Up close it is also a groove (docs/SHADING.md, "Up
// close"), WALL_SCRATCH_DEPTH deep where it covers the footprint: smooth profiles, so
// that its normal has no crease. .x: the share of the footprint they cover, in [0, 1];
// .yzw: the grooves' coverage summed, and its gradient.
vec4 wallFacetScratches(vec2 q, vec2 size, vec2 lanes, vec2 fp, WallShading s) {
  vec2 sc = lanes.yx;
  vec3 groove = vec3(0.0);
  for (int i = 0; i < WALL_SCRATCHES; i++) {
    sc = wallHashNext(sc);
    WallMark m = wallMark(sc, q, size);
    vec2 d = m.d, axis = m.axis;
    vec2 across_ = vec2(-axis.y, axis.x);
    float mixed = m.mixed;
    float half_ = (WALL_SCRATCH_LENGTH_MIN + WALL_SCRATCH_LENGTH_RANGE * fract(mixed * 4.0)) * min(size.x, size.y);
    float along = dot(d, axis) / half_;
    vec2 dAlong = axis / half_;
    float l = max(0.0, 1.0 - along * along);
    vec2 dL = l > 0.0 ? -2.0 * along * dAlong : vec2(0.0);
    float bend = (fract(mixed * 16.0) - 0.5) * WALL_SCRATCH_BEND * half_;
    float side = dot(d, across_) - bend * along * along;
    vec2 dOff = (side < 0.0 ? -1.0 : 1.0) * (across_ - 2.0 * bend * along * dAlong);
    float off = abs(side);
    float widest = WALL_SCRATCH_WIDTH_MIN + WALL_SCRATCH_WIDTH_RANGE * fract(mixed * 64.0);
    float thin = widest * (0.35 + 0.65 * l);
    vec2 dThin = widest * 0.65 * dL;
    float seen = 0.5 * dot(abs(across_), fp);
    bool wide = thin >= seen;
    float reach = max(thin, seen);
    vec2 dReach = wide ? dThin : vec2(0.0);
    float a = thin / reach;
    vec2 dA = wide ? vec2(0.0) : dThin / reach;
    float x = off / reach;
    vec2 dX = (dOff * reach - off * dReach) / (reach * reach);
    float t = max(0.0, 1.0 - x * x);
    vec2 dT = t > 0.0 ? -2.0 * x * dX : vec2(0.0);
    float on = fract(mixed * 256.0) < s.scratches ? 15.0 / 16.0 : 0.0;
    groove += on * vec3(a * t * t * l * l, (dA * t * l + 2.0 * a * (dT * l + t * dL)) * t * l);
  }
  return vec4(min(groove.x, 1.0), groove);
}

// The pixel-rate terms of brick k seen from a pixel centred at c (cells, the origin's
// frame); footprint: the pixel's footprint on the wall's axes (cells), vec2(0) for a
// point. Each feature compiled in adds its terms (the functions above).
WallFacet wallFacet(WallBrick k, vec2 c, WallShading s, vec2 footprint) {
  vec2 pixel = wallFiltered(footprint);
  WallFacet f;
  f.rect = k.rect;
  f.cell = k.cell;
  f.random = k.random;
  f.centre = c;
  vec2 asp = vec2(s.aspect, 1.0);
  vec2 q = (c - k.rect.xy) * asp;
  vec2 size = (k.rect.zw - k.rect.xy) * asp;
  vec2 fp = pixel * asp;
  float fpMax = max(fp.x, fp.y);
  f.size = size;
  f.invSize = 1.0 / size;
  // Distance LOD: as the brick shrinks towards a pixel, what the pixel averages.
  f.lod = smoothstep(0.3, 1.2, fpMax * max(f.invSize.x, f.invSize.y));
  // The two lanes of the brick's hash (random = (a * 4096 + b) / 2^24, exactly): the
  // seeds of its noise and the streams of its stamps and scratches.
  float la = floor(k.random * 4096.0);
  vec2 lanes = vec2(la, k.random * 16777216.0 - la * 4096.0);
  f.tone = wallFacetTone(k, fp, f.invSize, s);
  // A fill (openings: a sliver given as mortar, docs/OPENINGS.md) is mortar all over: its
  // half gap wider than any brick. Every other brick keeps the look's.
  f.width = vec3(k.kind == 2.0 ? 1024.0 : 0.5 * s.mortarWidth, 0.0, 0.0);
  f.glow = 1.0;
  f.mortar = 1.0;
  f.chip = vec3(0.0);
  f.flake = vec4(0.0);
  f.shade = 1.0;
  f.scratch = 0.0;
  f.spread = 0.0;
  f.relief = vec3(0.0);
#if (WALL_FEATURES & WALL_FEATURE_TILT) != 0
  f.relief = wallFacetTilt(k.random, q, size, f.invSize, s);
#endif
#if (WALL_FEATURES & WALL_FEATURE_MORTAR_NOISE) != 0
  vec4 noise = wallFacetMortarNoise(q, lanes, fpMax, s);
  f.width += noise.xyz;
  f.glow = noise.w;
#endif
  // The other stone of a joint is not seen from here: its edge is expected at the
  // plain half gap plus its chips' mean bite.
  f.joint = 0.5 * s.mortarWidth;
#if (WALL_FEATURES & WALL_FEATURE_CHIPS) != 0
  f.joint += s.chips * WALL_CHIP_GAP * WALL_CHIP_MEAN;
  WallChips chips = wallFacetChips(q, lanes, fpMax, s);
  f.chip = chips.edge;
  f.flake = chips.flake;
  f.width += WALL_CHIP_GAP * f.chip;
#endif
#if (WALL_FEATURES & WALL_FEATURE_STAMPS) != 0
  vec3 dabs = wallFacetStamps(q, size, lanes, fpMax, s);
  f.relief += s.stamps * WALL_STAMP_RELIEF * dabs;
  f.shade += s.stamps * WALL_STAMP_SHADE * dabs.x;
#endif
#if (WALL_FEATURES & WALL_FEATURE_GRAIN) != 0
  WallGrain grain = wallFacetGrain(q, lanes, fpMax, s, f.relief, f.shade, f.mortar);
  f.relief = grain.relief;
  f.shade = grain.shade;
  f.mortar = grain.mortar;
  f.spread += grain.spread;
#endif
#if (WALL_FEATURES & WALL_FEATURE_SCRATCHES) != 0
  vec4 marks = wallFacetScratches(q, size, lanes, fp, s);
  f.scratch = marks.x;
  f.relief -= WALL_SCRATCH_DEPTH * marks.yzw;
#endif
  return f;
}

// The surface at p (cells, the origin's frame) of a sample whose pixel met brick f;
// footprint: the sample's footprint on the wall's axes (cells), vec2(0) for a point.
WallSurface wallSurface(WallFacet f, vec2 p, WallShading s, vec2 footprint) {
  vec2 pixel = wallFiltered(footprint);
  vec2 asp = vec2(s.aspect, 1.0);
  vec2 d0 = (p - f.rect.xy) * asp, d1 = (f.rect.zw - p) * asp;
  vec2 v = min(d0, d1);
  vec2 toward = vec2(d0.x < d1.x ? 1.0 : -1.0, d0.y < d1.y ? 1.0 : -1.0);
  vec2 side = v.x < v.y ? vec2(toward.x, 0.0) : vec2(0.0, toward.y);
  float dist = min(v.x, v.y);
  vec2 grad = side;
#if (WALL_FEATURES & WALL_FEATURE_CORNER_RADIUS) != 0
  // The polar parameterisation of Fig. 10: within the radius of a corner, the distance
  // is measured from the corner's circle; elsewhere it is the Cartesian one. (At radius
  // 0 both give min(v), bit for bit.)
  float radius = min(s.cornerRadius, 0.5 * min(d0.x + d1.x, d0.y + d1.y));
  vec2 e = radius - v;
  float len = length(max(e, 0.0));
  dist = radius - len - min(max(e.x, e.y), 0.0);
  grad = e.x > 0.0 && e.y > 0.0 && len > 0.0 ? e / len * toward : side;
#endif
  // Half the footprint along each axis, and across the edge (cell heights): across the
  // nearest side, so that it is constant but on the medial lines (a filter width that
  // varied along the edge would put its own slope into the height).
  vec2 h = 0.5 * pixel * asp;
  float across = dot(abs(side), h);
  // The pixel-rate terms, carried to the sample by their gradients.
  vec2 dp = (p - f.centre) * asp;
  vec3 width = f.width;
  float w = max(width.x + dot(width.yz, dp), 0.0);
  float wn = f.joint;
  float edge = dist - w;
  WallSurface o;
  // The mortar as coverage: each axis's gaps (ours of half width w, the neighbour's as
  // expected) filtered over the footprint; a rounded corner removes the share
  // of the rectangle's stone that the rounded one lacks (the ratio of the two edges'
  // filtered steps, 1 away from the corners where the distances agree).
  o.stone = (1.0 - wallGap(v.x, h.x, f.size.x, wn, w)) * (1.0 - wallGap(v.y, h.y, f.size.y, wn, w));
#if (WALL_FEATURES & WALL_FEATURE_CORNER_RADIUS) != 0
  float k = max(across, 1e-5);
  float rounded = clamp(edge * (0.5 / k) + 0.5, 0.0, 1.0), square = clamp((min(v.x, v.y) - w) * (0.5 / k) + 0.5, 0.0, 1.0);
  float point = edge > 0.0 ? 1.0 : 0.0;
  o.stone *= across > 1e-5 ? (square > 0.0 ? min(rounded / square, 1.0) : 1.0) : point;
#endif
  vec2 rim = wallSmoothBox(edge * s.invBevel, across * s.invBevel);
  float flat_ = 1.0 - f.lod;
  float top = 0.4 + 0.45 * rim.x + f.relief.x + dot(f.relief.yz, dp);
  vec2 rise = 0.45 * rim.y * s.invBevel * (grad - width.yz) + f.relief.yz;
  float scar = 0.0;
#if (WALL_FEATURES & WALL_FEATURE_CHIPS) != 0
  // The scar of a flake broken off (docs/SHADING.md, "Up close"): where the chips' noise,
  // less its level, exceeds WALL_CHIP_TAPER times the depth into the stone (edge over
  // WALL_CHIP_REACH), so that its steep flank follows the noise's contour and curves round
  // as a flake's scar does. Its floor a conchoidal break: a shallow bowl, deepest at the
  // stone's edge, with WALL_CHIP_RIPPLES ripples a WALL_CHIP_REACH along the flank (a
  // smoothstep of a triangle wave of the distance to it: smooth, no trigonometry), faded
  // as the footprint passes their period. A far wall keeps the chips' mean bite as a band
  // WALL_CHIP_REACH wide (.flake.w blends the two). The flank's smoothstep is filtered
  // over what the footprint sweeps of it at the noise's mean slope (WALL_CHIP_SCAR_SWEEP),
  // a constant over the brick, so that the scar's slope stays the derivative of its
  // height. The slope by the chain rule through the edge distance and the noise.
  vec2 dEdge = grad - width.yz;
  float noise = f.flake.x + dot(f.flake.yz, dp);
  float x = (noise - WALL_CHIP_TAPER * (1.0 / WALL_CHIP_REACH) * edge) * (1.0 / WALL_CHIP_SCAR_SOFT);
  vec2 dx = (f.flake.yz - WALL_CHIP_TAPER * (1.0 / WALL_CHIP_REACH) * dEdge) * (1.0 / WALL_CHIP_SCAR_SOFT);
  float inward = edge > 0.0 && edge < WALL_CHIP_REACH ? 1.0 : 0.0;
  float u = clamp(edge * (1.0 / WALL_CHIP_REACH), 0.0, 1.0);
  float toFlank = noise * (WALL_CHIP_REACH / WALL_CHIP_TAPER) - edge;
  vec2 dFlank = f.flake.yz * (WALL_CHIP_REACH / WALL_CHIP_TAPER) - dEdge;
  float wave = toFlank * (WALL_CHIP_RIPPLES / WALL_CHIP_REACH), phase = fract(wave);
  vec2 crest = wallSmooth(abs(phase - 0.5) * 2.0);
  float ripple = WALL_CHIP_RIPPLE * wallBand(2.0 * across, WALL_CHIP_REACH / WALL_CHIP_RIPPLES);
  float shell = 1.0 - WALL_CHIP_SHELL * u * u + ripple * (crest.x - 0.5);
  vec2 dShell = -2.0 * WALL_CHIP_SHELL * u * inward * (1.0 / WALL_CHIP_REACH) * dEdge + ripple * crest.y * (phase < 0.5 ? -2.0 : 2.0) * (WALL_CHIP_RIPPLES / WALL_CHIP_REACH) * dFlank;
  // Near and far in one filtered step: the far band's own (1 - its inner flank's
  // smoothstep, which is the smoothstep of the flank mirrored) blended with the flake's.
  float kept = f.flake.w;
  float xFar = (WALL_CHIP_REACH + WALL_CHIP_WALL - edge) * (1.0 / WALL_CHIP_WALL);
  vec2 dxAt = mix(-dEdge * (1.0 / WALL_CHIP_WALL), dx, kept);
  vec2 bite = wallSmoothBox(mix(xFar, x, kept), mix(across * (1.0 / WALL_CHIP_WALL), max(h.x, h.y) * WALL_CHIP_SCAR_SWEEP, kept));
  float depth = mix(WALL_CHIP_MEAN, shell, kept);
  scar = s.chips * bite.x * depth;
  top -= WALL_CHIP_DEPTH * scar;
  rise -= WALL_CHIP_DEPTH * s.chips * (bite.y * depth * dxAt + bite.x * kept * dShell);
#endif
  o.height = o.stone * top;
  vec2 slope = o.stone * flat_ * rise;
  o.normal = normalize(vec3(-WALL_RELIEF_SLOPE * s.relief * slope, 1.0));
  // A fresh break is lighter than the weathered face.
  vec3 albedo = f.tone * f.shade * (1.0 + 0.25 * scar);
#if (WALL_FEATURES & WALL_FEATURE_GRADIENT) != 0
  // Gradations (Fig. 19): the tone falls off from the brick's centre to its sides; a
  // brick near a pixel's size takes the fall-off's mean (E[sqrt(16 u(1-u) v(1-v))] = (pi/4)^2).
  vec2 uv = d0 * f.invSize;
  float fall = 1.0 - sqrt(clamp(16.0 * uv.x * (1.0 - uv.x) * uv.y * (1.0 - uv.y), 0.0, 1.0));
  albedo *= 1.0 - s.gradient * 0.6 * mix(fall, 1.0 - 0.61685, f.lod);
#endif
  // The light rim and the scratches brighten towards white (a screen blend: the albedo stays in [0, 1]).
#if (WALL_FEATURES & WALL_FEATURE_HIGHLIGHT) != 0
  // The rim, 1 at the stone's edge falling to 0 1.5 bevels in, is the stone's alone: its
  // mean over the stone's part of the footprint across the nearest edge (the mortar
  // beyond the edge must not bleed into it, or a wider footprint would brighten the
  // stone). As the brick shrinks, the rim's share of the stone over the footprint (a
  // band as wide as the rim's integral, 0.75 bevels, inside each gap, by wallGap as
  // the mortar is).
  float rimIn = 1.5 * s.bevel;
  float x1 = max(edge - across, 0.0), x2 = max(edge + across, 0.0);
  float near = x2 - x1 > 1e-6 ? 1.0 - rimIn * (wallSmoothIntegral(x2 / rimIn) - wallSmoothIntegral(x1 / rimIn)) / (x2 - x1) : 1.0 - wallSmooth(edge / rimIn).x;
  float band = 0.75 * s.bevel;
  float beyond = (1.0 - wallGap(v.x, h.x, f.size.x, wn + band, w + band)) * (1.0 - wallGap(v.y, h.y, f.size.y, wn + band, w + band));
  near = mix(near, clamp((o.stone - beyond) / max(o.stone, 1e-4), 0.0, 1.0), max(f.lod, smoothstep(0.25, 1.0, across / rimIn)));
  albedo = mix(albedo, 1.0 - (1.0 - albedo) * 0.55, s.highlight * near);
#endif
  float rough = s.roughness;
  // The spread of the normal's slope over the footprint (Toksvig): the rim's (its mean
  // squared slope over the footprint less its mean slope squared), the details faded
  // out (f.spread) and, as the brick shrinks, the bevel's. It widens the roughness so
  // that the highlight does not sparkle, and shortens the mean of the unit normals the
  // footprint spans (normalLength), which is what a mean Lambert term sees.
  float kn = WALL_RELIEF_SLOPE * s.relief;
  float rimSlope = 0.45 * s.invBevel * length(grad - width.yz) * o.stone * flat_;
  float bevelSlope = kn * 0.45 * 1.5 * s.invBevel;
  float spread = kn * kn * rimSlope * rimSlope * max(wallSmoothSquareBox(edge * s.invBevel, across * s.invBevel) - rim.y * rim.y, 0.0)
    + f.spread + f.lod * min(s.bevel * 4.0 * min(f.invSize.x, f.invSize.y), 1.0) * bevelSlope * bevelSlope * 0.5;
  float mean2 = kn * kn * dot(slope, slope);
  o.normalLength = sqrt((1.0 + mean2) / (1.0 + mean2 + spread));
#if (WALL_FEATURES & WALL_FEATURE_SCRATCHES) != 0
  albedo = mix(albedo, 1.0 - (1.0 - albedo) * 0.45, 0.8 * f.scratch);
  rough *= 1.0 - 0.4 * f.scratch;
#endif
  o.albedo = clamp(mix(s.mortarColor * f.mortar, albedo, o.stone), 0.0, 1.0);
  o.roughness = mix(0.95, min(sqrt(rough * rough + spread), 1.0), o.stone);
  // The gap's walls shade the mortar near the stones; its middle, and a gap thinner
  // than the footprint (its mean: 0.85), keep the mortar's colour.
  float thin = smoothstep(0.5, 2.0, across / max(w, 1e-4));
  float wall_ = 1.0 - clamp(-edge / max(w, 1e-4), 0.0, 1.0);
  o.occlusion = mix(1.0, mix(1.0 - 0.45 * wall_ * wall_, 0.85, thin), 1.0 - o.stone);
  o.emission = vec3(0.0);
  // Emission is tone-mapped where it is emitted, before the stone and the gap are mixed
  // by their coverage: the shoulder is not linear, so shouldering the mix would make a
  // glowing line thinner than a pixel as bright as a wide one. Each part gives what
  // takes the shoulder of its flat-lit colour to the shoulder of that colour plus its
  // light (0 where the light is 0, so a field at 0 compiled in draws as compiled out).
#if (WALL_FEATURES & WALL_FEATURE_MORTAR_GLOW) != 0
  // Magma: the gap glows, brightest at its middle.
  vec3 gap = s.mortarColor * f.mortar * o.occlusion;
  o.emission += (1.0 - o.stone) * (wallShoulder(gap + s.mortarGlow * s.mortarColor * f.glow * (0.35 + 0.65 * mix(1.0 - wall_, 0.5, thin))) - wallShoulder(gap));
#endif
#if (WALL_FEATURES & WALL_FEATURE_GLASS) != 0
  // Stained glass: the stones are lit from behind in their own colour.
  vec3 pane = clamp(albedo, 0.0, 1.0);
  o.emission += o.stone * (wallShoulder(pane * (1.0 + s.glass)) - wallShoulder(pane));
#endif
  return o;
}

// The surface of brick k at p, everything evaluated at p (one sample per pixel);
// footprint: its extent on the wall's axes (cells), abs(dFdx(p)) + abs(dFdy(p)) taken
// before any branch, or vec2(0) for a point.
WallSurface wallSurfaceAt(WallBrick k, vec2 p, WallShading s, vec2 footprint) {
  return wallSurface(wallFacet(k, p, s, footprint), p, s, footprint);
}

// A mesh's normal tilted by the relief's slope (d height / d wall coordinates, in cell
// heights: -normal.xy / normal.z of a WallSurface) through the cotangent frame of the
// wall coordinates st (cell heights on both axes), so that no tangent attribute is
// needed: q0, q1 are the screen derivatives of the view-space position, st0, st1 those
// of st, all taken by the caller in uniform control flow.
vec3 wallTiltNormal(vec3 normal, vec3 q0, vec3 q1, vec2 st0, vec2 st1, vec2 slope) {
  vec3 q1perp = cross(q1, normal), q0perp = cross(normal, q0);
  vec3 T = q1perp * st0.x + q0perp * st1.x;
  vec3 B = q1perp * st0.y + q0perp * st1.y;
  float det = max(dot(T, T), dot(B, B));
  float s = det == 0.0 ? 0.0 : inversesqrt(det);
  return normalize(normal - slope.x * T * s - slope.y * B * s);
}

// The surface lit from the shading's light direction, seen from above: a Lambert term
// scaled so that a flat face shows its albedo as picked (the light modulates around
// it), a Blinn-Phong lobe (pow(x, n) as exp2(n (x - 1) / ln 2): the same peak, one
// transcendental), the occlusion, then emission, through the shoulder.
vec3 wallLit(WallSurface o, WallShading s) {
  float diffuse = max(dot(o.normal, s.light), 0.0) * o.normalLength;
  float gloss = 1.0 - o.roughness;
  float g2 = gloss * gloss;
  float shininess = 4.0 + 1020.0 * g2 * g2;
  float specular = g2 * exp2(shininess * 1.442695 * (max(dot(o.normal, s.halfway), 0.0) - 1.0));
  return wallShoulder(o.albedo * (0.3 + 0.85 * diffuse) * s.invFlat * o.occlusion + 0.5 * specular + o.emission);
}

// Relief in depth (docs/SHADING.md, "Relief in depth"): the height of the bricks' shape
// alone at p (cells, the origin's frame) in brick k (the brick there), in
// WallSurface.height's units: 0 in the mortar, rising over the bevel to 0.85 on a
// stone's face, the corners rounded as the surface rounds them. The facet's detail
// (tilt, chips, grain) stays in the normal: a march that looked it up would pay for a
// whole facet at every step.
float wallShapeHeight(WallBrick k, vec2 p, WallShading s) {
  vec2 asp = vec2(s.aspect, 1.0);
  vec2 d0 = (p - k.rect.xy) * asp, d1 = (k.rect.zw - p) * asp;
  vec2 v = min(d0, d1);
  float dist = min(v.x, v.y);
#if (WALL_FEATURES & WALL_FEATURE_CORNER_RADIUS) != 0
  float radius = min(s.cornerRadius, 0.5 * min(d0.x + d1.x, d0.y + d1.y));
  vec2 e = radius - v;
  dist = radius - length(max(e, 0.0)) - min(max(e.x, e.y), 0.0);
#endif
  float edge = dist - (k.kind == 2.0 ? 1024.0 : 0.5 * s.mortarWidth);
  return edge > 0.0 ? 0.4 + 0.45 * wallSmooth(edge * s.invBevel).x : 0.0;
}

// Parallax occlusion: where a view ray entering the wall at p (cells, the origin's
// frame) first meets the shape's height, the ray going from the face (height 1) down to
// the mortar's floor (height 0) while it moves across the wall by `shift` (cells). It
// steps `steps` times to the first step below the surface; that step is halved
// WALL_PARALLAX_HALVINGS times (a stone's side is a cliff of 0.4, where interpolating
// the step alone would put the crossing anywhere in it: stripes along the sides), and
// the crossing interpolated in what is left. A ray always ends on the floor (the floor's
// depth is the ray's last), so the first loop ends by its last step at the latest.
// A point looks its brick up only when it has left the one in hand (the ray crosses a
// brick or two, and a query is the march's cost): as a loop run 0 or 1 times, which a
// rasteriser that runs both sides of every branch skips when no pixel of its group needs it.
// The brick found is the query's at that point either way, so the march is the same.
vec2 wallParallax(vec2 origin, vec2 p, vec2 shift, int steps, WallParams w, WallShading s) {
  float dt = 1.0 / float(steps);
  // No brick in hand yet (an empty rectangle): the first step looks its brick up. At the
  // face the ray is taken to be above a stone's top (0.15), not looked up: where the first
  // step is already below, the halvings find the crossing, and the guess weighs only if
  // the crossing lies within 1 / 2^WALL_PARALLAX_HALVINGS of a step from the face.
  WallBrick k = WallBrick(vec4(0.0), vec2(0.0), vec2(0.0), 0.0, vec2(0.0), 0.0, 0.0), before = k;
  // Above the surface by `above` at depth t (in brick `before`), by `ahead` at depth next
  // (in brick k): the surface's depth (1 - height) less the ray's.
  float t = 0.0, above = 0.15, next = 0.0, ahead = above;
  for (int i = 1; i <= steps; i++) {
    next = float(i) * dt;
    vec2 q = p + next * shift;
    before = k;
    for (int j = wallInside(k.rect, q) ? 1 : 0; j < 1; j++) k = wallBrickAt(origin, q, w);
    ahead = 1.0 - wallShapeHeight(k, q, s) - next;
    if (ahead <= 0.0) break;
    t = next;
    above = ahead;
  }
  for (int i = 0; i < int(WALL_PARALLAX_HALVINGS); i++) {
    float mid = 0.5 * (t + next);
    vec2 q = p + mid * shift;
    WallBrick m = k;
    if (wallInside(before.rect, q)) m = before;
    for (int j = wallInside(m.rect, q) ? 1 : 0; j < 1; j++) m = wallBrickAt(origin, q, w);
    float at = 1.0 - wallShapeHeight(m, q, s) - mid;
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
#endif
