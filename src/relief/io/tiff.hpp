#pragma once

// Internal to relief_io: the float32 TIFF codec behind export_heightmap / read_heightmap.

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::io::detail {

// Baseline little-endian TIFF, uncompressed, one 32-bit IEEE float sample per pixel, row 0 on top, in
// strips of about 64 KiB. Throws relief::Error naming `path` when the image exceeds TIFF's 4 GiB offsets.
void write_tiff_float32(std::ostream& out, const HeightField& heights, const std::filesystem::path& path);

// Reads what write_tiff_float32 writes and files like it (any strip layout, SHORT or LONG tags); refuses
// big-endian, BigTIFF, compressed, tiled, multi-sample or non-float files with an error naming `path`.
HeightField read_tiff_float32(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& path);

}  // namespace relief::io::detail
