#include "relief/terrain/heightfield_ops.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace relief::terrain {

glm::vec3 normal_at(const HeightField& heights, int i, int j, float spacing) {
  const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, heights.width() - 1);
  const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, heights.height() - 1);
  const float dhdx = (heights.at(i1, j) - heights.at(i0, j)) / (static_cast<float>(i1 - i0) * spacing);
  const float dhdz = (heights.at(i, j1) - heights.at(i, j0)) / (static_cast<float>(j1 - j0) * spacing);
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

}  // namespace relief::terrain
