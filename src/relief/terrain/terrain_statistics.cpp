#include "relief/terrain/terrain_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "relief/core/error.hpp"
#include "relief/terrain/fft.hpp"

namespace relief::terrain {

// The choices behind the statistics, and what they do on the Jacksboro DEM (tests/data/README.md, whose
// reference values were measured with priority-flood filling, D8, channels from 1e5 m² and 10-cell reaches,
// which are the defaults here):
// - Channel slopes are taken on the filled surface over `reach_cells` receivers downstream; cells whose
//   reach is flat (filled lakes) are left out of the slope fit rather than put into a bin's median as 0.
//   Kept, they pull the medians of the large-area bins to 0 and θ goes to 0.48; single-cell slopes give
//   0.33 (the README's implementation says about 0.20 for those).
// - The fits use medians of log-binned channel cells, 10 bins per decade, bins of at least 5 cells, each
//   bin one point (median log A, median log y), unweighted. θ is 0.399 with these, 0.384 with 5 bins per
//   decade; Hack's exponent moves by under 0.002.
// - The spectrum is fitted over the middle wavenumbers (see spectral_slope). The DEM's spectrum bends, so
//   the range matters: a first version fitted from 4 samples up to a quarter of the shorter side and gave
//   3.49; the range now ends at half the side, one octave from the fundamental as 4 samples is one octave
//   from Nyquist, and gives 3.25. Bins weighted by their coefficient counts instead would give 4.17 (the
//   shortest wavelengths dominate).

namespace {
// Median of `values` (reordered). The mean of the two middle values for an even count.
double median(std::vector<double>& values) {
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

struct Line {
  double slope = 0.0;
  double intercept = 0.0;
  double r_squared = 0.0;
};

// Ordinary least squares y = intercept + slope x; x must not be constant.
Line fit_line(std::span<const double> x, std::span<const double> y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  Line line;
  line.slope = sxy / sxx;
  line.intercept = my - line.slope * mx;
  line.r_squared = syy > 0.0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  return line;
}

std::string cells_text(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " cell" : " cells");
}
}  // namespace

void validate(const TerrainStatisticsOptions& options) {
  if (!std::isfinite(options.channel_area_m2) || !(options.channel_area_m2 > 0.0)) {
    throw Error("channel area " + format_shortest(options.channel_area_m2) +
                " m² is not a finite area above 0");
  }
  if (options.reach_cells < 1 || options.reach_cells > 10000) {
    throw Error("reach " + std::to_string(options.reach_cells) + " cells is outside [1, 10000]");
  }
  if (options.bins_per_decade < 1 || options.bins_per_decade > 100) {
    throw Error("bins per decade " + std::to_string(options.bins_per_decade) + " is outside [1, 100]");
  }
  if (options.min_cells_per_bin < 1) {
    throw Error("cells per bin " + std::to_string(options.min_cells_per_bin) + " must be at least 1");
  }
  if (!std::isfinite(options.drainage.depression_tolerance_m) ||
      options.drainage.depression_tolerance_m < 0.0) {
    throw Error("depression tolerance " + format_shortest(options.drainage.depression_tolerance_m) +
                " m is not a finite height of at least 0");
  }
}

PowerLawFit fit_binned_power_law(std::span<const double> x, std::span<const double> y, double x_start,
                                 int bins_per_decade, int min_per_bin, const char* what) {
  const double log_start = std::log10(x_start);
  std::vector<std::vector<double>> bin_x, bin_y;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0) || x[i] < x_start) continue;
    const double lx = std::log10(x[i]);
    // Clamped at 0: log10 of x_start itself may round a hair below log_start.
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor((lx - log_start) * bins_per_decade)));
    if (bin >= bin_x.size()) {
      bin_x.resize(bin + 1);
      bin_y.resize(bin + 1);
    }
    bin_x[bin].push_back(lx);
    bin_y[bin].push_back(std::log10(y[i]));
  }
  std::vector<double> fit_x, fit_y;
  std::size_t points = 0;
  for (std::size_t b = 0; b < bin_x.size(); ++b) {
    points += bin_x[b].size();
    if (bin_x[b].size() < static_cast<std::size_t>(min_per_bin)) continue;
    fit_x.push_back(median(bin_x[b]));
    fit_y.push_back(median(bin_y[b]));
  }
  if (fit_x.size() < 3) {
    throw Error(std::string("too few channel cells to fit ") + what + ": " + cells_text(points) + " fill " +
                std::to_string(fit_x.size()) + " drainage-area " + (fit_x.size() == 1 ? "bin" : "bins") +
                " of at least " + std::to_string(min_per_bin) + " cells (" + std::to_string(bins_per_decade) +
                " bins per decade), and a line needs 3");
  }
  const Line line = fit_line(fit_x, fit_y);
  PowerLawFit fit;
  fit.exponent = line.slope;
  fit.coefficient = std::pow(10.0, line.intercept);
  fit.bins = static_cast<int>(fit_x.size());
  fit.r_squared = line.r_squared;
  fit.x_min = std::pow(10.0, fit_x.front());
  fit.x_max = std::pow(10.0, fit_x.back());
  return fit;
}

