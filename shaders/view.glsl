// The renderer's fragment shader: view `u_mode` of the wall, u_samples per pixel (Table 1).
precision highp float;
precision highp int;
#include <shading>

uniform vec2 u_origin;  // integer cell origin of the view
uniform vec2 u_offset;  // cells from the origin to the canvas's bottom-left corner
uniform float u_scale;  // cells per pixel
uniform vec3 u_params;  // seed, colors, maxLine (0: no limit)
uniform int u_mode;
uniform int u_samples;  // 1 to 32
out vec4 outColor;

void main() {
  WallParams w = WallParams(u_params.x, u_params.y, u_params.z);
  vec3 sum = vec3(0.0);
  for (int s = 0; s < 32; s++) {
    if (s >= u_samples) break;
    vec2 local = u_offset + (floor(gl_FragCoord.xy) + wallSampleOffset(s)) * u_scale;
    sum += wallView(u_mode, u_origin, local, w, u_scale);
  }
  outColor = vec4(sum / float(u_samples), 1.0);
}
