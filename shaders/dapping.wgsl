// Procedural dapping (paper §4.3) read at block level, as src/core/dapping.ts and
// shaders/dapping.glsl: block b is a checkerboard block when (b.x - b.y) mod P == 0
// ('diagonal'), or always ('pairs').
#include <params>

fn wallIsCheckerboard(t: WallTiling, b: vec2f) -> bool {
  let kind = wallKind(t);
  if (kind == WALL_KIND_NONE) { return false; }
  if (kind == WALL_KIND_PAIRS) { return true; }
  return wallMod(b.x - b.y, t.period) == 0.0;
}
