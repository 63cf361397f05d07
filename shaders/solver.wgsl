// The 2 x 2 base-case solver of Appendix B, as src/core/solver.ts and
// shaders/solver.glsl. A pattern has bit k set when cell k is vertical (0 BL, 1 BR,
// 2 TL, 3 TR); the case holds the paper's four equality bits. Its tables
// (WALL_ALT_COUNTS, WALL_ALT_LOW, WALL_ALT_HIGH, WALL_CHECKERBOARD_VERTICAL) are generated into <constants>
// from ALTERNATIVES of solver.ts (src/library/constants.ts).
#include <hash>
#include <colour>
#include <params>

// A solved block, without arrays: H edges by row (bottom, middle, top), .x for the left
// column, .y the right; V edges by column (left, middle, right), .x for the bottom row,
// .y the top. tiling.ts keeps the same edges in slots H(c, r) at 2r + c, V(c, r) at 6 + 2c + r.
struct WallBlock { hB: vec2f, hM: vec2f, hT: vec2f, vL: vec2f, vM: vec2f, vR: vec2f }

fn wallCaseOf(k: WallBlock) -> i32 {
  return select(0, 8, k.hT.x == k.hB.x) + select(0, 4, k.hB.y == k.hT.y) + select(0, 2, k.vL.y == k.vR.y) + select(0, 1, k.vL.x == k.vR.x);
}

// The alternative of case k picked by solver word w3 (w3 mod 6, then mod the count),
// read from the packed table of <constants>: a constant array indexed at run time costs
// a copy into memory on every call here (docs/WGSL.md, "What the WGSL costs").
fn wallChoosePattern(k: i32, w3: f32) -> i32 {
  let r6 = i32(w3 - 6.0 * wallQuotient(w3, 6.0));
  let count = i32((WALL_ALT_COUNTS >> u32(2 * k)) & 3u);
  let words = select(WALL_ALT_LOW, WALL_ALT_HIGH, k >= 8);
  let word = words[(k >> 1) & 3];
  return i32((word >> u32(12 * (k & 1) + 4 * (r6 % count))) & 15u);
}

fn wallBetween(t: WallTiling, r: f32, c1: f32, c2: f32) -> f32 {
  let m = wallAvoidModulus(t, c1, c2);
  return wallAvoid(r - wallQuotientInv(r, m.x, m.y) * m.x, c1, c2);
}

// The four inner edges: a vertical tile copies the H edge across it, a horizontal one
// the V edge, an edge between two tiles that copy nothing avoids both outer edges.
// (GLSL's inout block is the block returned.)
fn wallSolveInner(t: WallTiling, k: WallBlock, pattern: i32, w3: f32) -> WallBlock {
  var solved = k;
  let rA = wallQuotient(w3, 6.0);
  let rB = floor(rA * (1.0 / 64.0));
  let bl = (pattern & 1) != 0;
  let br = (pattern & 2) != 0;
  let tl = (pattern & 4) != 0;
  let tr = (pattern & 8) != 0;
  solved.hM.x = select(select(wallBetween(t, rA, k.hB.x, k.hT.x), k.hT.x, tl), k.hB.x, bl);
  solved.hM.y = select(select(wallBetween(t, rB, k.hB.y, k.hT.y), k.hT.y, tr), k.hB.y, br);
  solved.vM.x = select(select(wallBetween(t, rA, k.vL.x, k.vR.x), k.vR.x, !br), k.vL.x, !bl);
  solved.vM.y = select(select(wallBetween(t, rB, k.vL.y, k.vR.y), k.vR.y, !tr), k.vL.y, !tl);
  return solved;
}
