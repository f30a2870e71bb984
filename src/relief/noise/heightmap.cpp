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

void validate(const SampleGrid& grid) {
  validate_heightmap_size(grid.size);
  const float far_x = grid.x(grid.size - 1), far_z = grid.z(grid.size - 1);
  if (!std::isfinite(grid.origin_x) || !std::isfinite(grid.origin_z) || !std::isfinite(far_x) ||
      !std::isfinite(far_z) || std::abs(grid.origin_x) > 1e7f || std::abs(grid.origin_z) > 1e7f ||
      std::abs(far_x) > 1e7f || std::abs(far_z) > 1e7f) {
    throw Error("sample grid from " + std::to_string(grid.origin_x) + "," + std::to_string(grid.origin_z) +
                " is outside [-1e7, 1e7]");
  }
  if (!std::isfinite(grid.spacing) || grid.spacing <= 0.0f) {
    throw Error("sample spacing " + std::to_string(grid.spacing) + " must be positive");
  }
}

namespace {
// Row j of the map at the z of `z(j)`, sample i at the x of `x(i)`, on all hardware threads.
template <class X, class Z>
HeightField evaluate_rows(const LayeredTerrain& terrain, int size, X x, Z z) {
  const TerrainEvaluator evaluator(terrain);
  HeightField heights(size, size);
  const int thread_count = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 64);
  auto rows = [&](int first_row) {
    for (int j = first_row; j < size; j += thread_count) {
      const float row_z = z(j);
      for (int i = 0; i < size; ++i) heights.at(i, j) = evaluator.at(x(i), row_z);
    }
  };
  std::vector<std::jthread> workers;
  for (int t = 1; t < thread_count; ++t) workers.emplace_back(rows, t);
  rows(0);
  return heights;
}
}  // namespace

HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const WorldWindow& window, int size) {
  validate(terrain);
  validate(window);
  validate_heightmap_size(size);
  return evaluate_rows(
      terrain, size, [&](int i) { return sample_coordinate(window.origin_x, window.extent, i, size); },
      [&](int j) { return sample_coordinate(window.origin_z, window.extent, j, size); });
}

HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const SampleGrid& grid) {
  validate(terrain);
  validate(grid);
  return evaluate_rows(
      terrain, grid.size, [&](int i) { return grid.x(i); }, [&](int j) { return grid.z(j); });
}

}  // namespace relief::noise
