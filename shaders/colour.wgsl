// Edge colours (paper §3.1), as src/core/colour.ts and shaders/colour.glsl.
// Offset in (0, 1) along its edge of the line crossing an edge of colour c.
fn wallColourOffset(c: f32, colors: f32) -> f32 {
  return (c + 1.0) / (colors + 1.0);
}

// How many colours wallAvoid(., c1, c2) can return: wallAvoidModulus in params.wgsl.

// The r-th colour different from c1 and c2 (h_d1 / v_d1 when equal, h_d2 / v_d2 otherwise).
fn wallAvoid(r0: f32, c1: f32, c2: f32) -> f32 {
  let lo = min(c1, c2);
  let hi = max(c1, c2);
  var r = r0;
  r += select(0.0, 1.0, r >= lo);
  r += select(0.0, 1.0, hi != lo && r >= hi);
  return r;
}
