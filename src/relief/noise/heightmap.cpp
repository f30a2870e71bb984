#include "relief/noise/heightmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/noise/terrain_batch.hpp"

namespace relief::noise {

void validate(const WorldWindow& window) {
  if (!std::isfinite(window.origin_x) || !std::isfinite(window.origin_z) || std::abs(window.origin_x) > 1e7 ||
      std::abs(window.origin_z) > 1e7) {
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
  const double far_x = grid.x(grid.size - 1), far_z = grid.z(grid.size - 1);
  if (!std::isfinite(grid.origin_x) || !std::isfinite(grid.origin_z) || !std::isfinite(far_x) ||
      !std::isfinite(far_z) || std::abs(grid.origin_x) > 1e7 || std::abs(grid.origin_z) > 1e7 ||
      std::abs(far_x) > 1e7 || std::abs(far_z) > 1e7) {
    throw Error("sample grid from " + std::to_string(grid.origin_x) + "," + std::to_string(grid.origin_z) +
                " is outside [-1e7, 1e7]");
  }
  if (!std::isfinite(grid.spacing) || grid.spacing <= 0.0f) {
    throw Error("sample spacing " + std::to_string(grid.spacing) + " must be positive");
  }
}

MapAnchor map_anchor(double origin_x, double origin_z) {
  const double x = snap_to_anchor(origin_x), z = snap_to_anchor(origin_z);
  return {x, z, static_cast<float>(origin_x - x), static_cast<float>(origin_z - z)};
}

namespace {
// Row j of the map at the z offset `z(j)` from the anchor, sample i at the x offset `x(i)`, rows dealt
// round-robin to the threads (neighbouring rows cost alike, so the threads finish together).
template <class X, class Z>
HeightField evaluate_rows(const LayeredTerrain& terrain, const MapAnchor& anchor, int size, X x, Z z,
                          const CpuGeneration& how) {
  const TerrainBatch batch(terrain);
  const TerrainEvaluator& evaluator = batch.evaluator();
  const TerrainEvaluator::Anchors anchors = evaluator.anchor(anchor.x, anchor.z);
  std::vector<float> xs(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) xs[static_cast<std::size_t>(i)] = x(i);
  HeightField heights(size, size);
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int thread_count = std::clamp(how.threads > 0 ? how.threads : hardware, 1, std::min(64, size));
  std::vector<HeightExtremes> extremes(
      static_cast<std::size_t>(thread_count),
      {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()});
  auto rows = [&](int first_row) {
    HeightExtremes& range = extremes[static_cast<std::size_t>(first_row)];
    for (int j = first_row; j < size; j += thread_count) {
      if (how.cancel != nullptr && how.cancel->load(std::memory_order_relaxed)) return;
      float* row = &heights.at(0, j);
      const float row_z = z(j);
      if (how.kernel == CpuKernel::simd) {
        batch.row(anchors, xs.data(), row_z, xs.size(), row);
      } else {
        for (int i = 0; i < size; ++i) row[i] = evaluator.at(anchors, xs[static_cast<std::size_t>(i)], row_z);
      }
      if (how.rows_done != nullptr) how.rows_done->fetch_add(1, std::memory_order_relaxed);
      if (how.extremes == nullptr) continue;
      for (int i = 0; i < size; ++i) {
        range.min = std::min(range.min, row[i]);
        range.max = std::max(range.max, row[i]);
      }
    }
  };
  {
    std::vector<std::jthread> workers;
    for (int t = 1; t < thread_count; ++t) workers.emplace_back(rows, t);
    rows(0);
  }
  if (how.extremes != nullptr) {
    *how.extremes = extremes.front();
    for (const HeightExtremes& range : extremes) {
      how.extremes->min = std::min(how.extremes->min, range.min);
      how.extremes->max = std::max(how.extremes->max, range.max);
    }
  }
  return heights;
}
}  // namespace

HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const WorldWindow& window, int size,
                                   const CpuGeneration& how) {
  validate(terrain);
  validate(window);
  validate_heightmap_size(size);
  const MapAnchor anchor = map_anchor(window.origin_x, window.origin_z);
  return evaluate_rows(
      terrain, anchor, size,
      [&](int i) { return sample_coordinate(anchor.offset_x, window.extent, i, size); },
      [&](int j) { return sample_coordinate(anchor.offset_z, window.extent, j, size); }, how);
}

HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const SampleGrid& grid,
                                   const CpuGeneration& how) {
  validate(terrain);
  validate(grid);
  const MapAnchor anchor = map_anchor(grid.origin_x, grid.origin_z);
  return evaluate_rows(
      terrain, anchor, grid.size,
      [&](int i) { return anchor.offset_x + static_cast<float>(i) * grid.spacing; },
      [&](int j) { return anchor.offset_z + static_cast<float>(j) * grid.spacing; }, how);
}

}  // namespace relief::noise
