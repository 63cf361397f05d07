// stochastic-wall for ShaderToy: procedural Wang-tile walls (Derouet-Jourdan, Salvati,
// Jonchier 2017), bit-exact with the TypeScript core. Drag to pan.
#define WALL_VIEW WALL_VIEW_SHADED // or _ALBEDO, _HEIGHT, _NORMAL, _ROUGHNESS, _ORIENTATION, _STRUCTURE, _BRICKS, _UV, _DISTANCE
#define WALL_PRESET wallPresetCastle // or wallPresetAshlar, _Cobblestone, _Flagstone, _Magma, _Mosaic, _StainedGlass
#define WALL_SEED 0.0
#define WALL_COLORS 4.0
#define WALL_MAX_LINE 2.0 // an integer >= 1, or WALL_NO_LIMIT
#define WALL_PIXELS_PER_CELL 32.0 // per cell height
#define WALL_CELL vec2(0.0, 0.0) // the integer cell at the centre, |.| < 2^23 (exact as an integer)
#define WALL_IN_CELL vec2(0.0, 0.0) // where in that cell, in [0, 1)
#define WALL_SAMPLES 4 // per pixel; those in the pixel's brick share its query
#define WALL_ANTIALIAS 1 // 1: each sample filtered over its share of the pixel; 0: point samples
#define WALL_HOLE_COLOR vec3(0.0) // what an opening's hole shows, where the wall is laid around openings
// The playground writes a wall's openings table here, where it is laid around openings.
#include <shading>

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  WallParams w = WallParams(WALL_SEED, WALL_COLORS, WALL_MAX_LINE);
  WallShading s = WALL_PRESET();
  // Pan with the mouse and drift slowly with time; an integer origin + a small offset
  // keeps it exact, and pixels counted from the centre place it as the renderer does.
  vec2 toCells = vec2(1.0 / s.aspect, 1.0) / WALL_PIXELS_PER_CELL;
  vec2 moved = WALL_IN_CELL + vec2(iTime * 0.25, 0.0) - iMouse.xy * toCells;
  vec2 origin = WALL_CELL + floor(moved);
  vec2 fragment = floor(fragCoord) - floor(0.5 * iResolution.xy);
  fragColor = vec4(wallPixel(WALL_VIEW, origin, moved - floor(moved), fragment, toCells, WALL_SAMPLES, w, s), 1.0);
#ifdef WALL_OPENINGS
  // A hole shows WALL_HOLE_COLOR: decided at the pixel's centre, as the core's brickAt there says.
  if (wallBrickAt(origin, moved - floor(moved) + (fragment + 0.5) * toCells, w).kind == 1.0) fragColor = vec4(WALL_HOLE_COLOR, 1.0);
#endif
}
