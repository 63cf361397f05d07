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

// x offset of the vertical segment at height fy in cell (col, row) of a solved block.
float wallLineX(float e[12], int col, int row, float fy, float nc) {
  float bottom = e[2 * row + col], top = e[2 * row + 2 + col], left = e[6 + 2 * col + row];
  return bottom == top || fy < wallColourOffset(left, nc) ? wallColourOffset(bottom, nc) : wallColourOffset(top, nc);
}

// y offset of the horizontal segment at abscissa fx in cell (col, row) of a solved block.
float wallLineY(float e[12], int col, int row, float fx, float nc) {
  float left = e[6 + 2 * col + row], right = e[8 + 2 * col + row], bottom = e[2 * row + col];
  return left == right || fx < wallColourOffset(bottom, nc) ? wallColourOffset(left, nc) : wallColourOffset(right, nc);
}

// The brick containing origin + local, for an integer-valued origin (|origin| <= 2^23)
// and a small local offset: the tiling stays exact and the shading smooth far out.
WallBrick wallBrickAt(vec2 origin, vec2 local, WallParams w) {
  float nc = w.colors;
  vec2 fl = floor(local);
  vec2 f = local - fl;
  vec2 cell = origin + fl;
  vec2 b = floor(cell * 0.5);
  int col = int(cell.x - 2.0 * b.x), row = int(cell.y - 2.0 * b.y);
  float c0[12], n[12];
  wallSolveBlock(b, w, c0);

  float xc = wallLineX(c0, col, row, f.y, nc);
  bool right = f.x >= xc;
  int side = right ? col + 1 : col - 1;
  float xn;
  if (side < 0 || side > 1) {
    wallSolveBlock(b + vec2(right ? 1.0 : -1.0, 0.0), w, n);
    xn = wallLineX(n, right ? 0 : 1, row, f.y, nc);
  } else {
    xn = wallLineX(c0, side, row, f.y, nc);
  }
  float yc = wallLineY(c0, col, row, f.x, nc);
  bool up = f.y >= yc;
  int level = up ? row + 1 : row - 1;
  float yn;
  if (level < 0 || level > 1) {
    wallSolveBlock(b + vec2(0.0, up ? 1.0 : -1.0), w, n);
    yn = wallLineY(n, col, up ? 0 : 1, f.x, nc);
  } else {
    yn = wallLineY(c0, col, level, f.x, nc);
  }

  WallBrick k;
  k.rect = vec4(right ? fl.x + xc : fl.x - 1.0 + xn, up ? fl.y + yc : fl.y - 1.0 + yn,
                right ? fl.x + 1.0 + xn : fl.x + xc, up ? fl.y + 1.0 + yn : fl.y + yc);
  k.cell = cell - vec2(right ? 0.0 : 1.0, up ? 0.0 : 1.0);
  k.corner = k.rect.xy;
  k.random = wallUnitFloat(wallHash(k.cell, wallHashKey(w.seed, 1.0)));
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
