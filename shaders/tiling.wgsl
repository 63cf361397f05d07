// Edge colouring of the plane (paper §4.2, §4.3), as src/core/tiling.ts and
// shaders/tiling.glsl: each 2 x 2 block owns its bottom pair (word 1) and left pair
// (word 2) of edges; word 3 feeds its solver choices; the inner edges come from the
// 2 x 2 solver.
#include <hash>
#include <colour>
#include <params>
#include <solver>
#include <dapping>

// Two base-nc digits of a word: (word mod nc, floor(word / nc) mod nc).
fn wallDigits(t: WallTiling, word: f32) -> vec2f {
  let nc = t.colors;
  let inv = t.inv.x;
  let q = wallQuotientInv(word, nc, inv);
  return vec2f(word - q * nc, q - wallQuotientInv(q, nc, inv) * nc);
}

// The pair fed by `word`, each edge avoiding its colours in the pairs lo and hi
// (h_d1 / v_d1 when they are equal, h_d2 / v_d2 otherwise).
fn wallDappedPair(t: WallTiling, word: f32, lo: vec2f, hi: vec2f) -> vec2f {
  let m0 = wallAvoidModulus(t, lo.x, hi.x);
  let m1 = wallAvoidModulus(t, lo.y, hi.y);
  let q = wallQuotientInv(word, m0.x, m0.y);
  return vec2f(wallAvoid(word - q * m0.x, lo.x, hi.x), wallAvoid(q - wallQuotientInv(q, m1.x, m1.y) * m1.x, lo.y, hi.y));
}

// The two outer pairs of one axis of a block, (lo pair, hi pair): fed by words wLo
// (bottom or left) and wHi (top or right). Under dapping the pair on the own side (lo
// when own) avoids, edge by edge, the colours of the far word and, when pairs (n = 1,
// 2), those of the other pair, which stays free. As solveAxis in src/core/tiling.ts.
fn wallSolveAxis(t: WallTiling, wLo: f32, wHi: f32, own: bool, dapped: bool, far: f32, pairs: bool) -> vec4f {
  let free = wallDigits(t, select(wLo, wHi, own));
  let word = select(wHi, wLo, own);
  let g = wallDigits(t, far);
  var c = wallDappedPair(t, word, g, select(g, free, pairs));
  // Specialised to pairs (WALL_DAPPING_KIND), every axis is dapped: the test folds away.
  if (WALL_DAPPING_KIND != WALL_KIND_PAIRS && !dapped) { c = wallDigits(t, word); }
  return select(vec4f(free, c), vec4f(c, free), own);
}

// A tileable wall's period in blocks, tiling.glsl's uniform wallEdgeBlocks: withTileable
// (src/library/wgsl.ts) sets it; this library's own draws no tileable wall.
const wallEdgeBlocks = vec2f(1.0, 1.0);

// Texel `at` of a tileable wall's edge map, as tiling.glsl's: this library's own has
// none, and withTileable makes it read the host's texture or a constant array (WGSL has
// no preprocessor to choose).
fn wallEdgeTexel(at: vec2i) -> vec4u {
  return vec4u(0u);
}

// A tileable wall's block b: its 12 colours read from the edge map, as tiling.glsl's.
// withTileable makes wallSolveBlock return it.
fn wallEdgeBlock(b: vec2f, t: WallTiling) -> WallBlock {
  let at = vec2i(i32(3.0 * wallMod(b.x, wallEdgeBlocks.x)), i32(wallMod(b.y, wallEdgeBlocks.y)));
  let s0 = vec4f(wallEdgeTexel(at));
  let s1 = vec4f(wallEdgeTexel(at + vec2i(1, 0)));
  let s2 = vec4f(wallEdgeTexel(at + vec2i(2, 0)));
  return WallBlock(s0.xy, s0.zw, s1.xy, s1.zw, s2.xy, s2.zw);
}

