#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace relief {

struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit length
  glm::vec2 uv{0.0f};
};

// An indexed triangle mesh, counter-clockwise seen from outside.
struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t triangles() const { return indices.size() / 3; }
  void append(const Mesh& other) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (std::uint32_t index : other.indices) indices.push_back(base + index);
  }
};

}  // namespace relief

namespace relief {

// A closed cylinder on the y axis from y = 0 to `height`: `sides` quads around (u around, v up) and
// two caps, normals outward.
Mesh make_cylinder(float radius, float height, int sides);
// A unit-radius sphere from an icosahedron split `subdivisions` times (20 * 4^n triangles), centred at
// the origin, vertices shared (the mesh is closed), normals outward.
Mesh make_icosphere(int subdivisions);
// A box centred at the origin, each face with its own four vertices.
Mesh make_box(float width, float height, float depth);

}  // namespace relief
