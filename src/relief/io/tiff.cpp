#include "relief/io/tiff.hpp"

#include <algorithm>
#include <climits>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "relief/core/error.hpp"
#include "relief/io/binary_file.hpp"

namespace relief::io::detail {
namespace fs = std::filesystem;

namespace {

enum Tag : std::uint16_t {
  image_width = 256,
  image_length = 257,
  bits_per_sample = 258,
  compression = 259,
  photometric = 262,
  strip_offsets = 273,
  samples_per_pixel = 277,
  rows_per_strip = 278,
  strip_byte_counts = 279,
  x_resolution = 282,
  y_resolution = 283,
  planar_configuration = 284,
  resolution_unit = 296,
  tile_width = 322,
  sample_format = 339,
};

enum FieldType : std::uint16_t { type_short = 3, type_long = 4, type_rational = 5 };

constexpr std::uint64_t strip_target_bytes = 64 * 1024;

struct Entry {
  std::uint16_t tag;
  std::uint16_t type;
  std::uint32_t count;
  std::uint32_t value;  // the value itself when it fits in 4 bytes, else the offset of the values
};

void put_entry(std::vector<std::uint8_t>& out, const Entry& entry) {
  put_u16le(out, entry.tag);
  put_u16le(out, entry.type);
  put_u32le(out, entry.count);
  // A SHORT stored inline is left-justified in the 4-byte field; little-endian, that is the same bytes
  // as the 32-bit value.
  put_u32le(out, entry.value);
}

}  // namespace

void write_tiff_float32(std::ostream& out, const HeightField& heights, const fs::path& path) {
  const auto width = static_cast<std::uint64_t>(heights.width());
  const auto height = static_cast<std::uint64_t>(heights.height());
  const std::uint64_t row_bytes = width * 4;
  const std::uint64_t rows_in_strip = std::clamp<std::uint64_t>(strip_target_bytes / row_bytes, 1, height);
  const std::uint64_t strip_count = (height + rows_in_strip - 1) / rows_in_strip;

  constexpr std::uint64_t entry_count = 14;
  constexpr std::uint64_t header_bytes = 8;
  constexpr std::uint64_t ifd_bytes = 2 + entry_count * 12 + 4;
  // Out-of-line values follow the IFD; TIFF wants them at word boundaries, and 4-byte alignment of the
  // pixel data lets readers map the floats directly.
  const std::uint64_t arrays_offset = (header_bytes + ifd_bytes + 3) / 4 * 4;
  const bool inline_strips = strip_count == 1;
  const std::uint64_t offsets_offset = arrays_offset;
  const std::uint64_t counts_offset = offsets_offset + (inline_strips ? 0 : strip_count * 4);
  const std::uint64_t x_resolution_offset = counts_offset + (inline_strips ? 0 : strip_count * 4);
  const std::uint64_t y_resolution_offset = x_resolution_offset + 8;
  const std::uint64_t data_offset = y_resolution_offset + 8;
  const std::uint64_t total_bytes = data_offset + row_bytes * height;
  if (total_bytes > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("height map " + quoted(path) + " of " + std::to_string(width) + "x" + std::to_string(height) +
                " is too large for TIFF's 4 GiB limit; use .pfm instead");
  }
  const auto u32 = [](std::uint64_t value) { return static_cast<std::uint32_t>(value); };

  std::vector<std::uint8_t> head;
  head.reserve(static_cast<std::size_t>(data_offset));
  head.push_back('I');
  head.push_back('I');
  put_u16le(head, 42);
  put_u32le(head, u32(header_bytes));

  put_u16le(head, static_cast<std::uint16_t>(entry_count));
  const std::uint32_t first_strip_bytes = u32(rows_in_strip * row_bytes);
  // Ascending tag order is required by the TIFF specification.
  put_entry(head, {image_width, type_long, 1, u32(width)});
  put_entry(head, {image_length, type_long, 1, u32(height)});
  put_entry(head, {bits_per_sample, type_short, 1, 32});
  put_entry(head, {compression, type_short, 1, 1});
  put_entry(head, {photometric, type_short, 1, 1});  // BlackIsZero
  put_entry(head,
            {strip_offsets, type_long, u32(strip_count), u32(inline_strips ? data_offset : offsets_offset)});
  put_entry(head, {samples_per_pixel, type_short, 1, 1});
  put_entry(head, {rows_per_strip, type_long, 1, u32(rows_in_strip)});
  put_entry(head, {strip_byte_counts, type_long, u32(strip_count),
                   inline_strips ? first_strip_bytes : u32(counts_offset)});
  // Resolution is required by baseline TIFF; 1 pixel per unit with "no absolute unit" claims nothing.
  put_entry(head, {x_resolution, type_rational, 1, u32(x_resolution_offset)});
  put_entry(head, {y_resolution, type_rational, 1, u32(y_resolution_offset)});
  put_entry(head, {planar_configuration, type_short, 1, 1});
  put_entry(head, {resolution_unit, type_short, 1, 1});
  put_entry(head, {sample_format, type_short, 1, 3});  // IEEE floating point
  put_u32le(head, 0);                                  // no further IFD
  while (head.size() < arrays_offset) head.push_back(0);

  if (!inline_strips) {
    for (std::uint64_t strip = 0; strip < strip_count; ++strip) {
      put_u32le(head, u32(data_offset + strip * rows_in_strip * row_bytes));
    }
    for (std::uint64_t strip = 0; strip < strip_count; ++strip) {
      const std::uint64_t rows = std::min(rows_in_strip, height - strip * rows_in_strip);
      put_u32le(head, u32(rows * row_bytes));
    }
  }
  for (int resolution = 0; resolution < 2; ++resolution) {
    put_u32le(head, 1);
    put_u32le(head, 1);
  }
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));

  std::vector<std::uint8_t> row;
  row.reserve(static_cast<std::size_t>(row_bytes));
  for (int y = 0; y < heights.height(); ++y) {
    row.clear();
    for (int x = 0; x < heights.width(); ++x) put_f32le(row, heights.at(x, y));
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
}

