#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "relief/core/error.hpp"
#include "relief/noise/basis.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"

using namespace relief::noise;
using relief::HeightField;

TEST(Periodic, WrapLatticeFoldsNegativeCoordinates) {
  EXPECT_EQ(wrap_lattice(7, 0), 7);
  EXPECT_EQ(wrap_lattice(-1, 5), 4);
  EXPECT_EQ(wrap_lattice(-5, 5), 0);
  EXPECT_EQ(wrap_lattice(-6, 5), 4);
  EXPECT_EQ(wrap_lattice(12, 5), 2);
}

class PeriodicBasis : public ::testing::TestWithParam<Basis> {};

// Each periodic basis repeats exactly (same lattice values, same fractional position) along every axis,
// for a period that does not divide the permutation's 256, and is not periodic without one.
TEST_P(PeriodicBasis, RepeatsExactlyAfterItsPeriod) {
  FbmParams params;
  params.basis = GetParam();
  params.seed = 8;
  for (int period : {3, 7, 300}) {
    params.period = period;
    const Fbm fbm(params);
    const float p = static_cast<float>(period);
    for (int i = 0; i < 400; ++i) {
      // Quarter-cell steps: exact in float, so x + p is the same fraction of a cell as x.
      const float x = float(i % 40) * 0.25f - 5.0f, y = float(i / 40) * 0.75f - 3.0f,
                  z = float(i % 13) * 0.5f;
      ASSERT_EQ(fbm.basis(x + p, y), fbm.basis(x, y)) << period;
      ASSERT_EQ(fbm.basis(x, y - p), fbm.basis(x, y)) << period;
      ASSERT_EQ(fbm.basis(x - 2 * p, y, z), fbm.basis(x, y, z)) << period;
      ASSERT_EQ(fbm.basis(x, y + p, z), fbm.basis(x, y, z)) << period;
      ASSERT_EQ(fbm.basis(x, y, z + p), fbm.basis(x, y, z)) << period;
    }
  }
  params.period = 0;
  const Fbm plain(params);
  int repeats = 0;
  for (int i = 0; i < 200; ++i)
    repeats += plain.basis(float(i) * 0.37f + 3.0f, 1.1f) == plain.basis(float(i) * 0.37f, 1.1f);
  EXPECT_LT(repeats, 5);
}

INSTANTIATE_TEST_SUITE_P(Bases, PeriodicBasis, ::testing::Values(Basis::perlin, Basis::value, Basis::worley),
                         [](const auto& test) { return std::string(to_string(test.param)); });

// A periodic fractal makes a tileable height map: with frequency 1/64 and period 4 the terrain repeats
// every 256 m, every octave included (lacunarity 2 and 3). The octave shifts make noise-space coordinates
// round differently, hence a tolerance (1e-4 of the amplitude; 2e-4 for the warp, whose displacement
// carries the rounding into the final fBm) rather than equality.
TEST(Periodic, FractalHeightMapTiles) {
  for (Fractal fractal : {Fractal::fbm, Fractal::ridged, Fractal::derivative, Fractal::warp}) {
    for (float lacunarity : {2.0f, 3.0f}) {
      FbmParams params;
      params.fractal = fractal;
      params.frequency = 1.0f / 64.0f;
      params.period = 4;
      params.lacunarity = lacunarity;
      params.octaves = 6;
      params.amplitude = 100.0f;
      const HeightField a = generate_heightmap_cpu(params, {0.0f, 0.0f, 256.0f}, 65);
      const HeightField b = generate_heightmap_cpu(params, {256.0f, -512.0f, 256.0f}, 65);
      double worst = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k)
        worst = std::max(worst, double(std::abs(a.values()[k] - b.values()[k])));
      const double tolerance = (fractal == Fractal::warp ? 2e-4 : 1e-4) * params.amplitude;
      EXPECT_LT(worst, tolerance) << to_string(fractal) << " lacunarity " << lacunarity;
      // ... and its opposite edges meet: column 0 equals column 64.
      for (int j = 0; j < 65; ++j) EXPECT_NEAR(a.at(0, j), a.at(64, j), tolerance) << to_string(fractal);
    }
  }
}

TEST(Periodic, RefusesWhatCannotTile) {
  FbmParams params;
  params.period = 4;
  params.lacunarity = 2.5f;
  EXPECT_THROW(validate(params), relief::Error);
  params.lacunarity = 2.0f;
  params.basis = Basis::simplex;
  EXPECT_THROW(validate(params), relief::Error);
  params.basis = Basis::perlin;
  params.period = 1 << 16;
  params.octaves = 16;  // 2^16 * 2^15 cells: beyond exact float lattice coordinates
  EXPECT_THROW(validate(params), relief::Error);
  params.period = -1;
  EXPECT_THROW(validate(params), relief::Error);
  params.period = 3;
  params.octaves = 8;
  EXPECT_NO_THROW(validate(params));
}
