// The 2 x 2 base-case solver of Appendix B, as src/core/solver.ts. A pattern has bit k
// set when cell k is vertical (0 BL, 1 BR, 2 TL, 3 TR); the case holds the paper's four
// equality bits. The table is ALTERNATIVES of solver.ts (tests/shaders.test.ts checks).
#include <hash>
#include <colour>

const int WALL_ALT_COUNT[16] = int[16](2, 3, 3, 3, 3, 2, 2, 1, 3, 2, 2, 1, 3, 1, 1, 2);
const int WALL_ALT[48] = int[48](
  6, 9, 0,   4, 8, 12,   1, 2, 3,   0, 3, 12,
  10, 11, 14,   4, 11, 0,   1, 14, 0,   0, 0, 0,
  5, 7, 13,   7, 8, 0,   2, 13, 0,   0, 0, 0,
  5, 10, 15,   15, 0, 0,   15, 0, 0,   0, 15, 0);
const int WALL_CHECKERBOARD_VERTICAL = 9;

// Slots of a solved block: H(column c, row r) at 2r + c; V(column c, row r) at 6 + 2c + r.
int wallCaseOf(float e[12]) {
  return (e[4] == e[0] ? 8 : 0) + (e[1] == e[5] ? 4 : 0) + (e[7] == e[11] ? 2 : 0) + (e[6] == e[10] ? 1 : 0);
}

// The alternative of case k picked by solver word w3 (w3 mod 6, then mod the count).
int wallChoosePattern(int k, float w3) {
  int r6 = int(w3 - 6.0 * wallQuotient(w3, 6.0));
  return WALL_ALT[3 * k + r6 % WALL_ALT_COUNT[k]];
}

float wallBetween(float colors, float r, float c1, float c2) {
  float m = wallAvoidChoices(colors, c1, c2);
  return wallAvoid(r - wallQuotient(r, m) * m, c1, c2);
}

bool wallVertical(int pattern, int bit) {
  return (pattern / bit) % 2 == 1;
}

// The four inner edges: a vertical tile copies the H edge across it, a horizontal one
// the V edge, an edge between two tiles that copy nothing avoids both outer edges.
void wallSolveInner(float colors, inout float e[12], int pattern, float w3) {
  float rA = wallQuotient(w3, 6.0);
  float rB = floor(rA * (1.0 / 64.0));
  bool bl = wallVertical(pattern, 1), br = wallVertical(pattern, 2);
  bool tl = wallVertical(pattern, 4), tr = wallVertical(pattern, 8);
  e[2] = bl ? e[0] : tl ? e[4] : wallBetween(colors, rA, e[0], e[4]);
  e[3] = br ? e[1] : tr ? e[5] : wallBetween(colors, rB, e[1], e[5]);
  e[8] = !bl ? e[6] : !br ? e[10] : wallBetween(colors, rA, e[6], e[10]);
  e[9] = !tl ? e[7] : !tr ? e[11] : wallBetween(colors, rB, e[7], e[11]);
}
