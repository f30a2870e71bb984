// The level-of-detail rule of the tessellated terrain, mirrored on the CPU by render/tessellation_lod.cpp
// (the tests hold them together). An edge's level is its length on screen in pixels over the target
// edge length: the distance between its two ends projected by the frame's view-projection, so an edge
// seen end-on (the ground far ahead of a low eye) gets few vertices and grazing views are not filled
// with thin triangles. It never falls below a quarter of the edge's size as a sphere of its length
// around its midpoint (what the rule was before), which keeps detail on silhouettes, nor is it used
// where an end lies behind the eye (there the sphere's size is). Both measures depend on the two ends
// alone, not their order, so the two patches sharing an edge compute the same level and the edge has
// the same vertices on both sides: no cracks. The rule's values come from the frame block.
#include "frame_block.glsl"

const float relief_sphere_floor = 0.25;

float relief_edge_level(vec3 a, vec3 b, vec3 eye) {
  vec3 middle = (a + b) * 0.5;
  float size = length(b - a);
  float distance = max(length(middle - eye), size * 0.5);  // the sphere may contain the eye
  float sphere_pixels = size / distance * frame.pixels_per_radian;
  vec4 clip_a = frame.view_projection * vec4(a, 1.0), clip_b = frame.view_projection * vec4(b, 1.0);
  float pixels = sphere_pixels;
  if (clip_a.w > 0.0 && clip_b.w > 0.0) {
    vec2 on_screen = (clip_a.xy / clip_a.w - clip_b.xy / clip_b.w) * 0.5 * frame.viewport_px;
    pixels = max(length(on_screen), relief_sphere_floor * sphere_pixels);
  }
  return clamp(pixels / frame.target_edge_px, 1.0, frame.max_level);
}

// False when the box lies wholly outside one of the frustum's planes (a.xyz . p + a.w < 0 outside).
bool relief_box_visible(vec3 low, vec3 high, vec4 planes[6]) {
  for (int i = 0; i < 6; ++i) {
    vec3 n = planes[i].xyz;
    vec3 far_corner = vec3(n.x >= 0.0 ? high.x : low.x, n.y >= 0.0 ? high.y : low.y, n.z >= 0.0 ? high.z : low.z);
    if (dot(n, far_corner) + planes[i].w < 0.0) return false;
  }
  return true;
}
