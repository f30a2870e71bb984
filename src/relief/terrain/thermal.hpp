#pragma once

#include <vector>

#include "relief/terrain/stage.hpp"

namespace relief::terrain {

// Thermal erosion: weathered material slides off slopes steeper than the talus angle (angle of repose)
// and comes to rest below them as scree. Each step every cell computes, from its own height and its
// eight neighbours', how much it sheds towards each lower neighbour whose drop exceeds the talus slope
// (a share `rate` of half the largest excess, split in proportion to the excesses), and then every cell
// takes what it shed off and what its neighbours shed towards it. Both halves read only the previous
// step, so the result does not depend on the order cells are visited, the GPU pass does the same float
// operations, and material is conserved to rounding (the edge is a wall). Mask: talus (m deposited).
extern const StageKind thermal_stage;

// The eight neighbours in the order both the C++ reference and thermal_*.comp.glsl visit them; pipe k
// and pipe (k ^ 1) point in opposite directions.
inline constexpr int thermal_dx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
inline constexpr int thermal_dz[8] = {0, 0, 1, -1, 1, -1, -1, 1};

// One step of the C++ reference on `h` (width w, rows ht), for the tests.
void thermal_step(std::vector<float>& h, std::vector<float>& shed, int w, int ht, float dx, float dz,
                  float talus_tangent, float rate);

}  // namespace relief::terrain
