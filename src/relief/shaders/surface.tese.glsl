#version 450 core
// Places a tile vertex: inside [0, 1] on the surface; in the skirt ring, on the tile's edge lowered by
// the skirt depth, a curtain that hides the gaps where a tile meets a coarser neighbour.
#include "surface_common.glsl"
#include "lighting.glsl"
#include "air_out.glsl"
#include "air_patch_in.glsl"

layout(quads, fractional_even_spacing, cw) in;
in vec2 tc_grid[];
patch in int tc_tile;
patch in float tc_level;
out vec3 v_relative;  // metres from the eye
out vec3 v_tile;      // tile uv and layer, for normals
out float v_ground;   // the ground's height (metres), below the water surface where there is water
out float v_level;
#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
out vec3 v_up;
out vec3 v_tangent_u;  // metres per sample: the fragment shader makes the normal from them and the heights
out vec3 v_tangent_v;
#else
flat out float v_spacing;  // metres between the tile's samples
#endif

void main() {
  vec2 t = gl_TessCoord.xy;
  vec2 g = mix(mix(tc_grid[0], tc_grid[1], t.x), mix(tc_grid[3], tc_grid[2], t.x), t.y);
  SurfaceTile tile = tiles[tc_tile];
  vec2 inside = clamp(g, 0.0, 1.0);
  bool skirt = g != inside;
  SurfacePoint point = surface_point(tile, g, skirt ? -tile.anchor_skirt.w : 0.0, RELIEF_SURFACE == RELIEF_SURFACE_SPHERE);
  v_relative = point.relative;
  v_tile = tile_uv(inside, tile.origin_size_layer.w);
  v_ground = point.ground;
  v_level = tc_level;
#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
  v_up = point.up;
  v_tangent_u = point.tangent_u;
  v_tangent_v = point.tangent_v;
#else
  v_spacing = tile_spacing(tile);
#endif
  pass_patch_air(t);
  gl_Position = frame.view_projection * vec4(v_relative, 1.0);
}
