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

struct WallSurface {
  vec3 albedo;     // colour without light (as written to the canvas), in [0, 1]
  float height;    // in [0, 1]: 0 deep in the mortar, about 0.85 on a stone's top
  vec3 normal;     // unit; z towards the viewer
  float roughness; // in [0, 1]
  vec3 emission;   // light emitted (magma mortar, stained glass), added after lighting
  float stone;     // 1 on a stone, 0 in the mortar, antialiased over a pixel between
};

// A brick as one pixel sees it: what its samples in that brick share.
struct WallFacet {
  vec4 rect;      // the brick (WallBrick.rect), in cells, relative to the origin
  vec2 cell;      // WallBrick.cell
  float random;   // WallBrick.random
  vec2 centre;    // where the pixel-rate terms were evaluated, in cells
  vec3 tone;      // the brick's colour
  vec3 width;     // half the gap at the centre, and its gradient (cell heights)
  vec3 relief;    // the material's height at the centre, and its gradient
  float shade;    // the material's albedo factor
  vec2 scratch;   // a scratch's strength at the centre, and 1 / how far it runs in
  float glow;     // the mortar's glow factor
  vec3 inv;       // 1 / the pixel, 1 / the half gap at the centre (glow), and 0
  vec2 invSize;   // 1 / the brick's size (cell heights)
};

// The permutation polynomial (34 x + 1) x mod 289 (Gustavson's value-noise lattice):
// for x < 578 every product stays below 2^24, so it is exact in float32 (docs/PRECISION.md).
const float WALL_PERM = 289.0;
float wallPermute(float x) {
  return wallMod((34.0 * x + 1.0) * x, WALL_PERM);
}

// Value noise in [0, 1] and its gradient (cubic fade, differentiated analytically: the
// height stays C1, all a normal needs) at p, on the integer lattice shifted by o
// (integers, |o| < 2^23).
vec3 wallNoise(vec2 p, vec2 o) {
  vec2 i = floor(p), f = p - i;
  vec2 u = f * f * (3.0 - 2.0 * f);
  vec2 du = 6.0 * f * (1.0 - f);
  vec2 a = vec2(wallMod(i.x + o.x, WALL_PERM), wallMod(i.y + o.y, WALL_PERM));
  vec2 b = vec2(wallShift(a.x, 1.0, WALL_PERM), wallShift(a.y, 1.0, WALL_PERM));
  float x0 = wallPermute(a.x), x1 = wallPermute(b.x);
  vec4 h = vec4(wallPermute(x0 + a.y), wallPermute(x1 + a.y), wallPermute(x0 + b.y), wallPermute(x1 + b.y)) * (1.0 / (WALL_PERM - 1.0));
  float k = h.x - h.y - h.z + h.w;
  return vec3(h.x + (h.y - h.x) * u.x + (h.z - h.x) * u.y + k * u.x * u.y, du * (vec2(h.y - h.x, h.z - h.x) + k * u.yx));
}

// smoothstep(0, 1, t) of a clamped t and its derivative in t.
vec2 wallSmooth(float t) {
  t = clamp(t, 0.0, 1.0);
  return vec2(t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t));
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

