#pragma once

// The plain data the SIMD kernels of terrain_batch.cpp read: one per layer, resolved from the layer's
// parameters once. Internal to terrain_batch.cpp (included once per Highway target).

#include <cstdint>
#include <vector>

#include "relief/noise/layered_terrain.hpp"

namespace relief::noise {

// Per-seed lookup tables as 32-bit words, the width SIMD gathers read.
struct BatchTables {
  // perm[i], i in [0, 512): the permutation repeated (perlin3's three-level hash).
  std::vector<std::int32_t> perm;
  // One word per lattice cell (x, y) at y * cell_row_stride + x: the gradient codes (gradient_code_2d)
  // of its corners (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1) in bytes 0..3, as
  // cell_gradient_codes packs them. Each row of 256 cells continues with copies of its first
  // cell_row_stride - 256, so that a vector of consecutive cells starting anywhere in a row is one
  // unaligned load, whatever the wrap.
  static constexpr int cell_row_stride = 256 + 64;
  std::vector<std::int32_t> cell_codes;
  // One word per lattice corner: its own code, for periodic octaves whose corners wrap one by one.
  std::vector<std::int32_t> corner_codes;
};

struct BatchFbm {
  Basis basis = Basis::perlin;
  Fractal fractal = Fractal::fbm;
  int count = 1;
  float last_weight = 1.0f;
  float lacunarity = 2.0f, gain = 0.5f, frequency = 1.0f, amplitude = 1.0f, offset = 0.0f;
  float ridge_offset = 1.0f, ridge_gain = 2.0f, warp_strength = 0.0f;
  int warp_levels = 1, warp_octaves = 1;
  CellularParams cellular;
  std::uint32_t key = 0;
  int periods[FbmLimits::max_octaves] = {};
  const BatchTables* tables = nullptr;
};

struct BatchLayer {
  BatchFbm noise;
  BatchFbm mask;
  bool has_mask = false;
  LayerShape shape;
  LayerShape mask_shape;
  LayerBlend blend = LayerBlend::add;
};

struct TerrainBatch::Plan {
  std::vector<BatchLayer> layers;
};

}  // namespace relief::noise
