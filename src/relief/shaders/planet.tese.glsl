#version 450 core
#include "planet_common.glsl"
layout(quads, fractional_even_spacing, cw) in;
in vec2 tc_uv[];
patch in int tc_face;
uniform mat4 u_view_projection;
out vec3 v_relative;
out vec2 v_uv;
flat out int v_face;

void main() {
  vec2 t = gl_TessCoord.xy;
  vec2 uv = mix(mix(tc_uv[0], tc_uv[1], t.x), mix(tc_uv[3], tc_uv[2], t.x), t.y);
  float ground;
  vec3 direction;
  v_relative = planet_point(tc_face, uv, ground, direction);
  v_uv = uv;
  v_face = tc_face;
  gl_Position = u_view_projection * vec4(v_relative, 1.0);
}
