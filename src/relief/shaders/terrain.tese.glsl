#version 450 core
// Places each tessellated vertex by bilinear interpolation of the patch corners in grid units (so a
// shared edge gives both patches the same points) and lifts it by the height map.
#include "terrain_common.glsl"
#include "air_out.glsl"
#include "air_patch_in.glsl"

layout(quads, fractional_even_spacing, cw) in;
in vec2 tc_grid[];
patch in float tc_level;
out vec3 v_world;
out float v_level;

void main() {
  vec2 u = gl_TessCoord.xy;
  vec2 grid = mix(mix(tc_grid[0], tc_grid[1], u.x), mix(tc_grid[3], tc_grid[2], u.x), u.y);
  vec2 world_xz = u_origin + grid * u_extent;
  float height = textureLod(u_heightmap, heightmap_uv(world_xz), 0.0).r * frame.height_scale;
  v_world = vec3(world_xz.x, height, world_xz.y);
  v_level = tc_level;
  pass_patch_air(u);
  gl_Position = frame.view_projection * vec4(v_world, 1.0);
}
