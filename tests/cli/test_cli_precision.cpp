// End-to-end tests of precision far from the origin (issue 11): the noise is anchored in double, so
// heights 1e6 to 1e7 m out still change from sample to sample.
#include <gtest/gtest.h>

#include <set>

#include "../support/cli_fixture.hpp"

namespace {
using namespace relief_cli_test;

// A row of 65 samples 0.25 m apart at 1e7 m: in float the coordinates stepped by 1 m, so the row held
// 17 distinct heights.
TEST_F(Cli, HeightmapFarFromTheOriginHasADistinctHeightPerSample) {
  const std::string out = in_work("far.pfm");
  const Result result =
      relief({"heightmap", "--size", "65", "--origin", "1e7,1e7", "--extent", "16", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result;
  const std::vector<float> heights = heights_of(out);
  ASSERT_EQ(heights.size(), 65u * 65u);
  for (int row : {0, 32, 64}) {
    const std::set<float> distinct(heights.begin() + row * 65, heights.begin() + row * 65 + 65);
    EXPECT_EQ(distinct.size(), 65u) << "row " << row;
  }
}

// `relief sample` at (1e6 + 0.01 k, 1e6 + 0.007 k): the coordinates are read as double and both the CPU
// reference and the GPU sampler give a new height at every step (float repeated each for several steps).
TEST_F(Cli, SampleFarFromTheOriginChangesEveryCentimetre) {
  std::string input;
  for (int k = 0; k < 100; ++k) {
    input += std::to_string(1e6 + 0.01 * k) + " " + std::to_string(1e6 + 0.007 * k) + "\n";
  }
  for (bool gpu : {false, true}) {
    const std::vector<std::string> args{"sample", "--path", gpu ? "gpu" : "cpu"};
    const Result result = relief(args, input);
    ASSERT_EQ(result.exit_code, 0) << result;
    const std::vector<float> values = parse_floats(result.out);
    ASSERT_EQ(values.size(), 100u);
    for (std::size_t k = 1; k < values.size(); ++k)
      ASSERT_NE(values[k], values[k - 1]) << (gpu ? "GPU" : "CPU") << " step " << k;
  }
}

}  // namespace
