#pragma once

// Internal to relief_io: the OpenEXR codec behind export_heightmap / read_heightmap (.exr).

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::io::detail {

// OpenEXR 2, single-part scan lines, no compression, one FLOAT channel "Y" (luminance: grey in every
// viewer), increasing y with row 0 on top. Engines and DCC tools (Houdini, Blender, Unreal, Gaea) read
// this as a 32-bit height field.
void write_exr_float32(std::ostream& out, const HeightField& heights);

// Reads such files: one FLOAT (or HALF) channel, uncompressed scan lines, any data window. Refuses
// tiled, multi-part, deep or compressed files and several channels, with an error naming `path`.
HeightField read_exr(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& path);

}  // namespace relief::io::detail
