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

// The cell a brick is named by, as brick.glsl's: its own; withTileable makes it the cell
// modulo a tileable wall's period (2 wallEdgeBlocks cells), whose bricks and openings
// repeat with it.
fn wallNamed(cell: vec2f) -> vec2f {
  return cell;
}

// Texel k of the openings' table (src/core/table.ts), as brick.glsl's: this library's
// own has none, and withOpenings (src/library/wgsl.ts) makes it read the host's texture
// or a constant array (WGSL has no preprocessor to choose).
fn wallOpeningTexel(k: i32) -> vec4f {
  return vec4f(0.0);
}

// A wall laid around openings (docs/OPENINGS.md), as brick.glsl's wallLaid: this
// library's own keeps brick k, and withOpenings makes it look k up through
// wallOpeningLookup.
fn wallLaid(k: WallBrick, origin: vec2f, local: vec2f) -> WallBrick {
  return k;
}

// Brick k of the query at origin + local as the core laid it: the first entry of its
// cell in the openings' table that holds the point (brick.glsl's wallLaid, the same
// steps, the texels read by wallOpeningTexel; mask the table's hash slots less one,
// probes its longest probe). The point in the cell's own coordinates moves by an
// integer, and the entries lie on a 2^-16 grid: both exact, as the core's are. The key is
// the named cell: a tileable wall's table is keyed by the cell modulo its period.
fn wallOpeningLookup(k: WallBrick, origin: vec2f, local: vec2f, mask: i32, probes: i32) -> WallBrick {
  var b = k;
  let at = local - (k.cell - origin);
  let key = wallNamed(k.cell);
  let c = vec2u(vec2i(key));
  var slot = i32(((c.x * 0x9E3779B1u) ^ (c.y * 0x85EBCA77u)) & u32(mask));
  var entry = vec4f(0.0);
  for (var n = 0; n < probes; n++) {
    let e = wallOpeningTexel(slot);
    if (e.w == 0.0) { break; }
    if (all(e.xy == key)) {
      entry = e;
      break;
    }
    slot = (slot + 1) & mask;
  }
  let first = i32(entry.z);
  let count = i32(entry.w);
  for (var n = 0; n < count; n++) {
    let e = first + 2 * n;
    let r = wallOpeningTexel(e);
    if (at.x >= r.x && at.x < r.z && at.y >= r.y && at.y < r.w) {
      // A side written 1e9 is the stone's own: its value here, as this query made it.
      let base = k.cell - origin;
      b.rect = vec4f(select(base.x + r.x, k.rect.x, abs(r.x) >= 1e8), select(base.y + r.y, k.rect.y, abs(r.y) >= 1e8), select(base.x + r.z, k.rect.z, abs(r.z) >= 1e8), select(base.y + r.w, k.rect.w, abs(r.w) >= 1e8));
      b.corner = b.rect.xy;
      let v = wallOpeningTexel(e + 1);
      b.random = v.x;
      b.kind = v.y;
      break;
    }
  }
  return b;
}

// Whether p lies in the half-open rectangle r: the rule by which wallBrickAt gives each point one brick.
fn wallInside(r: vec4f, p: vec2f) -> bool {
  return p.x >= r.x && p.x < r.z && p.y >= r.y && p.y < r.w;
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
  let named = wallNamed(k.cell);
  let kb = floor(named * 0.5);
  let parity = named - 2.0 * kb;
  k.random = wallUnitFloat(wallHash(kb, wallHashKey(t.seed, 1.0 + parity.x + 2.0 * parity.y)));
  k.kind = 0.0;
  k = wallLaid(k, origin, local);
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
