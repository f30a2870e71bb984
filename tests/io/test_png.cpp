#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../support/temp_folder.hpp"
#include "relief/core/error.hpp"
#include "relief/core/image.hpp"
#include "relief/io/png.hpp"

namespace fs = std::filesystem;
using relief::io::Gray16Image;

namespace {

// Hand-made PNGs of the kinds Relief never writes, so the RGBA8 conversions are tested on real files.
// 2x2 palette: red, green / blue (tRNS alpha 128), red.
const unsigned char kPalettePng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x03, 0x00, 0x00, 0x00, 0x45, 0x68, 0xfd,
    0x16, 0x00, 0x00, 0x00, 0x09, 0x50, 0x4c, 0x54, 0x45, 0xff, 0x00, 0x00, 0x00, 0xff, 0x00, 0x00,
    0x00, 0xff, 0x2d, 0x4a, 0xcd, 0x8a, 0x00, 0x00, 0x00, 0x03, 0x74, 0x52, 0x4e, 0x53, 0xff, 0xff,
    0x80, 0x3a, 0x72, 0x8e, 0x61, 0x00, 0x00, 0x00, 0x0e, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63,
    0x60, 0x60, 0x64, 0x60, 0x62, 0x00, 0x00, 0x00, 0x0e, 0x00, 0x04, 0xc6, 0x88, 0x7c, 0xf8, 0x00,
    0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
// 3x1 8-bit RGB without alpha: (10,20,30) (40,50,60) (70,80,90).
const unsigned char kRgbPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49,
                                 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02,
                                 0x00, 0x00, 0x00, 0x94, 0x82, 0x83, 0xe3, 0x00, 0x00, 0x00, 0x12, 0x49, 0x44,
                                 0x41, 0x54, 0x78, 0x9c, 0x63, 0xe0, 0x12, 0x91, 0xd3, 0x30, 0xb2, 0x71, 0x0b,
                                 0x88, 0x02, 0x00, 0x06, 0x7c, 0x01, 0xc3, 0xdf, 0x7c, 0xa3, 0xe0, 0x00, 0x00,
                                 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
// 4x1 4-bit grayscale: 0, 15, 8, 10 (expanding to 0, 255, 136, 170).
const unsigned char kGray4Png[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
    0x00, 0x00, 0x04, 0x00, 0x00, 0x00, 0x01, 0x04, 0x00, 0x00, 0x00, 0x00, 0x19, 0xa7, 0xbd, 0x10, 0x00,
    0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xe0, 0xef, 0x02, 0x00, 0x00, 0xab, 0x00,
    0x9a, 0x68, 0xb6, 0xc2, 0xbd, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

class PngTest : public ::testing::Test {
 protected:
  void write_bytes(const fs::path& path, const unsigned char* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }

  std::vector<char> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  std::vector<fs::path> entries() {
    std::vector<fs::path> result;
    for (const auto& entry : fs::directory_iterator(folder)) result.push_back(entry.path().filename());
    return result;
  }

  TempFolder temp{"relief-png"};
  const fs::path& folder = temp.path;
};

relief::ImageRgba8 pattern_image(int width, int height) {
  relief::ImageRgba8 image{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.pixels.push_back(static_cast<std::uint8_t>(x * 37 + y * 11));
      image.pixels.push_back(static_cast<std::uint8_t>(y * 53));
      image.pixels.push_back(static_cast<std::uint8_t>((x ^ y) * 29));
      image.pixels.push_back(static_cast<std::uint8_t>(255 - x * 7));
    }
  }
  return image;
}

std::uint32_t crc32(const char* data, std::size_t size) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= static_cast<std::uint8_t>(data[i]);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

}  // namespace

