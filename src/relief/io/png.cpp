#include "relief/io/png.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>

#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/io/binary_file.hpp"

namespace relief::io {
namespace fs = std::filesystem;
using detail::quoted;

namespace {

// libpng is C: its error callback must not return, and a C++ exception thrown from it would unwind through
// C frames built without unwind tables. So the callback copies the message into a fixed buffer (nothing
// that could itself throw) and longjmps back to the setjmp of the stage function that called libpng; that
// function returns false and ordinary C++ code throws relief::Error.
struct ErrorSink {
  char message[256] = {};
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s",
                message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

// Warnings (e.g. a known-incorrect sRGB profile) do not affect the pixels we read; printing them from a
// library would clutter the command line's standard error.
void on_png_warning(png_structp, png_const_charp) {}

struct MemoryReader {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (length > reader->size - reader->position) png_error(png, "file is truncated");
  std::memcpy(out, reader->data + reader->position, length);
  reader->position += length;
}

void write_to_stream(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  bool failed = false;
  // A stream with exceptions enabled must not throw through libpng; png_error is called outside the
  // handler so that the longjmp does not abandon a live exception object.
  try {
    out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
    failed = !*out;
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "write failed");
}

void flush_stream(png_structp png) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  try {
    out->flush();
  } catch (...) {
    // A failed flush shows up as a failed stream in AtomicFileSet, which checks it after writing.
  }
}

struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
  int channels = 0;  // in the file, before any conversion
  png_size_t row_bytes = 0;
};

enum class Conversion { to_rgba8, gray16_as_is };

// Every function below that calls setjmp is its own stage, because longjmp may only return into a frame
// that is still active. The stages own no objects with destructors, so the jump skips none, and they
// modify no locals after setjmp (which -Wclobbered would rightly flag).
bool read_header_stage(png_structp png, png_infop info, Header* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &header->width, &header->height, &header->bit_depth, &header->color_type, nullptr,
               nullptr, nullptr);
  header->channels = png_get_channels(png, info);
  return true;
}

