#version 450 core
// Mesh surfaces: a base colour or a solid (3D-noise) material in object space, lit by the sun and the
// sky, two-sided where asked (leaf cards). Defines choose the kind: RELIEF_TEXTURED 1 (billboards: the
// picture holds the lit colour, its alpha cuts the outline), RELIEF_TWO_SIDED 1, RELIEF_MATERIAL
// (materials.glsl; -1: the base colour).
#define RELIEF_OCTAVES 1
#define RELIEF_BASIS 2
#include "lighting.glsl"
#include "noise.glsl"
#include "materials.glsl"
#include "air_in.glsl"
in vec3 v_relative;
in vec3 v_normal;
in vec3 v_object;
in vec2 v_uv;
flat in vec2 v_light;  // the terrain's shadow and occlusion at the instance's base (mesh.vert.glsl)
out vec4 out_colour;
uniform vec3 u_base_colour;
layout(binding = 3) uniform sampler2D u_picture;

void main() {
#if RELIEF_TEXTURED
  vec4 picture = texture(u_picture, v_uv);
  if (picture.a < 0.5) discard;
  // The picture holds the tree lit by the sun: in the terrain's shadow the sky's light alone is left.
  vec3 lit = albedo_from_display(picture.rgb) * mix(0.3, 1.0, v_light.x) * (0.5 + 0.5 * v_light.y);
  out_colour = display(through_air(lit, vertex_air()), 1.0);
#else
  vec3 normal = normalize(v_normal);
#if RELIEF_TWO_SIDED
  if (!gl_FrontFacing) normal = -normal;
#endif
#if RELIEF_MATERIAL >= 0
  vec3 base = relief_solid_texture(v_object);
#else
  vec3 base = u_base_colour;
#endif
  float diffuse = max(dot(normal, frame.sun_direction), 0.0) * v_light.x;
#if RELIEF_ATMOSPHERE
  vec3 colour = albedo_from_display(base) / 3.14159265 *
                (vertex_air().sun * diffuse + sky_light() * (0.6 + 0.4 * normal.y) * v_light.y * (frame.ambient / 0.22));
#else
  vec3 sky = mix(sky_horizon, sky_zenith, 0.5 + 0.5 * normal.y);
  vec3 colour = base * (sun_colour * diffuse * (1.0 - frame.ambient) + sky * frame.ambient * 1.4 * v_light.y);
#endif
  out_colour = display(through_air(colour, vertex_air()), 1.0);
#endif
}
