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
#include <utility>
#include <vector>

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

// The window's stages erode live: the viewer draws the heights as the worker reaches them (it says so at
// each tenth of the run), stays responsive meanwhile, and counts --frames once erosion has finished, so
// the screenshot shows the eroded terrain, not the layer stack it started from.
TEST(Viewer, ErodesLiveAndShowsTheFinishedTerrain) {
  const TempFolder temp("relief-viewer-erosion");
  std::ifstream source(std::string(RELIEF_SOURCE_DIR) + "/presets/alpine-eroded.json");
  std::string text((std::istreambuf_iterator<char>(source)), std::istreambuf_iterator<char>());
  // A smaller map with more steps: a run of a second or two, several publishing intervals long.
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"heightmap_size\": 1024", "\"heightmap_size\": 257"},
        {"\"grid_size\": 1024", "\"grid_size\": 257"},
        {"\"steps\": 100", "\"steps\": 400"},
        {"\"finest_steps\": 30", "\"finest_steps\": 100"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const fs::path preset = temp.path / "eroding.json";
  std::ofstream(preset) << text;
  const std::string plain_preset = (temp.path / "plain.json").string();
  {
    std::string plain = text;
    const auto stages = plain.find("\"stages\": [");
    ASSERT_NE(stages, std::string::npos);
    plain.replace(stages, plain.find(']', stages) - stages + 1, "\"stages\": []");
    std::ofstream(plain_preset) << plain;
  }
  auto view = [&](const std::string& preset_path, const fs::path& shot, const fs::path& log_path) {
    const std::string command = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(RELIEF_BINARY) +
                                " view --samples 1 --width 800 --height 450 --frames 2 --screenshot " +
                                shot.string() + " --preset " + preset_path + " > " + log_path.string() +
                                " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log_file(log_path);
    std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
    EXPECT_EQ(status, 0) << "viewer failed:\n" << log;
    return log;
  };
  const std::string log = view(preset.string(), temp.path / "eroded.png", temp.path / "log");
  std::vector<double> drawn_at;
  for (std::size_t at = log.find("erosion: drew the heights at "); at != std::string::npos;
       at = log.find("erosion: drew the heights at ", at + 1))
    drawn_at.push_back(std::stod(log.substr(at + 29)));
  ASSERT_FALSE(drawn_at.empty()) << log;
  EXPECT_EQ(drawn_at.back(), 100.0) << log;
  EXPECT_GE(drawn_at.size(), 3u) << "too few heights drawn while eroding:\n" << log;
  EXPECT_TRUE(std::is_sorted(drawn_at.begin(), drawn_at.end())) << log;
  view(plain_preset, temp.path / "plain.png", temp.path / "log-plain");
  const relief::ImageRgba8 eroded = relief::io::read_png_rgba8(temp.path / "eroded.png");
  const relief::ImageRgba8 plain = relief::io::read_png_rgba8(temp.path / "plain.png");
  ASSERT_EQ(eroded.width, plain.width);
  int differ = 0;
  for (int y = 0; y < eroded.height; y += 2)
    for (int x = 420; x < eroded.width; x += 2)  // right of the panel
      differ += std::abs(int(eroded.pixel(x, y)[1]) - int(plain.pixel(x, y)[1])) > 8;
  EXPECT_GT(differ, 500) << "the screenshot does not show the eroded terrain";
}
