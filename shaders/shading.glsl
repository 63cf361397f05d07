// A first, plain shading of a brick (paper §3.2: a colour per brick id, mortar from the
// distance to the brick edges) and the diagnostic views.
// View ids (WALL_VIEW_*) come from <constants>, generated from src/render/views.ts.
#ifndef WALL_SHADING_GLSL
#define WALL_SHADING_GLSL
#include <brick>
#include <constants>

// A flat colour per brick from its random value (views 'bricks' and 'shaded').
vec3 wallBrickColour(float r) {
  vec3 warm = vec3(0.62, 0.47, 0.37), cool = vec3(0.50, 0.50, 0.42);
  float tone = fract(r * 7.0);
  return mix(warm, cool, fract(r * 3.0)) * (0.72 + 0.45 * tone);
}

// Stone with mortar: darker near the edges, mortar where the distance is below ~0.035 cells.
vec3 wallShaded(WallBrick k, float pixel) {
  vec3 stone = wallBrickColour(k.random);
  float bevel = smoothstep(0.0, 0.18, k.distance);
  stone *= 0.78 + 0.22 * bevel;
  float mortar = 1.0 - smoothstep(0.03 - pixel, 0.03 + pixel, k.distance);
  return mix(stone, vec3(0.23, 0.21, 0.2), mortar);
}

// Edge colours of the point's cell as triangles towards each edge (view 'structure').
vec3 wallStructure(vec4 tile, vec2 f, float colors) {
  vec2 d = f - 0.5;
  float c = abs(d.x) > abs(d.y) ? (d.x < 0.0 ? tile.z : tile.w) : (d.y < 0.0 ? tile.x : tile.y);
  float t = (c + 0.5) / colors;
  return vec3(t, 1.0 - t, 0.5 + 0.5 * sin(6.2831 * t));
}

// The colour of view `mode` at origin + local; `pixel` is the pixel size in cells.
vec3 wallView(int mode, vec2 origin, vec2 local, WallParams w, float pixel) {
  if (mode == WALL_VIEW_ORIENTATION || mode == WALL_VIEW_STRUCTURE) {
    vec2 fl = floor(local);
    vec4 tile = wallTile(origin + fl, w);
    if (mode == WALL_VIEW_STRUCTURE) return wallStructure(tile, local - fl, w.colors);
    // Fig. 14: vertical tiles red, horizontal yellow.
    return tile.x == tile.y ? vec3(0.85, 0.2, 0.2) : vec3(0.93, 0.8, 0.2);
  }
  WallBrick k = wallBrickAt(origin, local, w);
  if (mode == WALL_VIEW_BRICKS) return wallBrickColour(k.random);
  if (mode == WALL_VIEW_UV) return vec3(k.uv, 0.0);
  if (mode == WALL_VIEW_DISTANCE) return vec3(clamp(k.distance * 2.0, 0.0, 1.0));
  return wallShaded(k, pixel);
}

// Offset in [0, 1)^2 of sample s of a pixel (R2 sequence; sample 0 is the centre).
vec2 wallSampleOffset(int s) {
  return fract(vec2(0.5) + float(s) * vec2(0.7548776662, 0.5698402910));
}
#endif
