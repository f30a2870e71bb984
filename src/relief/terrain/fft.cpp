#include "relief/terrain/fft.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "relief/core/error.hpp"

namespace relief::terrain {

bool is_power_of_two(std::size_t n) {
  return n != 0 && (n & (n - 1)) == 0;
}

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

namespace {
// exp(∓2πi k / n) for k < n / 2, each from its own cos and sin: a twiddle built by repeated
// multiplication drifts by about one ulp per step, which a 4096-point transform would accumulate.
std::vector<std::complex<double>> twiddles(std::size_t n, bool inverse) {
  std::vector<std::complex<double>> w(n / 2);
  const double sign = inverse ? 1.0 : -1.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double angle = sign * 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    w[k] = {std::cos(angle), std::sin(angle)};
  }
  return w;
}

void transform(std::span<std::complex<double>> data, const std::vector<std::complex<double>>& w) {
  const std::size_t n = data.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversed order
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  for (std::size_t length = 2; length <= n; length <<= 1) {
    const std::size_t half = length / 2;
    const std::size_t stride = n / length;
    for (std::size_t start = 0; start < n; start += length) {
      for (std::size_t k = 0; k < half; ++k) {
        const std::complex<double> odd = data[start + k + half] * w[k * stride];
        data[start + k + half] = data[start + k] - odd;
        data[start + k] += odd;
      }
    }
  }
}

void require_power_of_two(std::size_t n, const char* what) {
  if (!is_power_of_two(n)) {
    throw Error(std::string("FFT ") + what + " " + std::to_string(n) + " is not a power of two");
  }
}
}  // namespace

void fft(std::span<std::complex<double>> data, bool inverse) {
  require_power_of_two(data.size(), "length");
  transform(data, twiddles(data.size(), inverse));
}

void fft_2d(std::span<std::complex<double>> data, std::size_t width, std::size_t height, bool inverse) {
  require_power_of_two(width, "width");
  require_power_of_two(height, "height");
  if (data.size() != width * height) {
    throw Error("FFT data holds " + std::to_string(data.size()) + " values, not " + std::to_string(width) +
                " x " + std::to_string(height));
  }
  const std::vector<std::complex<double>> row_twiddles = twiddles(width, inverse);
  for (std::size_t y = 0; y < height; ++y) transform(data.subspan(y * width, width), row_twiddles);
  const std::vector<std::complex<double>> column_twiddles = twiddles(height, inverse);
  std::vector<std::complex<double>> column(height);
  for (std::size_t x = 0; x < width; ++x) {
    for (std::size_t y = 0; y < height; ++y) column[y] = data[y * width + x];
    transform(column, column_twiddles);
    for (std::size_t y = 0; y < height; ++y) data[y * width + x] = column[y];
  }
}

}  // namespace relief::terrain
