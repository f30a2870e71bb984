#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/basis.hpp"
#include "relief/noise/fbm.hpp"

using namespace relief::noise;

namespace {

struct BasisCase {
  std::string name;
  Basis basis;
  CellularParams cellular;
  float low, high;       // the range the basis must stay in
  float mean_tolerance;  // |mean| over a large window, or the expected mean for Worley
  float expected_mean;
};

float sample_at(const Fbm& fbm, int i, int dimensions) {
  const float x = (relief::hash_to_unit_float(relief::hash_u32(3 * std::uint32_t(i))) - 0.5f) * 2000.0f;
  const float y = (relief::hash_to_unit_float(relief::hash_u32(3 * std::uint32_t(i) + 1)) - 0.5f) * 2000.0f;
  const float z = (relief::hash_to_unit_float(relief::hash_u32(3 * std::uint32_t(i) + 2)) - 0.5f) * 2000.0f;
  return dimensions == 2 ? fbm.basis(x, y) : fbm.basis(x, y, z);
}

FbmParams params_for(const BasisCase& c, std::uint32_t seed = 7) {
  FbmParams params;
  params.basis = c.basis;
  params.cellular = c.cellular;
  params.seed = seed;
  return params;
}

class EveryBasis : public ::testing::TestWithParam<BasisCase> {};

}  // namespace

TEST_P(EveryBasis, StaysInRangeWithTheExpectedMean) {
  const BasisCase& c = GetParam();
  const Fbm fbm(params_for(c));
  for (int dimensions : {2, 3}) {
    double sum = 0.0;
    float low = 1e9f, high = -1e9f;
    const int count = 200000;
    for (int i = 0; i < count; ++i) {
      const float v = sample_at(fbm, i, dimensions);
      ASSERT_TRUE(std::isfinite(v));
      low = std::min(low, v);
      high = std::max(high, v);
      sum += v;
    }
    EXPECT_GE(low, c.low) << dimensions << "D";
    EXPECT_LE(high, c.high) << dimensions << "D";
    EXPECT_GT(high - low, 0.5f * (c.high - c.low)) << dimensions << "D: the range is barely used";
    EXPECT_NEAR(sum / count, c.expected_mean, c.mean_tolerance) << dimensions << "D";
  }
}

TEST_P(EveryBasis, IsDeterministicAndSeedSensitive) {
  const BasisCase& c = GetParam();
  const Fbm a(params_for(c, 1)), b(params_for(c, 1)), other(params_for(c, 2));
  int differing = 0;
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(sample_at(a, i, 2), sample_at(b, i, 2));
    ASSERT_EQ(sample_at(a, i, 3), sample_at(b, i, 3));
    differing += sample_at(a, i, 2) != sample_at(other, i, 2);
  }
  EXPECT_GT(differing, 1900);
}

