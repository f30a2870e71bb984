#version 450 core
// A flat quad at sea level over the world window.
#include "terrain_common.glsl"
#include "air_out.glsl"

layout(location = 0) in vec2 a_grid;
out vec3 v_world;

void main() {
  vec2 world_xz = u_origin + a_grid * u_extent;
  v_world = vec3(world_xz.x, frame.sea_level * frame.height_scale, world_xz.y);
  pass_air(v_world - frame.eye);
  gl_Position = frame.view_projection * vec4(v_world, 1.0);
}
