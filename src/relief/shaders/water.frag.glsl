#version 450 core
// Water coloured by depth (from the height map), with Fresnel reflection of the sky and a sun glint.
#include "terrain_common.glsl"
#include "air_in.glsl"

in vec3 v_world;
out vec4 out_colour;

void main() {
  float ground = terrain_height(heightmap_uv(v_world.xz));
  float depth = max(v_world.y - ground, 0.0) / max(frame.height_scale, 1e-6);
  vec3 shallow = vec3(0.10, 0.42, 0.46);
  vec3 deep = vec3(0.02, 0.10, 0.22);
  vec3 body = mix(shallow, deep, 1.0 - exp(-depth / 40.0));
  vec3 view = normalize(frame.eye - v_world);
  float fresnel = 0.02 + 0.98 * pow(1.0 - max(view.y, 0.0), 5.0);
  Air air = vertex_air();
  vec3 colour = water_surface(body, view, vec3(0.0, 1.0, 0.0), air.sun);
  float alpha = clamp(0.55 + depth / 30.0, 0.0, 0.97);
  out_colour = display(through_air(colour, air), mix(alpha, 1.0, fresnel));
}
