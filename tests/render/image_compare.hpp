#pragma once

#include <algorithm>
#include <cstdlib>

#include "relief/core/image.hpp"

// Per-channel differences of two RGBA8 images of the same size (colour channels only).
struct ImageDifference {
  int max = 0;        // largest |a - b| of any channel
  double mean = 0.0;  // mean |a - b| over all colour channels
};

// Pixels nothing was drawn into (alpha still 0 from the clear), for hole checks with the background off.
inline int count_undrawn(const relief::ImageRgba8& image) {
  int holes = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) holes += image.pixel(x, y)[3] == 0;
  return holes;
}

inline ImageDifference compare_images(const relief::ImageRgba8& a, const relief::ImageRgba8& b) {
  ImageDifference difference;
  long long total = 0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a.pixels[p * 4 + c]) - int(b.pixels[p * 4 + c]));
      difference.max = std::max(difference.max, d);
      total += d;
    }
  }
  difference.mean = pixels ? double(total) / double(pixels * 3) : 0.0;
  return difference;
}
