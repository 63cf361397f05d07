// Brick queries, as src/core/brick.ts: every cell holds exactly one brick's bottom-left
// corner, so the cell names the brick; a query walks from the point's cell to the next
// vertical and horizontal segments, solving at most three blocks.
#ifndef WALL_BRICK_GLSL
#define WALL_BRICK_GLSL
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
  float kind;     // 0 a stone, 1 an opening's hole, 2 a fill of mortar (Brick.kind; 0 without openings)
};

// Where the lines crossing the edges of a cell lie, relative to the origin, for edge
// colours t = (bottom, top, left, right) and the cell's corner fl: (x of the bottom
// edge's line, x of the top edge's, y of the left edge's, y of the right edge's). Each
// is the float32 sum fl + offset, computed once: every decision of a query and the
// rectangle it reports use these same values, so the rectangle contains the point in
// float32 by construction (docs/ALGORITHM.md), as the core's does in float64.
vec4 wallLines(vec4 t, vec2 fl, float nc) {
  return vec4(fl.xx, fl.yy) + (t + 1.0) / (nc + 1.0);
}

// x of the vertical segment crossing a cell of edges t and lines l at height y: the
// bottom edge's below the horizontal stub at height `stub`, the top edge's above it
// (a vertical tile has the two equal).
float wallLineX(vec4 t, vec4 l, float y, float stub) {
  return t.x == t.y || y < stub ? l.x : l.y;
}

// y of the horizontal segment crossing a cell at abscissa x (as wallLineX).
float wallLineY(vec4 t, vec4 l, float x, float stub) {
  return t.z == t.w || x < stub ? l.z : l.w;
}

// The cell a brick is named by: its own, or on a tileable wall, whose bricks and openings
// repeat with it, the cell modulo the period (2 wallEdgeBlocks cells).
vec2 wallNamed(vec2 cell) {
#ifdef WALL_EDGE_MAP
  return vec2(wallMod(cell.x, 2.0 * wallEdgeBlocks.x), wallMod(cell.y, 2.0 * wallEdgeBlocks.y));
#else
  return cell;
#endif
}

// Texel k of the openings' table (src/core/table.ts): from the host's texture
// wallOpenings, or, for a host with no texture to bind (ShaderToy, three's node
// materials), from the constant array it names WALL_OPENINGS_DATA.
vec4 wallOpeningTexel(int k) {
#if defined(WALL_OPENINGS_DATA)
  return WALL_OPENINGS_DATA[k];
#elif defined(WALL_OPENINGS)
  return texelFetch(wallOpenings, ivec2(k & 1023, k >> 10), 0);
#else
  return vec4(0.0);
#endif
}

// A wall laid around openings (docs/OPENINGS.md): brick k of the query at origin + local
// as the core laid it, the first entry of its cell in the openings' table that holds the
// point, as tableLookup in src/core/table.ts; k itself without WALL_OPENINGS. The point
// in the cell's own coordinates moves by an integer, and the entries lie on a 2^-16
// grid: both exact, as the core's are.
WallBrick wallLaid(WallBrick k, vec2 origin, vec2 local) {
#ifdef WALL_OPENINGS
  vec2 at = local - (k.cell - origin);
  // A tileable wall's openings repeat with it: its table is keyed by the named cell.
  vec2 key = wallNamed(k.cell);
  uvec2 c = uvec2(ivec2(key));
  int slot = int((c.x * 0x9E3779B1u ^ c.y * 0x85EBCA77u) & uint(wallOpeningMask));
  vec4 entry = vec4(0.0);
  for (int n = 0; n < WALL_OPENING_PROBES; n++) {
    vec4 e = wallOpeningTexel(slot);
    if (e.w == 0.0) break;
    if (e.xy == key) {
      entry = e;
      break;
    }
    slot = (slot + 1) & wallOpeningMask;
  }
  int first = int(entry.z), count = int(entry.w);
  for (int n = 0; n < count; n++) {
    int e = first + 2 * n;
    vec4 r = wallOpeningTexel(e);
    if (at.x >= r.x && at.x < r.z && at.y >= r.y && at.y < r.w) {
      // A side written 1e9 is the stone's own: its value here, as this query made it.
      vec2 base = k.cell - origin;
      k.rect = vec4(abs(r.x) >= 1e8 ? k.rect.x : base.x + r.x, abs(r.y) >= 1e8 ? k.rect.y : base.y + r.y, abs(r.z) >= 1e8 ? k.rect.z : base.x + r.z, abs(r.w) >= 1e8 ? k.rect.w : base.y + r.w);
      k.corner = k.rect.xy;
      vec4 v = wallOpeningTexel(e + 1);
      k.random = v.x;
      k.kind = v.y;
      break;
    }
  }
#endif
  return k;
}

// Whether p lies in the half-open rectangle r: the rule by which wallBrickAt gives each point one brick.
bool wallInside(vec4 r, vec2 p) {
  return p.x >= r.x && p.x < r.z && p.y >= r.y && p.y < r.w;
}

// The brick containing origin + local, for an integer-valued origin (|origin| <= 2^23)
// and a small local offset: the tiling stays exact and the shading smooth far out.
WallBrick wallBrickAt(vec2 origin, vec2 local, WallParams w) {
  WallTiling t = wallTiling(w);
  float nc = w.colors;
  vec2 fl = floor(local);
  vec2 cell = origin + fl;
  vec2 b = floor(cell * 0.5);
  bool col = cell.x - 2.0 * b.x == 1.0, row = cell.y - 2.0 * b.y == 1.0;
  // Keep cell edges (vec4), not blocks, alive: one solved block at a time.
  WallBlock c0 = wallSolveBlock(b, t);
  vec4 here = wallCellEdges(c0, col, row);
  vec4 acrossX = wallCellEdges(c0, !col, row);
  vec4 acrossY = wallCellEdges(c0, col, !row);
  vec4 l = wallLines(here, fl, nc);

  // Walk left or right to the next vertical segment, and down or up to the next
  // horizontal one: inside the block, or in the next block across.
  float xc = wallLineX(here, l, local.y, l.z);
  float yc = wallLineY(here, l, local.x, l.x);
  bool right = local.x >= xc, up = local.y >= yc;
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
  // The neighbour's stub that decides is on the edge it shares with this cell: the
  // same line, so the same value.
  float xn = wallLineX(acrossX, wallLines(acrossX, fl + vec2(right ? 1.0 : -1.0, 0.0), nc), local.y, right ? l.w : l.z);
  float yn = wallLineY(acrossY, wallLines(acrossY, fl + vec2(0.0, up ? 1.0 : -1.0), nc), local.x, up ? l.y : l.x);

  WallBrick k;
  k.rect = vec4(right ? xc : xn, up ? yc : yn, right ? xn : xc, up ? yn : yc);
  k.cell = cell - vec2(right ? 0.0 : 1.0, up ? 0.0 : 1.0);
  k.corner = k.rect.xy;
  // The brick's value hashes its block with one key per parity of its cell, as
  // brickAt in src/core/brick.ts: values repeat only after 4093 x 4091 blocks.
  vec2 named = wallNamed(k.cell);
  vec2 kb = floor(named * 0.5);
  vec2 parity = named - 2.0 * kb;
  k.random = wallUnitFloat(wallHash(kb, wallHashKey(t.seed, 1.0 + parity.x + 2.0 * parity.y)));
  k.kind = 0.0;
  k = wallLaid(k, origin, local);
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
#endif
