// Edge colours (paper §3.1), as src/core/colour.ts.
#ifndef WALL_COLOUR_GLSL
#define WALL_COLOUR_GLSL
// Offset in (0, 1) along its edge of the line crossing an edge of colour c.
float wallColourOffset(float c, float colors) {
  return (c + 1.0) / (colors + 1.0);
}

// How many colours wallAvoid(., c1, c2) can return: wallAvoidModulus in params.glsl.

// The r-th colour different from c1 and c2 (h_d1 / v_d1 when equal, h_d2 / v_d2 otherwise).
float wallAvoid(float r0, float c1, float c2) {
  float lo = min(c1, c2);
  float hi = max(c1, c2);
  float r = r0;
  r += r >= lo ? 1.0 : 0.0;
  r += (hi != lo && r >= hi) ? 1.0 : 0.0;
  return r;
}
#endif