TEST_F(PngTest, Rgba8RoundTripKeepsEveryPixel) {
  const relief::ImageRgba8 image = pattern_image(7, 5);
  const fs::path path = folder / "image.png";
  relief::io::write_png_rgba8(path, image);
  const relief::ImageRgba8 back = relief::io::read_png_rgba8(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_EQ(entries(), std::vector<fs::path>{"image.png"});  // no temporary left beside it
}

TEST_F(PngTest, Rgba8FileStartsWithPngSignatureAndTopRowFirst) {
  relief::ImageRgba8 image{1, 2, {255, 0, 0, 255, 0, 0, 255, 255}};  // red above blue
  const fs::path path = folder / "two.png";
  relief::io::write_png_rgba8(path, image);
  const std::vector<char> bytes = read_bytes(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(std::string(bytes.data() + 1, 3), "PNG");
  const relief::ImageRgba8 back = relief::io::read_png_rgba8(path);
  EXPECT_EQ(back.pixel(0, 0)[0], 255);
  EXPECT_EQ(back.pixel(0, 1)[2], 255);
  EXPECT_EQ(back.pixel(0, 1)[0], 0);
}

TEST_F(PngTest, Gray16RoundTripKeepsFullPrecision) {
  Gray16Image image{5, 3, {}};
  // 0x1234 and 0xff00 fail if the bytes of a sample were swapped.
  image.pixels = {0, 1, 0x1234, 0xff00, 65535, 2, 300, 40000, 65534, 7, 0x00ff, 12345, 54321, 32768, 32767};
  const fs::path path = folder / "gray.png";
  {
    std::ofstream out(path, std::ios::binary);
    relief::io::write_png_gray16(out, image);
  }
  const Gray16Image back = relief::io::read_png_gray16(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(PngTest, Gray16ReadAsRgba8IsScaledToEightBits) {
  // 0x00ff and 0xff00 give 1 and 254 only if the high byte is read as the high byte.
  const Gray16Image image{5, 1, {0, 65535, 0x8080, 0x00ff, 0xff00}};
  const fs::path path = folder / "gray.png";
  {
    std::ofstream out(path, std::ios::binary);
    relief::io::write_png_gray16(out, image);
  }
  const relief::ImageRgba8 back = relief::io::read_png_rgba8(path);
  ASSERT_EQ(back.width, 5);
  EXPECT_EQ(back.pixel(0, 0)[0], 0);
  EXPECT_EQ(back.pixel(1, 0)[1], 255);
  EXPECT_EQ(back.pixel(2, 0)[2], 128);
  EXPECT_EQ(back.pixel(2, 0)[3], 255);
  EXPECT_EQ(back.pixel(3, 0)[0], 1);
  EXPECT_EQ(back.pixel(4, 0)[0], 254);
}

TEST_F(PngTest, ReadsPaletteWithTransparencyAsRgba8) {
  const fs::path path = folder / "palette.png";
  write_bytes(path, kPalettePng, sizeof kPalettePng);
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(path);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  const std::vector<std::uint8_t> expected = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 0, 0, 255};
  EXPECT_EQ(image.pixels, expected);
}

TEST_F(PngTest, ReadsRgbAsOpaqueRgba8) {
  const fs::path path = folder / "rgb.png";
  write_bytes(path, kRgbPng, sizeof kRgbPng);
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(path);
  const std::vector<std::uint8_t> expected = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255};
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.pixels, expected);
}

TEST_F(PngTest, ReadsLowBitDepthGrayAsRgba8) {
  const fs::path path = folder / "gray4.png";
  write_bytes(path, kGray4Png, sizeof kGray4Png);
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(path);
  ASSERT_EQ(image.width, 4);
  EXPECT_EQ(image.pixel(0, 0)[0], 0);
  EXPECT_EQ(image.pixel(1, 0)[1], 255);
  EXPECT_EQ(image.pixel(2, 0)[2], 136);
  EXPECT_EQ(image.pixel(3, 0)[0], 170);
  EXPECT_EQ(image.pixel(3, 0)[3], 255);
}

TEST_F(PngTest, ReadingATextFileFailsNamingThePath) {
  const fs::path path = folder / "notes.png";
  std::ofstream(path) << "this is not a picture\n";
  const std::string message = error_message([&] { relief::io::read_png_rgba8(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not a PNG"), std::string::npos) << message;
  EXPECT_NE(error_message([&] { relief::io::read_png_gray16(path); }).find(path.string()), std::string::npos);
}

TEST_F(PngTest, ReadingAMissingFileFailsNamingThePath) {
  const fs::path path = folder / "absent.png";
  const std::string message = error_message([&] { relief::io::read_png_rgba8(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(PngTest, TruncatedFileFailsNamingThePath) {
  const fs::path path = folder / "cut.png";
  relief::io::write_png_rgba8(path, pattern_image(64, 64));
  fs::resize_file(path, fs::file_size(path) / 2);
  const std::string message = error_message([&] { relief::io::read_png_rgba8(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("cannot read PNG"), std::string::npos) << message;
}

TEST_F(PngTest, CorruptedImageDataFailsNamingThePath) {
  const fs::path path = folder / "corrupt.png";
  relief::io::write_png_rgba8(path, pattern_image(16, 16));
  std::vector<char> bytes = read_bytes(path);
  const std::string data(bytes.begin(), bytes.end());
  const std::size_t idat = data.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  bytes[idat + 10] = static_cast<char>(bytes[idat + 10] ^ 0x5a);  // breaks the chunk's CRC
  write_bytes(path, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  const std::string message = error_message([&] { relief::io::read_png_rgba8(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST_F(PngTest, HeaderClaimingMorePixelsThanTheFileHoldsIsRefused) {
  const fs::path path = folder / "huge.png";
  relief::io::write_png_rgba8(path, pattern_image(2, 2));
  std::vector<char> bytes = read_bytes(path);
  // IHDR data starts at byte 16: width and height, big-endian; 100000 x 100000 stays within libpng's limits.
  for (std::size_t field : {16u, 20u}) {
    const std::uint32_t size = 100000;
    for (int i = 0; i < 4; ++i) bytes[field + i] = static_cast<char>(size >> (24 - 8 * i));
  }
  const std::uint32_t crc = crc32(bytes.data() + 12, 17);  // chunk type + 13 data bytes
  for (int i = 0; i < 4; ++i) bytes[29 + i] = static_cast<char>(crc >> (24 - 8 * i));
  write_bytes(path, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  const std::string message = error_message([&] { relief::io::read_png_rgba8(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("100000x100000"), std::string::npos) << message;
}

TEST_F(PngTest, Gray16ReaderRefusesOtherKindsOfPng) {
  const fs::path path = folder / "colour.png";
  relief::io::write_png_rgba8(path, pattern_image(2, 2));
  const std::string message = error_message([&] { relief::io::read_png_gray16(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("8-bit RGBA"), std::string::npos) << message;
  EXPECT_NE(message.find("16-bit grayscale"), std::string::npos) << message;
}

TEST_F(PngTest, WriteIntoMissingFolderFailsAndCreatesNothing) {
  const fs::path missing = folder / "missing";
  const std::string message =
      error_message([&] { relief::io::write_png_rgba8(missing / "x.png", pattern_image(2, 2)); });
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_TRUE(entries().empty());
}

TEST_F(PngTest, WriteRefusesWrongPixelCountAndLeavesNoFile) {
  relief::ImageRgba8 image = pattern_image(3, 3);
  image.pixels.pop_back();
  EXPECT_THROW(relief::io::write_png_rgba8(folder / "bad.png", image), relief::Error);
  EXPECT_TRUE(entries().empty());
}

TEST_F(PngTest, Gray16WriteToFailedStreamThrowsNamingIt) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  const std::string message = error_message([&] {
    relief::io::write_png_gray16(out, Gray16Image{2, 2, {1, 2, 3, 4}}, "'target.png'");
  });
  EXPECT_NE(message.find("'target.png'"), std::string::npos) << message;
  EXPECT_NE(message.find("write failed"), std::string::npos) << message;
}
