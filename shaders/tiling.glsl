// Edge colouring of the plane (paper §4.2, §4.3), as src/core/tiling.ts: each 2 x 2
// block owns its bottom pair (word 1) and left pair (word 2) of edges; word 3 feeds
// its solver choices; the inner edges come from the 2 x 2 solver.
#ifndef WALL_TILING_GLSL
#define WALL_TILING_GLSL
#include <hash>
#include <colour>
#include <params>
#include <solver>
#include <dapping>

// Two base-nc digits of a word: (word mod nc, floor(word / nc) mod nc).
vec2 wallDigits(WallTiling t, float word) {
  float nc = t.colors, inv = t.inv.x;
  float q = wallQuotientInv(word, nc, inv);
  return vec2(word - q * nc, q - wallQuotientInv(q, nc, inv) * nc);
}

// The pair fed by `word`, each edge avoiding its colours in the pairs lo and hi
// (h_d1 / v_d1 when they are equal, h_d2 / v_d2 otherwise).
vec2 wallDappedPair(WallTiling t, float word, vec2 lo, vec2 hi) {
  vec2 m0 = wallAvoidModulus(t, lo.x, hi.x), m1 = wallAvoidModulus(t, lo.y, hi.y);
  float q = wallQuotientInv(word, m0.x, m0.y);
  return vec2(wallAvoid(word - q * m0.x, lo.x, hi.x), wallAvoid(q - wallQuotientInv(q, m1.x, m1.y) * m1.x, lo.y, hi.y));
}

// The two outer pairs of one axis of a block, (lo pair, hi pair): fed by words wLo
// (bottom or left) and wHi (top or right). Under dapping the pair on the own side (lo
// when own) avoids, edge by edge, the colours of the far word and, when pairs (n = 1,
// 2), those of the other pair, which stays free. As solveAxis in src/core/tiling.ts.
vec4 wallSolveAxis(WallTiling t, float wLo, float wHi, bool own, bool dapped, float far, bool pairs) {
  vec2 free = wallDigits(t, own ? wHi : wLo);
  float word = own ? wLo : wHi;
  vec2 g = wallDigits(t, far);
  vec2 c = wallDappedPair(t, word, g, pairs ? free : g);
#if !defined(WALL_DAPPING_KIND) || WALL_DAPPING_KIND != WALL_KIND_PAIRS
  if (!dapped) c = wallDigits(t, word);
#endif
  return own ? vec4(c, free) : vec4(free, c);
}

// Texel `at` of a tileable wall's edge map (src/tileable/wall.ts): 3 RGBA8 texels per
// block, read from the texture wallEdgeMap, or from the constant array that
// WALL_EDGE_DATA names (one uint a texel, its bytes r, g, b, a from the lowest: three's
// node materials, which bind no texture of ours). The declarations (wallEdgeMap,
// wallEdgeBlocks) come before the library (view.glsl).
uvec4 wallEdgeTexel(ivec2 at) {
#if defined(WALL_EDGE_DATA)
  uint w = WALL_EDGE_DATA[at.y * int(3.0 * wallEdgeBlocks.x) + at.x];
  return (uvec4(w) >> uvec4(0u, 8u, 16u, 24u)) & 255u;
#elif defined(WALL_EDGE_MAP)
  return texelFetch(wallEdgeMap, at, 0);
#else
  return uvec4(0u);
#endif
}

#ifdef WALL_EDGE_MAP
// A tileable wall's block b: its 12 colours read from the edge map in the slot order of
// src/core/slots.ts (hB, hM | hT, vL | vM, vR), the map repeating every wallEdgeBlocks
// blocks.
WallBlock wallEdgeBlock(vec2 b, WallTiling t) {
  ivec2 at = ivec2(3.0 * wallMod(b.x, wallEdgeBlocks.x), wallMod(b.y, wallEdgeBlocks.y));
  vec4 s0 = vec4(wallEdgeTexel(at)), s1 = vec4(wallEdgeTexel(at + ivec2(1, 0))), s2 = vec4(wallEdgeTexel(at + ivec2(2, 0)));
  return WallBlock(s0.xy, s0.zw, s1.xy, s1.zw, s2.xy, s2.zw);
}

// A tileable wall's colours are its edge map's.
WallBlock wallSolveBlock(vec2 b, WallTiling t) {
  return wallEdgeBlock(b, t);
}
#else
// Solves block b: its 12 edge colours.
WallBlock wallSolveBlock(vec2 b, WallTiling t) {
  vec2 key = t.key;
  vec4 lanes = wallLanes(b);
  vec2 s1 = wallHashLanes(lanes, key);
  vec2 s2 = wallHashNext(s1);
  float w1 = wallWord(s1), w2 = wallWord(s2), w3 = wallWord(wallHashNext(s2));
  float top = wallWord(wallHashUp(lanes, 1.0, key));
  float right = wallWord(wallHashNext(wallHashRight(lanes, 1.0, key)));

  // Under dapping at most one pair per axis avoids far pairs (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left)
  // or the far one (top, right). So each axis computes one free pair, the colours of
  // one far word, and the dapped pair from those (wallSolveAxis): less code for GPUs
  // that run both sides of every branch.
  bool ownY = true, ownX = true, dapY = false, dapX = false;
  float farY = 0.0, farX = 0.0;
  float kind = wallKind(t);
  if (kind == float(WALL_KIND_DIAGONAL)) {
    // A checkerboard block's pairs avoid the opposite pairs, owned by free blocks.
    if (wallIsCheckerboard(t, b)) {
      dapY = dapX = true;
      farY = top;
      farX = right;
    } else {
      if (wallIsCheckerboard(t, b + vec2(0.0, 1.0))) {
        ownY = false;
        dapY = true;
        farY = wallWord(wallHashUp(lanes, 2.0, key));
      }
      if (wallIsCheckerboard(t, b + vec2(1.0, 0.0))) {
        ownX = false;
        dapX = true;
        farX = wallWord(wallHashNext(wallHashRight(lanes, 2.0, key)));
      }
    }
  } else if (kind == float(WALL_KIND_PAIRS)) {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above);
    // one of the two is the free pair. One hash per axis, its offset chosen by parity.
    ownY = b.y - 2.0 * floor(b.y * 0.5) == 1.0;
    ownX = b.x - 2.0 * floor(b.x * 0.5) == 1.0;
    dapY = dapX = true;
    farY = wallWord(wallHashUp(lanes, ownY ? -1.0 : 2.0, key));
    farX = wallWord(wallHashNext(wallHashRight(lanes, ownX ? -1.0 : 2.0, key)));
  }
  bool pairs = kind == float(WALL_KIND_PAIRS);
  vec4 y = wallSolveAxis(t, w1, top, ownY, dapY, farY, pairs);
  vec4 x = wallSolveAxis(t, w2, right, ownX, dapX, farX, pairs);
  WallBlock k;
  k.hB = y.xy;
  k.hT = y.zw;
  k.vL = x.xy;
  k.vR = x.zw;
  k.hM = vec2(0.0);
  k.vM = vec2(0.0);
#if defined(WALL_DAPPING_KIND) && WALL_DAPPING_KIND == WALL_KIND_PAIRS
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
#endif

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
#endif