namespace {

class TiffParser {
 public:
  TiffParser(const std::vector<std::uint8_t>& bytes, const fs::path& path) : bytes_(bytes), path_(path) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw Error("cannot read TIFF height map " + quoted(path_) + ": " + reason);
  }

  void require(std::uint64_t offset, std::uint64_t length, const char* what) const {
    if (offset > bytes_.size() || length > bytes_.size() - offset) {
      fail(std::string(what) + " lies beyond the end of the file (truncated?)");
    }
  }

  const std::uint8_t* at(std::uint64_t offset) const { return bytes_.data() + offset; }

  void read_directory() {
    require(0, 8, "the header");
    if (bytes_[0] == 'M' && bytes_[1] == 'M') fail("big-endian (\"MM\") TIFF is not supported");
    if (bytes_[0] != 'I' || bytes_[1] != 'I') fail("not a TIFF file");
    const std::uint16_t magic = get_u16le(at(2));
    if (magic == 43) fail("BigTIFF is not supported");
    if (magic != 42) fail("not a TIFF file");
    const std::uint32_t ifd = get_u32le(at(4));
    require(ifd, 2, "the image directory");
    const std::uint16_t count = get_u16le(at(ifd));
    require(ifd + 2, std::uint64_t{count} * 12, "the image directory");
    for (std::uint16_t i = 0; i < count; ++i) {
      const std::uint8_t* entry = at(ifd + 2 + std::uint64_t{i} * 12);
      entries_[get_u16le(entry)] = static_cast<std::uint64_t>(entry - bytes_.data());
    }
  }

  bool has(std::uint16_t tag) const { return entries_.count(tag) != 0; }

  // The SHORT or LONG values of a tag, wherever the entry keeps them.
  std::vector<std::uint32_t> values(std::uint16_t tag) const {
    const auto found = entries_.find(tag);
    if (found == entries_.end()) fail("tag " + std::to_string(tag) + " is missing");
    const std::uint8_t* entry = at(found->second);
    const std::uint16_t type = get_u16le(entry + 2);
    const std::uint32_t count = get_u32le(entry + 4);
    std::uint64_t size = 0;
    if (type == type_short) {
      size = 2;
    } else if (type == type_long) {
      size = 4;
    } else {
      fail("tag " + std::to_string(tag) + " has field type " + std::to_string(type) + ", not SHORT or LONG");
    }
    const std::uint64_t total = size * count;
    std::uint64_t offset = found->second + 8;
    if (total > 4) {
      offset = get_u32le(entry + 8);
      require(offset, total, ("the values of tag " + std::to_string(tag)).c_str());
    }
    std::vector<std::uint32_t> result(count);
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint8_t* value = at(offset + i * size);
      result[i] = size == 2 ? get_u16le(value) : get_u32le(value);
    }
    return result;
  }

  std::uint32_t single(std::uint16_t tag, std::optional<std::uint32_t> fallback = std::nullopt) const {
    if (!has(tag) && fallback) return *fallback;
    const std::vector<std::uint32_t> all = values(tag);
    if (all.empty()) fail("tag " + std::to_string(tag) + " has no value");
    // BitsPerSample and SampleFormat have one value per sample; they must agree for a single sample.
    return all.front();
  }

 private:
  const std::vector<std::uint8_t>& bytes_;
  const fs::path& path_;
  std::map<std::uint16_t, std::uint64_t> entries_;  // tag -> offset of its directory entry
};

}  // namespace

