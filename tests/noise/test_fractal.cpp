#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"

using namespace relief::noise;

namespace {
FbmParams unit_params(Fractal fractal) {
  FbmParams params;
  params.fractal = fractal;
  params.amplitude = 1.0f;
  params.offset = 0.0f;
  params.seed = 4;
  return params;
}
}  // namespace

TEST(Fractal, NamesRoundTrip) {
  for (Fractal f :
       {Fractal::fbm, Fractal::turbulence, Fractal::ridged, Fractal::hybrid, Fractal::hetero, Fractal::warp})
    EXPECT_EQ(parse_fractal(to_string(f)), f);
  EXPECT_THROW(parse_fractal("billow"), relief::Error);
}

TEST(Fractal, TurbulenceIsTheSumOfMagnitudes) {
  const FbmParams params = unit_params(Fractal::turbulence);
  FbmParams one = params;
  one.octaves = 1;
  const Fbm turbulence(params), single(one), plain(unit_params(Fractal::fbm));
  for (int i = 0; i < 2000; ++i) {
    const float x = float(i) * 13.7f, z = float(i % 50) * 91.3f;
    EXPECT_GE(turbulence.at(x, z), 0.0f);
    EXPECT_GE(turbulence.at(x, z), std::abs(plain.at(x, z)) - 1e-5f);  // |sum| <= sum of |terms|
    EXPECT_EQ(single.at(x, z), std::abs(single.basis(x * params.frequency, z * params.frequency)));
  }
}

// Each ridged octave is (offset - |n|)^2 <= offset^2 (|n| stays below 2 offset) times a weight in
// [0, 1]: the sum lies in [0, offset^2 * sum_k gain^k].
TEST(Fractal, RidgedStaysInItsAnalyticRange) {
  const FbmParams params = unit_params(Fractal::ridged);
  const Fbm ridged(params);
  const double bound = params.ridge_offset * params.ridge_offset *
                       (1.0 - std::pow(params.gain, params.octaves)) / (1.0 - params.gain);
  float low = 1e9f, high = -1e9f;
  for (int i = 0; i < 256; ++i)
    for (int j = 0; j < 256; ++j) {
      const float v = ridged.at(float(i) * 17.0f, float(j) * 19.0f);
      low = std::min(low, v);
      high = std::max(high, v);
    }
  EXPECT_GE(low, 0.0f);
  EXPECT_LE(high, bound);
  EXPECT_GT(high, 0.8 * params.ridge_offset * params.ridge_offset);  // the ridges do reach near the top
}

// Roughness of the highest tenth of a map over that of the lowest tenth; roughness is the mean
// |Laplacian| of the samples.
static double peak_to_valley_roughness(const FbmParams& params) {
  const WorldWindow window{0.0f, 0.0f, 8192.0f};
  const auto heights = generate_heightmap_cpu(params, window, 257);
  std::vector<std::pair<float, float>> samples;  // height, roughness
  for (int j = 1; j < 256; ++j)
    for (int i = 1; i < 256; ++i) {
      const float h = heights.at(i, j);
      const float laplacian = heights.at(i - 1, j) + heights.at(i + 1, j) + heights.at(i, j - 1) +
                              heights.at(i, j + 1) - 4.0f * h;
      samples.emplace_back(h, std::abs(laplacian));
    }
  std::sort(samples.begin(), samples.end());
  const std::size_t decile = samples.size() / 10;
  double low = 0.0, high = 0.0;
  for (std::size_t k = 0; k < decile; ++k) {
    low += samples[k].second;
    high += samples[samples.size() - 1 - k].second;
  }
  return high / low;
}

// Musgrave's hybrid multifractal damps each octave where the terrain so far is low: valleys come out
// smoother than peaks, where plain fBm is equally rough at every height.
TEST(Fractal, HybridIsSmootherInValleysThanOnPeaks) {
  FbmParams hybrid = unit_params(Fractal::hybrid);
  hybrid.ridge_offset = 0.7f;
  const double hybrid_ratio = peak_to_valley_roughness(hybrid);
  const double fbm_ratio = peak_to_valley_roughness(unit_params(Fractal::fbm));
  EXPECT_GT(hybrid_ratio, 1.4);
  EXPECT_LT(std::abs(fbm_ratio - 1.0), 0.2) << "the measure itself favours peaks: " << fbm_ratio;
  EXPECT_GT(hybrid_ratio, fbm_ratio + 0.3);
}

TEST(Fractal, OutOfRangeMultifractalParametersAreRefused) {
  FbmParams params;
  params.ridge_offset = -1.0f;
  EXPECT_THROW(validate(params), relief::Error);
  params.ridge_offset = 1.0f;
  params.ridge_gain = 100.0f;
  EXPECT_THROW(validate(params), relief::Error);
}

TEST(Fractal, WarpWithoutStrengthIsPlainFbm) {
  FbmParams warp = unit_params(Fractal::warp);
  warp.warp_strength = 0.0f;
  const Fbm warped(warp), plain(unit_params(Fractal::fbm));
  for (int i = 0; i < 500; ++i) {
    const float x = float(i) * 31.0f, z = float(i % 23) * 57.0f;
    ASSERT_EQ(warped.at(x, z), plain.at(x, z));
  }
  warp.warp_strength = 2.0f;
  const Fbm strong(warp);
  int moved = 0;
  for (int i = 0; i < 500; ++i)
    moved += strong.at(float(i) * 31.0f, 0.0f) != plain.at(float(i) * 31.0f, 0.0f);
  EXPECT_GT(moved, 450);
  warp.warp_levels = 3;
  EXPECT_THROW(validate(warp), relief::Error);
}
