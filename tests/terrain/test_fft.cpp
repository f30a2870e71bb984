// The FFT that the spectral slope rests on, against the DFT's definition summed directly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/terrain/fft.hpp"

namespace {
using relief::terrain::fft;
using relief::terrain::fft_2d;
using Complex = std::complex<double>;

std::vector<Complex> hashed_signal(std::size_t n, std::uint32_t seed) {
  std::vector<Complex> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::uint32_t>(i);
    x[i] = {relief::hash_to_unit_double(relief::hash_combine(seed, 2 * index)) - 0.5,
            relief::hash_to_unit_double(relief::hash_combine(seed, 2 * index + 1)) - 0.5};
  }
  return x;
}

std::vector<Complex> direct_dft(const std::vector<Complex>& x, double sign) {
  const std::size_t n = x.size();
  std::vector<Complex> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      const double angle =
          sign * 2.0 * std::numbers::pi * static_cast<double>((j * k) % n) / static_cast<double>(n);
      out[k] += x[j] * Complex(std::cos(angle), std::sin(angle));
    }
  }
  return out;
}

TEST(Fft, EqualsTheDirectSumForEveryPowerOfTwoUpTo256) {
  for (std::size_t n = 1; n <= 256; n *= 2) {
    const std::vector<Complex> x = hashed_signal(n, static_cast<std::uint32_t>(n));
    for (const bool inverse : {false, true}) {
      std::vector<Complex> fast = x;
      fft(fast, inverse);
      const std::vector<Complex> slow = direct_dft(x, inverse ? 1.0 : -1.0);
      for (std::size_t k = 0; k < n; ++k) {
        EXPECT_NEAR(std::abs(fast[k] - slow[k]), 0.0, 1e-12 * static_cast<double>(n))
            << "n = " << n << ", k = " << k << (inverse ? " (inverse)" : "");
      }
    }
  }
}

TEST(Fft, ForwardThenInverseReturnsNTimesTheSignal) {
  const std::vector<Complex> x = hashed_signal(4096, 7);
  std::vector<Complex> y = x;
  fft(y);
  fft(y, true);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(std::abs(y[i] / 4096.0 - x[i]), 0.0, 1e-14) << i;
}

TEST(Fft, TwoDimensionalEqualsTheDirectSum) {
  const std::size_t width = 8, height = 4;
  const std::vector<Complex> x = hashed_signal(width * height, 3);
  std::vector<Complex> fast = x;
  fft_2d(fast, width, height);
  for (std::size_t v = 0; v < height; ++v) {
    for (std::size_t u = 0; u < width; ++u) {
      Complex sum = 0.0;
      for (std::size_t j = 0; j < height; ++j) {
        for (std::size_t i = 0; i < width; ++i) {
          const double angle = -2.0 * std::numbers::pi *
                               (static_cast<double>(u * i) / width + static_cast<double>(v * j) / height);
          sum += x[j * width + i] * Complex(std::cos(angle), std::sin(angle));
        }
      }
      EXPECT_NEAR(std::abs(fast[v * width + u] - sum), 0.0, 1e-12) << u << ", " << v;
    }
  }
}

TEST(Fft, RefusesLengthsThatAreNotPowersOfTwo) {
  std::vector<Complex> six(6);
  EXPECT_THROW(fft(six), relief::Error);
  std::vector<Complex> grid(12);
  EXPECT_THROW(fft_2d(grid, 4, 3), relief::Error);
  EXPECT_THROW(fft_2d(grid, 4, 4), relief::Error);  // 12 values are not 4 x 4
  EXPECT_EQ(relief::terrain::next_power_of_two(403), 512u);
  EXPECT_EQ(relief::terrain::next_power_of_two(512), 512u);
}

}  // namespace
