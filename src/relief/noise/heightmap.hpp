#pragma once

#include "relief/core/grid.hpp"
#include "relief/noise/layered_terrain.hpp"

namespace relief::noise {

// A square window of the infinite ground plane (x, z in metres). A height map of N x N samples covers it
// edge to edge: sample i lies at origin + extent * i / (N - 1), so neighbouring windows share their edges.
struct WorldWindow {
  float origin_x = -2048.0f;
  float origin_z = -2048.0f;
  float extent = 4096.0f;

  bool operator==(const WorldWindow&) const = default;
};

inline constexpr int min_heightmap_size = 2;
inline constexpr int max_heightmap_size = 16384;

void validate(const WorldWindow& window);
void validate_heightmap_size(int size);

// World coordinate of sample i along one axis; the GPU shader uses the same formula.
inline float sample_coordinate(float origin, float extent, int i, int size) {
  const float t = static_cast<float>(i) / static_cast<float>(size - 1);
  return origin + t * extent;
}

// A height map given by its first sample and the spacing between samples: sample i lies at
// origin + i * spacing. With a power-of-two spacing and whole-metre origins every coordinate is exact,
// so two such grids that overlap share their samples bit for bit (the endless terrain's tiles, which
// overlap by an apron sample for normals, rely on it; the window form rounds i / (N - 1)).
struct SampleGrid {
  float origin_x = 0.0f;
  float origin_z = 0.0f;
  float spacing = 1.0f;
  int size = 2;

  float x(int i) const { return origin_x + static_cast<float>(i) * spacing; }
  float z(int j) const { return origin_z + static_cast<float>(j) * spacing; }
};
void validate(const SampleGrid& grid);

// The CPU reference height map, on all hardware threads. A plain FbmParams is the one-layer terrain.
HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const WorldWindow& window, int size);
HeightField generate_heightmap_cpu(const LayeredTerrain& terrain, const SampleGrid& grid);

}  // namespace relief::noise
