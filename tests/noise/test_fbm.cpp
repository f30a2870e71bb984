#include <gtest/gtest.h>

#include <cmath>

#include "relief/core/error.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/perlin.hpp"

using namespace relief::noise;

TEST(Fbm, OneOctaveIsTheBasisNoise) {
  FbmParams params;
  params.octaves = 1;
  params.amplitude = 1.0f;
  params.frequency = 0.01f;
  params.seed = 42;
  const NoiseTables& t = noise_tables(params.seed);
  for (float x = -300.0f; x < 300.0f; x += 13.7f)
    for (float z = -300.0f; z < 300.0f; z += 17.1f)
      ASSERT_EQ(Fbm(params).at(x, z), perlin2(t, x * 0.01f, z * 0.01f));
}

TEST(Fbm, AmplitudeAndOffsetScale) {
  FbmParams params;
  params.seed = 9;
  FbmParams scaled = params;
  scaled.amplitude = params.amplitude * 2.0f;
  scaled.offset = 10.0f;
  EXPECT_FLOAT_EQ(Fbm(scaled).at(123.0f, 456.0f), 10.0f + 2.0f * Fbm(params).at(123.0f, 456.0f));
}

TEST(Fbm, BoundedByGeometricSeries) {
  FbmParams params;
  params.amplitude = 1.0f;
  const Fbm fbm(params);
  const double bound = perlin3_bound * (1.0 - std::pow(params.gain, params.octaves)) / (1.0 - params.gain);
  for (int i = 0; i < 256; ++i)
    for (int j = 0; j < 256; ++j) ASSERT_LE(std::abs(fbm.at(i * 37.0f, j * 41.0f)), bound);
}

TEST(Fbm, DeterministicAndSeedDependent) {
  const WorldWindow window{0.0f, 0.0f, 2000.0f};
  FbmParams params;
  params.seed = 1;
  const auto a = generate_heightmap_cpu(params, window, 64);
  const auto b = generate_heightmap_cpu(params, window, 64);
  params.seed = 2;
  const auto c = generate_heightmap_cpu(params, window, 64);
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.values()[k], b.values()[k]);
    differing += a.values()[k] != c.values()[k];
  }
  EXPECT_GT(differing, int(a.size()) * 9 / 10);
}

TEST(Fbm, AdjacentWindowsShareTheirEdge) {
  FbmParams params;
  const auto left = generate_heightmap_cpu(params, {0.0f, 0.0f, 1024.0f}, 65);
  const auto right = generate_heightmap_cpu(params, {1024.0f, 0.0f, 1024.0f}, 65);
  for (int j = 0; j < 65; ++j) EXPECT_EQ(left.at(64, j), right.at(0, j));
}

TEST(Fbm, ValidationNamesTheParameter) {
  FbmParams params;
  params.octaves = 0;
  try {
    validate(params);
    FAIL();
  } catch (const relief::Error& e) {
    EXPECT_NE(std::string(e.what()).find("octaves = 0"), std::string::npos) << e.what();
  }
  params.octaves = 8;
  params.gain = std::nanf("");
  EXPECT_THROW(validate(params), relief::Error);
  EXPECT_THROW(validate_heightmap_size(100000), relief::Error);
  EXPECT_THROW(validate_heightmap_size(0), relief::Error);
  EXPECT_THROW(parse_basis("perlinn"), relief::Error);
}
