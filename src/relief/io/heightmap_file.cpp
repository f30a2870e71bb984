#include "relief/io/heightmap_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/io/binary_file.hpp"
#include "relief/io/exr.hpp"
#include "relief/io/png.hpp"
#include "relief/io/tiff.hpp"

namespace relief::io {
namespace fs = std::filesystem;
using detail::quoted;

namespace {

constexpr double uint16_max = 65535.0;
// Unreal's landscape: code 32768 is the actor's height and one code is z_scale / 128 cm, so a Z scale
// of 100 spans -256 m .. +255.992 m (Epic's Landscape Technical Guide).
constexpr double unreal_zero_code = 32768.0;
constexpr double unreal_codes_per_z_scale_metre = 12800.0;  // 128 codes per cm of Z scale, in metres

// The heights that codes 0 and 65535 stand for; every code between is linear in them.
struct CodeRange {
  double code_0 = 0.0;
  double code_65535 = 0.0;
};

fs::path sidecar_path(const fs::path& path) {
  fs::path sidecar = path;
  sidecar += ".json";
  return sidecar;
}

// Refuses non-finite heights: they would quantise to garbage in 16-bit formats and poison min/max, and
// float formats would silently carry them into every tool that opens the file.
HeightRange checked_range(const HeightField& heights, const fs::path& path) {
  if (heights.empty()) throw Error("cannot export an empty height field to " + quoted(path));
  float min = heights.at(0, 0), max = heights.at(0, 0);
  for (int y = 0; y < heights.height(); ++y) {
    for (int x = 0; x < heights.width(); ++x) {
      const float h = heights.at(x, y);
      if (!std::isfinite(h)) {
        throw Error("height field sample (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                    (std::isnan(h) ? "NaN" : "infinite") + "; refusing to write " + quoted(path));
      }
      min = std::min(min, h);
      max = std::max(max, h);
    }
  }
  return {min, max};
}

// A fixed range would otherwise clamp the heights outside it without a word.
void require_within(const HeightField& heights, const HeightRange& range, const fs::path& path) {
  for (int y = 0; y < heights.height(); ++y) {
    for (int x = 0; x < heights.width(); ++x) {
      const double h = heights.at(x, y);
      if (h < range.min || h > range.max) {
        throw Error("height field sample (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                    format_number(h) + " m, outside the fixed height range [" + format_number(range.min) +
                    ", " + format_number(range.max) + "] m; refusing to write " + quoted(path));
      }
    }
  }
}

// The smallest Z scale (rounded up to three significant digits, to be typed in) whose codes reach every
// height of `range`: 32767 codes above 0 m and 32768 below.
double unreal_z_scale(const HeightRange& range) {
  const double needed =
      std::max({range.max * unreal_codes_per_z_scale_metre / (uint16_max - unreal_zero_code),
                -range.min * unreal_codes_per_z_scale_metre / unreal_zero_code, 0.0});
  if (needed == 0.0) return 100.0;  // all heights 0 m: Unreal's default scale
  const int exponent = static_cast<int>(std::floor(std::log10(needed))) - 2;
  // Dividing by a whole power of ten keeps 1.17 from coming out as 1.1700000000000002.
  return exponent < 0 ? std::ceil(needed * std::pow(10.0, -exponent)) / std::pow(10.0, -exponent)
                      : std::ceil(needed / std::pow(10.0, exponent)) * std::pow(10.0, exponent);
}

CodeRange unreal_codes(double z_scale) {
  const double metres_per_code = z_scale / unreal_codes_per_z_scale_metre;
  return {-unreal_zero_code * metres_per_code, (uint16_max - unreal_zero_code) * metres_per_code};
}

std::vector<std::uint16_t> quantise(const HeightField& heights, const CodeRange& codes) {
  const double span = codes.code_65535 - codes.code_0;
  std::vector<std::uint16_t> values(heights.size(), 0);
  if (span <= 0.0) return values;
  const std::span<const float> samples = heights.values();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double scaled = std::round((static_cast<double>(samples[i]) - codes.code_0) / span * uint16_max);
    // Only rounding can leave [0, 65535]: the heights were checked against the range before.
    values[i] = static_cast<std::uint16_t>(std::clamp(scaled, 0.0, uint16_max));
  }
  return values;
}

float dequantise(std::uint16_t value, double min, double span) {
  return static_cast<float>(min + static_cast<double>(value) / uint16_max * span);
}

std::string encoding_for(HeightmapFormat format, Uint16Encoding encoding) {
  std::string linear = "height = code_0_height + value / 65535 * (code_65535_height - code_0_height)";
  if (encoding == Uint16Encoding::unreal)
    linear += ", i.e. (value - 32768) * unreal.z_scale / 12800 m: value 32768 is 0 m";
  switch (format) {
    case HeightmapFormat::png16:
      return "uint16 linear (PNG 16-bit grayscale, big-endian as PNG requires): " + linear;
    case HeightmapFormat::r16:
      return "uint16 linear, little-endian, no header: " + linear;
    case HeightmapFormat::pfm:
      return "float32 metres, little-endian (PFM scale -1)";
    case HeightmapFormat::tiff_float32:
      return "float32 metres, little-endian (TIFF SampleFormat 3, uncompressed strips)";
    case HeightmapFormat::exr_float32:
      return "float32 metres (OpenEXR channel Y, FLOAT, no compression, increasing y)";
  }
  return {};
}

std::string row_order_for(HeightmapFormat format, const HeightmapExportOptions& options) {
  const std::string top = "image top row = height field row 0 = " + options.row_0 +
                          "; image left column = column 0 = " + options.column_0;
  if (format == HeightmapFormat::pfm) return top + "; PFM stores rows bottom to top, so row 0 is stored last";
  return top + "; row 0 is stored first";
}

void write_uint16_raw(std::ostream& out, const std::vector<std::uint16_t>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 2);
  for (const std::uint16_t value : values) detail::put_u16le(bytes, value);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void write_pfm(std::ostream& out, const HeightField& heights) {
  // The negative scale marks little-endian data; its magnitude 1 means the floats are metres as they are.
  out << "Pf\n" << heights.width() << ' ' << heights.height() << "\n-1.0\n";
  std::vector<std::uint8_t> row;
  row.reserve(static_cast<std::size_t>(heights.width()) * 4);
  // PFM runs bottom to top, so the last height-field row goes first and row 0 ends up on top.
  for (int y = heights.height() - 1; y >= 0; --y) {
    row.clear();
    for (int x = 0; x < heights.width(); ++x) detail::put_f32le(row, heights.at(x, y));
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
}

class PfmHeaderParser {
 public:
  PfmHeaderParser(const std::vector<std::uint8_t>& bytes, const fs::path& path)
      : bytes_(bytes), path_(path) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw Error("cannot read PFM height map " + quoted(path_) + ": " + reason);
  }

  std::string token(const char* what) {
    while (position_ < bytes_.size() && std::isspace(bytes_[position_]) != 0) ++position_;
    const std::size_t start = position_;
    while (position_ < bytes_.size() && std::isspace(bytes_[position_]) == 0) ++position_;
    if (start == position_) fail(std::string("the header ends before the ") + what);
    return std::string(reinterpret_cast<const char*>(bytes_.data() + start), position_ - start);
  }

  template <class T>
  T number(const char* what) {
    const std::string text = token(what);
    T value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size())
      fail(std::string("bad ") + what + " '" + text + "'");
    return value;
  }

  // Exactly one whitespace character separates the header from the data, which may itself begin with
  // bytes that look like whitespace.
  std::size_t data_offset() {
    if (position_ >= bytes_.size() || std::isspace(bytes_[position_]) == 0)
      fail("the header is not terminated");
    return position_ + 1;
  }

 private:
  const std::vector<std::uint8_t>& bytes_;
  const fs::path& path_;
  std::size_t position_ = 0;
};

HeightField read_pfm(const fs::path& path) {
  const std::vector<std::uint8_t> bytes = detail::read_whole_file(path, "height map");
  PfmHeaderParser header(bytes, path);
  const std::string magic = header.token("magic");
  if (magic == "PF") header.fail("colour PFM ('PF') is not supported; a height map needs grayscale 'Pf'");
  if (magic != "Pf") header.fail("not a PFM file (it does not start with 'Pf')");
  const int width = header.number<int>("width");
  const int height = header.number<int>("height");
  const float scale = header.number<float>("scale");
  const std::size_t offset = header.data_offset();
  if (width <= 0 || height <= 0) header.fail("size " + std::to_string(width) + "x" + std::to_string(height));
  if (scale == 0.0f || !std::isfinite(scale)) header.fail("scale must be a non-zero number");
  const bool little_endian = scale < 0.0f;

  const std::size_t row_values = static_cast<std::size_t>(width);
  // Compared by division: width * height * 4 of a hostile header can overflow 64 bits.
  const std::size_t available = bytes.size() - offset;
  if (available / 4 / row_values < static_cast<std::size_t>(height)) {
    header.fail("the data holds " + std::to_string(available) + " bytes, too few for " +
                std::to_string(width) + "x" + std::to_string(height) + " float32 samples");
  }
  HeightField heights(width, height);
  const std::uint8_t* data = bytes.data() + offset;
  for (int stored = 0; stored < height; ++stored) {
    const int y = height - 1 - stored;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* sample =
          data + (static_cast<std::size_t>(stored) * row_values + static_cast<std::size_t>(x)) * 4;
      heights.at(x, y) = little_endian ? detail::get_f32le(sample) : detail::get_f32be(sample);
    }
  }
  return heights;
}

struct Sidecar {
  int width = 0;
  int height = 0;
  CodeRange codes;
};

Sidecar read_sidecar(const fs::path& path, HeightmapFormat format) {
  const fs::path sidecar_file = sidecar_path(path);
  std::error_code ignored;
  if (!fs::exists(sidecar_file, ignored)) {
    throw Error("height map sidecar " + quoted(sidecar_file) +
                " does not exist; it is needed to turn the 16-bit values of " + quoted(path) +
                " back into metres");
  }
  const std::vector<std::uint8_t> bytes = detail::read_whole_file(sidecar_file, "height map sidecar");
  const auto fail = [&](const std::string& reason) -> Error {
    return Error("height map sidecar " + quoted(sidecar_file) + ": " + reason);
  };
  const nlohmann::json json = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (json.is_discarded()) throw fail("not valid JSON");
  if (!json.is_object()) throw fail("not a JSON object");

  if (const auto found = json.find("format"); found != json.end()) {
    if (!found->is_string() || found->get<std::string>() != to_string(format)) {
      // Named by its type when it is not a string: a dump() of any value could recurse as deep as the file.
      const std::string given = found->is_string() ? "\"" + found->get<std::string>() + "\""
                                                   : std::string("a ") + found->type_name();
      throw fail("describes format " + given + ", but " + quoted(path) + " is " +
                 std::string(to_string(format)));
    }
  }
  const auto number = [&](const char* key) {
    const auto found = json.find(key);
    if (found == json.end() || !found->is_number())
      throw fail(std::string("lacks the number \"") + key + "\"");
    return found->get<double>();
  };
  const auto size = [&](const char* key) {
    const auto found = json.find(key);
    if (found == json.end() || !found->is_number_integer() || found->get<std::int64_t>() <= 0 ||
        found->get<std::int64_t>() > INT32_MAX) {
      throw fail(std::string("lacks a positive integer \"") + key + "\"");
    }
    return static_cast<int>(found->get<std::int64_t>());
  };

  Sidecar result;
  result.width = size("width");
  result.height = size("height");
  // Sidecars from before fixed ranges have no code heights: their codes span min_height..max_height.
  const bool has_codes = json.contains("code_0_height") || json.contains("code_65535_height");
  const char* low = has_codes ? "code_0_height" : "min_height";
  const char* high = has_codes ? "code_65535_height" : "max_height";
  result.codes = {number(low), number(high)};
  if (!std::isfinite(result.codes.code_0) || !std::isfinite(result.codes.code_65535) ||
      result.codes.code_0 > result.codes.code_65535) {
    throw fail(std::string(low) + " and " + high + " must be finite with " + low + " <= " + high);
  }
  return result;
}

HeightField dequantise_field(int width, int height, const std::vector<std::uint16_t>& values,
                             const Sidecar& sidecar) {
  HeightField heights(width, height);
  const double span = sidecar.codes.code_65535 - sidecar.codes.code_0;
  const std::span<float> out = heights.values();
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = dequantise(values[i], sidecar.codes.code_0, span);
  return heights;
}

HeightField read_png16(const fs::path& path) {
  // The PNG is read first so that a missing or broken image is reported as such, not as a missing sidecar.
  const Gray16Image image = read_png_gray16(path);
  const Sidecar sidecar = read_sidecar(path, HeightmapFormat::png16);
  if (image.width != sidecar.width || image.height != sidecar.height) {
    throw Error("height map " + quoted(path) + " is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " but its sidecar " + quoted(sidecar_path(path)) + " says " +
                std::to_string(sidecar.width) + "x" + std::to_string(sidecar.height));
  }
  return dequantise_field(image.width, image.height, image.pixels, sidecar);
}

HeightField read_r16(const fs::path& path) {
  const std::vector<std::uint8_t> bytes = detail::read_whole_file(path, "height map");
  const Sidecar sidecar = read_sidecar(path, HeightmapFormat::r16);
  const std::size_t count =
      static_cast<std::size_t>(sidecar.width) * static_cast<std::size_t>(sidecar.height);
  if (bytes.size() != count * 2) {
    throw Error("height map " + quoted(path) + " holds " + std::to_string(bytes.size()) +
                " bytes, but its sidecar " + quoted(sidecar_path(path)) + " describes " +
                std::to_string(sidecar.width) + "x" + std::to_string(sidecar.height) + " 16-bit samples (" +
                std::to_string(count * 2) + " bytes)");
  }
  std::vector<std::uint16_t> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = detail::get_u16le(bytes.data() + 2 * i);
  return dequantise_field(sidecar.width, sidecar.height, values, sidecar);
}

}  // namespace

