#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "relief/core/hash.hpp"
#include "relief/noise/perlin.hpp"

using namespace relief::noise;

// Values printed by Ken Perlin's reference ImprovedNoise.java (double precision), as quoted by the
// Rosetta Code "Perlin noise" task and reproduced by many independent ports.
TEST(Perlin, MatchesPublishedReferenceValues) {
  const NoiseTables& t = noise_tables(0);
  EXPECT_EQ(perlin3<double>(t, 3.14, 42.0, 7.0), 0.13691995878400012);
  EXPECT_EQ(perlin3<double>(t, -4.20, 10.0, 6.0), 0.14208000000000043);
  EXPECT_EQ(perlin3<double>(t, 0.5, 0.5, 0.5), -0.25);
  EXPECT_EQ(perlin3<double>(t, 0.1, 0.1, 0.1), 0.1861607143544832);
  EXPECT_EQ(fade(0.75), 0.896484375);
}

TEST(Perlin, ReferencePermutationIsAPermutation) {
  std::set<int> values(reference_permutation.begin(), reference_permutation.end());
  EXPECT_EQ(values.size(), 256u);
  EXPECT_EQ(reference_permutation[0], 151);
  EXPECT_EQ(reference_permutation[255], 180);
}

TEST(Perlin, SeededTablesArePermutationsAndDiffer) {
  for (std::uint32_t seed : {1u, 2u, 12345u, 0xffffffffu}) {
    const NoiseTables& t = noise_tables(seed);
    std::set<int> values(t.perm.begin(), t.perm.begin() + 256);
    EXPECT_EQ(values.size(), 256u) << "seed " << seed;
    EXPECT_FALSE(std::equal(reference_permutation.begin(), reference_permutation.end(), t.perm.begin()))
        << seed;
    EXPECT_TRUE(std::equal(t.perm.begin(), t.perm.begin() + 256, t.perm.begin() + 256));
  }
  EXPECT_NE(noise_tables(1).perm, noise_tables(2).perm);
}

TEST(Perlin, ZeroAtLatticePoints) {
  const NoiseTables& t = noise_tables(7);
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y) EXPECT_EQ(perlin2(t, float(x), float(y)), 0.0f);
}

TEST(Perlin, TwoDIsTheZeroSliceOfThreeD) {
  for (std::uint32_t seed : {0u, 99u}) {
    const NoiseTables& t = noise_tables(seed);
    for (int i = 0; i < 20000; ++i) {
      const float x = (relief::hash_to_unit_float(relief::hash_u32(2 * i)) - 0.5f) * 1000.0f;
      const float y = (relief::hash_to_unit_float(relief::hash_u32(2 * i + 1)) - 0.5f) * 1000.0f;
      ASSERT_EQ(perlin2(t, x, y), perlin3<float>(t, x, y, 0.0f)) << x << "," << y;
    }
  }
}

TEST(Perlin, StaysWithinPublishedBound) {
  const NoiseTables& t = noise_tables(0);
  double largest = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = relief::hash_to_unit_float(relief::hash_u32(3 * i)) * 64.0;
    const double y = relief::hash_to_unit_float(relief::hash_u32(3 * i + 1)) * 64.0;
    const double z = relief::hash_to_unit_float(relief::hash_u32(3 * i + 2)) * 64.0;
    largest = std::max(largest, std::abs(perlin3<double>(t, x, y, z)));
    largest = std::max(largest, double(std::abs(perlin2(t, float(x), float(y)))));
  }
  EXPECT_LE(largest, perlin3_bound);
  EXPECT_GT(largest, 0.6);  // a noise that never leaves [-0.6, 0.6] would be wrongly scaled
}

TEST(Perlin, IsContinuous) {
  // The fade curve makes noise C2: a step of 1e-3 changes it by at most |gradient| * step (gradient <= ~2.5).
  const NoiseTables& t = noise_tables(3);
  for (int i = 0; i < 5000; ++i) {
    const float x = relief::hash_to_unit_float(relief::hash_u32(i)) * 100.0f;
    const float y = relief::hash_to_unit_float(relief::hash_u32(i + 777777)) * 100.0f;
    EXPECT_LT(std::abs(perlin2(t, x + 1e-3f, y) - perlin2(t, x, y)), 3e-3f);
    EXPECT_LT(std::abs(perlin2(t, x, y + 1e-3f) - perlin2(t, x, y)), 3e-3f);
  }
}

TEST(Perlin, IsPeriodicOver256Cells) {
  const NoiseTables& t = noise_tables(5);
  EXPECT_EQ(perlin2(t, 3.25f, 7.5f), perlin2(t, 3.25f + 256.0f, 7.5f - 256.0f));
}
