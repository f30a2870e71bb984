// The level-of-detail rule of the tessellated terrain, mirrored on the CPU by render/tessellation_lod.cpp
// (the tests hold them together). An edge's level is its projected size in pixels over the target edge
// length: the edge seen as a sphere of its length around its midpoint, at that midpoint's distance from
// the eye. Midpoint and length do not depend on the order of the endpoints, so the two patches sharing
// an edge compute the same level and the edge has the same vertices on both sides: no cracks. The rule's
// values (pixels per radian, target edge, level limit) come from the frame block.
#include "frame_block.glsl"

float relief_edge_level(vec3 a, vec3 b, vec3 eye) {
  vec3 middle = (a + b) * 0.5;
  float size = length(b - a);
  float distance = max(length(middle - eye), size * 0.5);  // the sphere may contain the eye
  float pixels = size / distance * frame.pixels_per_radian;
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
