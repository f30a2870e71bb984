#pragma once

#include <glm/vec3.hpp>

#include "relief/core/grid.hpp"

namespace relief::terrain {

// Unit normal (+y up) by central differences in world units; one-sided at the border. `spacing` is the
// world distance between neighbouring samples. The terrain fragment shader computes the same formula.
glm::vec3 normal_at(const HeightField& heights, int i, int j, float spacing);

}  // namespace relief::terrain
