#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::terrain {

// Metres between neighbouring samples: dx between columns (x, west-east), dz between rows (z,
// north-south). Real DEMs in geographic coordinates have dx != dz, so the two are never assumed equal.
struct GridSpacing {
  double dx = 1.0;
  double dz = 1.0;
};

// Throws relief::Error unless both distances are finite and positive (naming the bad one).
void validate(const GridSpacing& spacing);

// Throws relief::Error naming the first sample (column, row) that is NaN or infinite.
void require_finite_heights(const HeightField& heights);

struct DrainageOptions {
  // A cell counts as inside a closed depression when the fill raised it by more than this many metres;
  // smaller raises are taken as float noise on a flat, not a basin.
  double depression_tolerance_m = 1e-3;
  // Ground at or below this height is sea: outlets like the border (rivers end there), never filled, and
  // left out of the depression fraction, which is then a share of the land.
  std::optional<double> sea_level;
};

// Where water goes on a height field: every cell has one receiver (D8) and every chain of receivers ends
// at the border, which is the only outlet. Vectors are indexed by cell y * width + x, like HeightField.
struct Drainage {
  static constexpr std::int32_t no_receiver = -1;

  int width = 0;
  int height = 0;
  GridSpacing spacing;
  // The heights after priority-flood filling: no cell is lower than all its neighbours, except at the
  // border.
  std::vector<float> filled;
  // The downstream neighbour of each cell; no_receiver for the border cells (the outlets).
  std::vector<std::int32_t> receiver;
  // Every cell once, each after its receiver: outlets first, so accumulating in reverse order visits each
  // cell after all of its donors.
  std::vector<std::int32_t> order;
  // Area draining through each cell, its own included, in m².
  std::vector<double> area;
  // Length in metres of the longest flow path from a divide down to each cell (0 where nothing flows in).
  std::vector<double> upstream_length;
  // Flow distance in metres from each cell along its receivers to the outlet (0 on the border).
  std::vector<double> outlet_distance;
  // 1 where the fill raised the cell by more than DrainageOptions::depression_tolerance_m.
  std::vector<std::uint8_t> in_depression;
  // Share of the map's area inside closed depressions, in [0, 1] (all cells have the same area).
  double depression_fraction = 0.0;

  // The kind of D8 step from each cell to its receiver, an index into step_lengths: 0 none (an outlet),
  // 1 along x, 2 along z, 3 diagonal. Kept so that walking the network needs no division or square root.
  std::vector<std::uint8_t> step;
  std::array<double, 4> step_lengths{};  // 0, dx, dz, sqrt(dx² + dz²)

  std::size_t cells() const { return receiver.size(); }
  // Metres from cell `from` to its receiver (0 for an outlet).
  double step_length(std::int32_t from) const { return step_lengths[step[static_cast<std::size_t>(from)]]; }
};

// Priority-flood depression filling (Barnes, Lehman & Mulla 2014, with the FIFO pit queue of their
// improved variant) with the border as the outlet, then D8 steepest-descent receivers on the filled
// surface, drainage area, longest upstream flow length and flow distance to the outlet. Cells with no lower
// neighbour (flats, filled depressions) take the neighbour that flooded them as receiver, so they drain along
// the flood towards the spill point. O(n log n) time, no recursion; deterministic (ties resolved by flood
// order and a fixed neighbour order). Throws relief::Error for a bad spacing or a non-finite height.
Drainage analyse_drainage(const HeightField& heights, const GridSpacing& spacing,
                          const DrainageOptions& options = {});

}  // namespace relief::terrain