bool configure_stage(png_structp png, png_infop info, Conversion conversion, Header* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (conversion == Conversion::to_rgba8) {
    const bool has_trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (header->color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (header->color_type == PNG_COLOR_TYPE_GRAY && header->bit_depth < 8)
      png_set_expand_gray_1_2_4_to_8(png);
    if (has_trns) png_set_tRNS_to_alpha(png);
    // Scaling (v * 255 / 65535, rounded) rather than stripping the low byte keeps 0xffff as 255 and is exact.
    if (header->bit_depth == 16) png_set_scale_16(png);
    if ((header->color_type & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
    if ((header->color_type & PNG_COLOR_MASK_ALPHA) == 0 && !has_trns) {
      png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    }
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  header->row_bytes = png_get_rowbytes(png, info);
  return true;
}

bool read_rows_stage(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// Owns the libpng read structures and the file's bytes for one decode.
class PngDecoder {
 public:
  explicit PngDecoder(const fs::path& path) : path_(path), bytes_(detail::read_whole_file(path, "PNG file")) {
    constexpr std::size_t signature_size = 8;
    if (bytes_.size() < signature_size || png_sig_cmp(bytes_.data(), 0, signature_size) != 0) {
      throw Error(quoted(path) + " is not a PNG file (it lacks the PNG signature)");
    }
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink_, on_png_error, on_png_warning);
    if (png_ == nullptr) throw Error("cannot initialise libpng to read " + quoted(path));
    info_ = png_create_info_struct(png_);
    if (info_ == nullptr) {
      png_destroy_read_struct(&png_, nullptr, nullptr);
      throw Error("cannot initialise libpng to read " + quoted(path));
    }
    reader_ = MemoryReader{bytes_.data(), bytes_.size(), 0};
    png_set_read_fn(png_, &reader_, read_from_memory);
  }
  PngDecoder(const PngDecoder&) = delete;
  PngDecoder& operator=(const PngDecoder&) = delete;
  ~PngDecoder() { png_destroy_read_struct(&png_, &info_, nullptr); }

  Header read_header() {
    Header header;
    if (!read_header_stage(png_, info_, &header)) fail();
    // Deflate cannot compress better than 1032:1, so a header claiming more pixels than the file could
    // hold is corrupt; refusing it here keeps a few bytes from making us allocate gigabytes.
    constexpr double max_deflate_ratio = 1032.0;
    const double bits_per_row = static_cast<double>(header.width) * header.bit_depth * header.channels;
    const double raw_bytes = (std::ceil(bits_per_row / 8.0) + 1.0) * static_cast<double>(header.height);
    if (raw_bytes > max_deflate_ratio * static_cast<double>(bytes_.size()) + 65536.0) {
      throw Error("PNG file " + quoted(path_) + " claims " + std::to_string(header.width) + "x" +
                  std::to_string(header.height) + " pixels, more than its " + std::to_string(bytes_.size()) +
                  " bytes can hold (corrupt file?)");
    }
    return header;
  }

  void configure(Conversion conversion, Header& header) {
    if (!configure_stage(png_, info_, conversion, &header)) fail();
  }

  // Decodes into `pixels`, `row_bytes` per row, top row first.
  void read_rows(std::uint8_t* pixels, const Header& header) {
    std::vector<png_bytep> rows(header.height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels + y * header.row_bytes;
    if (!read_rows_stage(png_, rows.data())) fail();
  }

  [[noreturn]] void fail() const {
    throw Error("cannot read PNG file " + quoted(path_) + ": " + sink_.message);
  }

  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  std::vector<std::uint8_t> bytes_;
  ErrorSink sink_;
  MemoryReader reader_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

bool write_stage(png_structp png, png_infop info, const Header* header, const std::uint8_t* pixels) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, header->width, header->height, header->bit_depth, header->color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // One filter (each row against the row above) and zlib level 3 instead of libpng's trial of all five
  // filters a row at level 6: a 1024² 16-bit height map is written in 0.07 s less (0.33 -> 0.25 s for
  // the whole `relief heightmap --size 1024`) for a file 2.8 % larger; still lossless.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  // One row at a time because png_write_row takes const rows, so no row-pointer array has to cast away const.
  for (png_uint_32 y = 0; y < header->height; ++y) png_write_row(png, pixels + y * header->row_bytes);
  png_write_end(png, nullptr);
  return true;
}

void encode(std::ostream& out, const Header& header, const std::uint8_t* pixels, std::string_view name) {
  ErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (png == nullptr) throw Error("cannot initialise libpng to write " + std::string(name));
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw Error("cannot initialise libpng to write " + std::string(name));
  }
  png_set_write_fn(png, &out, write_to_stream, flush_stream);
  const bool written = write_stage(png, info, &header, pixels);
  png_destroy_write_struct(&png, &info);
  if (!written) throw Error("cannot write PNG " + std::string(name) + ": " + sink.message);
}

void check_size(int width, int height, std::size_t pixel_count, std::size_t channels, std::string_view what) {
  if (width <= 0 || height <= 0) {
    throw Error(std::string(what) + " size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be positive");
  }
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels;
  if (pixel_count != expected) {
    throw Error(std::string(what) + " of " + std::to_string(width) + "x" + std::to_string(height) + " has " +
                std::to_string(pixel_count) + " values instead of " + std::to_string(expected));
  }
}

std::string describe_color_type(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grayscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grayscale + alpha";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    default:
      return "colour type " + std::to_string(color_type);
  }
}

}  // namespace

void write_png_rgba8(const fs::path& path, const ImageRgba8& image) {
  check_size(image.width, image.height, image.pixels.size(), 4, "RGBA image");
  Header header;
  header.width = static_cast<png_uint_32>(image.width);
  header.height = static_cast<png_uint_32>(image.height);
  header.bit_depth = 8;
  header.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  header.row_bytes = static_cast<png_size_t>(image.width) * 4;
  const std::string name = quoted(path);
  write_file_atomically(path, [&](std::ostream& out) { encode(out, header, image.pixels.data(), name); });
}

ImageRgba8 read_png_rgba8(const fs::path& path) {
  PngDecoder decoder(path);
  Header header = decoder.read_header();
  decoder.configure(Conversion::to_rgba8, header);
  if (header.row_bytes != static_cast<png_size_t>(header.width) * 4) {
    throw Error("cannot convert PNG file " + quoted(path) + " to RGBA8 (unexpected row size)");
  }
  ImageRgba8 image;
  image.width = static_cast<int>(header.width);
  image.height = static_cast<int>(header.height);
  image.pixels.resize(header.row_bytes * header.height);
  decoder.read_rows(image.pixels.data(), header);
  return image;
}

void write_png_gray16(std::ostream& out, const Gray16Image& image, std::string_view name_for_errors) {
  check_size(image.width, image.height, image.pixels.size(), 1, "16-bit grayscale image");
  // PNG stores 16-bit samples big-endian whatever the host is.
  std::vector<std::uint8_t> bytes(image.pixels.size() * 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(image.pixels[i] >> 8);
    bytes[2 * i + 1] = static_cast<std::uint8_t>(image.pixels[i] & 0xffu);
  }
  Header header;
  header.width = static_cast<png_uint_32>(image.width);
  header.height = static_cast<png_uint_32>(image.height);
  header.bit_depth = 16;
  header.color_type = PNG_COLOR_TYPE_GRAY;
  header.row_bytes = static_cast<png_size_t>(image.width) * 2;
  encode(out, header, bytes.data(), name_for_errors);
}

Gray16Image read_png_gray16(const fs::path& path) {
  PngDecoder decoder(path);
  Header header = decoder.read_header();
  if (header.color_type != PNG_COLOR_TYPE_GRAY || header.bit_depth != 16) {
    throw Error("PNG file " + quoted(path) + " is " + std::to_string(header.bit_depth) + "-bit " +
                describe_color_type(header.color_type) + "; a 16-bit grayscale PNG is required");
  }
  decoder.configure(Conversion::gray16_as_is, header);
  if (header.row_bytes != static_cast<png_size_t>(header.width) * 2) {
    throw Error("cannot read PNG file " + quoted(path) + " as 16-bit grayscale (unexpected row size)");
  }
  std::vector<std::uint8_t> bytes(header.row_bytes * header.height);
  decoder.read_rows(bytes.data(), header);

  Gray16Image image;
  image.width = static_cast<int>(header.width);
  image.height = static_cast<int>(header.height);
  image.pixels.resize(bytes.size() / 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
  }
  return image;
}

}  // namespace relief::io
