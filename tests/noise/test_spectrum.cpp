// Spectral properties of the CPU noise reference: the power law of the fBm spectrum and the isotropy
// of the basis noises. The spectra come from a small radix-2 FFT below (no external library).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"

using namespace relief::noise;

namespace {

using Complex = std::complex<double>;

// Explicit product: std::complex's operator* goes through the NaN-checking __muldc3 and is several
// times slower, which matters for a 1024 x 1024 transform.
Complex multiply(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// In-place iterative radix-2 complex FFT (forward, unnormalised) of one power-of-two length.
class Fft {
 public:
  explicit Fft(int n) : n_(static_cast<std::size_t>(n)), twiddles_(n_ / 2) {
    for (std::size_t k = 0; k < n_ / 2; ++k) {
      const double angle = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n_);
      twiddles_[k] = {std::cos(angle), std::sin(angle)};
    }
  }

  void operator()(Complex* a) const {
    for (std::size_t i = 1, j = 0; i < n_; ++i) {  // bit-reversal permutation
      std::size_t bit = n_ >> 1;
      for (; j & bit; bit >>= 1) j ^= bit;
      j ^= bit;
      if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n_; len <<= 1) {
      const std::size_t half = len / 2, stride = n_ / len;
      for (std::size_t i = 0; i < n_; i += len) {
        for (std::size_t k = 0; k < half; ++k) {
          const Complex u = a[i + k], v = multiply(a[i + k + half], twiddles_[k * stride]);
          a[i + k] = u + v;
          a[i + k + half] = u - v;
        }
      }
    }
  }

 private:
  std::size_t n_;
  std::vector<Complex> twiddles_;
};

int signed_frequency(int k, int n) {
  return k < n / 2 ? k : k - n;
}

// The periodogram |F(kx, ky)|^2 of an n x n image, its mean removed and a separable Hann window applied
// (the noise is not periodic over the image, and without the window the edge discontinuity leaks a
// k^-2 floor that would swamp a k^-4 to k^-5 spectrum). Frequencies are in cycles per image.
class Spectrum {
 public:
  Spectrum(const std::vector<double>& image, int n) : n_(n), power_(image.size()) {
    double mean = 0.0;
    for (double v : image) mean += v;
    mean /= static_cast<double>(image.size());
    std::vector<double> hann(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) hann[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / n);
    std::vector<Complex> f(image.size());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) f[index(i, j)] = (image[index(i, j)] - mean) * hann[i] * hann[j];
    const Fft fft(n);
    for (int j = 0; j < n; ++j) fft(&f[index(0, j)]);  // rows
    std::vector<Complex> column(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {  // then columns
      for (int j = 0; j < n; ++j) column[j] = f[index(i, j)];
      fft(column.data());
      for (int j = 0; j < n; ++j) power_[index(i, j)] = std::norm(column[j]);
    }
  }

  int size() const { return n_; }

  // Adds another realisation: averaging periodograms of independent seeds lowers the variance.
  void add(const Spectrum& other) {
    for (std::size_t k = 0; k < power_.size(); ++k) power_[k] += other.power_[k];
  }

  // visit(kx, ky, power) for every mode but the mean, kx and ky in [-n/2, n/2).
  template <class Visit>
  void for_each_mode(Visit visit) const {
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < n_; ++i) {
        if (i == 0 && j == 0) continue;
        visit(signed_frequency(i, n_), signed_frequency(j, n_), power_[index(i, j)]);
      }
  }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i);
  }

  int n_;
  std::vector<double> power_;
};

// The exponent beta of P(k) ~ k^-beta: least squares of log P against log k over the radially averaged
// spectrum in [k_low, k_high), in log-spaced bins (bins_per_octave of them) so that every octave of the
// range weighs the same whatever its number of modes.
double fit_spectral_exponent(const Spectrum& spectrum, double k_low, double k_high, int bins_per_octave) {
  const int bins = static_cast<int>(std::ceil(std::log2(k_high / k_low) * bins_per_octave));
  std::vector<double> power(bins), radius(bins), count(bins);
  spectrum.for_each_mode([&](int kx, int ky, double p) {
    const double r = std::sqrt(double(kx) * kx + double(ky) * ky);
    if (r < k_low || r >= k_high) return;
    const int b = std::min(bins - 1, static_cast<int>(std::log2(r / k_low) * bins_per_octave));
    power[b] += p;
    radius[b] += r;
    count[b] += 1.0;
  });
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, m = 0.0;
  for (int b = 0; b < bins; ++b) {
    if (count[b] == 0.0) continue;
    const double x = std::log(radius[b] / count[b]), y = std::log(power[b] / count[b]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    m += 1.0;
  }
  return -(m * sxy - sx * sy) / (m * sxx - sx * sx);
}

// beta = 2H + 2 with H = -log2(gain) for lacunarity 2: octave k carries gain^(2k) of the power spread
// over an area of k-space 4^k larger, so the 2D power density falls as (gain^2 / 4)^k at k ~ 2^k.
double expected_exponent(double gain) {
  return 2.0 - 2.0 * std::log2(gain);
}

// The gains tested; their exponents are 4, 5.03 and 3.47, at least 0.53 apart.
const float slope_gains[] = {0.5f, 0.35f, 0.6f};

// Measured over seeds 1..8 for each of these gains, the fitted exponent stayed within 0.071 of
// 2H + 2 (seed 1: 3.99, 5.05, 3.46; the spread is that of one periodogram: its octave-to-octave ripple
// and the chi-square scatter of the coarse bins). 0.15 is twice that, and less than a third of the
// distance to the exponent of any other gain tested, so an fBm whose H were off by 0.075 or more fails.
constexpr double slope_tolerance = 0.15;

class FbmSpectrumSlope : public ::testing::TestWithParam<float> {};

}  // namespace

