#version 450 core
// The grid: one vertex per (i, j) of an N x N lattice over the world window, lifted by the height map.
#include "terrain_common.glsl"
#include "air_out.glsl"

layout(location = 0) in vec2 a_grid;  // (i, j) / (N - 1), in [0, 1]


out vec3 v_world;

void main() {
  vec2 world_xz = u_origin + a_grid * u_extent;
  float height = textureLod(u_heightmap, heightmap_uv(world_xz), 0.0).r * frame.height_scale;
  v_world = vec3(world_xz.x, height, world_xz.y);
  pass_air(v_world - frame.eye);
  gl_Position = frame.view_projection * vec4(v_world, 1.0);
}
