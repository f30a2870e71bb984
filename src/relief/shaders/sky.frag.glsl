#version 450 core
#include "terrain_common.glsl"

uniform mat4 u_inverse_view_projection;
in vec2 v_ndc;
out vec4 out_colour;

void main() {
  vec4 far_point = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 direction = normalize(far_point.xyz / far_point.w - u_eye);
  out_colour = vec4(sky_colour(direction), 1.0);
}
