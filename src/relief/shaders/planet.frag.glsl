#version 450 core
// The planet's surface: normals from neighbouring samples on the sphere, ground colours by height and
// slope, polar ice by latitude, the ocean below sea level, and the atmosphere's blue towards the limb.
#include "terrain_common.glsl"
#include "ground.glsl"
#include "planet_common.glsl"
#include "planet_shading.glsl"
in vec3 v_relative;
in vec2 v_uv;
flat in int v_face;
out vec4 out_colour;

vec3 surface(int face, vec2 uv) {
  vec3 direction = relief_cube_to_sphere(relief_cube_point(face, uv));
  return direction * (u_radius + face_height(face, uv) * u_planet_height_scale);  // centre-relative
}

void main() {
  float step = 2.0 / float(textureSize(u_faces, 0).x - 1);
  vec2 du = vec2(step, 0.0), dv = vec2(0.0, step);
  vec3 up = relief_cube_to_sphere(relief_cube_point(v_face, v_uv));
  vec3 normal = normalize(cross(surface(v_face, v_uv + du) - surface(v_face, v_uv - du),
                                surface(v_face, v_uv + dv) - surface(v_face, v_uv - dv)));
  if (dot(normal, up) < 0.0) normal = -normal;
  out_colour = vec4(planet_colour(normal, up, face_height(v_face, v_uv), normalize(-v_relative)), 1.0);
}
