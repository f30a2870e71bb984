// Terrain statistics on surfaces with known answers, and on a real DEM against independently measured
// values (tests/data/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/terrain/fft.hpp"
#include "relief/terrain/terrain_statistics.hpp"
#include "terrain_test_support.hpp"

namespace {
using namespace relief_terrain_test;
using relief::terrain::analyse_drainage;
using relief::terrain::analyse_terrain;
using relief::terrain::GridSpacing;
using relief::terrain::TerrainStatistics;
using relief::terrain::TerrainStatisticsOptions;

std::string error_of(const HeightField& heights, const GridSpacing& spacing,
                     const TerrainStatisticsOptions& options = {}) {
  try {
    analyse_terrain(heights, spacing, options);
  } catch (const relief::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// --- planes and cones: no concavity ------------------------------------------------------------------------

// Parallel flow down a plane: every channel cell has the plane's slope, so θ is 0 and k_s the slope;
// the flow length grows in step with the area (h = 1); half the relief lies below the mean.
TEST(TerrainStatistics, TiltedPlane) {
  const int width = 24, height = 400;
  const GridSpacing spacing{15.0, 10.0};
  const HeightField plane = field(width, height, [&](int, int z) { return 0.08 * z * spacing.dz; });
  TerrainStatisticsOptions options;
  options.channel_area_m2 = 20 * 150.0;  // 20 cells
  const TerrainStatistics s = analyse_terrain(plane, spacing, options);
  EXPECT_NEAR(s.hypsometric_integral, 0.5, 1e-6);  // float heights
  EXPECT_NEAR(s.concavity, 0.0, 1e-6);
  EXPECT_NEAR(s.steepness, 0.08, 1e-6);
  EXPECT_NEAR(s.hack_exponent, 1.0, 0.03);
  EXPECT_EQ(s.depression_fraction, 0.0);
  // Interior cell (x, z) gathers the height - 1 - z cells above it in its column, and the outlet below
  // row 1 all height - 1: the channels are the cells with at least 20, and all but the outlets are dz from
  // their receivers.
  const std::size_t flowing = static_cast<std::size_t>(width - 2) * (height - 1 - 20);
  EXPECT_EQ(s.channel_cells, flowing + (width - 2));
  EXPECT_NEAR(s.drainage_density, flowing * spacing.dz / (width * height * spacing.dx * spacing.dz), 1e-12);
}

// A cone has the same slope everywhere: its concavity is 0 (the D8 paths bend a little around the rays,
// so not exactly), and its hypsometric integral over the square is 1 - mean radius / corner radius,
// (√2 + asinh 1) / 3 half-sides over √2 half-sides.
TEST(TerrainStatistics, Cone) {
  const int size = 201;
  const double centre = 100.0, slope = 0.3, spacing = 10.0;
  const HeightField cone = field(size, size, [&](int x, int z) {
    return 2000.0 - slope * spacing * std::hypot(x - centre, z - centre);
  });
  TerrainStatisticsOptions options;
  options.channel_area_m2 = 30 * spacing * spacing;
  const TerrainStatistics s = analyse_terrain(cone, {spacing, spacing}, options);
  const double expected_hi = 1.0 - (std::sqrt(2.0) + std::asinh(1.0)) / (3.0 * std::sqrt(2.0));
  EXPECT_NEAR(s.hypsometric_integral, expected_hi, 0.005);
  EXPECT_NEAR(s.concavity, 0.0, 0.05);
  EXPECT_LE(s.steepness, slope * 1.10);
  EXPECT_GE(s.steepness, slope * 0.85);
  EXPECT_EQ(s.depression_fraction, 0.0);
}

// --- steady-state stream power: S = k A^-θ exactly ---------------------------------------------------------

// A 1D profile on a long strip: each column flows straight down to row 0, the area at row z is the
// height - 1 - z cells above it, and the heights are integrated so that the drop from each cell to its
// receiver is exactly k A^-θ times the distance. With single-cell slopes θ and k come back exactly (up
// to float heights); with the default 10-cell reach the averaging bends the relation slightly.
TEST(TerrainStatistics, StreamPowerProfileRecoversConcavity) {
  const int width = 18, height = 4096;
  const GridSpacing spacing{30.0, 10.0};
  const double cell_area = spacing.dx * spacing.dz;
  for (const double theta : {0.35, 0.6}) {
    const double k = 50.0;
    std::vector<double> profile(height, 0.0);
    for (int z = 1; z < height - 1; ++z) {
      profile[z] = profile[z - 1] + k * std::pow((height - 1 - z) * cell_area, -theta) * spacing.dz;
    }
    profile[height - 1] = profile[height - 2];
    const HeightField strip = field(width, height, [&](int, int z) { return profile[z]; });
    for (const int reach : {1, 10}) {
      TerrainStatisticsOptions options;
      options.channel_area_m2 = 20 * cell_area;
      options.reach_cells = reach;
      const TerrainStatistics s = analyse_terrain(strip, spacing, options);
      EXPECT_NEAR(s.concavity, theta, reach == 1 ? 0.002 : 0.02) << "θ " << theta << ", reach " << reach;
      if (reach == 1) {
        EXPECT_NEAR(s.steepness / k, 1.0, 0.02) << "θ " << theta;
      }
    }
  }
}

// A 2D steady-state landscape: starting from hashed bumps, the heights are rebuilt from the outlets up
// so that every cell stands k A^-θ times the step above its receiver, and rebuilt again on the new
// drainage until the network no longer changes. Then the law holds on every cell of a branching network.
HeightField steady_state_landscape(int size, const GridSpacing& spacing, double theta, double k) {
  HeightField h = field(size, size, [](int x, int z) {
    return 20.0 * relief::hash_to_unit_double(
                      relief::hash_combine(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(z))) +
           0.3 * std::hypot(x - 64.0, z - 64.0);
  });
  std::vector<std::int32_t> previous;
  for (int round = 0; round < 100; ++round) {
    const Drainage d = analyse_drainage(h, spacing);
    if (d.receiver == previous) return h;
    previous = d.receiver;
    std::vector<double> rebuilt(d.cells(), 0.0);
    for (const std::int32_t c : d.order) {
      const auto i = static_cast<std::size_t>(c);
      const std::int32_t r = d.receiver[i];
      if (r == Drainage::no_receiver) continue;
      rebuilt[i] = rebuilt[static_cast<std::size_t>(r)] + k * std::pow(d.area[i], -theta) * d.step_length(c);
    }
    for (std::size_t i = 0; i < d.cells(); ++i) h.values()[i] = static_cast<float>(rebuilt[i]);
  }
  ADD_FAILURE() << "the landscape did not settle";
  return h;
}

// Single-cell slopes: the law holds cell by cell. (A 10-cell reach runs past confluences on a network
// this small and lowers θ by about 0.12: the reach is for quantised real heights, not for this.)
TEST(TerrainStatistics, SteadyStateStreamPowerLandscapeRecoversConcavity) {
  const GridSpacing spacing{20.0, 25.0};
  for (const double theta : {0.4, 0.55}) {
    const HeightField h = steady_state_landscape(129, spacing, theta, 200.0);
    TerrainStatisticsOptions options;
    options.channel_area_m2 = 10 * spacing.dx * spacing.dz;
    options.reach_cells = 1;
    const TerrainStatistics s = analyse_terrain(h, spacing, options);
    EXPECT_NEAR(s.concavity, theta, 0.02) << "θ " << theta;
    EXPECT_NEAR(s.steepness / 200.0, 1.0, 0.05) << "θ " << theta;
    EXPECT_GT(s.slope_area.bins, 10);
  }
}

// --- a known pit ---------------------------------------------------------------------------------------

TEST(TerrainStatistics, DepressionFractionIsThePitsShareOfTheMap) {
  const int width = 64, height = 48;
  auto in_pit = [](int x, int z) { return std::hypot(x - 30.0, z - 20.0) < 6.0; };
  int pit_cells = 0;
  for (int z = 0; z < height; ++z)
    for (int x = 0; x < width; ++x) pit_cells += in_pit(x, z);
  const HeightField pitted =
      field(width, height, [&](int x, int z) { return 0.5 * z + 0.1 * x - (in_pit(x, z) ? 40.0 : 0.0); });
  TerrainStatisticsOptions options;
  options.channel_area_m2 = 5.0;
  const TerrainStatistics s = analyse_terrain(pitted, {1.0, 1.0}, options);
  EXPECT_DOUBLE_EQ(s.depression_fraction, static_cast<double>(pit_cells) / (width * height));
}

// --- the power spectrum --------------------------------------------------------------------------------

// A field with P(k) ∝ k^-β, made in Fourier space (amplitudes k^-β/2, hashed phases) on cells that are
// not square, then transformed back: the fitted slope must find β again.
HeightField power_law_field(std::size_t width, std::size_t height, const GridSpacing& spacing, double beta,
                            std::uint32_t seed) {
  std::vector<std::complex<double>> spectrum(width * height);
  for (std::size_t j = 0; j < height; ++j) {
    for (std::size_t i = 0; i < width; ++i) {
      if (i == 0 && j == 0) continue;
      const double fx =
          (i <= width / 2 ? double(i) : double(i) - double(width)) / (double(width) * spacing.dx);
      const double fz =
          (j <= height / 2 ? double(j) : double(j) - double(height)) / (double(height) * spacing.dz);
      const double phase =
          2.0 * std::numbers::pi *
          relief::hash_to_unit_double(relief::hash_combine(seed, static_cast<std::uint32_t>(j * width + i)));
      spectrum[j * width + i] = std::polar(std::pow(std::hypot(fx, fz), -beta / 2.0), phase);
    }
  }
  relief::terrain::fft_2d(spectrum, width, height, true);
  double peak = 0.0;
  for (const auto& v : spectrum) peak = std::max(peak, std::abs(v.real()));
  HeightField h(static_cast<int>(width), static_cast<int>(height));
  for (std::size_t i = 0; i < spectrum.size(); ++i)
    h.values()[i] = static_cast<float>(300.0 * spectrum[i].real() / peak);
  return h;
}

// One map's estimate scatters by about 0.07 (the window mixes the few coefficients of the longest
// wavelengths, and every bin weighs the same), so the test takes the mean of four seeds within 0.1, and
// each seed within 0.25.
TEST(TerrainStatistics, PowerLawSpectrumSlopeIsRecovered) {
  const GridSpacing spacing{30.0, 45.0};
  for (const double beta : {2.0, 3.0, 3.5}) {
    double sum = 0.0;
    for (const std::uint32_t seed : {1u, 2u, 3u, 4u}) {
      const double fitted =
          relief::terrain::spectral_slope(power_law_field(1024, 512, spacing, beta, seed), spacing).beta;
      EXPECT_NEAR(fitted, beta, 0.25) << "β " << beta << ", seed " << seed;
      sum += fitted;
    }
    EXPECT_NEAR(sum / 4.0, beta, 0.1) << "β " << beta;
  }
}

// --- anisotropic spacing -------------------------------------------------------------------------------

// Turning the map a quarter (columns become rows, dx and dz swap) is the same terrain: the statistics
// that do not depend on how ties between equal heights are broken agree exactly, the drainage fits
// nearly (the flood visits flats in another order).
TEST(TerrainStatistics, TransposedMapWithSwappedSpacingGivesTheSameStatistics) {
  const HeightField dem = relief::io::read_heightmap(RELIEF_SOURCE_DIR "/tests/data/jacksboro-dem.pfm");
  HeightField turned(dem.height(), dem.width());
  for (int z = 0; z < dem.height(); ++z)
    for (int x = 0; x < dem.width(); ++x) turned.at(z, x) = dem.at(x, z);
  const TerrainStatistics a = analyse_terrain(dem, {74.48, 92.46});
  const TerrainStatistics b = analyse_terrain(turned, {92.46, 74.48});
  EXPECT_EQ(a.hypsometric_integral, b.hypsometric_integral);
  EXPECT_EQ(a.depression_fraction, b.depression_fraction);
  EXPECT_NEAR(a.spectrum.beta, b.spectrum.beta, 1e-9);
  EXPECT_NEAR(a.concavity, b.concavity, 0.005);
  EXPECT_NEAR(a.hack_exponent, b.hack_exponent, 0.005);
  EXPECT_NEAR(a.drainage_density, b.drainage_density, 0.001 * a.drainage_density);
  // The wrong way round it is another terrain: the spacing is not ignored.
  const TerrainStatistics wrong = analyse_terrain(dem, {92.46, 74.48});
  EXPECT_GT(std::abs(wrong.drainage_density - a.drainage_density), 0.005 * a.drainage_density);
  EXPECT_GT(std::abs(wrong.spectrum.beta - a.spectrum.beta), 0.03);
}

// --- the real DEM --------------------------------------------------------------------------------------

// The four values measured by an independent implementation (tests/data/README.md), each within ±0.05.
TEST(RealDem, AgreesWithTheReferenceStatistics) {
  const HeightField dem = relief::io::read_heightmap(RELIEF_SOURCE_DIR "/tests/data/jacksboro-dem.pfm");
  ASSERT_EQ(dem.width(), 403);
  ASSERT_EQ(dem.height(), 344);
  const TerrainStatistics s = analyse_terrain(dem, {74.48, 92.46});
  EXPECT_NEAR(s.concavity, 0.41, 0.05);
  EXPECT_NEAR(s.hack_exponent, 0.54, 0.05);
  EXPECT_NEAR(s.hypsometric_integral, 0.35, 0.05);
  EXPECT_NEAR(s.spectrum.beta, 3.24, 0.05);
  EXPECT_EQ(s.min_height, 236.0);
  EXPECT_EQ(s.max_height, 1076.0);
}

// The README's remark: single-cell slopes on whole-metre heights flatten the relation.
TEST(RealDem, SingleCellSlopesUnderestimateConcavity) {
  const HeightField dem = relief::io::read_heightmap(RELIEF_SOURCE_DIR "/tests/data/jacksboro-dem.pfm");
  TerrainStatisticsOptions single;
  single.reach_cells = 1;
  EXPECT_LT(analyse_terrain(dem, {74.48, 92.46}, single).concavity,
            analyse_terrain(dem, {74.48, 92.46}).concavity - 0.05);
}

// --- refusals ------------------------------------------------------------------------------------------

TEST(TerrainStatistics, RefusesMapsSmallerThan16x16) {
  EXPECT_EQ(error_of(HeightField(15, 40, 1.0f), {1.0, 1.0}),
            "the height map is 15x40; the analysis needs at least 16x16 samples");
  EXPECT_EQ(error_of(HeightField(4, 4, 1.0f), {1.0, 1.0}),
            "the height map is 4x4; the analysis needs at least 16x16 samples");
}

TEST(TerrainStatistics, RefusesNonFiniteHeightsBadSpacingsAndFlatMaps) {
  HeightField h = field(32, 32, [](int x, int z) { return x + z; });
  h.at(5, 9) = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(error_of(h, {1.0, 1.0}),
            "height at column 5, row 9 is -infinity; the analysis needs finite heights");
  const HeightField ramp = field(32, 32, [](int x, int z) { return x + z; });
  EXPECT_EQ(error_of(ramp, {0.0, 1.0}), "sample spacing dx = 0 m is not a finite distance above 0");
  EXPECT_EQ(error_of(ramp, {1.0, std::numeric_limits<double>::quiet_NaN()}),
            "sample spacing dz = NaN m is not a finite distance above 0");
  EXPECT_EQ(error_of(HeightField(32, 32, 7.0f), {1.0, 1.0}),
            "all heights are 7 m: a flat map has no relief to analyse");
}

TEST(TerrainStatistics, RefusesTooFewChannelCellsSayingHowMany) {
  // A 32 x 32 plane of 1 m cells: the most any cell drains is 30 m², so no cell reaches 1e5 m².
  const HeightField ramp = field(32, 32, [](int, int z) { return z; });
  EXPECT_EQ(error_of(ramp, {1.0, 1.0}),
            "too few channel cells to fit: 0 of the map's 1024 cells drain at least 100000 m² (the channel "
            "threshold), and the fits need at least 15; lower the channel area or analyse a larger map");
  // Enough cells, but of nearly one area: they fill one bin, and a line needs three.
  TerrainStatisticsOptions options;
  options.channel_area_m2 = 28.0;
  EXPECT_EQ(error_of(ramp, {1.0, 1.0}, options),
            "too few channel cells to fit the slope-area relation: 90 cells fill 1 drainage-area bin of at "
            "least 5 cells (10 bins per decade), and a line needs 3");
}

TEST(TerrainStatistics, RefusesBadOptions) {
  const HeightField ramp = field(32, 32, [](int x, int z) { return x + z; });
  TerrainStatisticsOptions options;
  options.reach_cells = 0;
  EXPECT_EQ(error_of(ramp, {1.0, 1.0}, options), "reach 0 cells is outside [1, 10000]");
  options = {};
  options.channel_area_m2 = -5.0;
  EXPECT_EQ(error_of(ramp, {1.0, 1.0}, options), "channel area -5 m² is not a finite area above 0");
}

}  // namespace

// The sea is base level: a basin below sea level is an outlet, not a closed depression, and a river
// falls to the water's surface, not to the sea floor.
TEST(TerrainStatistics, TheSeaIsAnOutletNotADepression) {
  relief::HeightField heights(64, 64);
  for (int z = 0; z < 64; ++z)
    for (int x = 0; x < 64; ++x) heights.at(x, z) = 2.0f + 0.5f * static_cast<float>(x);  // land rising east
  for (int z = 20; z < 44; ++z)
    for (int x = 10; x < 30; ++x) heights.at(x, z) = -50.0f;  // a sunk basin, below sea level
  relief::terrain::DrainageOptions dry;
  const relief::terrain::Drainage without = relief::terrain::analyse_drainage(heights, {10.0, 10.0}, dry);
  EXPECT_GT(without.depression_fraction, 0.1);
  relief::terrain::DrainageOptions wet;
  wet.sea_level = 0.0;
  const relief::terrain::Drainage with = relief::terrain::analyse_drainage(heights, {10.0, 10.0}, wet);
  EXPECT_EQ(with.depression_fraction, 0.0);
  const std::size_t sea_cell = 30 * 64 + 20, coast = 30 * 64 + 30;
  EXPECT_EQ(with.receiver[sea_cell], relief::terrain::Drainage::no_receiver);
  EXPECT_EQ(with.filled[sea_cell], 0.0f);                                    // the water's surface
  EXPECT_EQ(with.receiver[coast], static_cast<std::int32_t>(30 * 64 + 29));  // into the sea, westwards
  // The hypsometric integral of the land alone (the basin left out).
  double sum = 0.0, low = 1e9, high = -1e9;
  int land = 0;
  for (float h : heights.values()) {
    if (h <= 0.0f) continue;
    sum += h;
    low = std::min(low, double(h));
    high = std::max(high, double(h));
    ++land;
  }
  EXPECT_NEAR(relief::terrain::hypsometric_integral(heights, 0.0), (sum / land - low) / (high - low), 1e-12);
  EXPECT_NE(relief::terrain::hypsometric_integral(heights, 0.0),
            relief::terrain::hypsometric_integral(heights));
}
