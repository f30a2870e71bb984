#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "image_compare.hpp"
#include "relief/io/png.hpp"

// Golden images: tests/golden/<name>.png with per-image tolerances (largest and mean channel difference)
// in tests/golden/tolerances.json, as data. Rendering differs slightly between drivers and Mesa
// versions, hence thresholds instead of equality. To accept a deliberate change, run the test with
// RELIEF_UPDATE_GOLDEN=1 and commit the new PNG (docs/testing.md).
inline void expect_matches_golden(const std::string& name, const relief::ImageRgba8& image) {
  const std::filesystem::path folder = std::filesystem::path(RELIEF_SOURCE_DIR) / "tests" / "golden";
  std::ifstream tolerance_file(folder / "tolerances.json");
  ASSERT_TRUE(tolerance_file) << "missing " << (folder / "tolerances.json");
  const nlohmann::json tolerances = nlohmann::json::parse(tolerance_file);
  ASSERT_TRUE(tolerances.contains(name)) << "no tolerances for " << name << " in tolerances.json";
  const auto golden_path = folder / (name + ".png");
  if (std::getenv("RELIEF_UPDATE_GOLDEN")) {
    relief::io::write_png_rgba8(golden_path, image);
    GTEST_SKIP() << "golden image rewritten: " << golden_path;  // only on explicit request
  }
  const relief::ImageRgba8 golden = relief::io::read_png_rgba8(golden_path);
  ASSERT_EQ(golden.width, image.width) << name;
  ASSERT_EQ(golden.height, image.height) << name;
  const ImageDifference difference = compare_images(image, golden);
  ::testing::Test::RecordProperty(name + ".max_difference", difference.max);
  ::testing::Test::RecordProperty(name + ".mean_difference", std::to_string(difference.mean));
  if (const char* keep = std::getenv("RELIEF_GOLDEN_OUT"))  // where to put the renders to look at
    relief::io::write_png_rgba8(std::filesystem::path(keep) / (name + ".png"), image);
  EXPECT_LE(difference.max, tolerances[name]["max"].get<int>()) << name;
  EXPECT_LE(difference.mean, tolerances[name]["mean"].get<double>()) << name;
}
