#pragma once

#include <cstdint>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::terrain {

// The D8 drainage network of a height field whose border cells are outlets (base level): each cell's
// receiver (the neighbour of steepest descent, itself for an outlet), an order in which every receiver
// comes before its donors, and the drainage area. Heights must have no closed depression (fill_depressions
// first): then every inner cell has a lower neighbour and reaches the border.
struct DrainageNetwork {
  int width = 0, height = 0;
  std::vector<std::int32_t> receiver;  // cell index (j * width + i)
  std::vector<double> distance;        // metres to the receiver (0 for outlets)
  std::vector<std::int32_t> order;     // outlets first, then each cell after its receiver
  std::vector<double> area;            // m², the cell's own area plus all its donors'
};

// Priority-flood depression filling (Barnes, Lehman & Mulla 2014) with a small rise along every filled
// path ("+epsilon"), in double: the result has no closed depression and no flat, so D8 routing on it
// drains every cell to the border. The rise is relative (1e-9 of the local height, at least 1e-9 m),
// below any height a float stores, so the filled heights read back as the float input on open ground.
// Heights on which every cell already has a lower neighbour are returned as they are.
// `outlets` (optional, one flag per cell) adds base-level cells inside the map, such as the sea: they
// drain like the border and are never raised.
std::vector<double> fill_depressions(const std::vector<double>& heights, int width, int height,
                                     const std::vector<char>* outlets = nullptr);
std::vector<double> fill_depressions(const HeightField& heights);

// Receivers, order and area on heights without depressions (fill_depressions' output), cells
// spacing_x by spacing_z metres. Ties between equal slopes go to the first neighbour in a fixed order, so
// the network is the same on every run and compiler.
DrainageNetwork drainage_network(const std::vector<double>& filled, int width, int height, double spacing_x,
                                 double spacing_z, const std::vector<char>* outlets = nullptr);

}  // namespace relief::terrain
