#pragma once

#include <glm/vec3.hpp>

#include "relief/core/grid.hpp"

namespace relief::terrain {

struct HeightRange {
  float min = 0.0f;
  float max = 0.0f;
};

HeightRange height_range(const HeightField& heights);

// Unit normal (+y up) by central differences in world units; one-sided at the border. `spacing` is the
// world distance between neighbouring samples. The terrain fragment shader computes the same formula.
glm::vec3 normal_at(const HeightField& heights, int i, int j, float spacing);

}  // namespace relief::terrain
