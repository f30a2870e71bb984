#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "relief/core/grid.hpp"

namespace relief::io {

// Height-map file formats. In every one the top row of the picture is HeightField row 0 (for a window the
// first z sample, north), so all five look the same in an image viewer.
enum class HeightmapFormat {
  png16,         // .png: 16-bit grayscale, heights quantised linearly (the codes' heights in the sidecar)
  r16,           // .r16 / .raw: headerless little-endian uint16, same quantisation; size in the sidecar
  pfm,           // .pfm: "Pf" float32 little-endian (scale -1), metres exactly, rows stored bottom to top
  tiff_float32,  // .tif / .tiff: baseline uncompressed little-endian TIFF, one float32 sample, metres exactly
  exr_float32,   // .exr: OpenEXR scan lines, uncompressed, one FLOAT channel "Y", metres exactly
};

// Picks the format from the extension, case-insensitively; throws relief::Error naming the extension and
// listing the supported ones otherwise.
HeightmapFormat heightmap_format_for(const std::filesystem::path& path);

std::string_view to_string(HeightmapFormat format);
bool is_16_bit(HeightmapFormat format);

// How the 16-bit formats turn metres into codes 0..65535.
enum class Uint16Encoding {
  linear,  // code 0 = the range's MIN, 65535 = its MAX: the map's own min..max, or a fixed range
  unreal,  // code 32768 = 0 m, one code = z_scale / 128 cm (Unreal's landscape Z scale), z_scale fitted
};

struct HeightRange {
  double min = 0.0;
  double max = 0.0;
};

// What a file holds besides its heights, for export_heightmap. The defaults describe a flat window.
struct HeightmapExportOptions {
  // What height-field row 0 and column 0 are on the ground, for the sidecar's row_order.
  std::string row_0 = "the first z sample (window.origin_z, north)";
  std::string column_0 = "the first x sample (window.origin_x, west)";
  Uint16Encoding encoding = Uint16Encoding::linear;
  // 16-bit formats: heights fixed to this range instead of the map's own min..max, so that tiles share
  // their codes; a height outside it is refused. With the Unreal encoding it picks the Z scale.
  std::optional<HeightRange> fixed_range;
  // The Unreal encoding: metres between neighbouring samples (the landscape's X and Y scale).
  double sample_spacing_m = 0.0;
};

// Writes `heights` in the format picked by the extension of `path`, plus a JSON sidecar at path + ".json"
// describing size, height range, encoding and row order, with `parameters` embedded verbatim. Both files
// go through one AtomicFileSet, so either both appear or neither. A field with NaN or infinity, or a
// height outside options.fixed_range, is refused before anything is written, with an error naming the
// first bad sample; so is a fixed range or the Unreal encoding for a float format.
void export_heightmap(const std::filesystem::path& path, const HeightField& heights,
                      const nlohmann::json& parameters, const HeightmapExportOptions& options = {});

// Where mask NAME of the map `out` goes: "map.png" -> "map.drainage_area.png", the same format.
std::filesystem::path mask_file_path(const std::filesystem::path& out, std::string_view name);

// The files export_heightmap writes for `path`: the map and its sidecar (for checking them before any work).
std::vector<std::filesystem::path> heightmap_files(const std::filesystem::path& path);

// Reads a height map written by export_heightmap (or a compatible file). The 16-bit formats need the
// sidecar to restore metres (and, for .r16/.raw, the size); float formats are read without it.
HeightField read_heightmap(const std::filesystem::path& path);

}  // namespace relief::io
