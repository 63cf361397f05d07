// The renderer's fragment shader: view WALL_VIEW of the wall, WALL_SAMPLES per pixel
// (Table 1). The renderer defines WALL_VIEW, WALL_SAMPLES, WALL_DAPPING_KIND and
// WALL_FEATURES, one program each: constants let every unused path compile away.
// WALL_PER_SAMPLE 1 picks the reference loop (a query per sample; tests and bench).
precision highp float;
precision highp int;
// The user maps surface.glsl reads when the renderer defines them.
#ifdef WALL_TONE_MAP
uniform sampler2D wallToneMap;
uniform float wallToneMapCells;
#endif
#ifdef WALL_STAMP_MAP
uniform sampler2D wallStampMap;
#endif
// A tileable wall's edge colours, which tiling.glsl reads instead of solving.
#ifdef WALL_EDGE_MAP
uniform highp usampler2D wallEdgeMap;
uniform vec2 wallEdgeBlocks;
#endif
// The openings' table (src/library/openings.ts), which brick.glsl reads.
#ifdef WALL_OPENINGS
uniform highp sampler2D wallOpenings;
uniform int wallOpeningMask;
uniform vec4 u_holeColor; // what a hole shows, premultiplied: (0, 0, 0, 0) lets the page through
#endif
#include <shading>

uniform vec2 u_origin;  // integer cell origin of the view
uniform vec2 u_offset;  // cells from the origin to the picture's centre pixel corner
uniform vec2 u_scale;   // cells per drawing-buffer pixel, on each axis
uniform vec2 u_pixel;   // this buffer's bottom-left pixel, counted from the picture's centre (an integer)
uniform vec3 u_params;  // seed, colors, maxLine (0: no limit)
uniform vec4 u_shading[WALL_SHADING_SLOTS]; // packShading (core/shading.ts)
out vec4 outColor;

void main() {
  WallParams w = WallParams(u_params.x, u_params.y, u_params.z);
  WallShading s = wallShadingFromSlots(u_shading);
  // Integers all along: a pixel gets the same position whichever tile of a big picture
  // it is drawn in (docs/PLAYGROUND.md, tiled export).
  vec2 fragment = floor(gl_FragCoord.xy) + u_pixel;
#if WALL_SAMPLES == 1 && defined(WALL_OPENINGS)
  // One sample, at the pixel's centre (wallSampleOffset(0) is 0.5): its brick says
  // whether the pixel is a hole, so the hole costs no second query (wallView's steps).
  vec2 p = u_offset + (fragment + wallSampleOffset(0)) * u_scale;
  WallBrick k = wallBrickAt(u_origin, p, w);
  outColor = WALL_VIEW == WALL_VIEW_ORIENTATION || WALL_VIEW == WALL_VIEW_STRUCTURE ? vec4(wallView(WALL_VIEW, u_origin, p, w, s, u_scale), 1.0) : vec4(wallFacetView(WALL_VIEW, wallFacet(k, p, s, u_scale), p, s, u_scale), 1.0);
  if (k.kind == 1.0) outColor = u_holeColor;
#elif WALL_SAMPLES == 1
  // No loop at all for one sample: a loop around this much code costs SwiftShader twice.
  outColor = vec4(wallView(WALL_VIEW, u_origin, u_offset + (fragment + wallSampleOffset(0)) * u_scale, w, s, u_scale), 1.0);
#elif defined(WALL_PER_SAMPLE) && WALL_PER_SAMPLE == 1
  outColor = vec4(wallPixelPerSample(WALL_VIEW, u_origin, u_offset, fragment, u_scale, WALL_SAMPLES, w, s), 1.0);
#else
  outColor = vec4(wallPixel(WALL_VIEW, u_origin, u_offset, fragment, u_scale, WALL_SAMPLES, w, s), 1.0);
#endif
#if WALL_SAMPLES > 1 && defined(WALL_OPENINGS)
  // A hole shows what lies behind the wall: decided at the pixel's centre, as the core's
  // brickAt there says (docs/OPENINGS.md).
  if (wallBrickAt(u_origin, u_offset + (fragment + 0.5) * u_scale, w).kind == 1.0) outColor = u_holeColor;
#endif
}
