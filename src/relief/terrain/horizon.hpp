#pragma once

#include <array>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::terrain {

// Heightfield horizons: for each sample, how high the terrain rises around it in the eight compass
// directions of the sample lattice (north, north-east, ... : along rows, columns and diagonals, so every
// sample on the way is a sample of the map, nothing interpolated), as the sine of the horizon's
// elevation angle (0 where nothing rises above the level plane). The horizon is exact over the whole
// map: each line of samples is swept once from its far end keeping the upper convex hull of the samples
// ahead, whose tangent from a sample is its horizon (an O(1) amortised step per sample). One map gives
// the sun's shadows for any sun, by comparing the sun's elevation with the horizon towards it, and
// ambient occlusion, the share of the sky's cosine-weighted light above the horizons. The GPU pass
// (horizon.comp.glsl) makes the same sweep; tests hold them together.
inline constexpr int horizon_directions = 8;  // azimuth k * 45 degrees: 0 north (-z), 90 east (+x)

// The sample step towards direction k: (x, y) with y the row, growing southwards (+z).
struct LatticeStep {
  int x, y;
};
LatticeStep horizon_step(int direction);

// Per direction k, a grid the size of `heights` / `stride` of sin(horizon elevation) in [0, 1]: sample
// (i, j) is the map's (i stride, j stride). `spacing` is metres between the map's samples.
std::array<Grid<float>, horizon_directions> compute_horizons(const HeightField& heights, float spacing,
                                                             int stride = 1);

// The share of the sky's cosine-weighted light above the horizons: the mean over the directions of
// cos^2 of the horizon elevation (1 on a plain, less in a valley).
float sky_visibility(const std::array<float, horizon_directions>& horizon_sines);

}  // namespace relief::terrain
