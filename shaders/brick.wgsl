// Brick queries, as src/core/brick.ts and shaders/brick.glsl: every cell holds exactly
// one brick's bottom-left corner, so the cell names the brick; a query walks from the
// point's cell to the next vertical and horizontal segments, solving at most three blocks.
#include <hash>
#include <colour>
#include <tiling>

struct WallBrick {
  rect: vec4f,      // (x0, y0, x1, y1), relative to the query's origin; half-open
  cell: vec2f,      // absolute integer cell holding the bottom-left corner: the brick's identity
  corner: vec2f,    // the bottom-left corner, relative to the origin (rect.xy)
  random: f32,      // in [0, 1), the same value as Brick.random on the CPU
  uv: vec2f,        // the point in the brick, in [0, 1]^2
  distance: f32,    // to the nearest side, in cell units
  kind: f32,        // 0 a stone, 1 an opening's hole, 2 a fill of mortar (Brick.kind; 0 without openings)
}

// Where the lines crossing the edges of a cell lie, relative to the origin, for edge
// colours t = (bottom, top, left, right) and the cell's corner fl (as brick.glsl): each
// is the f32 sum fl + offset, computed once, so that every decision of a query and the
// rectangle it reports use the same values (docs/ALGORITHM.md).
fn wallLines(t: vec4f, fl: vec2f, nc: f32) -> vec4f {
  return vec4f(fl.xx, fl.yy) + (t + 1.0) / (nc + 1.0);
}

// x of the vertical segment crossing a cell of edges t and lines l at height y: the
// bottom edge's below the horizontal stub at height `stub`, the top edge's above it.
fn wallLineX(t: vec4f, l: vec4f, y: f32, stub: f32) -> f32 {
  return select(l.y, l.x, t.x == t.y || y < stub);
}

// y of the horizontal segment crossing a cell at abscissa x (as wallLineX).
fn wallLineY(t: vec4f, l: vec4f, x: f32, stub: f32) -> f32 {
  return select(l.w, l.z, t.z == t.w || x < stub);
}

// The brick containing origin + local, for an integer-valued origin (|origin| <= 2^23)
// and a small local offset: the tiling stays exact and the shading smooth far out.
fn wallBrickAt(origin: vec2f, local: vec2f, w: WallParams) -> WallBrick {
  let t = wallTiling(w);
  let nc = w.colors;
  let fl = floor(local);
  let cell = origin + fl;
  let b = floor(cell * 0.5);
  let col = cell.x - 2.0 * b.x == 1.0;
  let row = cell.y - 2.0 * b.y == 1.0;
  // Keep cell edges (vec4), not blocks, alive: one solved block at a time.
  let c0 = wallSolveBlock(b, t);
  let here = wallCellEdges(c0, col, row);
  var acrossX = wallCellEdges(c0, !col, row);
  var acrossY = wallCellEdges(c0, col, !row);
  let l = wallLines(here, fl, nc);

  // Walk left or right to the next vertical segment, and down or up to the next
  // horizontal one: inside the block, or in the next block across.
  let xc = wallLineX(here, l, local.y, l.z);
  let yc = wallLineY(here, l, local.x, l.x);
  let right = local.x >= xc;
  let up = local.y >= yc;
  let needX = right == col;
  let needY = up == row;
  // The neighbour blocks the walks enter, solved in a loop that runs once per block
  // needed (0 to 2): GPUs that run both sides of a branch still stop a loop.
  let needed = select(0, 1, needX) + select(0, 1, needY);
  for (var n = 0; n < needed; n++) {
    let alongX = needX && n == 0;
    let k = wallSolveBlock(b + select(vec2f(0.0, select(-1.0, 1.0, up)), vec2f(select(-1.0, 1.0, right), 0.0), alongX), t);
    if (alongX) { acrossX = wallCellEdges(k, !col, row); } else { acrossY = wallCellEdges(k, col, !row); }
  }
  // The neighbour's stub that decides is on the edge it shares with this cell: the
  // same line, so the same value.
  let xn = wallLineX(acrossX, wallLines(acrossX, fl + vec2f(select(-1.0, 1.0, right), 0.0), nc), local.y, select(l.z, l.w, right));
  let yn = wallLineY(acrossY, wallLines(acrossY, fl + vec2f(0.0, select(-1.0, 1.0, up)), nc), local.x, select(l.x, l.y, up));

  var k: WallBrick;
  k.rect = vec4f(select(xn, xc, right), select(yn, yc, up), select(xc, xn, right), select(yc, yn, up));
  k.cell = cell - vec2f(select(1.0, 0.0, right), select(1.0, 0.0, up));
  k.corner = k.rect.xy;
  // The brick's value hashes its block with one key per parity of its cell, as
  // brickAt in src/core/brick.ts: values repeat only after 4093 x 4091 blocks.
  let named = k.cell;
  let kb = floor(named * 0.5);
  let parity = named - 2.0 * kb;
  k.random = wallUnitFloat(wallHash(kb, wallHashKey(t.seed, 1.0 + parity.x + 2.0 * parity.y)));
  k.kind = 0.0;
  let size = k.rect.zw - k.rect.xy;
  let d0 = local - k.rect.xy;
  let d1 = k.rect.zw - local;
  k.uv = clamp(d0 / size, vec2f(0.0), vec2f(1.0));
  k.distance = max(0.0, min(min(d0.x, d1.x), min(d0.y, d1.y)));
  return k;
}

// The brick containing point p in cell units, |p| < 2^23 (exact tiling; for smooth
// shading beyond about 2^12 cells use wallBrickAt with an integer origin).
fn wallBrick(p: vec2f, w: WallParams) -> WallBrick {
  return wallBrickAt(vec2f(0.0), p, w);
}
