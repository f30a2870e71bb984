#version 450 core
// Mesh surfaces: a base colour lit by the sun and the sky, two-sided where asked (leaf cards).
#include "terrain_common.glsl"
in vec3 v_relative;
in vec3 v_normal;
in vec3 v_object;
in vec2 v_uv;
out vec4 out_colour;
uniform vec3 u_base_colour;
uniform bool u_two_sided;

void main() {
  vec3 normal = normalize(v_normal);
  if (u_two_sided && !gl_FrontFacing) normal = -normal;
  float diffuse = max(dot(normal, u_sun_direction), 0.0);
  vec3 sky_light = mix(sky_horizon, sky_zenith, 0.5 + 0.5 * normal.y);
  vec3 colour = u_base_colour * (sun_colour * diffuse * (1.0 - u_ambient) + sky_light * u_ambient * 1.4);
  out_colour = vec4(apply_fog(colour, v_relative), 1.0);
}
