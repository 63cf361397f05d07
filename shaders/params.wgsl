// Parameters, as shaders/params.glsl: WallParams is what a user passes; WallTiling is
// derived from it once per query (as TilingParams in src/core/tiling.ts).
#include <hash>
#include <constants>

// seed: integer in [0, 2^20]; colors: integer in [3, 64]; maxLine: integer >= 1, or WALL_NO_LIMIT (0.0).
struct WallParams { seed: f32, colors: f32, maxLine: f32 }

struct WallTiling {
  seed: f32,
  colors: f32,
  inv: vec3f,        // 1/colors, 1/(colors - 1), 1/(colors - 2)
  kind: f32,         // WALL_KIND_NONE (§4.2), WALL_KIND_PAIRS (n = 1, 2), WALL_KIND_DIAGONAL (n >= 3)
  period: f32,       // blocks between checkerboard diagonals
  fixedType: bool,   // odd n: every checkerboard has a vertical bottom-left tile
  key: vec2f,        // hash key of the tiling
}

fn wallTiling(w: WallParams) -> WallTiling {
  var t: WallTiling;
  t.seed = w.seed;
  t.colors = w.colors;
  t.inv = vec3f(1.0) / (vec3f(w.colors) - vec3f(0.0, 1.0, 2.0));
  t.kind = select(select(WALL_KIND_DIAGONAL, WALL_KIND_PAIRS, w.maxLine <= WALL_PAIRS_MAX_LINE), WALL_KIND_NONE, w.maxLine == WALL_NO_LIMIT);
  t.period = floor((w.maxLine + 1.0) * 0.5);
  t.fixedType = w.maxLine != WALL_NO_LIMIT && w.maxLine - 2.0 * floor(w.maxLine * 0.5) == 1.0;
  t.key = wallHashKey(w.seed, 0.0);
  return t;
}

// The dapping kind. A pipeline whose maxLine is fixed may set the override
// WALL_DAPPING_KIND to that kind (as GLSL's #define): the other paths then fold away.
override WALL_DAPPING_KIND: f32 = -1.0;
fn wallKind(t: WallTiling) -> f32 {
  return select(t.kind, WALL_DAPPING_KIND, WALL_DAPPING_KIND >= 0.0);
}

// colors - |{c1, c2}| (how many colours wallAvoid can return) and its reciprocal.
fn wallAvoidModulus(t: WallTiling, c1: f32, c2: f32) -> vec2f {
  return select(vec2f(t.colors - 2.0, t.inv.z), vec2f(t.colors - 1.0, t.inv.y), c1 == c2);
}
