// The viewer in a real window: GLFW on an X server (Xvfb), GLX on llvmpipe, Dear ImGui on top. The
// test runs `relief view` for a few frames of a five-layer preset (so the panel's layer editor draws its
// list) and checks the screenshot it saves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/temp_folder.hpp"
#include "relief/io/png.hpp"

namespace fs = std::filesystem;

TEST(Viewer, RendersFramesInAWindowAndSavesAScreenshot) {
  const TempFolder temp("relief-viewer");
  const fs::path& folder = temp.path;
  const fs::path shot = folder / "viewer.png";
  // xvfb-run starts a private X server for the command; -a picks a free display number.
  const std::string command = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
                              " view --width 480 --height 270 --frames 4 --screenshot " + shot.string() +
                              " --preset " + RELIEF_SOURCE_DIR + "/presets/canyons.json > " +
                              (folder / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_file(folder / "log");
  const std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << "viewer failed:\n" << log;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(shot);
  EXPECT_EQ(image.width, 480);
  EXPECT_EQ(image.height, 270);
  int distinct = 0;
  const std::uint8_t* first = image.pixel(0, 0);
  for (int y = 0; y < image.height; y += 7)
    for (int x = 0; x < image.width; x += 7) {
      const std::uint8_t* p = image.pixel(x, y);
      distinct += p[0] != first[0] || p[1] != first[1] || p[2] != first[2];
    }
  EXPECT_GT(distinct, 100) << "the screenshot is blank";
}

// The endless mode flies the default camera over the tiles around it: a few frames, a screenshot that is
// not blank.
TEST(Viewer, FliesOverTheEndlessTerrain) {
  const TempFolder temp("relief-viewer-infinite");
  const fs::path shot = temp.path / "infinite.png";
  const std::string command =
      "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
      " view --infinite --samples 1 --width 320 --height 180 --frames 3 --screenshot " + shot.string() +
      " > " + (temp.path / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_file(temp.path / "log");
  const std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << "viewer failed:\n" << log;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(shot);
  EXPECT_EQ(image.width, 320);
  int distinct = 0;
  const std::uint8_t* first = image.pixel(image.width - 1, image.height - 1);
  for (int y = 0; y < image.height; y += 5)
    for (int x = image.width / 2; x < image.width; x += 5) {  // right half: the panel covers the left
      const std::uint8_t* p = image.pixel(x, y);
      distinct += p[0] != first[0] || p[1] != first[1] || p[2] != first[2];
    }
  EXPECT_GT(distinct, 50) << "the screenshot is blank";
}

TEST(Viewer, OrbitsThePlanet) {
  const TempFolder temp("relief-viewer-planet");
  const fs::path shot = temp.path / "planet.png";
  const std::string command =
      "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
      " view --planet --radius 200000 --samples 1 --width 320 --height 180 --frames 3 "
      "--screenshot " +
      shot.string() + " > " + (temp.path / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_file(temp.path / "log");
  const std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << "viewer failed:\n" << log;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(shot);
  // The right half shows the planet: lit pixels around its middle, black space in the far corner.
  const std::uint8_t* middle = image.pixel(image.width * 3 / 4, image.height / 2);
  const std::uint8_t* corner = image.pixel(image.width - 1, 0);
  EXPECT_GT(std::max({middle[0], middle[1], middle[2]}), 20);
  EXPECT_LT(std::max({corner[0], corner[1], corner[2]}), 12);
}

// With --trees the viewer grows the shipped species and scatters them and boulders over the terrain;
// a missing species folder is reported in the panel and switches the trees off, it does not stop it.
TEST(Viewer, GrowsTreesOnTheTerrain) {
  const TempFolder temp("relief-viewer-trees");
  const fs::path shot = temp.path / "trees.png";
  const std::string command = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
                              " view --trees --species " + std::string(RELIEF_SOURCE_DIR) +
                              "/species --samples 1 --width 320 --height 180 --frames 3 --screenshot " +
                              shot.string() + " > " + (temp.path / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_file(temp.path / "log");
  const std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << "viewer failed:\n" << log;
  EXPECT_TRUE(fs::exists(shot));
  const std::string missing = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
                              " view --trees --species " + (temp.path / "nowhere").string() +
                              " --samples 1 --width 160 --height 90 --frames 2 > " +
                              (temp.path / "log2").string() + " 2>&1";
  EXPECT_EQ(std::system(missing.c_str()), 0) << "a missing species folder must not stop the viewer";
  // And over the endless terrain, where trees are placed per tile.
  const std::string endless = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
                              " view --infinite --trees --species " + std::string(RELIEF_SOURCE_DIR) +
                              "/species --samples 1 --width 160 --height 90 --frames 3 > " +
                              (temp.path / "log3").string() + " 2>&1";
  EXPECT_EQ(std::system(endless.c_str()), 0);
}