// Solves block b: its 12 edge colours.
fn wallSolveBlock(b: vec2f, t: WallTiling) -> WallBlock {
  let key = t.key;
  let lanes = wallLanes(b);
  let s1 = wallHashLanes(lanes, key);
  let s2 = wallHashNext(s1);
  let w1 = wallWord(s1);
  let w2 = wallWord(s2);
  let w3 = wallWord(wallHashNext(s2));
  let top = wallWord(wallHashUp(lanes, 1.0, key));
  let right = wallWord(wallHashNext(wallHashRight(lanes, 1.0, key)));

  // Under dapping at most one pair per axis avoids far pairs (P >= 2 keeps checkerboard
  // blocks apart; n = 1, 2 dap odd rows and columns only): the own pair (bottom, left)
  // or the far one (top, right), as in tiling.glsl.
  var ownY = true;
  var ownX = true;
  var dapY = false;
  var dapX = false;
  var farY = 0.0;
  var farX = 0.0;
  let kind = wallKind(t);
  if (kind == WALL_KIND_DIAGONAL) {
    // A checkerboard block's pairs avoid the opposite pairs, owned by free blocks.
    if (wallIsCheckerboard(t, b)) {
      dapY = true;
      dapX = true;
      farY = top;
      farX = right;
    } else {
      if (wallIsCheckerboard(t, b + vec2f(0.0, 1.0))) {
        ownY = false;
        dapY = true;
        farY = wallWord(wallHashUp(lanes, 2.0, key));
      }
      if (wallIsCheckerboard(t, b + vec2f(1.0, 0.0))) {
        ownX = false;
        dapX = true;
        farX = wallWord(wallHashNext(wallHashRight(lanes, 2.0, key)));
      }
    }
  } else if (kind == WALL_KIND_PAIRS) {
    // Odd block rows avoid both even neighbours: an odd row its own bottom pair (far
    // words below and above), an even row its top pair (this block and two above);
    // one of the two is the free pair. One hash per axis, its offset chosen by parity.
    ownY = b.y - 2.0 * floor(b.y * 0.5) == 1.0;
    ownX = b.x - 2.0 * floor(b.x * 0.5) == 1.0;
    dapY = true;
    dapX = true;
    farY = wallWord(wallHashUp(lanes, select(2.0, -1.0, ownY), key));
    farX = wallWord(wallHashNext(wallHashRight(lanes, select(2.0, -1.0, ownX), key)));
  }
  let pairs = kind == WALL_KIND_PAIRS;
  let y = wallSolveAxis(t, w1, top, ownY, dapY, farY, pairs);
  let x = wallSolveAxis(t, w2, right, ownX, dapX, farX, pairs);
  var k = WallBlock(y.xy, vec2f(0.0), y.zw, x.xy, vec2f(0.0), x.zw);
  if (WALL_DAPPING_KIND == WALL_KIND_PAIRS) {
    // n = 1, 2: every block is a checkerboard (case 0000, alternatives 6 and 9), whose
    // inner edges only copy outer ones: wallChoosePattern and wallSolveInner would give
    // the same, with code that never runs here.
    let bl = t.fixedType || w3 - 2.0 * floor(w3 * 0.5) == 1.0;
    k.hM = select(vec2f(k.hT.x, k.hB.y), vec2f(k.hB.x, k.hT.y), bl);
    k.vM = select(vec2f(k.vL.x, k.vR.y), vec2f(k.vR.x, k.vL.y), bl);
  } else {
    let pattern = select(wallChoosePattern(wallCaseOf(k), w3), WALL_CHECKERBOARD_VERTICAL, t.fixedType && wallIsCheckerboard(t, b));
    k = wallSolveInner(t, k, pattern, w3);
  }
  return k;
}

// Component x (first) or y of v: cell columns and rows are 0 or 1.
fn wallPick(v: vec2f, second: bool) -> f32 {
  return select(v.x, v.y, second);
}

// (bottom, top, left, right) colours of cell (col, row) of a solved block.
fn wallCellEdges(k: WallBlock, col: bool, row: bool) -> vec4f {
  return vec4f(wallPick(select(k.hB, k.hM, row), col), wallPick(select(k.hM, k.hT, row), col),
               wallPick(select(k.vL, k.vM, col), row), wallPick(select(k.vM, k.vR, col), row));
}

// (bottom, top, left, right) colours of integer cell `cell`, |cell| <= 2^23.
fn wallTile(cell: vec2f, w: WallParams) -> vec4f {
  let b = floor(cell * 0.5);
  let l = cell - 2.0 * b;
  return wallCellEdges(wallSolveBlock(b, wallTiling(w)), l.x == 1.0, l.y == 1.0);
}
