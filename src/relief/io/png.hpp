#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string_view>
#include <vector>

#include "relief/core/image.hpp"

namespace relief::io {

// Writes an 8-bit RGBA PNG, rows top to bottom, through write_file_atomically: a failure leaves no file.
void write_png_rgba8(const std::filesystem::path& path, const ImageRgba8& image);

// Reads any PNG (grayscale, palette, RGB, with or without alpha, 1 to 16 bits, interlaced or not) and
// converts it to 8-bit RGBA; 16-bit channels are scaled, not truncated. Throws relief::Error naming the
// path for a missing, truncated or non-PNG file.
ImageRgba8 read_png_rgba8(const std::filesystem::path& path);

// 16-bit single-channel image, rows top to bottom: the container for 16-bit height maps.
struct Gray16Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;  // width * height
};

// Writes a 16-bit grayscale PNG to `out`. `name_for_errors` is what error messages call the stream
// (normally the destination file), since an ostream does not know its own name.
void write_png_gray16(std::ostream& out, const Gray16Image& image,
                      std::string_view name_for_errors = "PNG stream");

// Reads a 16-bit grayscale PNG; any other kind of PNG is refused with a relief::Error saying what it is,
// because silently widening 8-bit data would pass off a coarse height map as a precise one.
Gray16Image read_png_gray16(const std::filesystem::path& path);

}  // namespace relief::io
