#version 450 core
#include "terrain_common.glsl"
#include "ground.glsl"
uniform float u_planet_sea_level;
uniform bool u_planet_water;
#include "planet_shading.glsl"
in vec3 v_relative;
in vec3 v_up;
in vec3 v_normal;
in float v_ground;
out vec4 out_colour;

void main() {
  if (u_wireframe != 0) {
    out_colour = vec4(0.05, 0.05, 0.05, 1.0);
    return;
  }
  vec3 colour = planet_colour(normalize(v_normal), normalize(v_up), v_ground, normalize(-v_relative));
  out_colour = vec4(apply_fog(colour, v_relative), 1.0);
}
