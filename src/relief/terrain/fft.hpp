#pragma once

#include <complex>
#include <cstddef>
#include <span>

namespace relief::terrain {

bool is_power_of_two(std::size_t n);
// The smallest power of two >= n (n >= 1).
std::size_t next_power_of_two(std::size_t n);

// In-place discrete Fourier transform of a power-of-two length (iterative radix-2 Cooley-Tukey):
// X[k] = sum_j x[j] exp(-2 pi i j k / n), or with +i when `inverse` (unscaled: divide by n yourself).
// Throws relief::Error for a length that is not a power of two.
void fft(std::span<std::complex<double>> data, bool inverse = false);

// The same over a row-major width x height array (both powers of two): every row, then every column.
void fft_2d(std::span<std::complex<double>> data, std::size_t width, std::size_t height,
            bool inverse = false);

}  // namespace relief::terrain
