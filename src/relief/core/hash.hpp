#pragma once

#include <cstdint>

namespace relief {

// Integer hashes used for every seed-dependent choice. They are defined on exact 32-bit unsigned
// arithmetic, so CPU and GLSL (src/relief/shaders/hash.glsl) give identical results on any compiler;
// <random> distributions are implementation-defined and are never used for terrain.

// A bijective 32-bit mixer (the "lowbias32" constants published by Chris Wellons).
constexpr std::uint32_t hash_u32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

constexpr std::uint32_t hash_combine(std::uint32_t seed, std::uint32_t value) {
  return hash_u32(seed ^ (value + 0x9e3779b9U + (seed << 6) + (seed >> 2)));
}

// Maps a hash to [0, 1) with 24 bits, exactly representable as float.
constexpr float hash_to_unit_float(std::uint32_t h) {
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// Maps a hash to [0, 1) with all 32 bits (CPU-only choices: placement, stochastic rules).
constexpr double hash_to_unit_double(std::uint32_t h) {
  return static_cast<double>(h) / 4294967296.0;
}

}  // namespace relief
