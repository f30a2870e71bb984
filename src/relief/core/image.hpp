#pragma once

#include <cstdint>
#include <vector>

namespace relief {

// 8-bit RGBA colour image, rows top to bottom (the order of PNG files, not of glReadPixels).
struct ImageRgba8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4

  const std::uint8_t* pixel(int x, int y) const {
    return pixels.data() +
           (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
  }
};

}  // namespace relief