// The pixel-rate terms of brick k seen from a pixel centred at c (cells, the origin's
// frame); pixel: the pixel's size in cell heights.
WallFacet wallFacet(WallBrick k, vec2 c, WallShading s, float pixel) {
  WallFacet f;
  f.rect = k.rect;
  f.cell = k.cell;
  f.random = k.random;
  f.centre = c;
  vec2 asp = vec2(s.aspect, 1.0);
  vec2 q = (c - k.rect.xy) * asp;
  vec2 size = (k.rect.zw - k.rect.xy) * asp;
  // The two lanes of the brick's hash (random = (a * 4096 + b) / 2^24, exactly): the
  // seeds of its noise and the stream of its stamps.
  float la = floor(k.random * 4096.0);
  float lb = k.random * 16777216.0 - la * 4096.0;
#ifdef WALL_TONE_MAP
  // The map under the brick's centre: from its exact cell (wallMod keeps it exact at
  // any distance) plus the centre's offset from that cell.
  vec2 mid = 0.5 * (k.rect.xy + k.rect.zw) - floor(k.rect.xy);
  vec2 toneAt = vec2(wallMod(k.cell.x, wallToneMapCells), wallMod(k.cell.y, wallToneMapCells)) + mid;
  f.tone = textureLod(wallToneMap, toneAt / wallToneMapCells, 0.0).rgb * wallJitter(k.random, s);
#else
  f.tone = wallTone(k.random, s);
#endif
  f.width = vec3(0.5 * s.mortarWidth, 0.0, 0.0);
  f.glow = 1.0;
  f.relief = vec3(0.0);
  f.shade = 1.0;
  f.scratch = vec2(0.0, 1.0);
  f.invSize = 1.0 / size;
#if (WALL_FEATURES & WALL_FEATURE_MORTAR_NOISE) != 0
  // Irregular gaps (Fig. 9 c): the width varies along the edges by noise.
  vec3 n = wallNoise(q * 3.0, vec2(la, lb));
  f.width += 0.5 * s.mortarWidth * s.mortarNoise * vec3(2.0 * n.x - 1.0, 6.0 * n.yz);
  f.glow = 1.0 + s.mortarNoise * (n.x - 0.5);
#endif
#if (WALL_FEATURES & WALL_FEATURE_CHIPS) != 0
  // Chips: where a finer noise is high the stone's edge is bitten back.
  vec3 m = wallNoise(q * 7.0, vec2(lb, la));
  vec2 bite = wallSmooth((m.x - 0.6) * (1.0 / 0.3));
  f.width += s.chips * 0.12 * vec3(bite.x, bite.y * (7.0 / 0.3) * m.yz);
#endif
#if (WALL_FEATURES & WALL_FEATURE_STAMPS) != 0
  // Texture bombing [6]: WALL_STAMPS soft, elongated dabs per brick, each from one
  // word of the brick's hash stream (wallHashNext, the exact hash): its lanes (a, b)
  // place it; their low 6 bits give its direction (a point of the square around 0,
  // never 0: the offsets are odd halves; no trigonometry), and a * b its size and sign
  // (every step exact: integers below 2^24, power-of-two scalings).
  vec2 st = vec2(la, lb);
  vec3 dabs = vec3(0.0);
  for (int i = 0; i < WALL_STAMPS; i++) {
    st = wallHashNext(st);
    vec2 d = q - st * vec2(1.0 / WALL_P, 1.0 / WALL_Q) * size;
    vec2 u = fract(st * (1.0 / 64.0)) - (31.5 / 64.0);
    vec2 axis = u * inversesqrt(dot(u, u));
    float mixed = fract(st.x * st.y * (1.0 / 4096.0));
    vec2 inv = vec2(1.0, 2.0) * (s.invStampSize / (0.6 + 0.8 * fract(mixed * 2.0))); // 1 / the dab's radii
    vec2 e = vec2(dot(d, axis), dot(d, vec2(-axis.y, axis.x))) * inv;
    float sign = mixed < 0.5 ? 1.0 : -1.0;
#ifdef WALL_STAMP_MAP
    // The map over the dab's square (e in [-1, 1]^2), its slope by central differences
    // of one texel, carried to the brick's frame as the procedural dab's is.
    vec2 uvs = e * 0.5 + 0.5;
    vec2 texel = 1.0 / vec2(textureSize(wallStampMap, 0));
    float in_ = abs(e.x) < 1.0 && abs(e.y) < 1.0 ? 1.0 : 0.0;
    vec2 slope = vec2(textureLod(wallStampMap, uvs + vec2(texel.x, 0.0), 0.0).r - textureLod(wallStampMap, uvs - vec2(texel.x, 0.0), 0.0).r,
                      textureLod(wallStampMap, uvs + vec2(0.0, texel.y), 0.0).r - textureLod(wallStampMap, uvs - vec2(0.0, texel.y), 0.0).r) * (0.25 / texel);
    dabs += sign * in_ * vec3(textureLod(wallStampMap, uvs, 0.0).r, slope.x * inv.x * axis + slope.y * inv.y * vec2(-axis.y, axis.x));
#else
    float v = max(0.0, 1.0 - dot(e, e));
    dabs += sign * vec3(v * v, -4.0 * v * (e.x * inv.x * axis + e.y * inv.y * vec2(-axis.y, axis.x)));
#endif
  }
  f.relief += s.stamps * 0.12 * dabs;
  f.shade += s.stamps * 0.22 * dabs.x;
#endif
#if (WALL_FEATURES & WALL_FEATURE_GRAIN) != 0
  // Fine grain, faded out where it would be finer than the pixel (no aliasing).
  float fine = s.grain * (1.0 - smoothstep(0.015, 0.06, pixel));
  vec3 g = wallNoise(q * 16.0, vec2(la + lb, lb));
  f.relief += fine * 0.05 * vec3(g.x - 0.5, 16.0 * g.yz);
  f.shade *= 1.0 + fine * 0.3 * (g.x - 0.5);
#endif
#if (WALL_FEATURES & WALL_FEATURE_SCRATCHES) != 0
  // Scratches: thin strokes across the nearest side, one chance per ninth of a cell
  // along it, running in by a random reach (the highlights and scratches of Fig. 9 c).
  vec2 v2 = min(q, size - q);
  bool vertical = v2.x < v2.y;
  float t = (vertical ? q.y : q.x) * 9.0;
  float cellT = floor(t);
  float h = wallPermute(wallMod(cellT + (vertical ? la : lb), WALL_PERM)) * (1.0 / 288.0);
  float hit = h < 0.55 * s.scratches ? 1.0 : 0.0;
  float scratchAt = 0.25 + 0.5 * fract(h * 37.0);
  f.scratch = vec2(hit * (1.0 - smoothstep(0.06, 0.06 + 9.0 * pixel, abs(t - cellT - scratchAt))), 1.0 / (0.06 + 0.22 * fract(h * 53.0)));
#endif
  f.inv = vec3(1.0 / pixel, 1.0 / max(f.width.x, 1e-4), 0.0);
  return f;
}

