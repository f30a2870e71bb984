#pragma once
// Surfaces with known drainage and the invariants every Drainage must keep, shared by the terrain tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "relief/core/grid.hpp"
#include "relief/terrain/drainage.hpp"

namespace relief_terrain_test {

using relief::HeightField;
using relief::terrain::Drainage;

// A field of width x height samples with heights f(x, z) for column x and row z.
template <class F>
HeightField field(int width, int height, F f) {
  HeightField h(width, height);
  for (int z = 0; z < height; ++z)
    for (int x = 0; x < width; ++x) h.at(x, z) = static_cast<float>(f(x, z));
  return h;
}

inline std::size_t cell(const Drainage& d, int x, int z) {
  return static_cast<std::size_t>(z) * static_cast<std::size_t>(d.width) + static_cast<std::size_t>(x);
}

inline bool on_border(const Drainage& d, std::size_t c) {
  const auto x = static_cast<int>(c % static_cast<std::size_t>(d.width));
  const auto z = static_cast<int>(c / static_cast<std::size_t>(d.width));
  return x == 0 || z == 0 || x == d.width - 1 || z == d.height - 1;
}

// Every cell drains to the border: the border cells are the outlets, every other cell's receiver is one
// of its 8 neighbours and comes earlier in `order` (so no chain loops and each ends at the border), the
// order holds every cell once, and the area reaching the outlets is the whole map's.
inline void expect_every_cell_drains(const Drainage& d) {
  const std::size_t n = d.cells();
  ASSERT_EQ(d.order.size(), n);
  std::vector<std::int64_t> position(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(d.order[i]);
    ASSERT_LT(c, n);
    ASSERT_EQ(position[c], -1) << "cell " << c << " twice in the order";
    position[c] = static_cast<std::int64_t>(i);
  }
  std::size_t failures = 0;
  double outlet_area = 0.0;
  for (std::size_t c = 0; c < n && failures < 10; ++c) {
    const std::int32_t r = d.receiver[c];
    if (on_border(d, c)) {
      if (r != Drainage::no_receiver) ++failures, ADD_FAILURE() << "border cell " << c << " has a receiver";
      outlet_area += d.area[c];
      continue;
    }
    if (r == Drainage::no_receiver) {
      ++failures, ADD_FAILURE() << "interior cell " << c << " has no receiver";
      continue;
    }
    const auto rc = static_cast<std::size_t>(r);
    const auto w = static_cast<std::int64_t>(d.width);
    const std::int64_t dx = static_cast<std::int64_t>(rc) % w - static_cast<std::int64_t>(c) % w;
    const std::int64_t dz = static_cast<std::int64_t>(rc) / w - static_cast<std::int64_t>(c) / w;
    if (std::llabs(dx) > 1 || std::llabs(dz) > 1 || (dx == 0 && dz == 0))
      ++failures, ADD_FAILURE() << "cell " << c << " drains to " << r << ", not a neighbour";
    if (position[rc] >= position[c])
      ++failures, ADD_FAILURE() << "cell " << c << " comes before its receiver " << r << " in the order";
    if (d.filled[rc] > d.filled[c]) ++failures, ADD_FAILURE() << "cell " << c << " drains uphill";
  }
  const double total = static_cast<double>(n) * d.spacing.dx * d.spacing.dz;
  EXPECT_NEAR(outlet_area, total, 1e-9 * total);
}

}  // namespace relief_terrain_test