double hypsometric_integral(const HeightField& heights, std::optional<double> sea_level) {
  std::vector<float> land;
  if (sea_level) {
    for (float h : heights.values())
      if (static_cast<double>(h) > *sea_level) land.push_back(h);
    if (land.empty())
      throw Error("every height is at or below sea level " + format_number(*sea_level) +
                  " m: no land to analyse");
  }
  const std::span<const float> values = sea_level ? std::span<const float>(land) : heights.values();
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  double sum = 0.0;
  for (float h : values) sum += static_cast<double>(h);
  const double mean = sum / static_cast<double>(values.size());
  const double range = static_cast<double>(*high) - static_cast<double>(*low);
  if (!(range > 0.0))
    throw Error("all heights are " + format_number(*low) + " m: a flat map has no relief to analyse");
  return (mean - static_cast<double>(*low)) / range;
}

RadialSpectrum radial_power_spectrum(const HeightField& heights, const GridSpacing& spacing,
                                     int bins_per_decade) {
  validate(spacing);
  require_finite_heights(heights);
  const auto width = static_cast<std::size_t>(heights.width());
  const auto height = static_cast<std::size_t>(heights.height());
  // A least-squares plane is removed first: a regional tilt is not relief at any wavelength, but its
  // jump at the map's edges would put k^-2 power everywhere. On centred coordinates the plane's three
  // terms are orthogonal and fit separately.
  const double cx = 0.5 * static_cast<double>(width - 1);
  const double cz = 0.5 * static_cast<double>(height - 1);
  double sum = 0.0, sum_x = 0.0, sum_z = 0.0, xx = 0.0, zz = 0.0;
  for (std::size_t z = 0; z < height; ++z) {
    for (std::size_t x = 0; x < width; ++x) {
      const double h = heights.at(static_cast<int>(x), static_cast<int>(z));
      const double u = static_cast<double>(x) - cx;
      const double v = static_cast<double>(z) - cz;
      sum += h;
      sum_x += u * h;
      sum_z += v * h;
      xx += u * u;
      zz += v * v;
    }
  }
  const double mean = sum / static_cast<double>(width * height);
  const double tilt_x = xx > 0.0 ? sum_x / xx : 0.0;
  const double tilt_z = zz > 0.0 ? sum_z / zz : 0.0;

  // An elliptical Hann window (as Perron, Kirchner & Dietrich 2008 use for DEMs) tapers the detrended
  // field to 0 at the ellipse inscribed in the map, so that the map's edges, which a DFT joins
  // periodically, add no step; zero padding to powers of two then only refines the frequency grid.
  const std::size_t padded_width = next_power_of_two(width);
  const std::size_t padded_height = next_power_of_two(height);
  std::vector<std::complex<double>> field(padded_width * padded_height);
  for (std::size_t z = 0; z < height; ++z) {
    for (std::size_t x = 0; x < width; ++x) {
      const double u = (static_cast<double>(x) - cx) / (cx + 0.5);
      const double v = (static_cast<double>(z) - cz) / (cz + 0.5);
      const double r = std::sqrt(u * u + v * v);
      const double w = r < 1.0 ? 0.5 * (1.0 + std::cos(std::numbers::pi * r)) : 0.0;
      const double h = heights.at(static_cast<int>(x), static_cast<int>(z));
      const double detrended =
          h - mean - tilt_x * (static_cast<double>(x) - cx) - tilt_z * (static_cast<double>(z) - cz);
      field[z * padded_width + x] = w * detrended;
    }
  }
  fft_2d(field, padded_width, padded_height);

  const double kx_unit = 1.0 / (static_cast<double>(padded_width) * spacing.dx);
  const double kz_unit = 1.0 / (static_cast<double>(padded_height) * spacing.dz);
  const double k_first = std::min(kx_unit, kz_unit);
  const double log_first = std::log10(k_first);
  RadialSpectrum spectrum;
  std::vector<double> k_sum, power_sum;
  for (std::size_t j = 0; j < padded_height; ++j) {
    const double fz = (j <= padded_height / 2 ? static_cast<double>(j)
                                              : static_cast<double>(j) - static_cast<double>(padded_height)) *
                      kz_unit;
    for (std::size_t i = 0; i < padded_width; ++i) {
      if (i == 0 && j == 0) continue;
      const double fx = (i <= padded_width / 2 ? static_cast<double>(i)
                                               : static_cast<double>(i) - static_cast<double>(padded_width)) *
                        kx_unit;
      const double k = std::hypot(fx, fz);
      const auto bin =
          static_cast<std::size_t>(std::max(0.0, std::floor((std::log10(k) - log_first) * bins_per_decade)));
      if (bin >= k_sum.size()) {
        k_sum.resize(bin + 1, 0.0);
        power_sum.resize(bin + 1, 0.0);
        spectrum.count.resize(bin + 1, 0);
      }
      k_sum[bin] += k;
      power_sum[bin] += std::norm(field[j * padded_width + i]);
      ++spectrum.count[bin];
    }
  }
  std::size_t kept = 0;
  for (std::size_t b = 0; b < k_sum.size(); ++b) {
    if (spectrum.count[b] == 0) continue;
    spectrum.k.push_back(k_sum[b] / spectrum.count[b]);
    spectrum.power.push_back(power_sum[b] / spectrum.count[b]);
    spectrum.count[kept++] = spectrum.count[b];
  }
  spectrum.count.resize(kept);
  return spectrum;
}

