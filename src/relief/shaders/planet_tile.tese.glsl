#version 450 core
#include "cube_sphere.glsl"
#include "planet_tile_common.glsl"
layout(quads, fractional_even_spacing, cw) in;
in vec2 tc_grid[];
patch in int tc_tile;
uniform mat4 u_view_projection;
out vec3 v_relative;
out vec3 v_up;
out vec3 v_tangent_u;  // metres per sample: the fragment shader makes the normal from them and the heights
out vec3 v_tangent_v;
out vec3 v_tile;
out float v_ground;

void main() {
  vec2 t = gl_TessCoord.xy;
  vec2 g = mix(mix(tc_grid[0], tc_grid[1], t.x), mix(tc_grid[3], tc_grid[2], t.x), t.y);
  PlanetTile tile = planet_tiles[tc_tile];
  bool skirt = g != clamp(g, 0.0, 1.0);
  PlanetPoint point = planet_tile_point(tile, g, skirt ? -tile.anchor_skirt.w : 0.0, true);
  v_relative = point.relative;
  v_up = point.up;
  v_tangent_u = point.tangent_u;
  v_tangent_v = point.tangent_v;
  v_tile = tile_uv(clamp(g, 0.0, 1.0), tile.origin_size_layer.w);
  v_ground = point.ground;
  gl_Position = u_view_projection * vec4(v_relative, 1.0);
}