TEST_P(EveryBasis, IsContinuous) {
  // A step of 1e-3 cell changes a continuous noise by at most its Lipschitz constant times the step;
  // 8 covers every basis here (value noise's steepest slope is 2 * 1.875, simplex's about 7).
  const BasisCase& c = GetParam();
  const Fbm fbm(params_for(c));
  for (int i = 0; i < 5000; ++i) {
    const float x = relief::hash_to_unit_float(relief::hash_u32(std::uint32_t(i))) * 100.0f;
    const float y = relief::hash_to_unit_float(relief::hash_u32(std::uint32_t(i) + 99991u)) * 100.0f;
    ASSERT_LT(std::abs(fbm.basis(x + 1e-3f, y) - fbm.basis(x, y)), 8e-3f) << x << "," << y;
    ASSERT_LT(std::abs(fbm.basis(x, y, 0.5f) - fbm.basis(x, y + 1e-3f, 0.5f)), 8e-3f);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bases, EveryBasis,
    ::testing::Values(BasisCase{"perlin", Basis::perlin, {}, -1.0363539f, 1.0363539f, 0.01f, 0.0f},
                      BasisCase{"value", Basis::value, {}, -1.0f, 1.0f, 0.01f, 0.0f},
                      BasisCase{"simplex", Basis::simplex, {}, -1.0f, 1.0f, 0.01f, 0.0f},
                      BasisCase{"worley_f1", Basis::worley, {}, 0.0f, 1.5f, 0.15f, 0.45f},
                      BasisCase{"worley_f2_manhattan",
                                Basis::worley,
                                {CellularReturn::f2, CellularDistance::manhattan, 1.0f},
                                0.0f,
                                2.5f,
                                0.4f,
                                0.95f},
                      BasisCase{"worley_f2_minus_f1_chebyshev",
                                Basis::worley,
                                {CellularReturn::f2_minus_f1, CellularDistance::chebyshev, 0.8f},
                                0.0f,
                                1.2f,
                                0.2f,
                                0.3f}),
    [](const auto& test) { return test.param.name; });

TEST(Value, EqualsTheLatticeValueAtLatticePoints) {
  const std::uint32_t key = seed_key(3);
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      EXPECT_EQ(value2(key, float(x), float(y)), hash_to_signed_float(lattice_hash(key, x, y)));
}

TEST(Simplex, IsZeroAtSimplexCornersAndNotAxisAligned) {
  // At a lattice corner every contribution's dot product vanishes (its own) or its falloff is zero.
  const std::uint32_t key = seed_key(11);
  EXPECT_EQ(simplex2(key, 0.0f, 0.0f), 0.0f);
  // No axis-aligned grid artefact: the variance of differences along the axes and along the diagonals
  // agree within 15 %.
  double axis = 0.0, diagonal = 0.0;
  const float step = 0.25f;
  for (int i = 0; i < 20000; ++i) {
    const float x = relief::hash_to_unit_float(relief::hash_u32(std::uint32_t(i))) * 500.0f;
    const float y = relief::hash_to_unit_float(relief::hash_u32(std::uint32_t(i) + 7u)) * 500.0f;
    const float n = simplex2(key, x, y);
    const float dx = simplex2(key, x + step, y) - n, dy = simplex2(key, x, y + step) - n;
    const float d1 = simplex2(key, x + step * 0.70710678f, y + step * 0.70710678f) - n;
    const float d2 = simplex2(key, x + step * 0.70710678f, y - step * 0.70710678f) - n;
    axis += dx * dx + dy * dy;
    diagonal += d1 * d1 + d2 * d2;
  }
  EXPECT_NEAR(axis / diagonal, 1.0, 0.15);
}

TEST(Worley, F1IsZeroAtAFeaturePointAndGridAtZeroJitter) {
  CellularParams params;
  params.jitter = 0.0f;  // feature points at cell centres
  const std::uint32_t key = seed_key(5);
  EXPECT_NEAR(cellular2(key, params, 3.5f, -1.5f), 0.0f, 1e-6f);
  EXPECT_NEAR(cellular2(key, params, 3.0f, -1.5f), 0.5f, 1e-6f);
  params.result = CellularReturn::f2_minus_f1;
  EXPECT_NEAR(cellular2(key, params, 3.0f, -1.5f), 0.0f, 1e-6f);  // equidistant from two centres
  params.result = CellularReturn::f1;
  params.distance = CellularDistance::manhattan;
  EXPECT_NEAR(cellular2(key, params, 3.0f, -1.0f), 1.0f, 1e-6f);
  params.distance = CellularDistance::chebyshev;
  EXPECT_NEAR(cellular2(key, params, 3.0f, -1.0f), 0.5f, 1e-6f);
}

TEST(Basis, NamesRoundTrip) {
  for (Basis basis : {Basis::perlin, Basis::value, Basis::simplex, Basis::worley})
    EXPECT_EQ(parse_basis(to_string(basis)), basis);
}

TEST(Worley, JitterOutsideItsRangeIsRefused) {
  FbmParams params;
  params.cellular.jitter = 1.5f;
  EXPECT_THROW(validate(params), relief::Error);
}
