#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "relief/core/grid.hpp"
#include "relief/terrain/drainage.hpp"

namespace relief::terrain {

struct TerrainStatisticsOptions {
  // Cells draining at least this area (m²) are channels: the slope-area and Hack fits and the drainage
  // density use them.
  double channel_area_m2 = 1e5;
  // The slope of a channel cell is the drop over the flow distance to the cell this many receivers
  // downstream (fewer near an outlet): whole-metre heights make single-cell slopes mostly 0 or 1 m per
  // cell, which flattens the slope-area relation.
  int reach_cells = 10;
  // Log-spaced bins of drainage area per decade for the slope-area and Hack fits.
  int bins_per_decade = 10;
  // A bin holding fewer channel cells is left out of the fits (its median is noise).
  int min_cells_per_bin = 5;
  DrainageOptions drainage;
};

// Throws relief::Error naming the first option out of range.
void validate(const TerrainStatisticsOptions& options);

// y = coefficient * x^exponent, fitted by least squares of log10 y on log10 x over binned medians.
struct PowerLawFit {
  double exponent = 0.0;
  double coefficient = 0.0;
  int bins = 0;            // bins that entered the fit
  double r_squared = 0.0;  // of the fit in log-log space (1 when the bins lie on a line)
  double x_min = 0.0;      // the range of bin medians fitted
  double x_max = 0.0;
};

// Fits y = c x^e to the points (x[i], y[i]) with x, y > 0 (others are skipped): the points are put into
// bins of log10 x, `bins_per_decade` per decade starting at `x_start`; each bin with at least
// `min_per_bin` points gives one point (median log10 x, median log10 y), and those are fitted by least
// squares. Medians, not means: a few cells on a flat or a cliff must not pull a bin. Throws
// relief::Error (saying what `what` is and how many bins there were) when fewer than 3 bins qualify.
PowerLawFit fit_binned_power_law(std::span<const double> x, std::span<const double> y, double x_start,
                                 int bins_per_decade, int min_per_bin, const char* what);

// (mean - min) / (max - min) of the heights: the share of the relief that lies below the mean.
// Over the land only when a sea level is given.
double hypsometric_integral(const HeightField& heights, std::optional<double> sea_level = std::nullopt);

// The radially averaged 2D power spectrum, in log-spaced bins of the wavenumber k (cycles per metre,
// k = sqrt(kx² + kz²) with each axis's own spacing).
struct RadialSpectrum {
  std::vector<double> k;      // mean wavenumber of the bin
  std::vector<double> power;  // mean power of the bin (arbitrary but consistent units)
  std::vector<int> count;     // Fourier coefficients in the bin
};
RadialSpectrum radial_power_spectrum(const HeightField& heights, const GridSpacing& spacing,
                                     int bins_per_decade = 20);

struct SpectralSlope {
  double beta = 0.0;  // P(k) ∝ k^-beta
  double min_wavelength_m = 0.0;
  double max_wavelength_m = 0.0;
  int bins = 0;
};
// β fitted over the middle wavenumbers (see the .cpp for the range and why).
SpectralSlope spectral_slope(const HeightField& heights, const GridSpacing& spacing);

struct TerrainStatistics {
  int width = 0;
  int height = 0;
  GridSpacing spacing;
  double min_height = 0.0;
  double max_height = 0.0;
  double mean_height = 0.0;
  double hypsometric_integral = 0.0;
  // S = steepness * A^-concavity over the channel cells (S in m/m, A in m²).
  double concavity = 0.0;
  double steepness = 0.0;
  PowerLawFit slope_area;
  // L = hack_coefficient * A^hack_exponent (L the longest upstream flow length in m, A in m²).
  double hack_exponent = 0.0;
  double hack_coefficient = 0.0;
  PowerLawFit hack;
  SpectralSlope spectrum;
  double depression_fraction = 0.0;
  // Channel length per map area, in m per m² (1/m): the distance from each channel cell to its receiver,
  // summed, over width * height * dx * dz.
  double drainage_density = 0.0;
  std::size_t channel_cells = 0;
  double channel_area_m2 = 0.0;
  int reach_cells = 0;
};

// Every statistic at once. Throws relief::Error for a map smaller than 16x16, a non-finite height (named),
// a bad spacing, a flat map, bad options, or too few channel cells to fit (saying how many there are).
TerrainStatistics analyse_terrain(const HeightField& heights, const GridSpacing& spacing,
                                  const TerrainStatisticsOptions& options = {});

// Also returns the drainage it computed, for callers that want both.
TerrainStatistics analyse_terrain(const HeightField& heights, const GridSpacing& spacing,
                                  const TerrainStatisticsOptions& options, Drainage& drainage);

inline constexpr int min_analysis_size = 16;

}  // namespace relief::terrain
