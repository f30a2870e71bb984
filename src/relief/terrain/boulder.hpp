#pragma once

#include <cstdint>

#include "relief/core/mesh.hpp"

namespace relief::terrain {

// A procedural rock: an icosphere (20 * 4^subdivisions triangles) pushed in and out along its normals by
// 3D simplex fBm of the seed, flattened underneath so it sits on the ground, with smooth normals. About
// `radius` metres across its middle; its base at y = 0 (sunk a little: -0.1 radius).
Mesh make_boulder(std::uint32_t seed, float radius = 1.0f, int subdivisions = 3, float roughness = 0.28f);

}  // namespace relief::terrain
