#version 450 core
// Sets each patch's tessellation from the projected size of its edges (tessellation.glsl) and drops
// the patches outside the view frustum, bounded by their height range (patch_ranges.comp.glsl), where
// RELIEF_CULL is 1.
#include "terrain_common.glsl"
#include "tessellation.glsl"
#include "patch_levels.glsl"
#include "air_patch_out.glsl"

layout(vertices = 4) out;
in vec2 vs_grid[];
flat in int vs_patch[];
out vec2 tc_grid[];
patch out float tc_level;  // the largest outer level, for the level overlay

layout(std430, binding = RELIEF_BUFFER_PATCH_RANGES) readonly buffer PatchRanges { vec2 patch_range[]; };  // min, max metres

vec3 corner_world(vec2 grid) {
  vec2 xz = u_origin + grid * u_extent;
  return vec3(xz.x, textureLod(u_heightmap, heightmap_uv(xz), 0.0).r * frame.height_scale, xz.y);
}

void main() {
  tc_grid[gl_InvocationID] = vs_grid[gl_InvocationID];
  pass_corner_air(corner_world(vs_grid[gl_InvocationID]) - frame.eye);
  if (gl_InvocationID != 0) return;
  // Corners 0 (0, 0), 1 (1, 0), 2 (1, 1), 3 (0, 1) in (u, v); outer level k is the edge u = 0, v = 0,
  // u = 1, v = 1 for k = 0, 1, 2, 3.
  vec3 c0 = corner_world(vs_grid[0]), c1 = corner_world(vs_grid[1]);
  vec3 c2 = corner_world(vs_grid[2]), c3 = corner_world(vs_grid[3]);
#if RELIEF_CULL
  vec2 range = patch_range[vs_patch[0]] * frame.height_scale;
  vec3 low = vec3(min(c0.x, c2.x), min(range.x, range.y), min(c0.z, c2.z));
  vec3 high = vec3(max(c0.x, c2.x), max(range.x, range.y), max(c0.z, c2.z));
  if (!relief_box_visible(low, high, frame.frustum)) {
    relief_drop_patch();
    tc_level = 0.0;
    return;
  }
#endif
  tc_level = relief_set_patch_levels(c0, c1, c2, c3, frame.eye);
}