TEST_P(FbmSpectrumSlope, FallsAsThePowerLawOfItsHurstExponent) {
  const float gain = GetParam();
  const int n = 1024;
  const float extent = 4096.0f;  // metres
  FbmParams params;
  params.basis = Basis::perlin;
  params.gain = gain;
  params.lacunarity = 2.0f;
  params.amplitude = 1.0f;
  params.seed = 1;
  // Octave 0 makes 4 cycles across the image; 7 octaves put the last at 256 cycles, a quarter cycle per
  // sample, so it and its spectral tail stay below the Nyquist frequency (512) and do not alias.
  params.octaves = 7.0f;
  params.frequency = 4.0f / extent;
  const auto map = generate_heightmap_cpu(params, WorldWindow{-1000.0f, 3000.0f, extent}, n);
  ASSERT_EQ(map.width(), n);
  const std::vector<double> image(map.values().begin(), map.values().end());
  const Spectrum spectrum(image, n);

  // Cycles per image of octave 0 (samples are extent / (n - 1) apart) and of the last octave.
  const double k_base = params.frequency * extent * n / (n - 1);
  const double k_top = k_base * std::pow(2.0, params.octaves - 1.0f);
  // One octave inside each end: below 2 k_base the missing coarser octaves bend the spectrum, above
  // k_top / 2 the missing finer ones do. The four whole octaves left average the per-octave ripple.
  const double beta = fit_spectral_exponent(spectrum, 2.0 * k_base, 0.5 * k_top, 8);
  const double expected = expected_exponent(gain);
  RecordProperty("gain", std::to_string(gain));
  RecordProperty("expected_beta", std::to_string(expected));
  RecordProperty("fitted_beta", std::to_string(beta));
  EXPECT_NEAR(beta, expected, slope_tolerance) << "gain " << gain << ", H " << -std::log2(gain);
  for (float other : slope_gains) {
    if (other == gain) continue;
    EXPECT_GT(std::abs(beta - expected_exponent(other)), slope_tolerance)
        << "the fit cannot tell gain " << gain << " from gain " << other;
  }
}

INSTANTIATE_TEST_SUITE_P(Gains, FbmSpectrumSlope, ::testing::ValuesIn(slope_gains), [](const auto& test) {
  return "gain_" + std::to_string(static_cast<int>(std::lround(test.param * 100.0f)));
});

namespace {

// Accepted ratios of the spectral energy per unit of k-space area in wedges of +-10 degrees around the
// axes to the same in wedges around the diagonals, in two radial bands: the main band (10% to 90% of the
// cumulative energy) and the tail [2, 3) cycles per lattice cell.
struct IsotropyCase {
  std::string name;
  Basis basis;
  double main_low, main_high;
  double tail_low, tail_high;
};

// Measured over ten groups of four seeds (1-4, 5-8, ... 37-40), main band / tail:
//   perlin  1.04 to 1.35 / 22 to 26   (a moderate axis excess in the band, a strong one in the tail)
//   value   0.93 to 1.11 / 66 to 79   (isotropic in the band, the strongest axis artefacts in the tail)
//   simplex 0.96 to 1.05 / 0.97 to 1.05
//   worley  1.07 to 1.23 / 1.06 to 1.13  (the square grid of its feature points shows a little)
// The lattice noises interpolate with the separable quintic fade, whose spectrum |K(kx) K(ky)|^2 keeps
// energy along the axes (K(0) = 1 on one factor) long after the diagonal (K(k / sqrt 2)^2) has died:
// the tail ratio of perlin and value is 20 to 80, which we require to be above 10. Simplex's kernel is
// radial, so both its ratios must stay within 0.1 of 1 (twice its largest deviation measured); that it
// beats the lattice noises in the tail by more than an order of magnitude is the meaningful contrast.
// In the main band the value noise is as isotropic as simplex (0.15, over its largest deviation of
// 0.11), and perlin is held to [0.9, 1.5] (its worst group was 1.35). The Hann window's own leakage is
// cross-shaped too, but periodic noise over the image without a window gives the same ratios.
const IsotropyCase isotropy_cases[] = {
    {"perlin", Basis::perlin, 0.9, 1.5, 10.0, 1e9},
    {"value", Basis::value, 0.85, 1.15, 10.0, 1e9},
    {"simplex", Basis::simplex, 0.9, 1.1, 0.9, 1.1},
    {"worley", Basis::worley, 0.9, 1.4, 0.85, 1.3},
};

// Test names and failure messages show the basis, not the bytes of the struct.
void PrintTo(const IsotropyCase& c, std::ostream* os) {
  *os << c.name;
}

struct WedgeEnergy {
  double axis = 0.0, axis_modes = 0.0, diagonal = 0.0, diagonal_modes = 0.0;
  double ratio() const { return (axis / axis_modes) / (diagonal / diagonal_modes); }
};

WedgeEnergy wedge_energy(const Spectrum& spectrum, double r_low, double r_high) {
  WedgeEnergy e;
  spectrum.for_each_mode([&](int kx, int ky, double p) {
    const double r = std::sqrt(double(kx) * kx + double(ky) * ky);
    if (r < r_low || r >= r_high) return;
    // The angle folded into the first quadrant, in degrees: 0 and 90 are the axes, 45 the diagonal.
    const double angle = std::atan2(std::abs(ky), std::abs(kx)) * 180.0 / std::numbers::pi;
    if (angle <= 10.0 || angle >= 80.0) {
      e.axis += p;
      e.axis_modes += 1.0;
    } else if (std::abs(angle - 45.0) <= 10.0) {
      e.diagonal += p;
      e.diagonal_modes += 1.0;
    }
  });
  return e;
}

class BasisIsotropy : public ::testing::TestWithParam<IsotropyCase> {};

}  // namespace

