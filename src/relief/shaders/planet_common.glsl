// The planet pass (render/planet_renderer.cpp): six cube faces of heights in an R32F array texture,
// drawn relative to the eye (the planet's centre is at u_centre, metres from the eye).
#include "cube_sphere.glsl"
layout(binding = 4) uniform sampler2DArray u_faces;
uniform vec3 u_centre;
uniform float u_radius;
uniform float u_planet_height_scale;
uniform float u_planet_sea_level;
uniform bool u_planet_water;

vec3 face_texcoord(int face, vec2 uv) {
  float size = float(textureSize(u_faces, 0).x);
  return vec3(((uv * 0.5 + 0.5) * (size - 1.0) + 0.5) / size, float(face));
}
float face_height(int face, vec2 uv) { return textureLod(u_faces, face_texcoord(face, uv), 0.0).r; }

// The surface point of face coordinates (u, v), relative to the eye: the sea lifts the surface to sea level.
vec3 planet_point(int face, vec2 uv, out float ground, out vec3 direction) {
  direction = relief_cube_to_sphere(relief_cube_point(face, uv));
  ground = face_height(face, uv);
  float h = u_planet_water ? max(ground, u_planet_sea_level) : ground;
  return u_centre + direction * (u_radius + h * u_planet_height_scale);
}
