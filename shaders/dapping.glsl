// Procedural dapping (paper §4.3) read at block level, as src/core/dapping.ts.
#include <hash>

// seed: integer in [0, 2^20]; colors: integer in [3, 64]; maxLine: integer >= 1, or 0.0 for no limit.
struct WallParams { float seed; float colors; float maxLine; };

// 0: no dapping (§4.2), 1: 'pairs' (n = 1, 2), 2: 'diagonal' (n >= 3). A shader whose
// maxLine is fixed may #define WALL_DAPPING_KIND to that kind: the other paths then
// compile away (GPUs that run both sides of a branch, SwiftShader among them, gain most).
float wallDappingKind(WallParams w) {
#ifdef WALL_DAPPING_KIND
  return float(WALL_DAPPING_KIND);
#else
  return w.maxLine == 0.0 ? 0.0 : w.maxLine <= 2.0 ? 1.0 : 2.0;
#endif
}

// Blocks between checkerboard diagonals: n/2 for even n, (n + 1)/2 for odd n.
float wallDappingPeriod(WallParams w) {
  return floor((w.maxLine + 1.0) * 0.5);
}

// Odd n: every checkerboard is the one with a vertical bottom-left tile.
bool wallFixedType(WallParams w) {
  return w.maxLine > 0.0 && w.maxLine - 2.0 * floor(w.maxLine * 0.5) == 1.0;
}

bool wallIsCheckerboard(WallParams w, vec2 b) {
  float kind = wallDappingKind(w);
  if (kind == 0.0) return false;
  if (kind == 1.0) return true;
  return wallMod(b.x - b.y, wallDappingPeriod(w)) == 0.0;
}