// The surface at p (cells, the origin's frame) of a sample whose pixel met brick f.
WallSurface wallSurface(WallFacet f, vec2 p, WallShading s, float pixel) {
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
  // The pixel-rate terms, carried to the sample by their gradients.
  vec2 dp = (p - f.centre) * asp;
  vec3 width = f.width;
  float edge = dist - (width.x + dot(width.yz, dp));
  WallSurface o;
  // (Divisions by per-pixel constants are multiplications by their reciprocals.)
  o.stone = wallSmooth(edge * f.inv.x + 0.5).x;
  vec2 rim = wallSmooth(edge * s.invBevel);
  o.height = o.stone * (0.4 + 0.45 * rim.x + f.relief.x + dot(f.relief.yz, dp));
  vec2 slope = o.stone * (0.45 * rim.y * s.invBevel * (grad - width.yz) + f.relief.yz);
  o.normal = normalize(vec3(-0.1 * s.relief * slope, 1.0));
  vec3 albedo = f.tone * f.shade;
#if (WALL_FEATURES & WALL_FEATURE_GRADIENT) != 0
  // Gradations (Fig. 19): the tone falls off from the brick's centre to its sides.
  vec2 uv = d0 * f.invSize;
  albedo *= 1.0 - s.gradient * 0.6 * (1.0 - sqrt(clamp(16.0 * uv.x * (1.0 - uv.x) * uv.y * (1.0 - uv.y), 0.0, 1.0)));
#endif
  float near = 1.0 - wallSmooth(edge * s.invBevel * (1.0 / 1.5)).x;
#if (WALL_FEATURES & WALL_FEATURE_HIGHLIGHT) != 0
  albedo = mix(albedo, albedo * 1.45 + 0.06, s.highlight * near);
#endif
  float rough = s.roughness;
#if (WALL_FEATURES & WALL_FEATURE_SCRATCHES) != 0
  float scratch = f.scratch.x * (1.0 - wallSmooth(edge * f.scratch.y).x);
  albedo = mix(albedo, albedo * 1.6 + 0.1, 0.7 * scratch);
  rough *= 1.0 - 0.4 * scratch;
#endif
  o.albedo = clamp(mix(s.mortarColor, albedo, o.stone), 0.0, 1.0);
  o.roughness = mix(0.95, rough, o.stone);
  o.emission = vec3(0.0);
#if (WALL_FEATURES & WALL_FEATURE_MORTAR_GLOW) != 0
  // Magma: the gap glows, brightest at its middle.
  o.emission += (1.0 - o.stone) * s.mortarGlow * s.mortarColor * f.glow * (0.35 + 0.65 * clamp(-edge * f.inv.y, 0.0, 1.0));
#endif
#if (WALL_FEATURES & WALL_FEATURE_GLASS) != 0
  // Stained glass: the stones are lit from behind in their own colour.
  o.emission += o.stone * s.glass * o.albedo;
#endif
  return o;
}

// The surface of brick k at p, everything evaluated at p (one sample per pixel).
WallSurface wallSurfaceAt(WallBrick k, vec2 p, WallShading s, float pixel) {
  return wallSurface(wallFacet(k, p, s, pixel), p, s, pixel);
}

// The surface lit from the shading's light direction, seen from above: Lambert and a
// Blinn-Phong lobe (pow(x, n) as exp2(n (x - 1) / ln 2): the same peak, one
// transcendental), occluded in the gap, plus emission.
vec3 wallLit(WallSurface o, WallShading s) {
  float diffuse = max(dot(o.normal, s.light), 0.0);
  float gloss = 1.0 - o.roughness;
  float g2 = gloss * gloss;
  float shininess = 4.0 + 1020.0 * g2 * g2;
  float specular = g2 * exp2(shininess * 1.442695 * (max(dot(o.normal, s.halfway), 0.0) - 1.0));
  float occlusion = 0.55 + 0.45 * clamp(o.height * (1.0 / 0.6), 0.0, 1.0);
  return o.albedo * (0.3 + 0.85 * diffuse) * occlusion + 0.5 * specular + o.emission;
}
#endif
