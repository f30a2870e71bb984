#include "relief/terrain/boulder.hpp"

#include <cmath>
#include <glm/geometric.hpp>

#include "relief/noise/basis.hpp"

namespace relief::terrain {

Mesh make_boulder(std::uint32_t seed, float radius, int subdivisions, float roughness) {
  Mesh mesh = make_icosphere(subdivisions);
  const std::uint32_t key = noise::seed_key(seed);
  for (MeshVertex& v : mesh.vertices) {
    const glm::vec3 p = v.position;
    float bump = 0.0f, weight = 1.0f, frequency = 0.9f;
    for (int k = 0; k < 4; ++k) {
      const float shift = static_cast<float>(k);
      bump += weight * noise::simplex3(key, p.x * frequency + 7.0f * shift, p.y * frequency,
                                       p.z * frequency - 3.0f * shift);
      weight *= 0.4f;
      frequency *= 2.1f;
    }
    glm::vec3 q = p * (1.0f + roughness * bump);
    q.y = q.y > 0.0f ? q.y * 0.75f : q.y * 0.35f;  // squat, with a flat underside
    v.position = (q + glm::vec3(0.0f, 0.25f, 0.0f)) * radius;
    v.normal = glm::vec3(0.0f);
  }
  // Smooth normals: the area-weighted face normals around each shared vertex.
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    MeshVertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]],
               &c = mesh.vertices[mesh.indices[t + 2]];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    a.normal += face;
    b.normal += face;
    c.normal += face;
  }
  for (MeshVertex& v : mesh.vertices) v.normal = glm::normalize(v.normal);
  return mesh;
}

}  // namespace relief::terrain