HeightmapFormat heightmap_format_for(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  if (extension == ".png") return HeightmapFormat::png16;
  if (extension == ".r16" || extension == ".raw") return HeightmapFormat::r16;
  if (extension == ".pfm") return HeightmapFormat::pfm;
  if (extension == ".tif" || extension == ".tiff") return HeightmapFormat::tiff_float32;
  if (extension == ".exr") return HeightmapFormat::exr_float32;
  const std::string supported = "(supported: .png .r16 .raw .pfm .tif .tiff .exr)";
  if (extension.empty()) throw Error("height map path " + quoted(path) + " has no extension " + supported);
  throw Error("unsupported height map extension '" + path.extension().string() + "' " + supported);
}

bool is_16_bit(HeightmapFormat format) {
  return format == HeightmapFormat::png16 || format == HeightmapFormat::r16;
}

std::string_view to_string(HeightmapFormat format) {
  switch (format) {
    case HeightmapFormat::png16:
      return "png16";
    case HeightmapFormat::r16:
      return "r16";
    case HeightmapFormat::pfm:
      return "pfm";
    case HeightmapFormat::tiff_float32:
      return "tiff_float32";
    case HeightmapFormat::exr_float32:
      return "exr_float32";
  }
  return "unknown";
}

fs::path mask_file_path(const fs::path& out, std::string_view name) {
  fs::path path = out;
  path.replace_filename(out.stem().string() + "." + std::string(name) + out.extension().string());
  return path;
}

