#include "relief/core/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "relief/core/error.hpp"

namespace relief {

Mesh make_cylinder(float radius, float height, int sides) {
  if (sides < 3 || sides > 1024)
    throw Error("cylinder sides " + std::to_string(sides) + " is outside [3, 1024]");
  Mesh mesh;
  const auto n = static_cast<std::uint32_t>(sides);
  for (int k = 0; k <= sides; ++k) {
    const float angle =
        2.0f * std::numbers::pi_v<float> * static_cast<float>(k % sides) / static_cast<float>(sides);
    const glm::vec3 out(std::cos(angle), 0.0f, -std::sin(angle));
    const float u = static_cast<float>(k) / static_cast<float>(sides);
    mesh.vertices.push_back({out * radius, out, {u, 0.0f}});
    mesh.vertices.push_back({out * radius + glm::vec3(0.0f, height, 0.0f), out, {u, 1.0f}});
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t a = 2 * k, b = 2 * k + 1, c = 2 * k + 2, d = 2 * k + 3;
    mesh.indices.insert(mesh.indices.end(), {a, c, d, a, d, b});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap == 0 ? 0.0f : height;
    const glm::vec3 normal(0.0f, cap == 0 ? -1.0f : 1.0f, 0.0f);
    const auto centre = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({{0.0f, y, 0.0f}, normal, {0.5f, 0.5f}});
    for (int k = 0; k < sides; ++k) {
      const float angle =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(sides);
      mesh.vertices.push_back({{radius * std::cos(angle), y, -radius * std::sin(angle)},
                               normal,
                               {0.5f + 0.5f * std::cos(angle), 0.5f + 0.5f * std::sin(angle)}});
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = centre + 1 + k, b = centre + 1 + (k + 1) % n;
      if (cap == 0) {
        mesh.indices.insert(mesh.indices.end(), {centre, b, a});
      } else {
        mesh.indices.insert(mesh.indices.end(), {centre, a, b});
      }
    }
  }
  return mesh;
}

Mesh make_icosphere(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 7)
    throw Error("sphere subdivisions " + std::to_string(subdivisions) + " is outside [0, 7]");
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& p : points) p = glm::normalize(p);
  std::vector<std::uint32_t> faces = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                      4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                      6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middles;
    auto middle = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = middles.find(key);
      if (found != middles.end()) return found->second;
      points.push_back(glm::normalize(points[a] + points[b]));
      const auto index = static_cast<std::uint32_t>(points.size() - 1);
      middles.emplace(key, index);
      return index;
    };
    std::vector<std::uint32_t> next;
    for (std::size_t f = 0; f < faces.size(); f += 3) {
      const std::uint32_t a = faces[f], b = faces[f + 1], c = faces[f + 2];
      const std::uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    faces = std::move(next);
  }
  Mesh mesh;
  for (const glm::vec3& p : points) {
    const float u = 0.5f + std::atan2(p.x, -p.z) / (2.0f * std::numbers::pi_v<float>);
    const float v = 0.5f + std::asin(std::fmax(-1.0f, std::fmin(1.0f, p.y))) / std::numbers::pi_v<float>;
    mesh.vertices.push_back({p, p, {u, v}});
  }
  mesh.indices = std::move(faces);
  return mesh;
}

Mesh make_box(float width, float height, float depth) {
  Mesh mesh;
  const glm::vec3 half(width * 0.5f, height * 0.5f, depth * 0.5f);
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // Two axes across the face, right-handed with the normal so the face winds counter-clockwise.
    const glm::vec3 u =
        std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const float us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 p = (n + u * us[k] + v * vs[k]) * half;
      mesh.vertices.push_back({p, n, {0.5f + 0.5f * us[k], 0.5f + 0.5f * vs[k]}});
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

}  // namespace relief
