// Priority-flood drainage on surfaces whose flow is known by construction.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "relief/core/error.hpp"
#include "terrain_test_support.hpp"

namespace {
using namespace relief_terrain_test;
using relief::terrain::analyse_drainage;
using relief::terrain::GridSpacing;

// Sloping down towards x = 0 at 0.1 and towards z = 0 at 0.05 (metres per metre), on cells 10 m wide and
// 20 m long. Per D8 step the drops are 1 m along x over 10 m (0.1), 1 m along z over 20 m (0.05) and 2 m
// diagonally over 22.4 m (0.089): every cell drains along -x. With the spacing taken as square the
// diagonal would win (2 m over 1.41 cells against 1 m over 1): the test sees whether dx and dz are kept
// apart.
TEST(Drainage, TiltedPlaneDrainsStraightDownTheSteepestD8Step) {
  const GridSpacing spacing{10.0, 20.0};
  const HeightField plane =
      field(40, 30, [&](int x, int z) { return 0.1 * x * spacing.dx + 0.05 * z * spacing.dz; });
  const Drainage d = analyse_drainage(plane, spacing);
  expect_every_cell_drains(d);
  EXPECT_EQ(d.depression_fraction, 0.0);
  for (int z = 1; z < 29; ++z) {
    for (int x = 1; x < 39; ++x) {
      ASSERT_EQ(d.receiver[cell(d, x, z)], static_cast<std::int32_t>(cell(d, x - 1, z))) << x << ", " << z;
      // Row z's cells from x to the east edge (exclusive) drain through (x, z).
      EXPECT_DOUBLE_EQ(d.area[cell(d, x, z)], (39 - x) * 200.0) << x << ", " << z;
      EXPECT_DOUBLE_EQ(d.upstream_length[cell(d, x, z)], (38 - x) * 10.0) << x << ", " << z;
      EXPECT_DOUBLE_EQ(d.step_length(static_cast<std::int32_t>(cell(d, x, z))), 10.0);
      EXPECT_DOUBLE_EQ(d.outlet_distance[cell(d, x, z)], x * 10.0);
    }
  }
}

// A cone (a peak): water runs away from the apex, so every receiver lies farther from it than its donor.
TEST(Drainage, ConeDrainsRadiallyOutwards) {
  const double cx = 31.5, cz = 24.25;
  const HeightField cone =
      field(64, 50, [&](int x, int z) { return 500.0 - 2.0 * std::hypot(x - cx, z - cz); });
  const Drainage d = analyse_drainage(cone, {5.0, 5.0});
  expect_every_cell_drains(d);
  EXPECT_EQ(d.depression_fraction, 0.0);
  for (std::size_t c = 0; c < d.cells(); ++c) {
    if (on_border(d, c)) continue;
    const auto r = static_cast<std::size_t>(d.receiver[c]);
    const auto radius = [&](std::size_t i) {
      return std::hypot(static_cast<double>(i % 64) - cx, static_cast<double>(i / 64) - cz);
    };
    EXPECT_GT(radius(r), radius(c)) << "cell " << c;
  }
}

// A V-shaped valley along z, its floor (column 20) falling towards z = 0. The walls are steep enough that
// each wall cell drains sideways onto the floor in its own row, so the floor at row z gathers the rows
// from z up to the last interior row: the area grows by one row's (width - 2) cells per row downstream,
// exactly, and the longest path comes from the far corner of the top row.
TEST(Drainage, VValleyAreaGrowsLinearlyDownTheThalweg) {
  const int width = 41, height = 60, floor = 20;
  const GridSpacing spacing{30.0, 40.0};
  const HeightField valley = field(width, height, [&](int x, int z) {
    return 0.5 * std::abs(x - floor) * spacing.dx + 0.05 * z * spacing.dz;
  });
  const Drainage d = analyse_drainage(valley, spacing);
  expect_every_cell_drains(d);
  const double cell_area = spacing.dx * spacing.dz;
  for (int z = 1; z <= height - 2; ++z) {
    const std::size_t c = cell(d, floor, z);
    EXPECT_NEAR(d.area[c], (height - 1 - z) * (width - 2) * cell_area, 1e-6) << "row " << z;
    EXPECT_NEAR(d.upstream_length[c], (floor - 1) * spacing.dx + (height - 2 - z) * spacing.dz, 1e-9)
        << "row " << z;
    EXPECT_NEAR(d.outlet_distance[c], z * spacing.dz, 1e-9) << "row " << z;
    if (z > 1) {
      EXPECT_NEAR(d.area[cell(d, floor, z - 1)] - d.area[c], (width - 2) * cell_area, 1e-6) << "row " << z;
    }
  }
}

// A plane falling towards z = 0 with a 6 x 5 box sunk 50 m into it: the fill raises exactly the box to
// the lowest point of its rim (the row just below it), and the box drains out over that rim.
TEST(Drainage, PitIsFilledToItsSpillPointAndCountedAsDepression) {
  const int width = 32, height = 24;
  auto in_box = [](int x, int z) { return x >= 10 && x < 16 && z >= 8 && z < 13; };
  const HeightField pitted =
      field(width, height, [&](int x, int z) { return 0.2 * z - (in_box(x, z) ? 50.0 : 0.0); });
  const Drainage d = analyse_drainage(pitted, {10.0, 10.0});
  expect_every_cell_drains(d);
  EXPECT_DOUBLE_EQ(d.depression_fraction, 30.0 / (width * height));
  for (int z = 0; z < height; ++z) {
    for (int x = 0; x < width; ++x) {
      EXPECT_EQ(d.in_depression[cell(d, x, z)], in_box(x, z) ? 1 : 0) << x << ", " << z;
      const float expected = in_box(x, z) ? pitted.at(x, 7) : pitted.at(x, z);
      EXPECT_EQ(d.filled[cell(d, x, z)], expected) << x << ", " << z;
    }
  }
}

// A map with no slope at all must still drain everywhere (along the flood, from the border inwards), and
// a flat is not a depression.
TEST(Drainage, FlatMapDrainsToTheBorder) {
  const Drainage d = analyse_drainage(field(37, 23, [](int, int) { return 120.0; }), {2.0, 3.0});
  expect_every_cell_drains(d);
  EXPECT_EQ(d.depression_fraction, 0.0);
}

// A shallow depression (raised by less than the tolerance) is float noise on a flat, not a basin; a
// deeper one counts.
TEST(Drainage, DepressionToleranceSeparatesNoiseFromBasins) {
  const auto dimple = [](float depth) {
    return field(20, 20, [=](int x, int z) { return (x == 9 && z == 9) ? 100.0 - depth : 100.0; });
  };
  EXPECT_EQ(analyse_drainage(dimple(0.0005f), {1.0, 1.0}).depression_fraction, 0.0);
  EXPECT_DOUBLE_EQ(analyse_drainage(dimple(0.01f), {1.0, 1.0}).depression_fraction, 1.0 / 400.0);
}

// One channel that snakes through the whole map between one-cell walls: a flow path of over half a
// million cells, which a recursive traversal would not survive. The whole interior drains through it.
TEST(Drainage, SerpentineChannelOfHalfAMillionCellsDrainsWithoutRecursion) {
  const int size = 1025;
  HeightField maze(size, size, 1e6f);
  // The channel rows are the odd rows; the walls between them open at alternate ends. Heights rise by
  // 0.01 per cell along the path from the exit at (0, 1).
  float h = 0.0f;
  maze.at(0, 1) = h;
  for (int z = 1; z < size - 1; z += 2) {
    const bool eastwards = (z / 2) % 2 == 0;
    for (int i = 1; i < size - 1; ++i) maze.at(eastwards ? i : size - 1 - i, z) = (h += 0.01f);
    if (z + 2 < size - 1) maze.at(eastwards ? size - 2 : 1, z + 1) = (h += 0.01f);
  }
  const auto start = std::chrono::steady_clock::now();
  const Drainage d = analyse_drainage(maze, {1.0, 1.0});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expect_every_cell_drains(d);
  EXPECT_DOUBLE_EQ(d.area[cell(d, 1, 1)], static_cast<double>(size - 2) * (size - 2));
  EXPECT_GT(d.upstream_length[cell(d, 1, 1)], 500'000.0);
  EXPECT_EQ(d.depression_fraction, 0.0);
  EXPECT_LT(seconds, 20.0);
}

// The same input gives the same drainage, bit for bit (ties are broken by the flood's order, not by
// addresses or the heap's layout).
TEST(Drainage, IsDeterministic) {
  const HeightField terraced =
      field(50, 40, [](int x, int z) { return std::floor(std::sin(x * 0.3) * 3 + std::cos(z * 0.2) * 3); });
  const Drainage a = analyse_drainage(terraced, {1.5, 2.5});
  const Drainage b = analyse_drainage(terraced, {1.5, 2.5});
  expect_every_cell_drains(a);
  EXPECT_EQ(a.receiver, b.receiver);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.area, b.area);
  EXPECT_GT(a.depression_fraction, 0.0);  // the terraces hold closed basins
}

TEST(Drainage, RefusesNonFiniteHeightsByTheirSample) {
  HeightField h(20, 20, 1.0f);
  h.at(7, 3) = std::numeric_limits<float>::quiet_NaN();
  h.at(9, 12) = std::numeric_limits<float>::infinity();
  try {
    analyse_drainage(h, {1.0, 1.0});
    FAIL() << "a NaN height was accepted";
  } catch (const relief::Error& e) {
    EXPECT_EQ(std::string(e.what()), "height at column 7, row 3 is NaN; the analysis needs finite heights");
  }
}

TEST(Drainage, RefusesSpacingsThatAreNotFinitePositiveDistances) {
  const HeightField h(20, 20, 1.0f);
  for (const GridSpacing bad : {GridSpacing{0.0, 1.0}, GridSpacing{1.0, -2.0},
                                GridSpacing{std::numeric_limits<double>::infinity(), 1.0},
                                GridSpacing{1.0, std::numeric_limits<double>::quiet_NaN()}}) {
    try {
      analyse_drainage(h, bad);
      FAIL() << "spacing " << bad.dx << ", " << bad.dz << " was accepted";
    } catch (const relief::Error& e) {
      EXPECT_NE(std::string(e.what()).find("is not a finite distance above 0"), std::string::npos)
          << e.what();
    }
  }
  try {
    analyse_drainage(h, {1.0, -2.0});
  } catch (const relief::Error& e) {
    EXPECT_EQ(std::string(e.what()), "sample spacing dz = -2 m is not a finite distance above 0");
  }
}

}  // namespace
