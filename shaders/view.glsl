// The renderer's fragment shader: view WALL_VIEW of the wall, WALL_SAMPLES per pixel
// (Table 1). The renderer defines WALL_VIEW, WALL_SAMPLES and WALL_DAPPING_KIND, one
// program each: constants let every unused path compile away.
precision highp float;
precision highp int;
#include <shading>

uniform vec2 u_origin;  // integer cell origin of the view
uniform vec2 u_offset;  // cells from the origin to the canvas's bottom-left corner
uniform vec2 u_scale;   // cells per drawing-buffer pixel, on each axis
uniform vec3 u_params;  // seed, colors, maxLine (0: no limit)
out vec4 outColor;

void main() {
  WallParams w = WallParams(u_params.x, u_params.y, u_params.z);
#if WALL_SAMPLES == 1
  // No loop at all for one sample: a loop around this much code costs SwiftShader twice.
  vec2 local = u_offset + (floor(gl_FragCoord.xy) + 0.5) * u_scale;
  outColor = vec4(wallView(WALL_VIEW, u_origin, local, w, u_scale.x), 1.0);
#else
  vec3 sum = vec3(0.0);
  for (int s = 0; s < WALL_SAMPLES; s++) {
    vec2 local = u_offset + (floor(gl_FragCoord.xy) + wallSampleOffset(s)) * u_scale;
    sum += wallView(WALL_VIEW, u_origin, local, w, u_scale.x);
  }
  outColor = vec4(sum / float(WALL_SAMPLES), 1.0);
#endif
}
