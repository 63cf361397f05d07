// The 2 x 2 base-case solver of Appendix B, as src/core/solver.ts. A pattern has bit k
// set when cell k is vertical (0 BL, 1 BR, 2 TL, 3 TR); the case holds the paper's four
// equality bits. Its tables (WALL_ALT_COUNTS, WALL_ALT_LOW, WALL_ALT_HIGH, WALL_CHECKERBOARD_VERTICAL) are generated
// into <constants> from ALTERNATIVES of solver.ts (src/library/constants.ts).
#ifndef WALL_SOLVER_GLSL
#define WALL_SOLVER_GLSL
#include <hash>
#include <colour>
#include <params>

// A solved block, without arrays (dynamic indexing is slow on many GPUs and on
// SwiftShader): H edges by row (bottom, middle, top), .x for the left column, .y the
// right; V edges by column (left, middle, right), .x for the bottom row, .y the top.
// tiling.ts keeps the same edges in slots H(c, r) at 2r + c, V(c, r) at 6 + 2c + r.
struct WallBlock { vec2 hB; vec2 hM; vec2 hT; vec2 vL; vec2 vM; vec2 vR; };

int wallCaseOf(WallBlock k) {
  return (k.hT.x == k.hB.x ? 8 : 0) + (k.hB.y == k.hT.y ? 4 : 0) + (k.vL.y == k.vR.y ? 2 : 0) + (k.vL.x == k.vR.x ? 1 : 0);
}

// The alternative of case k picked by solver word w3 (w3 mod 6, then mod the count),
// read from the packed table of <constants>: no array indexed at run time (one costs
// WGSL a copy into memory on every call; docs/WGSL.md, "What the WGSL costs").
int wallChoosePattern(int k, float w3) {
  int r6 = int(w3 - 6.0 * wallQuotient(w3, 6.0));
  int count = int((WALL_ALT_COUNTS >> uint(2 * k)) & 3u);
  uvec4 words = k < 8 ? WALL_ALT_LOW : WALL_ALT_HIGH;
  uint word = words[(k >> 1) & 3];
  return int((word >> uint(12 * (k & 1) + 4 * (r6 % count))) & 15u);
}

float wallBetween(WallTiling t, float r, float c1, float c2) {
  vec2 m = wallAvoidModulus(t, c1, c2);
  return wallAvoid(r - wallQuotientInv(r, m.x, m.y) * m.x, c1, c2);
}

// The four inner edges: a vertical tile copies the H edge across it, a horizontal one
// the V edge, an edge between two tiles that copy nothing avoids both outer edges.
void wallSolveInner(WallTiling t, inout WallBlock k, int pattern, float w3) {
  float rA = wallQuotient(w3, 6.0);
  float rB = floor(rA * (1.0 / 64.0));
  bool bl = (pattern & 1) != 0, br = (pattern & 2) != 0;
  bool tl = (pattern & 4) != 0, tr = (pattern & 8) != 0;
  k.hM.x = bl ? k.hB.x : tl ? k.hT.x : wallBetween(t, rA, k.hB.x, k.hT.x);
  k.hM.y = br ? k.hB.y : tr ? k.hT.y : wallBetween(t, rB, k.hB.y, k.hT.y);
  k.vM.x = !bl ? k.vL.x : !br ? k.vR.x : wallBetween(t, rA, k.vL.x, k.vR.x);
  k.vM.y = !tl ? k.vL.y : !tr ? k.vR.y : wallBetween(t, rB, k.vL.y, k.vR.y);
}
#endif
