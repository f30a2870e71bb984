// Heightfield horizons (terrain/horizon.hpp): the sweep against the definition, and known geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/terrain/horizon.hpp"

using namespace relief;

namespace {
// The definition: the highest slope to any sample ahead on the lattice line, as a sine.
float brute_force_horizon(const HeightField& h, float spacing, int x, int y, int direction) {
  const terrain::LatticeStep step = terrain::horizon_step(direction);
  const float step_metres = spacing * ((step.x != 0 && step.y != 0) ? std::sqrt(2.0f) : 1.0f);
  float best = 0.0f;
  for (int i = 1;; ++i) {
    const int qx = x + step.x * i, qy = y + step.y * i;
    if (qx < 0 || qy < 0 || qx >= h.width() || qy >= h.height()) break;
    best = std::max(best, (h.at(qx, qy) - h.at(x, y)) / (static_cast<float>(i) * step_metres));
  }
  return best / std::sqrt(1.0f + best * best);
}
}  // namespace

// On a rough random map every direction's horizon of every sample is the brute-force maximum, bit for bit.
TEST(Horizons, SweepEqualsTheBruteForceMaximum) {
  HeightField h(37, 37);
  for (int y = 0; y < h.height(); ++y)
    for (int x = 0; x < h.width(); ++x)
      h.at(x, y) =
          hash_to_unit_float(hash_u32(static_cast<std::uint32_t>(y * 37 + x))) * 40.0f + 0.5f * float(x);
  const auto horizons = terrain::compute_horizons(h, 3.0f);
  int raised = 0;
  for (int k = 0; k < terrain::horizon_directions; ++k)
    for (int y = 0; y < h.height(); ++y)
      for (int x = 0; x < h.width(); ++x) {
        const float expected = brute_force_horizon(h, 3.0f, x, y, k);
        ASSERT_EQ(horizons[std::size_t(k)].at(x, y), expected)
            << "direction " << k << " at " << x << ", " << y;
        raised += expected > 0.0f;
      }
  EXPECT_GT(raised, 1000);  // the map does rise above most samples somewhere
}

// A single spike of height H seen from d samples west of it along its row: the eastern horizon is
// H / sqrt(H^2 + (d s)^2); from the north-west diagonal, along the diagonal's length; north sees nothing.
TEST(Horizons, ASpikeRisesAsTheGeometrySays) {
  HeightField h(21, 21);
  h.at(15, 10) = 50.0f;
  const float spacing = 10.0f;
  const auto horizons = terrain::compute_horizons(h, spacing);
  for (int d = 1; d <= 15; ++d) {
    const float run = float(d) * spacing;
    EXPECT_NEAR(horizons[2].at(15 - d, 10), 50.0f / std::sqrt(2500.0f + run * run), 1e-6f) << d;
  }
  const float diagonal = 5.0f * spacing * std::sqrt(2.0f);
  EXPECT_NEAR(horizons[3].at(10, 5), 50.0f / std::sqrt(2500.0f + diagonal * diagonal), 1e-6f);  // south-east
  EXPECT_EQ(horizons[0].at(5, 10), 0.0f);   // north of (5, 10) is flat
  EXPECT_EQ(horizons[6].at(5, 10), 0.0f);   // west too
  EXPECT_EQ(horizons[2].at(16, 10), 0.0f);  // east of the spike nothing rises
}

TEST(Horizons, StrideTakesEveryOtherSample) {
  HeightField h(9, 9);
  h.at(8, 4) = 30.0f;
  const auto horizons = terrain::compute_horizons(h, 1.0f, 2);
  ASSERT_EQ(horizons[2].width(), 5);
  EXPECT_NEAR(horizons[2].at(0, 2), 30.0f / std::sqrt(900.0f + 64.0f), 1e-6f);
}

TEST(Horizons, BadInputIsRefusedNamingIt) {
  const HeightField h(9, 9);
  EXPECT_THROW(terrain::compute_horizons(h, 0.0f), Error);
  EXPECT_THROW(terrain::compute_horizons(h, std::nanf("")), Error);
  EXPECT_THROW(terrain::compute_horizons(h, 1.0f, 3), Error);  // 3 does not divide 8 intervals
  EXPECT_THROW(terrain::compute_horizons(HeightField(9, 5), 1.0f), Error);
  try {
    terrain::compute_horizons(h, -2.0f);
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("-2"), std::string::npos) << error.what();
  }
}

TEST(Horizons, SkyVisibilityIsOneOnAPlainAndLessInAPit) {
  std::array<float, terrain::horizon_directions> plain{};
  EXPECT_FLOAT_EQ(terrain::sky_visibility(plain), 1.0f);
  std::array<float, terrain::horizon_directions> pit{};
  pit.fill(std::sin(0.5f));
  EXPECT_NEAR(terrain::sky_visibility(pit), std::cos(0.5f) * std::cos(0.5f), 1e-6f);
}
