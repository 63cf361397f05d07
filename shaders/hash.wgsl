// Exact float hash: the steps of src/core/hash.ts and shaders/hash.glsl, in the same
// order, with the same names. Every value is an integer below 2^24, exact in f32 under
// any rounding mode, any reassociation or contraction WGSL allows, and with subnormals
// flushed (none occurs); every reduction is an estimate of the quotient followed by one
// correction, exact for |t| + m < 2^24 when the division is a few ULP off
// (docs/PRECISION.md, "WGSL"). No integer operation is used.
#include <constants>

// floor(t / m) for integer-valued t in [0, 2^24), m in [1, 4096], given inv ~ 1/m
// (any rounding of it: the correction absorbs an estimate one off).
fn wallQuotientInv(t: f32, m: f32, inv: f32) -> f32 {
  var q = floor(t * inv);
  let r = t - m * q;
  q -= select(0.0, 1.0, r < 0.0);
  q += select(0.0, 1.0, r >= m);
  return q;
}

// floor(t / m) as above; for a constant m the compiler folds 1/m.
fn wallQuotient(t: f32, m: f32) -> f32 {
  return wallQuotientInv(t, m, 1.0 / m);
}

// t mod m in [0, m) for integer-valued |t| + m < 2^24.
fn wallMod(t: f32, m: f32) -> f32 {
  var r = t - m * floor(t * (1.0 / m));
  r += select(0.0, m, r < 0.0);
  r -= select(0.0, m, r >= m);
  return r;
}

// Key lanes for a seed in [0, 2^20] and a domain (0 tiling, 1 brick values).
fn wallHashKey(seed: f32, domain: f32) -> vec2f {
  let k = seed + domain * 1048577.0;
  return vec2f(wallMod(k, WALL_P), wallMod(k, WALL_Q));
}

// Input lanes of integer point p: (x mod P, x mod Q, y mod P, y mod Q).
fn wallLanes(p: vec2f) -> vec4f {
  return vec4f(wallMod(p.x, WALL_P), wallMod(p.x, WALL_Q), wallMod(p.y, WALL_P), wallMod(p.y, WALL_Q));
}

// Lane l of a coordinate moved by a small integer d (|d| < m): the lane of the neighbour.
fn wallShift(l: f32, d: f32, m: f32) -> f32 {
  var r = l + d;
  r += select(0.0, m, r < 0.0);
  r -= select(0.0, m, r >= m);
  return r;
}

// Lanes (a mod P, b mod Q) of the hash from input lanes: word 1 of a block.
fn wallHashLanes(l: vec4f, key: vec2f) -> vec2f {
  var a = l.x;
  var b = l.w;
  b = wallMod(b + a * (a + 1.0) + key.y, WALL_Q);
  a = wallMod(a + b * (b + 3.0) + l.z, WALL_P);
  b = wallMod(b + a * (a + 5.0) + l.y, WALL_Q);
  a = wallMod(a + b * (b + 7.0) + key.x, WALL_P);
  return vec2f(a, b);
}

// Lanes of the hash of integer point p, |p| < 2^23 (hash in hash.ts).
fn wallHash(p: vec2f, key: vec2f) -> vec2f {
  return wallHashLanes(wallLanes(p), key);
}

// The hash of p + (0, dy) and of p + (dx, 0) from the input lanes of p: a solve
// reduces its block once and shifts two lanes for each neighbour it hashes.
fn wallHashUp(l: vec4f, dy: f32, key: vec2f) -> vec2f {
  return wallHashLanes(vec4f(l.xy, wallShift(l.z, dy, WALL_P), wallShift(l.w, dy, WALL_Q)), key);
}
fn wallHashRight(l: vec4f, dx: f32, key: vec2f) -> vec2f {
  return wallHashLanes(vec4f(wallShift(l.x, dx, WALL_P), wallShift(l.y, dx, WALL_Q), l.zw), key);
}

// The next word of the same stream: one more Feistel round.
fn wallHashNext(s: vec2f) -> vec2f {
  let b = wallMod(s.y + s.x * (s.x + 2.0), WALL_Q);
  let a = wallMod(s.x + b * (b + 9.0), WALL_P);
  return vec2f(a, b);
}

// Packed word a*Q + b in [0, P*Q), as hash.ts returns it (exact: below 2^24).
fn wallWord(s: vec2f) -> f32 {
  return s.x * WALL_Q + s.y;
}

// A value in [0, 1) from lanes, exact: (a*4096 + b) / 2^24, as unitFloat in hash.ts.
fn wallUnitFloat(s: vec2f) -> f32 {
  return (s.x * 4096.0 + s.y) * (1.0 / 16777216.0);
}