TEST_P(BasisIsotropy, HasNoAxisAlignedEnergyBeyondTheExpected) {
  const IsotropyCase& c = GetParam();
  // 512 x 512 samples, 8 per lattice cell: 64 cells across, the Nyquist frequency at 4 cycles per cell,
  // well above the tail band. Four seeds average the periodogram's scatter.
  const int n = 512;
  const double step = 1.0 / 8.0;
  const double cells = n * step;  // cycles per image = cycles per cell * cells
  auto basis_spectrum = [&](std::uint32_t seed) {
    FbmParams params;
    params.basis = c.basis;
    params.seed = seed;
    const Fbm fbm(params);
    std::vector<double> image(static_cast<std::size_t>(n) * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        image[static_cast<std::size_t>(j) * n + i] =
            fbm.basis(static_cast<float>(10.3 + i * step), static_cast<float>(-7.1 + j * step));
    return Spectrum(image, n);
  };
  Spectrum spectrum = basis_spectrum(1);
  for (std::uint32_t seed = 2; seed <= 4; ++seed) spectrum.add(basis_spectrum(seed));

  // The main band: the radii between 10% and 90% of the cumulative energy.
  std::vector<double> shell(static_cast<std::size_t>(n));  // energy in [r, r + 1) cycles per image
  double total = 0.0;
  spectrum.for_each_mode([&](int kx, int ky, double p) {
    shell[static_cast<std::size_t>(std::sqrt(double(kx) * kx + double(ky) * ky))] += p;
    total += p;
  });
  double cumulative = 0.0, band_low = 0.0, band_high = 0.0;
  for (int r = 0; r < n; ++r) {
    cumulative += shell[r];
    if (band_low == 0.0 && cumulative >= 0.1 * total) band_low = r;
    if (band_high == 0.0 && cumulative >= 0.9 * total) band_high = r + 1;
  }
  const double tail_low = 2.0 * cells, tail_high = 3.0 * cells;
  ASSERT_GT(band_low, 0.0);
  ASSERT_LE(band_high, tail_low) << "the tail band must lie above the main band";
  double tail_energy = 0.0;
  for (int r = static_cast<int>(tail_low); r < static_cast<int>(tail_high); ++r) tail_energy += shell[r];

  const WedgeEnergy band = wedge_energy(spectrum, band_low, band_high);
  const WedgeEnergy tail = wedge_energy(spectrum, tail_low, tail_high);
  ASSERT_GT(band.axis_modes, 1000.0);
  ASSERT_GT(band.diagonal_modes, 1000.0);
  RecordProperty("band_low_cycles_per_cell", std::to_string(band_low / cells));
  RecordProperty("band_high_cycles_per_cell", std::to_string(band_high / cells));
  RecordProperty("axis_over_diagonal_main", std::to_string(band.ratio()));
  RecordProperty("axis_over_diagonal_tail", std::to_string(tail.ratio()));
  RecordProperty("tail_energy_fraction", std::to_string(tail_energy / total));
  EXPECT_GE(band.ratio(), c.main_low) << c.name;
  EXPECT_LE(band.ratio(), c.main_high) << c.name;
  EXPECT_GE(tail.ratio(), c.tail_low) << c.name;
  EXPECT_LE(tail.ratio(), c.tail_high) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Bases, BasisIsotropy, ::testing::ValuesIn(isotropy_cases),
                         [](const auto& test) { return test.param.name; });
