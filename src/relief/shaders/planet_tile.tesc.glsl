#version 450 core
#include "cube_sphere.glsl"
#include "planet_tile_common.glsl"
#include "tessellation.glsl"
#include "patch_levels.glsl"
layout(vertices = 4) out;
in vec2 vs_grid[];
flat in int vs_tile[];
out vec2 tc_grid[];
patch out int tc_tile;

void main() {
  tc_grid[gl_InvocationID] = vs_grid[gl_InvocationID];
  if (gl_InvocationID != 0) return;
  tc_tile = vs_tile[0];
  PlanetTile tile = planet_tiles[tc_tile];
  vec3 up;
  float ground;
  vec3 c0 = planet_tile_point(tile, vs_grid[0], 0.0, up, ground), c1 = planet_tile_point(tile, vs_grid[1], 0.0, up, ground);
  vec3 c2 = planet_tile_point(tile, vs_grid[2], 0.0, up, ground), c3 = planet_tile_point(tile, vs_grid[3], 0.0, up, ground);
  relief_set_patch_levels(c0, c1, c2, c3, vec3(0.0));  // positions are eye-relative
}