SpectralSlope spectral_slope(const HeightField& heights, const GridSpacing& spacing) {
  const RadialSpectrum spectrum = radial_power_spectrum(heights, spacing);
  // The middle range: the wavenumbers the map resolves less one octave at each end. From half the
  // shorter side (the lowest octave is a handful of coefficients, smeared by the window's main lobe) down
  // to 4 samples along the coarser axis (half its Nyquist wavenumber: above it the resampling that made a
  // DEM's grid, whole-metre quantisation and aliasing bend the spectrum away from the relief's own).
  // Real relief is not one power law over all scales (the Jacksboro DEM steepens from about 2.8 at
  // kilometres to over 4 near Nyquist), so β is only comparable between maps fitted over the same range.
  const double min_wavelength = 4.0 * std::max(spacing.dx, spacing.dz);
  const double max_wavelength = 0.5 * std::min(heights.width() * spacing.dx, heights.height() * spacing.dz);
  std::vector<double> x, y;
  for (std::size_t b = 0; b < spectrum.k.size(); ++b) {
    const double k = spectrum.k[b];
    if (k < 1.0 / max_wavelength || k > 1.0 / min_wavelength || !(spectrum.power[b] > 0.0)) continue;
    x.push_back(std::log10(k));
    y.push_back(std::log10(spectrum.power[b]));
  }
  if (x.size() < 3) {
    throw Error("the map is too small for a spectral slope: " + std::to_string(x.size()) +
                " wavenumber bins between wavelengths " + format_number(min_wavelength) + " and " +
                format_number(max_wavelength) + " m");
  }
  const Line line = fit_line(x, y);
  SpectralSlope result;
  result.beta = -line.slope;
  result.min_wavelength_m = min_wavelength;
  result.max_wavelength_m = max_wavelength;
  result.bins = static_cast<int>(x.size());
  return result;
}

TerrainStatistics analyse_terrain(const HeightField& heights, const GridSpacing& spacing,
                                  const TerrainStatisticsOptions& options) {
  Drainage drainage;
  return analyse_terrain(heights, spacing, options, drainage);
}

