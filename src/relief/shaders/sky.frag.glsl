#version 450 core
// The background: the sky (lighting.glsl), with the atmosphere from the ground or from space alike.
#include "lighting.glsl"

in vec2 v_ndc;
out vec4 out_colour;

void main() {
  vec4 far_point = frame.inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 direction = normalize(far_point.xyz / far_point.w - frame.eye);
  out_colour = display(background_radiance(direction) + sun_disc(direction), 1.0);
}
