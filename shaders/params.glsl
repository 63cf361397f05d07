// Parameters: WallParams is what a user passes; WallTiling is derived from it once per
// query (as TilingParams in src/core/tiling.ts), so that no solve recomputes a key or a
// reciprocal: shader compilers that do little common-subexpression elimination
// (SwiftShader's Subzero among them) would otherwise pay for each.
#ifndef WALL_PARAMS_GLSL
#define WALL_PARAMS_GLSL
#include <hash>
#include <constants>

// seed: integer in [0, 2^20]; colors: integer in [3, 64]; maxLine: integer >= 1, or WALL_NO_LIMIT (0.0).
struct WallParams { float seed; float colors; float maxLine; };

struct WallTiling {
  float seed;
  float colors;
  vec3 inv;        // 1/colors, 1/(colors - 1), 1/(colors - 2)
  float kind;      // WALL_KIND_NONE (§4.2), WALL_KIND_PAIRS (n = 1, 2), WALL_KIND_DIAGONAL (n >= 3)
  float period;    // blocks between checkerboard diagonals
  bool fixedType;  // odd n: every checkerboard has a vertical bottom-left tile
  vec2 key;        // hash key of the tiling
};

WallTiling wallTiling(WallParams w) {
  WallTiling t;
  t.seed = w.seed;
  t.colors = w.colors;
  t.inv = vec3(1.0) / (vec3(w.colors) - vec3(0.0, 1.0, 2.0));
  t.kind = float(w.maxLine == WALL_NO_LIMIT ? WALL_KIND_NONE : w.maxLine <= WALL_PAIRS_MAX_LINE ? WALL_KIND_PAIRS : WALL_KIND_DIAGONAL);
  t.period = floor((w.maxLine + 1.0) * 0.5);
  t.fixedType = w.maxLine != WALL_NO_LIMIT && w.maxLine - 2.0 * floor(w.maxLine * 0.5) == 1.0;
  t.key = wallHashKey(w.seed, 0.0);
  return t;
}

// The dapping kind. A shader whose maxLine is fixed may #define WALL_DAPPING_KIND to
// that kind: the other paths then compile away (GPUs that run both sides of a
// branch, SwiftShader among them, gain most).
float wallKind(WallTiling t) {
#ifdef WALL_DAPPING_KIND
  return float(WALL_DAPPING_KIND);
#else
  return t.kind;
#endif
}

// colors - |{c1, c2}| (how many colours wallAvoid can return) and its reciprocal.
vec2 wallAvoidModulus(WallTiling t, float c1, float c2) {
  return c1 == c2 ? vec2(t.colors - 1.0, t.inv.y) : vec2(t.colors - 2.0, t.inv.z);
}
#endif
