#version 450 core
#include "cube_sphere.glsl"
#include "planet_tile_common.glsl"
layout(quads, fractional_even_spacing, cw) in;
in vec2 tc_grid[];
patch in int tc_tile;
uniform mat4 u_view_projection;
out vec3 v_relative;
out vec3 v_up;
out vec3 v_normal;
out float v_ground;

void main() {
  vec2 t = gl_TessCoord.xy;
  vec2 g = mix(mix(tc_grid[0], tc_grid[1], t.x), mix(tc_grid[3], tc_grid[2], t.x), t.y);
  PlanetTile tile = planet_tiles[tc_tile];
  bool skirt = g != clamp(g, 0.0, 1.0);
  float ground;
  v_relative = planet_tile_point(tile, g, skirt ? -tile.skirt : 0.0, v_up, ground);
  v_ground = ground;
  // The normal from the neighbouring samples' positions (differences of nearby points: exact enough).
  float e = 1.0 / float(u_tile_samples - 1);
  vec2 inside = clamp(g, 0.0, 1.0);
  vec3 ignored_up;
  float ignored;
  vec3 du = planet_tile_point(tile, inside + vec2(e, 0.0), 0.0, ignored_up, ignored) -
            planet_tile_point(tile, inside - vec2(e, 0.0), 0.0, ignored_up, ignored);
  vec3 dv = planet_tile_point(tile, inside + vec2(0.0, e), 0.0, ignored_up, ignored) -
            planet_tile_point(tile, inside - vec2(0.0, e), 0.0, ignored_up, ignored);
  v_normal = normalize(cross(du, dv));
  if (dot(v_normal, v_up) < 0.0) v_normal = -v_normal;
  gl_Position = u_view_projection * vec4(v_relative, 1.0);
}
