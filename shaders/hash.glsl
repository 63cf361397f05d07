// Exact float hash: the steps of src/core/hash.ts, in the same order.
// Every value is an integer below 2^24, exact in float32 whatever the compiler fuses
// or reorders (docs/PRECISION.md); every reduction is an estimate of the
// quotient followed by one correction, exact for |t| + m < 2^24 even when a GPU's
// division is a few ULP off. No int or uint operation is used.
#ifndef WALL_HASH_GLSL
#define WALL_HASH_GLSL
#include <constants>

// floor(t / m) for integer-valued t in [0, 2^24), m in [1, 4096], given inv ~ 1/m
// (any rounding of it: the correction absorbs an estimate one off).
float wallQuotientInv(float t, float m, float inv) {
  float q = floor(t * inv);
  float r = t - m * q;
  q -= r < 0.0 ? 1.0 : 0.0;
  q += r >= m ? 1.0 : 0.0;
  return q;
}

// floor(t / m) as above; for a constant m the compiler folds 1/m.
float wallQuotient(float t, float m) {
  return wallQuotientInv(t, m, 1.0 / m);
}

// t mod m in [0, m) for integer-valued |t| + m < 2^24.
float wallMod(float t, float m) {
  float r = t - m * floor(t * (1.0 / m));
  r += r < 0.0 ? m : 0.0;
  r -= r >= m ? m : 0.0;
  return r;
}

// Key lanes for a seed in [0, 2^20] and a domain (0 tiling, 1 brick values).
vec2 wallHashKey(float seed, float domain) {
  float k = seed + domain * 1048577.0;
  return vec2(wallMod(k, WALL_P), wallMod(k, WALL_Q));
}

// Input lanes of integer point p: (x mod P, x mod Q, y mod P, y mod Q).
vec4 wallLanes(vec2 p) {
  return vec4(wallMod(p.x, WALL_P), wallMod(p.x, WALL_Q), wallMod(p.y, WALL_P), wallMod(p.y, WALL_Q));
}

// Lane l of a coordinate moved by a small integer d (|d| < m): the lane of the neighbour.
float wallShift(float l, float d, float m) {
  float r = l + d;
  r += r < 0.0 ? m : 0.0;
  r -= r >= m ? m : 0.0;
  return r;
}

// Lanes (a mod P, b mod Q) of the hash from input lanes: word 1 of a block.
vec2 wallHashLanes(vec4 l, vec2 key) {
  float a = l.x;
  float b = l.w;
  b = wallMod(b + a * (a + 1.0) + key.y, WALL_Q);
  a = wallMod(a + b * (b + 3.0) + l.z, WALL_P);
  b = wallMod(b + a * (a + 5.0) + l.y, WALL_Q);
  a = wallMod(a + b * (b + 7.0) + key.x, WALL_P);
  return vec2(a, b);
}

// Lanes of the hash of integer point p, |p| < 2^23 (hash in hash.ts).
vec2 wallHash(vec2 p, vec2 key) {
  return wallHashLanes(wallLanes(p), key);
}

// The hash of p + (0, dy) and of p + (dx, 0) from the input lanes of p: a solve
// reduces its block once and shifts two lanes for each neighbour it hashes.
vec2 wallHashUp(vec4 l, float dy, vec2 key) {
  return wallHashLanes(vec4(l.xy, wallShift(l.z, dy, WALL_P), wallShift(l.w, dy, WALL_Q)), key);
}
vec2 wallHashRight(vec4 l, float dx, vec2 key) {
  return wallHashLanes(vec4(wallShift(l.x, dx, WALL_P), wallShift(l.y, dx, WALL_Q), l.zw), key);
}

// The next word of the same stream: one more Feistel round.
vec2 wallHashNext(vec2 s) {
  float b = wallMod(s.y + s.x * (s.x + 2.0), WALL_Q);
  float a = wallMod(s.x + b * (b + 9.0), WALL_P);
  return vec2(a, b);
}

// Packed word a*Q + b in [0, P*Q), as hash.ts returns it (exact: below 2^24).
float wallWord(vec2 s) {
  return s.x * WALL_Q + s.y;
}

// A value in [0, 1) from lanes, exact: (a*4096 + b) / 2^24, as unitFloat in hash.ts.
float wallUnitFloat(vec2 s) {
  return (s.x * 4096.0 + s.y) * (1.0 / 16777216.0);
}
#endif
