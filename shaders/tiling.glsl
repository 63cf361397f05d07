// Edge colouring of the plane (paper §4.2, §4.3), as src/core/tiling.ts: each 2 x 2
// block owns its bottom pair (word 1) and left pair (word 2) of edges; word 3 feeds
// its solver choices; the inner edges come from the 2 x 2 solver.
#include <hash>
#include <colour>
#include <solver>
#include <dapping>

const float WALL_FREE = -1.0;

// The pair of edges fed by `word`; a dapped pair avoids, edge by edge, the colours of
// the pairs fed by words lo and hi.
vec2 wallDappedPair(float nc, float word, float lo, float hi) {
  if (lo == WALL_FREE) {
    float q = wallQuotient(word, nc);
    return vec2(word - q * nc, q - wallQuotient(q, nc) * nc);
  }
  float ql = wallQuotient(lo, nc), qh = wallQuotient(hi, nc);
  float lo0 = lo - ql * nc, lo1 = ql - wallQuotient(ql, nc) * nc;
  float hi0 = hi - qh * nc, hi1 = qh - wallQuotient(qh, nc) * nc;
  float m0 = wallAvoidChoices(nc, lo0, hi0), m1 = wallAvoidChoices(nc, lo1, hi1);
  float q = wallQuotient(word, m0);
  return vec2(wallAvoid(word - q * m0, lo0, hi0), wallAvoid(q - wallQuotient(q, m1) * m1, lo1, hi1));
}

// Solves block b: its 12 edge colours.
WallBlock wallSolveBlock(vec2 b, WallParams w) {
  float nc = w.colors;
  vec2 key = wallHashKey(w.seed, 0.0);
  vec2 s1 = wallHash(b, key);
  vec2 s2 = wallHashNext(s1);
  float w1 = wallWord(s1), w2 = wallWord(s2), w3 = wallWord(wallHashNext(s2));
  float top = wallWord(wallHash(b + vec2(0.0, 1.0), key));
  float right = wallWord(wallHashNext(wallHash(b + vec2(1.0, 0.0), key)));

  float bottomLo = WALL_FREE, bottomHi = WALL_FREE, topLo = WALL_FREE, topHi = WALL_FREE;
  float leftLo = WALL_FREE, leftHi = WALL_FREE, rightLo = WALL_FREE, rightHi = WALL_FREE;
  float kind = wallDappingKind(w);
  if (kind == 2.0) {
    if (wallIsCheckerboard(w, b)) {
      bottomLo = bottomHi = top;
      leftLo = leftHi = right;
    }
    if (wallIsCheckerboard(w, b + vec2(0.0, 1.0))) topLo = topHi = wallWord(wallHash(b + vec2(0.0, 2.0), key));
    if (wallIsCheckerboard(w, b + vec2(1.0, 0.0))) rightLo = rightHi = wallWord(wallHashNext(wallHash(b + vec2(2.0, 0.0), key)));
  } else if (kind == 1.0) {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above).
    // One hash per axis, its offset chosen by parity: no branch around a hash.
    bool oddY = b.y - 2.0 * floor(b.y * 0.5) == 1.0;
    float farY = wallWord(wallHash(b + vec2(0.0, oddY ? -1.0 : 2.0), key));
    if (oddY) {
      bottomLo = farY;
      bottomHi = top;
    } else {
      topLo = w1;
      topHi = farY;
    }
    bool oddX = b.x - 2.0 * floor(b.x * 0.5) == 1.0;
    float farX = wallWord(wallHashNext(wallHash(b + vec2(oddX ? -1.0 : 2.0, 0.0), key)));
    if (oddX) {
      leftLo = farX;
      leftHi = right;
    } else {
      rightLo = w2;
      rightHi = farX;
    }
  }
  WallBlock k;
  k.hB = wallDappedPair(nc, w1, bottomLo, bottomHi);
  k.hT = wallDappedPair(nc, top, topLo, topHi);
  k.vL = wallDappedPair(nc, w2, leftLo, leftHi);
  k.vR = wallDappedPair(nc, right, rightLo, rightHi);
  k.hM = vec2(0.0);
  k.vM = vec2(0.0);
  int pattern = wallFixedType(w) && wallIsCheckerboard(w, b) ? WALL_CHECKERBOARD_VERTICAL : wallChoosePattern(wallCaseOf(k), w3);
  wallSolveInner(nc, k, pattern, w3);
  return k;
}

// Component x (first) or y of v: cell columns and rows are 0 or 1.
float wallPick(vec2 v, bool second) {
  return second ? v.y : v.x;
}

// (bottom, top, left, right) colours of cell (col, row) of a solved block.
vec4 wallCellEdges(WallBlock k, bool col, bool row) {
  return vec4(wallPick(row ? k.hM : k.hB, col), wallPick(row ? k.hT : k.hM, col),
              wallPick(col ? k.vM : k.vL, row), wallPick(col ? k.vR : k.vM, row));
}

// (bottom, top, left, right) colours of integer cell `cell`, |cell| <= 2^23.
vec4 wallTile(vec2 cell, WallParams w) {
  vec2 b = floor(cell * 0.5);
  vec2 l = cell - 2.0 * b;
  return wallCellEdges(wallSolveBlock(b, w), l.x == 1.0, l.y == 1.0);
}