std::vector<fs::path> heightmap_files(const fs::path& path) {
  return {path, sidecar_path(path)};
}

void export_heightmap(const fs::path& path, const HeightField& heights, const nlohmann::json& parameters,
                      const HeightmapExportOptions& options) {
  const HeightmapFormat format = heightmap_format_for(path);
  const bool unreal = options.encoding == Uint16Encoding::unreal;
  if (!is_16_bit(format) && (options.fixed_range || unreal)) {
    throw Error(
        "a fixed height range and the Unreal encoding are for the 16-bit formats (.png, .r16, .raw); " +
        quoted(path) + " stores float32 metres exactly");
  }
  if (options.fixed_range) {
    const HeightRange& fixed = *options.fixed_range;
    if (!std::isfinite(fixed.min) || !std::isfinite(fixed.max) || !(fixed.min < fixed.max)) {
      throw Error("the fixed height range [" + format_number(fixed.min) + ", " + format_number(fixed.max) +
                  "] is not two finite heights with MIN < MAX");
    }
  }
  if (unreal && !(std::isfinite(options.sample_spacing_m) && options.sample_spacing_m > 0.0)) {
    throw Error("the Unreal encoding needs the spacing of the samples, not " +
                format_number(options.sample_spacing_m) + " m");
  }
  const HeightRange range = checked_range(heights, path);
  if (options.fixed_range) require_within(heights, *options.fixed_range, path);
  const HeightRange& coded = options.fixed_range ? *options.fixed_range : range;
  const double z_scale = unreal ? unreal_z_scale(coded) : 0.0;
  const CodeRange codes = unreal ? unreal_codes(z_scale) : CodeRange{coded.min, coded.max};

  nlohmann::json sidecar = nlohmann::json::object();
  sidecar["format"] = to_string(format);
  sidecar["width"] = heights.width();
  sidecar["height"] = heights.height();
  // Widened from float, so that the JSON holds the float exactly and reading it back restores it bit for bit.
  sidecar["min_height"] = range.min;
  sidecar["max_height"] = range.max;
  sidecar["height_unit"] = "metres";
  if (is_16_bit(format)) {
    sidecar["quantisation"] = unreal ? "unreal" : options.fixed_range ? "fixed_range" : "map_range";
    sidecar["code_0_height"] = codes.code_0;
    sidecar["code_65535_height"] = codes.code_65535;
  }
  if (unreal) {
    const double spacing_cm = options.sample_spacing_m * 100.0;
    sidecar["unreal"] = {
        {"x_scale_cm", spacing_cm},
        {"y_scale_cm", spacing_cm},
        {"z_scale", z_scale},
        {"location_z_cm", 0.0},
        {"metres_per_code", z_scale / unreal_codes_per_z_scale_metre},
        {"import",
         "Landscape mode, Import from File: Scale X, Y, Z as given, Location Z 0; code 32768 = 0 m, "
         "height_cm = (code - 32768) * z_scale / 128"}};
  }
  sidecar["encoding"] = encoding_for(format, options.encoding);
  sidecar["row_order"] = row_order_for(format, options);
  sidecar["parameters"] = parameters;

  AtomicFileSet files;
  switch (format) {
    case HeightmapFormat::png16: {
      const Gray16Image image{heights.width(), heights.height(), quantise(heights, codes)};
      const std::string name = quoted(path);
      files.add(path, [&](std::ostream& out) { write_png_gray16(out, image, name); });
      break;
    }
    case HeightmapFormat::r16: {
      const std::vector<std::uint16_t> values = quantise(heights, codes);
      files.add(path, [&](std::ostream& out) { write_uint16_raw(out, values); });
      break;
    }
    case HeightmapFormat::pfm:
      files.add(path, [&](std::ostream& out) { write_pfm(out, heights); });
      break;
    case HeightmapFormat::tiff_float32:
      files.add(path, [&](std::ostream& out) { detail::write_tiff_float32(out, heights, path); });
      break;
    case HeightmapFormat::exr_float32:
      files.add(path, [&](std::ostream& out) { detail::write_exr_float32(out, heights); });
      break;
  }
  files.add(sidecar_path(path), [&](std::ostream& out) { out << sidecar.dump(2) << '\n'; });
  files.commit();
}

HeightField read_heightmap(const fs::path& path) {
  switch (heightmap_format_for(path)) {
    case HeightmapFormat::png16:
      return read_png16(path);
    case HeightmapFormat::r16:
      return read_r16(path);
    case HeightmapFormat::pfm:
      return read_pfm(path);
    case HeightmapFormat::tiff_float32:
      return detail::read_tiff_float32(detail::read_whole_file(path, "height map"), path);
    case HeightmapFormat::exr_float32:
      return detail::read_exr(detail::read_whole_file(path, "height map"), path);
  }
  throw Error("unknown height map format");
}

}  // namespace relief::io