TerrainStatistics analyse_terrain(const HeightField& heights, const GridSpacing& spacing,
                                  const TerrainStatisticsOptions& options, Drainage& drainage) {
  if (heights.width() < min_analysis_size || heights.height() < min_analysis_size) {
    throw Error("the height map is " + std::to_string(heights.width()) + "x" +
                std::to_string(heights.height()) + "; the analysis needs at least " +
                std::to_string(min_analysis_size) + "x" + std::to_string(min_analysis_size) + " samples");
  }
  validate(spacing);
  validate(options);
  require_finite_heights(heights);

  TerrainStatistics s;
  s.width = heights.width();
  s.height = heights.height();
  s.spacing = spacing;
  s.channel_area_m2 = options.channel_area_m2;
  s.reach_cells = options.reach_cells;
  s.hypsometric_integral = hypsometric_integral(heights, options.drainage.sea_level);  // refuses a flat map
  const auto [low, high] = std::minmax_element(heights.values().begin(), heights.values().end());
  s.min_height = *low;
  s.max_height = *high;
  double sum = 0.0;
  for (float h : heights.values()) sum += static_cast<double>(h);
  s.mean_height = sum / static_cast<double>(heights.size());

  drainage = analyse_drainage(heights, spacing, options.drainage);
  s.depression_fraction = drainage.depression_fraction;

  std::vector<std::int32_t> channels;
  for (std::size_t i = 0; i < drainage.cells(); ++i) {
    const bool sea =
        options.drainage.sea_level && static_cast<double>(heights.values()[i]) <= *options.drainage.sea_level;
    if (!sea && drainage.area[i] >= options.channel_area_m2) channels.push_back(static_cast<std::int32_t>(i));
  }
  s.channel_cells = channels.size();
  const std::size_t needed = 3 * static_cast<std::size_t>(options.min_cells_per_bin);
  if (channels.size() < needed) {
    throw Error("too few channel cells to fit: " + std::to_string(channels.size()) + " of the map's " +
                cells_text(drainage.cells()) + " drain at least " + format_number(options.channel_area_m2) +
                " m² (the channel threshold), and the fits need at least " + std::to_string(needed) +
                "; lower the channel area or analyse a larger map");
  }

  // Slopes over a reach: the filled height's drop to the cell `reach_cells` receivers downstream over the
  // flow distance between them. Filled heights, so that a path across a filled lake counts as flat
  // rather than as climbing out of the pit; cells whose reach is flat (S = 0, inside filled depressions)
  // have no logarithm and drop out of the slope-area fit.
  std::vector<double> channel_area, channel_slope, channel_length;
  channel_area.reserve(channels.size());
  channel_slope.reserve(channels.size());
  channel_length.reserve(channels.size());
  double channel_length_total = 0.0;
  for (const std::int32_t cell : channels) {
    const auto c = static_cast<std::size_t>(cell);
    channel_length_total += drainage.step_length(cell);
    std::int32_t end = cell;
    double distance = 0.0;
    for (int step = 0; step < options.reach_cells; ++step) {
      const std::int32_t next = drainage.receiver[static_cast<std::size_t>(end)];
      if (next == Drainage::no_receiver) break;
      distance += drainage.step_length(end);
      end = next;
    }
    const double drop = static_cast<double>(drainage.filled[c]) -
                        static_cast<double>(drainage.filled[static_cast<std::size_t>(end)]);
    channel_area.push_back(drainage.area[c]);
    channel_slope.push_back(distance > 0.0 ? drop / distance : 0.0);
    channel_length.push_back(drainage.upstream_length[c]);
  }
  s.slope_area =
      fit_binned_power_law(channel_area, channel_slope, options.channel_area_m2, options.bins_per_decade,
                           options.min_cells_per_bin, "the slope-area relation");
  s.concavity = -s.slope_area.exponent;
  s.steepness = s.slope_area.coefficient;
  s.hack = fit_binned_power_law(channel_area, channel_length, options.channel_area_m2,
                                options.bins_per_decade, options.min_cells_per_bin, "Hack's law");
  s.hack_exponent = s.hack.exponent;
  s.hack_coefficient = s.hack.coefficient;
  s.drainage_density =
      channel_length_total / (static_cast<double>(drainage.cells()) * spacing.dx * spacing.dz);
  s.spectrum = spectral_slope(heights, spacing);
  return s;
}

}  // namespace relief::terrain
