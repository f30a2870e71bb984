#pragma once

#include <atomic>

#include "relief/core/grid.hpp"
#include "relief/noise/layered_terrain.hpp"

namespace relief::noise {

// A square window of the infinite ground plane (x, z in metres). A height map of N x N samples covers it
// edge to edge: sample i lies at origin + extent * i / (N - 1), so neighbouring windows share their edges.
// The origin is double: the noise is anchored at snap_to_anchor(origin) (fbm.hpp) and each sample is
// the float offset (origin - anchor) + extent * i / (N - 1) from it, on the CPU and the GPU alike.
struct WorldWindow {
  double origin_x = -2048.0;
  double origin_z = -2048.0;
  float extent = 4096.0f;

  bool operator==(const WorldWindow&) const = default;
};

inline constexpr int min_heightmap_size = 2;
inline constexpr int max_heightmap_size = 16384;

void validate(const WorldWindow& window);
void validate_heightmap_size(int size);

// Coordinate of sample i along one axis, from an origin given as its offset from the anchor; the GPU
// shader uses the same formula.
inline float sample_coordinate(float origin, float extent, int i, int size) {
  // A product with the reciprocal, not a division: GLSL's division is not correctly rounded (llvmpipe's
  // is not), a product is, so the shader computes the same t from the same reciprocal.
  const float t = static_cast<float>(i) * (1.0f / static_cast<float>(size - 1));
  return origin + t * extent;
}

// A height map given by its first sample and the spacing between samples: sample i lies at
// origin + i * spacing. With a power-of-two spacing and whole-metre origins every coordinate is exact,
// so two such grids that overlap share their samples bit for bit (the endless terrain's tiles, which
// overlap by an apron sample for normals, rely on it; the window form rounds i / (N - 1)).
// Anchored like the window: sample i is the float (origin - anchor) + i * spacing from the anchor.
struct SampleGrid {
  double origin_x = 0.0;
  double origin_z = 0.0;
  float spacing = 1.0f;
  int size = 2;

  double x(int i) const { return origin_x + static_cast<double>(i) * static_cast<double>(spacing); }
  double z(int j) const { return origin_z + static_cast<double>(j) * static_cast<double>(spacing); }
};
void validate(const SampleGrid& grid);

// Where a map's noise is anchored (snap_to_anchor of its first sample) and that sample's offset from the
// anchor, as the CPU reference and the GPU pass both use them.
struct MapAnchor {
  double x, z;
  float offset_x, offset_z;
};
MapAnchor map_anchor(double origin_x, double origin_z);

// Which CPU code computes a map: the SIMD batch (terrain_batch.hpp), or the scalar reference point by
// point. Both give the same floats, bit for bit; the reference exists to prove it.
enum class CpuKernel { simd, reference };

// The smallest and largest height of a map, as the batch finds them while it writes the rows.
struct HeightExtremes {
  float min = 0.0f, max = 0.0f;
};

// The height map on the CPU, rows shared among `threads` threads (0: all hardware threads; the result
// does not depend on the count). A plain FbmParams is the one-layer terrain. `extremes`, when given,
// receives the map's min and max. A viewer generating in the background passes `rows_done` (counted up as
// rows are written, for a progress bar) and `cancel` (set from another thread: the threads stop at the
// end of their row and the map returned is incomplete, to be thrown away).
struct CpuGeneration {
  CpuKernel kernel = CpuKernel::simd;
  int threads = 0;
  HeightExtremes* extremes = nullptr;
  std::atomic<int>* rows_done = nullptr;
  const std::atomic<bool>* cancel = nullptr;
};
HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const WorldWindow& window, int size,
                                   const CpuGeneration& how = {});
HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const SampleGrid& grid,
                                   const CpuGeneration& how = {});

}  // namespace relief::noise
