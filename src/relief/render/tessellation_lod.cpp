#include "relief/render/tessellation_lod.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace relief::render {

float tessellation_edge_level(const glm::vec3& a, const glm::vec3& b, const glm::vec3& eye,
                              const TessellationRule& rule) {
  const glm::vec3 middle = (a + b) * 0.5f;
  const float size = glm::length(b - a);
  const float distance = std::max(glm::length(middle - eye), size * 0.5f);
  const float sphere_pixels = size / distance * rule.pixels_per_radian;
  const glm::vec4 clip_a = rule.view_projection * glm::vec4(a, 1.0f),
                  clip_b = rule.view_projection * glm::vec4(b, 1.0f);
  float pixels = sphere_pixels;
  if (clip_a.w > 0.0f && clip_b.w > 0.0f) {
    const glm::vec2 on_screen =
        (glm::vec2(clip_a) / clip_a.w - glm::vec2(clip_b) / clip_b.w) * 0.5f * rule.viewport_px;
    pixels = std::max(glm::length(on_screen), tessellation_sphere_floor * sphere_pixels);
  }
  return std::clamp(pixels / rule.target_edge_px, 1.0f, rule.max_level);
}

std::array<glm::vec4, 6> frustum_planes(const glm::mat4& m) {
  // Gribb and Hartmann: clip-space -w <= x, y, z <= w, as rows of the matrix (glm stores columns).
  auto row = [&m](int i) { return glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  const glm::vec4 w = row(3);
  std::array<glm::vec4, 6> planes = {w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
  for (glm::vec4& plane : planes) plane /= glm::length(glm::vec3(plane));
  return planes;
}

bool box_visible(const glm::vec3& low, const glm::vec3& high, const std::array<glm::vec4, 6>& planes) {
  for (const glm::vec4& p : planes) {
    const glm::vec3 far_corner(p.x >= 0.0f ? high.x : low.x, p.y >= 0.0f ? high.y : low.y,
                               p.z >= 0.0f ? high.z : low.z);
    if (glm::dot(glm::vec3(p), far_corner) + p.w < 0.0f) return false;
  }
  return true;
}

int patches_per_draw(int max_level) {
  const int even = std::max(max_level, 1) + (std::max(max_level, 1) & 1);
  return std::max(1, 65536 / ((even + 1) * (even + 1)));
}

PatchDraws patch_draws(int patch_count, int vertices_per_patch, int max_level) {
  PatchDraws draws;
  const int step = patches_per_draw(max_level);
  for (int first = 0; first < patch_count; first += step) {
    draws.first.push_back(first * vertices_per_patch);
    draws.count.push_back(std::min(step, patch_count - first) * vertices_per_patch);
  }
  return draws;
}

}  // namespace relief::render
