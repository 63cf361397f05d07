// Edge colouring of the plane (paper §4.2, §4.3), as src/core/tiling.ts: each 2 x 2
// block owns its bottom pair (word 1) and left pair (word 2) of edges; word 3 feeds
// its solver choices; the inner edges come from the 2 x 2 solver.
#include <hash>
#include <colour>
#include <params>
#include <solver>
#include <dapping>

const float WALL_FREE = -1.0;

// The pair of edges fed by `word`; a dapped pair avoids, edge by edge, the colours of
// the pairs fed by words lo and hi.
// Two base-nc digits of a word: (word mod nc, floor(word / nc) mod nc).
vec2 wallDigits(WallTiling t, float word) {
  float nc = t.colors, inv = t.inv.x;
  float q = wallQuotientInv(word, nc, inv);
  return vec2(word - q * nc, q - wallQuotientInv(q, nc, inv) * nc);
}

vec2 wallDappedPair(WallTiling t, float word, float lo, float hi) {
#if !defined(WALL_DAPPING_KIND) || WALL_DAPPING_KIND != 1
  if (lo == WALL_FREE) return wallDigits(t, word); // never with n = 1, 2: both run on some GPUs
#endif
  vec2 l = wallDigits(t, lo), h = wallDigits(t, hi);
  vec2 m0 = wallAvoidModulus(t, l.x, h.x), m1 = wallAvoidModulus(t, l.y, h.y);
  float q = wallQuotientInv(word, m0.x, m0.y);
  return vec2(wallAvoid(word - q * m0.x, l.x, h.x), wallAvoid(q - wallQuotientInv(q, m1.x, m1.y) * m1.x, l.y, h.y));
}

// Solves block b: its 12 edge colours.
WallBlock wallSolveBlock(vec2 b, WallTiling t) {
  vec2 key = t.key;
  vec4 lanes = wallLanes(b);
  vec2 s1 = wallHashLanes(lanes, key);
  vec2 s2 = wallHashNext(s1);
  float w1 = wallWord(s1), w2 = wallWord(s2), w3 = wallWord(wallHashNext(s2));
  float top = wallWord(wallHashUp(lanes, 1.0, key));
  float right = wallWord(wallHashNext(wallHashRight(lanes, 1.0, key)));

  // Under dapping at most one pair per axis avoids far words (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left)
  // or the far one (top, right). So each axis computes one dapped and one free pair,
  // whichever they are: less code for GPUs that run both sides of a branch.
  bool ownY = true, ownX = true;
  float yLo = WALL_FREE, yHi = WALL_FREE, xLo = WALL_FREE, xHi = WALL_FREE;
  float kind = wallKind(t);
  if (kind == 2.0) {
    // A checkerboard block's pairs avoid the opposite pairs, owned by free blocks.
    if (wallIsCheckerboard(t, b)) {
      yLo = yHi = top;
      xLo = xHi = right;
    } else {
      if (wallIsCheckerboard(t, b + vec2(0.0, 1.0))) {
        ownY = false;
        yLo = yHi = wallWord(wallHashUp(lanes, 2.0, key));
      }
      if (wallIsCheckerboard(t, b + vec2(1.0, 0.0))) {
        ownX = false;
        xLo = xHi = wallWord(wallHashNext(wallHashRight(lanes, 2.0, key)));
      }
    }
  } else if (kind == 1.0) {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above).
    // One hash per axis, its offset chosen by parity.
    ownY = b.y - 2.0 * floor(b.y * 0.5) == 1.0;
    float farY = wallWord(wallHashUp(lanes, ownY ? -1.0 : 2.0, key));
    yLo = ownY ? farY : w1;
    yHi = ownY ? top : farY;
    ownX = b.x - 2.0 * floor(b.x * 0.5) == 1.0;
    float farX = wallWord(wallHashNext(wallHashRight(lanes, ownX ? -1.0 : 2.0, key)));
    xLo = ownX ? farX : w2;
    xHi = ownX ? right : farX;
  }
  vec2 dappedY = wallDappedPair(t, ownY ? w1 : top, yLo, yHi), freeY = wallDigits(t, ownY ? top : w1);
  vec2 dappedX = wallDappedPair(t, ownX ? w2 : right, xLo, xHi), freeX = wallDigits(t, ownX ? right : w2);
  WallBlock k;
  k.hB = ownY ? dappedY : freeY;
  k.hT = ownY ? freeY : dappedY;
  k.vL = ownX ? dappedX : freeX;
  k.vR = ownX ? freeX : dappedX;
  k.hM = vec2(0.0);
  k.vM = vec2(0.0);
#if defined(WALL_DAPPING_KIND) && WALL_DAPPING_KIND == 1
  // n = 1, 2: every block is a checkerboard (case 0000, alternatives 6 and 9), whose
  // inner edges only copy outer ones: wallChoosePattern and wallSolveInner would give
  // the same, with code that never runs here.
  bool bl = t.fixedType || w3 - 2.0 * floor(w3 * 0.5) == 1.0;
  k.hM = bl ? vec2(k.hB.x, k.hT.y) : vec2(k.hT.x, k.hB.y);
  k.vM = bl ? vec2(k.vR.x, k.vL.y) : vec2(k.vL.x, k.vR.y);
#else
  int pattern = t.fixedType && wallIsCheckerboard(t, b) ? WALL_CHECKERBOARD_VERTICAL : wallChoosePattern(wallCaseOf(k), w3);
  wallSolveInner(t, k, pattern, w3);
#endif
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
  return wallCellEdges(wallSolveBlock(b, wallTiling(w)), l.x == 1.0, l.y == 1.0);
}
