#version 450 core
// Mesh surfaces: a base colour or a solid (3D-noise) material in object space, lit by the sun and the
// sky, two-sided where asked (leaf cards).
#define RELIEF_OCTAVES 1
#define RELIEF_BASIS 2
#include "terrain_common.glsl"
#include "noise.glsl"
#include "materials.glsl"
in vec3 v_relative;
in vec3 v_normal;
in vec3 v_object;
in vec2 v_uv;
out vec4 out_colour;
uniform vec3 u_base_colour;
uniform bool u_two_sided;
uniform bool u_textured;  // billboards: the picture holds the lit colour; alpha cuts the outline
layout(binding = 3) uniform sampler2D u_picture;

void main() {
  if (u_textured) {
    vec4 picture = texture(u_picture, v_uv);
    if (picture.a < 0.5) discard;
    out_colour = vec4(apply_fog(picture.rgb, v_relative), 1.0);
    return;
  }
  vec3 normal = normalize(v_normal);
  if (u_two_sided && !gl_FrontFacing) normal = -normal;
  vec3 base = u_material >= 0 ? relief_solid_texture(v_object) : u_base_colour;
  float diffuse = max(dot(normal, u_sun_direction), 0.0);
  vec3 sky_light = mix(sky_horizon, sky_zenith, 0.5 + 0.5 * normal.y);
  vec3 colour = base * (sun_colour * diffuse * (1.0 - u_ambient) + sky_light * u_ambient * 1.4);
  out_colour = vec4(apply_fog(colour, v_relative), 1.0);
}
