// stochastic-wall for ShaderToy: procedural Wang-tile walls (Derouet-Jourdan, Salvati,
// Jonchier 2017), bit-exact with the TypeScript core. Drag to pan.
#define WALL_VIEW WALL_VIEW_SHADED // or WALL_VIEW_ORIENTATION, _STRUCTURE, _BRICKS, _UV, _DISTANCE
#define WALL_SEED 0.0
#define WALL_COLORS 4.0
#define WALL_MAX_LINE 2.0 // an integer >= 1, or WALL_NO_LIMIT
#define WALL_PIXELS_PER_CELL 32.0
#include <shading>

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  WallParams w = WallParams(WALL_SEED, WALL_COLORS, WALL_MAX_LINE);
  // Pan with the mouse and drift slowly with time; origin + local keeps it exact.
  vec2 centre = vec2(iTime * 0.25, 0.0) - iMouse.xy / WALL_PIXELS_PER_CELL;
  vec2 origin = floor(centre);
  vec2 local = (centre - origin) + (fragCoord - 0.5 * iResolution.xy) / WALL_PIXELS_PER_CELL;
  fragColor = vec4(wallView(WALL_VIEW, origin, local, w, 1.0 / WALL_PIXELS_PER_CELL), 1.0);
}