HeightField read_tiff_float32(const std::vector<std::uint8_t>& bytes, const fs::path& path) {
  TiffParser tiff(bytes, path);
  tiff.read_directory();

  const std::uint32_t width = tiff.single(image_width);
  const std::uint32_t height = tiff.single(image_length);
  if (width == 0 || height == 0 || width > INT_MAX || height > INT_MAX) {
    tiff.fail("image size " + std::to_string(width) + "x" + std::to_string(height) + " is not supported");
  }
  if (tiff.has(tile_width)) tiff.fail("tiled TIFF is not supported (only strips)");
  if (const std::uint32_t value = tiff.single(compression, 1); value != 1) {
    tiff.fail("compression " + std::to_string(value) + " is not supported (only uncompressed, 1)");
  }
  if (const std::uint32_t value = tiff.single(samples_per_pixel, 1); value != 1) {
    tiff.fail(std::to_string(value) + " samples per pixel; a height map needs exactly 1");
  }
  if (const std::uint32_t value = tiff.single(bits_per_sample, 1); value != 32) {
    tiff.fail(std::to_string(value) + " bits per sample; only 32-bit float is supported");
  }
  if (const std::uint32_t value = tiff.single(sample_format, 1); value != 3) {
    tiff.fail("sample format " + std::to_string(value) + " is not supported (only IEEE float, 3)");
  }
  if (const std::uint32_t value = tiff.single(planar_configuration, 1); value != 1) {
    tiff.fail("planar configuration " + std::to_string(value) + " is not supported");
  }

  const std::uint64_t row_bytes = std::uint64_t{width} * 4;
  const std::uint64_t rows_in_strip =
      std::min<std::uint64_t>(tiff.single(rows_per_strip, std::numeric_limits<std::uint32_t>::max()), height);
  if (rows_in_strip == 0) tiff.fail("RowsPerStrip is 0");
  const std::uint64_t strip_count = (height + rows_in_strip - 1) / rows_in_strip;
  const std::vector<std::uint32_t> offsets = tiff.values(strip_offsets);
  const std::vector<std::uint32_t> counts = tiff.values(strip_byte_counts);
  if (offsets.size() != strip_count || counts.size() != strip_count) {
    tiff.fail("expected " + std::to_string(strip_count) + " strips, found " + std::to_string(offsets.size()) +
              " offsets and " + std::to_string(counts.size()) + " byte counts");
  }

  const auto strip_bytes = [&](std::size_t strip) {
    return std::min<std::uint64_t>(rows_in_strip, height - strip * rows_in_strip) * row_bytes;
  };
  // Every strip is checked against the file before the field is allocated, so a corrupt size cannot
  // make us reserve gigabytes for a file of a few bytes.
  for (std::size_t strip = 0; strip < offsets.size(); ++strip) {
    const std::uint64_t needed = strip_bytes(strip);
    if (counts[strip] < needed) {
      tiff.fail("strip " + std::to_string(strip) + " holds " + std::to_string(counts[strip]) + " bytes, " +
                std::to_string(needed) + " needed");
    }
    tiff.require(offsets[strip], needed, ("strip " + std::to_string(strip)).c_str());
  }

  HeightField heights(static_cast<int>(width), static_cast<int>(height));
  float* out = heights.data();
  for (std::size_t strip = 0; strip < offsets.size(); ++strip) {
    const std::uint8_t* data = tiff.at(offsets[strip]);
    const std::uint64_t samples = strip_bytes(strip) / 4;
    for (std::uint64_t i = 0; i < samples; ++i) *out++ = get_f32le(data + i * 4);
  }
  return heights;
}

}  // namespace relief::io::detail
