#version 450 core
// The level rule of tessellation.glsl on a tiled surface's patches (eye-relative, so the eye is the
// origin) and, where RELIEF_CULL is 1, culling: flat tiles against the frustum by their box; sphere
// tiles by a bounding sphere against the frustum and the horizon (patches hidden behind the planet's
// bulk, e.g. its far side seen from the ground).
#include "surface_common.glsl"
#include "tessellation.glsl"
#include "patch_levels.glsl"
#include "lighting.glsl"
#include "air_patch_out.glsl"

layout(vertices = 4) out;
in vec2 vs_grid[];
flat in int vs_tile[];
out vec2 tc_grid[];
patch out int tc_tile;
patch out float tc_level;  // the largest outer level, for the level overlay

#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
uniform vec3 u_centre;            // the planet's centre relative to the eye
uniform float u_occluder_radius;  // a sphere inside all terrain: nothing behind it can be seen

// A sphere (centre c, radius r) whose every point hides behind the occluder: the segment from the eye
// to c passes within u_occluder_radius - r of the planet's centre, so the segment to any point within r
// of c passes within u_occluder_radius.
bool behind_horizon(vec3 c, float r) {
  float t = clamp(dot(u_centre, c) / max(dot(c, c), 1e-30), 0.0, 1.0);
  return length(t * c - u_centre) < u_occluder_radius - r;
}

bool outside_frustum(vec3 c, float r) {
  for (int i = 0; i < 6; ++i)
    if (dot(frame.frustum[i].xyz, c) + frame.frustum[i].w < -r) return true;
  return false;
}

// The patch's bounding sphere: around its middle, at the middle of the tile's height range, wide enough
// for the corners, the arc's bulge between them, the height range and the skirt.
bool patch_hidden(SurfaceTile tile, SurfacePoint p[4]) {
  SurfacePoint middle = surface_point(tile, (vs_grid[0] + vs_grid[2]) * 0.5, 0.0, false);
  vec2 range = slot_range[int(tile.origin_size_layer.w)];
#if RELIEF_WATER
  range = max(range, vec2(frame.sea_level));
#endif
  range *= frame.height_scale;
  float middle_lift = (range.x + range.y) * 0.5 - surface_height(middle.ground) * frame.height_scale;
  vec3 centre = middle.relative + middle.up * middle_lift;
  float spread = 0.0;
  for (int i = 0; i < 4; ++i) {
    float lift = (range.x + range.y) * 0.5 - surface_height(p[i].ground) * frame.height_scale;
    spread = max(spread, length(p[i].relative + p[i].up * lift - centre));
  }
  float radius = spread * 1.02 + spread * spread / u_radius + (range.y - range.x) * 0.5 + tile.anchor_skirt.w + 1.0;
  return outside_frustum(centre, radius) || behind_horizon(centre, radius);
}
#else
// The patch's box: its corners' x and z, the tile's height range lowered by the skirt.
bool patch_hidden(SurfaceTile tile, SurfacePoint p[4]) {
  vec2 range = slot_range[int(tile.origin_size_layer.w)];
#if RELIEF_WATER
  float bottom = min(range.x, frame.sea_level) * frame.height_scale - tile.anchor_skirt.w;
#else
  float bottom = range.x * frame.height_scale - tile.anchor_skirt.w;
#endif
  float top = surface_height(range.y) * frame.height_scale;
  vec3 low = vec3(min(p[0].relative.x, p[2].relative.x), min(bottom, top) - frame.eye_height, min(p[0].relative.z, p[2].relative.z));
  vec3 high = vec3(max(p[0].relative.x, p[2].relative.x), max(bottom, top) - frame.eye_height, max(p[0].relative.z, p[2].relative.z));
  return !relief_box_visible(low, high, frame.frustum);
}
#endif

void main() {
  tc_grid[gl_InvocationID] = vs_grid[gl_InvocationID];
  pass_corner_air(surface_point(tiles[vs_tile[gl_InvocationID]], vs_grid[gl_InvocationID], 0.0, false).relative);
  if (gl_InvocationID != 0) return;
  tc_tile = vs_tile[0];
  SurfaceTile tile = tiles[tc_tile];
  SurfacePoint p[4];
  for (int i = 0; i < 4; ++i) p[i] = surface_point(tile, vs_grid[i], 0.0, false);
#if RELIEF_CULL
  if (patch_hidden(tile, p)) {
    relief_drop_patch();
    tc_level = 0.0;
    return;
  }
#endif
  tc_level = relief_set_patch_levels(p[0].relative, p[1].relative, p[2].relative, p[3].relative, vec3(0.0));
}
