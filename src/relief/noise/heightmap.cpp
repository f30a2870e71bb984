#include "relief/noise/heightmap.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "relief/core/error.hpp"

namespace relief::noise {

void validate(const WorldWindow& window) {
  if (!std::isfinite(window.origin_x) || !std::isfinite(window.origin_z) ||
      std::abs(window.origin_x) > 1e7f || std::abs(window.origin_z) > 1e7f) {
    throw Error("origin " + std::to_string(window.origin_x) + "," + std::to_string(window.origin_z) +
                " is outside [-1e7, 1e7]");
  }
  if (!std::isfinite(window.extent) || window.extent <= 0.0f || window.extent > 1e7f) {
    throw Error("extent " + std::to_string(window.extent) + " is outside (0, 1e7]");
  }
}

void validate_heightmap_size(int size) {
  if (size < min_heightmap_size || size > max_heightmap_size) {
    throw Error("size " + std::to_string(size) + " is outside [" + std::to_string(min_heightmap_size) + ", " +
                std::to_string(max_heightmap_size) + "]");
  }
}

HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const WorldWindow& window, int size) {
  validate(terrain);
  validate(window);
  validate_heightmap_size(size);
  const TerrainEvaluator fbm(terrain);
  HeightField heights(size, size);
  const int thread_count = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 64);
  auto rows = [&](int first_row) {
    for (int j = first_row; j < size; j += thread_count) {
      const float z = sample_coordinate(window.origin_z, window.extent, j, size);
      for (int i = 0; i < size; ++i) {
        heights.at(i, j) = fbm.at(sample_coordinate(window.origin_x, window.extent, i, size), z);
      }
    }
  };
  std::vector<std::jthread> workers;
  for (int t = 1; t < thread_count; ++t) workers.emplace_back(rows, t);
  rows(0);
  return heights;
}

}  // namespace relief::noise
