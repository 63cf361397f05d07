// Procedural dapping (paper §4.3) read at block level, as src/core/dapping.ts: block b
// is a checkerboard block when (b.x - b.y) mod P == 0 ('diagonal'), or always ('pairs').
#ifndef WALL_DAPPING_GLSL
#define WALL_DAPPING_GLSL
#include <params>

bool wallIsCheckerboard(WallTiling t, vec2 b) {
  float kind = wallKind(t);
  if (kind == float(WALL_KIND_NONE)) return false;
  if (kind == float(WALL_KIND_PAIRS)) return true;
  return wallMod(b.x - b.y, t.period) == 0.0;
}
#endif
