// Brick queries, as src/core/brick.ts: every cell holds exactly one brick's bottom-left
// corner, so the cell names the brick; a query walks from the point's cell to the next
// vertical and horizontal segments, solving at most three blocks.
#include <hash>
#include <colour>
#include <tiling>

struct WallBrick {
  vec4 rect;      // (x0, y0, x1, y1), relative to the query's origin; half-open
  vec2 cell;      // absolute integer cell holding the bottom-left corner: the brick's identity
  vec2 corner;    // the bottom-left corner, relative to the origin (rect.xy)
  float random;   // in [0, 1), the same value as Brick.random on the CPU
  vec2 uv;        // the point in the brick, in [0, 1]^2
  float distance; // to the nearest side, in cell units
};

// x offset of the vertical segment at height fy in a cell of edges t = (bottom, top, left, right).
float wallLineX(vec4 t, float fy, float nc) {
  return t.x == t.y || fy < wallColourOffset(t.z, nc) ? wallColourOffset(t.x, nc) : wallColourOffset(t.y, nc);
}

// y offset of the horizontal segment at abscissa fx in a cell of edges t.
float wallLineY(vec4 t, float fx, float nc) {
  return t.z == t.w || fx < wallColourOffset(t.x, nc) ? wallColourOffset(t.z, nc) : wallColourOffset(t.w, nc);
}

// The brick containing origin + local, for an integer-valued origin (|origin| <= 2^23)
// and a small local offset: the tiling stays exact and the shading smooth far out.
WallBrick wallBrickAt(vec2 origin, vec2 local, WallParams w) {
  WallTiling t = wallTiling(w);
  float nc = w.colors;
  vec2 fl = floor(local);
  vec2 f = local - fl;
  vec2 cell = origin + fl;
  vec2 b = floor(cell * 0.5);
  bool col = cell.x - 2.0 * b.x == 1.0, row = cell.y - 2.0 * b.y == 1.0;
  // Keep cell edges (vec4), not blocks, alive: one solved block at a time.
  WallBlock c0 = wallSolveBlock(b, t);
  vec4 here = wallCellEdges(c0, col, row);
  vec4 acrossX = wallCellEdges(c0, !col, row);
  vec4 acrossY = wallCellEdges(c0, col, !row);

  // Walk left or right to the next vertical segment, and down or up to the next
  // horizontal one: inside the block, or in the next block across.
  float xc = wallLineX(here, f.y, nc);
  float yc = wallLineY(here, f.x, nc);
  bool right = f.x >= xc, up = f.y >= yc;
  bool needX = right == col, needY = up == row;
  // The neighbour blocks the walks enter, solved in a loop that runs once per block
  // needed (0 to 2): some GPUs (SwiftShader among them) run both sides of every branch,
  // but all stop a loop.
  int needed = (needX ? 1 : 0) + (needY ? 1 : 0);
  for (int n = 0; n < needed; n++) {
    bool alongX = needX && n == 0;
    WallBlock k = wallSolveBlock(b + (alongX ? vec2(right ? 1.0 : -1.0, 0.0) : vec2(0.0, up ? 1.0 : -1.0)), t);
    if (alongX) acrossX = wallCellEdges(k, !col, row);
    else acrossY = wallCellEdges(k, col, !row);
  }
  float xn = wallLineX(acrossX, f.y, nc);
  float yn = wallLineY(acrossY, f.x, nc);

  WallBrick k;
  k.rect = vec4(right ? fl.x + xc : fl.x - 1.0 + xn, up ? fl.y + yc : fl.y - 1.0 + yn,
                right ? fl.x + 1.0 + xn : fl.x + xc, up ? fl.y + 1.0 + yn : fl.y + yc);
  k.cell = cell - vec2(right ? 0.0 : 1.0, up ? 0.0 : 1.0);
  k.corner = k.rect.xy;
  k.random = wallUnitFloat(wallHash(k.cell, t.brickKey));
  vec2 size = k.rect.zw - k.rect.xy;
  vec2 d0 = local - k.rect.xy, d1 = k.rect.zw - local;
  k.uv = clamp(d0 / size, 0.0, 1.0);
  k.distance = max(0.0, min(min(d0.x, d1.x), min(d0.y, d1.y)));
  return k;
}

// The brick containing point p in cell units, |p| < 2^23 (exact tiling; for smooth
// shading beyond about 2^12 cells use wallBrickAt with an integer origin).
WallBrick wallBrick(vec2 p, WallParams w) {
  return wallBrickAt(vec2(0.0), p, w);
}
