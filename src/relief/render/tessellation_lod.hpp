#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace relief::render {

// The CPU mirror of src/relief/shaders/tessellation.glsl: the level of a patch edge and the frustum test
// of a patch's box, operation for operation, so tests can check the rules without reading the GPU.
struct TessellationRule {
  float pixels_per_radian = 1.0f;  // viewport height / (2 tan(fov / 2))
  float target_edge_px = 8.0f;     // wanted on-screen length of a tessellated edge
  float max_level = 64.0f;
  glm::mat4 view_projection{1.0f};
  glm::vec2 viewport_px{1.0f, 1.0f};
};

// The share of the edge's size as a sphere that its projected length never falls below.
inline constexpr float tessellation_sphere_floor = 0.25f;

// The edge's length on screen (both ends projected), at least tessellation_sphere_floor of its size as
// a sphere of its length around its midpoint (alone where an end is behind the eye), in pixels over
// the target, in [1, max_level]. Symmetric in a and b.
float tessellation_edge_level(const glm::vec3& a, const glm::vec3& b, const glm::vec3& eye,
                              const TessellationRule& rule);

// The six planes (left, right, bottom, top, near, far) of the frustum of an OpenGL view-projection
// matrix, each as (n, d) with n . p + d >= 0 inside.
std::array<glm::vec4, 6> frustum_planes(const glm::mat4& view_projection);

// False when the axis-aligned box lies wholly outside one plane.
bool box_visible(const glm::vec3& low, const glm::vec3& high, const std::array<glm::vec4, 6>& planes);

// Mesa's draw module (llvmpipe, softpipe) numbers the vertices that all the quad patches of one draw
// tessellate into with 16 bits (draw_tess.c: uint16_t elts = vert_start + index, vert_start summed over
// the draw's patches): past 65536 the indices wrap round to earlier patches' vertices, so close up, where
// many patches reach high levels, near patches vanish into stretched triangles. A patch makes at most
// (L + 1)^2 vertices, L the largest level rounded up to even (fractional_even_spacing); this many
// patches per draw stay below 65536 whatever the levels. At least 1.
int patches_per_draw(int max_level);

// Draws of at most patches_per_draw(max_level) patches of `vertices_per_patch` vertices covering
// patches [0, patch_count), for glMultiDrawArrays or one glDraw*Instanced per entry.
struct PatchDraws {
  std::vector<int> first;  // first vertex
  std::vector<int> count;  // vertices
};
PatchDraws patch_draws(int patch_count, int vertices_per_patch, int max_level);

}  // namespace relief::render
