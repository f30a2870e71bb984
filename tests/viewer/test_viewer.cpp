// The viewer in a real window: GLFW on an X server (Xvfb), GLX on llvmpipe, Dear ImGui on top. The
// test runs `relief view` for a few frames of a five-layer preset (so the panel's layer editor draws its
// list) and checks the screenshot it saves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/temp_folder.hpp"
#include "relief/io/png.hpp"
#include "viewer_session.hpp"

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

// ---- The viewer driven by scripted input (viewer_session.hpp) ----

namespace {
using relief::test::run_viewer_session;
using relief::test::ViewerRun;

double distance(const ViewerRun::Frame& a, const ViewerRun::Frame& b) {
  const double dx = a.eye[0] - b.eye[0], dy = a.eye[1] - b.eye[1], dz = a.eye[2] - b.eye[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::string read_text(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// The seed's "+" of the default preset's only layer, in window pixels (ImGui's built-in font and the
// panel's fixed layout put it there).
constexpr const char* seed_plus = "267 363";
}  // namespace

TEST(ViewerSession, KeysAloneDoNotFlyAndTheRightButtonFliesAtACappedSpeed) {
  const TempFolder temp("relief-session-fly");
  const ViewerRun run = run_viewer_session(temp.path, "",
                                           "view 900 400; frames 2; echo mark-keys\n"
                                           "xdotool key --delay 40 w a s d e q; frames 4; echo mark-fly\n"
                                           "xdotool mousedown 3; frames 2; xdotool keydown w; sleep 1.5\n"
                                           "xdotool keyup w; frames 2; xdotool mouseup 3; frames 2\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_GT(frames.size(), 12u) << run.log;
  const ViewerRun::Frame& first = frames.front();
  // Typing with the cursor over the view moved nothing until the right button went down.
  std::size_t first_flying = 0;
  while (first_flying < frames.size() && !frames[first_flying].flying) ++first_flying;
  ASSERT_LT(first_flying, frames.size()) << "no frame flew:\n" << run.log;
  EXPECT_LT(distance(first, frames[first_flying - 1]), 1e-3)
      << "keys without the right button moved the camera";
  // W held for 1.5 s: it moved, no further than the fly speed allows for the (capped) frame times.
  const ViewerRun::Frame& last = frames.back();
  double allowed_seconds = 0.0;
  for (std::size_t i = first_flying; i < frames.size(); ++i)
    allowed_seconds += std::min(frames[i].ms / 1000.0, 0.1);
  const double moved = distance(frames[first_flying], last);
  EXPECT_GT(moved, 5.0) << run.log;
  EXPECT_LE(moved, first.speed * allowed_seconds + 1.0);
  EXPECT_LT(moved, 1000.0) << "one and a half seconds of W must not cross a quarter of the terrain";
  EXPECT_FALSE(last.flying);
}

TEST(ViewerSession, FlyingDownStopsAboveTheGroundAndTheWheelSetsTheSpeed) {
  const TempFolder temp("relief-session-ground");
  const ViewerRun run = run_viewer_session(temp.path, "",
                                           "view 900 400; xdotool mousedown 3; frames 2\n"
                                           "xdotool click --repeat 12 --delay 30 4; frames 3\n"
                                           "xdotool keydown q; frames 40; xdotool keyup q; frames 2\n"
                                           "xdotool mouseup 3; frames 2\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_FALSE(frames.empty());
  double top_speed = 0.0;
  for (const auto& f : frames) {
    top_speed = std::max(top_speed, f.speed);
    EXPECT_GE(f.above, 1.99) << "frame " << f.index << " went below the ground's clearance";
  }
  EXPECT_NEAR(top_speed, frames.front().speed * std::pow(1.25, 12), 0.01 * top_speed)
      << "twelve wheel clicks while flying multiply the speed by 1.25^12";
  // Forty frames of Q at that speed reach the ground (2 km below) and stop at the clearance above it.
  EXPECT_LT(frames.back().above, 2.5) << "Q did not bring the eye down to the ground";
}

TEST(ViewerSession, EveryRapidClickCountsAndUndoRedoFollowIt) {
  const TempFolder temp("relief-session-clicks");
  const ViewerRun run = run_viewer_session(
      temp.path, "",
      std::string("view ") + seed_plus + "; frames 2; xdotool click --repeat 5 --delay 15 1; frames 14\n" +
          "view 900 400; frames 2; xdotool key ctrl+z; frames 4; xdotool key ctrl+z; frames 4; echo undone\n"
          "xdotool key ctrl+shift+z; frames 4\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  unsigned highest = 0;
  for (const auto& f : frames) highest = std::max(highest, f.seed);
  EXPECT_EQ(highest, 5u) << "five clicks on the seed's + within a frame or two: " << run.log;
  EXPECT_EQ(frames.back().seed, 4u) << "two undos and a redo from 5";
  EXPECT_TRUE(frames.back().dirty);
  EXPECT_TRUE(run.says("status: undid Layers")) << run.log;
  // The clicks on the panel did not turn the camera.
  EXPECT_NEAR(frames.back().yaw, frames.front().yaw, 1e-3);
}

TEST(ViewerSession, TabHidesThePanelAndTheViewTakesTheWindow) {
  const TempFolder temp("relief-session-tab");
  const ViewerRun run =
      run_viewer_session(temp.path, "",
                         "view 900 400; xdotool key Tab; frames 3; shot hidden.png\n"
                         "xdotool windowsize $W 1 1; frames 3; xdotool windowsize $W 1280 720; frames 3\n"
                         "xdotool key Tab; frames 3\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(frames.front().panel);
  EXPECT_LT(frames.front().view_width, 1280);
  bool hidden_full = false;
  for (const auto& f : frames) hidden_full |= !f.panel && f.view_width == 1280;
  EXPECT_TRUE(hidden_full) << run.log;
  EXPECT_TRUE(frames.back().panel);
  EXPECT_EQ(frames.back().view_width, frames.front().view_width)
      << "the panel is back where it was after 1x1";
  const relief::ImageRgba8 shot = relief::io::read_png_rgba8(temp.path / "hidden.png");
  EXPECT_EQ(shot.width, 1280) << "the screenshot is the 3D view, the whole window wide without the panel";
}

TEST(ViewerSession, ASavedShippedPresetGoesToTheUsersFolder) {
  const TempFolder temp("relief-session-save");
  const fs::path shipped = fs::path(RELIEF_SOURCE_DIR) / "presets" / "alpine.json";
  const std::string before = read_text(shipped);
  const ViewerRun run = run_viewer_session(temp.path, "--preset " + shipped.string(),
                                           "view 900 400; xdotool key ctrl+s; frames 4\n",
                                           "XDG_DATA_HOME=" + (temp.path / "data").string());
  ASSERT_EQ(run.status, 0) << run.log;
  const fs::path copy = temp.path / "data" / "relief" / "presets" / "alpine.json";
  EXPECT_TRUE(fs::exists(copy)) << run.log;
  EXPECT_TRUE(run.says("status: saved " + copy.string())) << run.log;
  EXPECT_EQ(read_text(shipped), before) << "the shipped preset was written";
}

TEST(ViewerSession, ExportsTheHeightMapItDrawsThroughTheFileDialog) {
  const TempFolder temp("relief-session-export");
  const ViewerRun run =
      run_viewer_session(temp.path, "",
                         "view 900 400; xdotool key ctrl+e; frames 3\n"
                         "xdotool key ctrl+a; frames 3; xdotool type --delay 30 map.exr; frames 2\n"
                         "xdotool key Return; frames 4\n"
                         "[ -f map.exr ] || xwd -root -silent > failed.xwd\n");
  ASSERT_EQ(run.status, 0) << run.log;
  ASSERT_TRUE(fs::exists(temp.path / "map.exr")) << run.log;
  const std::string sidecar = read_text(temp.path / "map.exr.json");
  EXPECT_NE(sidecar.find("\"exported_from\": \"viewer\""), std::string::npos) << sidecar;
  // The same map the CLI makes of the same preset.
  const std::string cli = std::string(RELIEF_BINARY) + " heightmap --out " +
                          (temp.path / "cli.exr").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cli.c_str()), 0);
  EXPECT_EQ(read_text(temp.path / "map.exr"), read_text(temp.path / "cli.exr"));
}

TEST(ViewerSession, ADoubleClickOrbitsAroundTheClickedGround) {
  const TempFolder temp("relief-session-double");
  const ViewerRun run = run_viewer_session(
      temp.path, "", "view 1000 450; frames 2; xdotool click --repeat 2 --delay 60 1; frames 4\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("status: orbiting around ")) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  EXPECT_LT(distance(frames.front(), frames.back()), 0.5) << "the eye stays where it was";
  EXPECT_GT(std::abs(frames.back().yaw - frames.front().yaw), 1.0) << "and turns to the clicked point";
}

TEST(ViewerSession, StaysResponsiveWhileALargeMapGenerates) {
  const TempFolder temp("relief-session-large");
  std::string preset = read_text(fs::path(RELIEF_SOURCE_DIR) / "presets" / "default.json");
  const auto at = preset.find("\"heightmap_size\": 1024");
  ASSERT_NE(at, std::string::npos);
  preset.replace(at, 22, "\"heightmap_size\": 4097");
  std::ofstream(temp.path / "large.json") << preset;
  // On the GPU path, where the map is made in bands of rows across frames (the CPU path makes it
  // within a frame or two here).
  const ViewerRun run = run_viewer_session(
      temp.path, "--path gpu --preset " + (temp.path / "large.json").string(),
      std::string("view ") + seed_plus + "; frames 2; xdotool click 1; frames 3\n" +
          "for i in $(seq 100); do grep -q 'generation: 4097' viewer.log && break; frames 1; done\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("generation: 4097 x 4097 map drawn")) << run.log;
  int drawn_while_generating = 0;
  for (const auto& f : run.frames()) drawn_while_generating += f.generating;
  EXPECT_GE(drawn_while_generating, 2) << "the window drew no frames while the map was made:\n" << run.log;
}

TEST(ViewerSession, ReloadsShadersInTheEndlessMode) {
  const TempFolder temp("relief-session-reload");
  fs::copy(fs::path(RELIEF_SOURCE_DIR) / "src/relief/shaders", temp.path / "shaders");
  const ViewerRun run = run_viewer_session(
      temp.path, "--infinite --shader-dir " + (temp.path / "shaders").string(),
      "frames 2; sleep 1.1; echo '// edited' >> shaders/surface.frag.glsl; frames 6; sleep 0.5; frames 3\n"
      "sleep 1.1; echo 'not glsl' >> shaders/surface.frag.glsl; frames 6; sleep 0.5; frames 3\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("reloaded surface.frag.glsl")) << run.log;
  EXPECT_TRUE(run.says("surface.frag.glsl: ")) << "the failed compile names the file:\n" << run.log;
}

TEST(ViewerSession, ReloadsShadersInThePlanetMode) {
  const TempFolder temp("relief-session-reload-planet");
  fs::copy(fs::path(RELIEF_SOURCE_DIR) / "src/relief/shaders", temp.path / "shaders");
  const ViewerRun run = run_viewer_session(
      temp.path, "--planet --radius 200000 --shader-dir " + (temp.path / "shaders").string(),
      "frames 2; sleep 1.1; echo '// edited' >> shaders/planet_shading.glsl; frames 6; sleep 0.5; frames "
      "3\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("reloaded planet_shading.glsl")) << run.log;
}

// The horizontal shift (pixels) that best carries the middle band of `before` onto `after`.
int best_shift(const relief::ImageRgba8& before, const relief::ImageRgba8& after, int limit) {
  auto luminance = [](const relief::ImageRgba8& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
  };
  int best = 0;
  double best_error = 1e300;
  for (int shift = -limit; shift <= limit; ++shift) {
    double error = 0.0;
    int count = 0;
    for (int y = before.height * 2 / 5; y < before.height * 3 / 5; y += 2)
      for (int x = before.width / 4; x < before.width * 3 / 4; x += 2) {
        const int moved = x + shift;
        if (moved < 0 || moved >= after.width) continue;
        const double d = luminance(before, x, y) - luminance(after, moved, y);
        error += d * d;
        ++count;
      }
    if (count > 0 && error / count < best_error) {
      best_error = error / count;
      best = shift;
    }
  }
  return best;
}

TEST(ViewerSession, DraggingThePlanetRightMovesTheGroundRight) {
  const TempFolder temp("relief-session-planet");
  // Over the disc's middle: the ground grabbed there follows the cursor, 150 px to the right.
  const ViewerRun run =
      run_viewer_session(temp.path, "--planet --radius 200000",
                         "view 845 347; frames 12; shot before.png; xdotool mousedown 1; frames 2\n"
                         "for i in 1 2 3 4 5; do xdotool mousemove_relative -- 30 0; frames 1; done; xdotool "
                         "mouseup 1; frames 12\n"
                         "shot after.png\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const relief::ImageRgba8 before = relief::io::read_png_rgba8(temp.path / "before.png");
  const relief::ImageRgba8 after = relief::io::read_png_rgba8(temp.path / "after.png");
  const int shift = best_shift(before, after, 300);
  EXPECT_GT(shift, 75) << "the ground moved " << shift << " px for a drag of 150 px to the right";
  EXPECT_LT(shift, 225) << "the ground moved " << shift << " px for a drag of 150 px to the right";
}

// A slider held still for a moment shows a preview map at 257 x 257; letting it go makes the full size.
// While it moves, nothing is generated.
TEST(ViewerSession, AHeldSliderPreviewsAtLowResolutionAndLettingGoMakesTheFullMap) {
  const TempFolder temp("relief-session-slider");
  // The amplitude slider of the default preset's layer: grab it, move, hold still, move, let go.
  const ViewerRun run = run_viewer_session(
      temp.path, "",
      "view 120 289; frames 2; xdotool mousedown 1; frames 2\n"
      "xdotool mousemove_relative -- 15 0; frames 1; sleep 1; frames 3\n"
      "xdotool mousemove_relative -- 15 0; frames 1; xdotool mouseup 1\n"
      "for i in $(seq 60); do grep -q 'generation: 1024' viewer.log && break; frames 1; done\n");
  ASSERT_EQ(run.status, 0) << run.log;
  const auto preview = run.log.find("generation: 257 x 257 map drawn");
  const auto full = run.log.find("generation: 1024 x 1024 map drawn");
  EXPECT_NE(preview, std::string::npos) << run.log;
  EXPECT_NE(full, std::string::npos) << run.log;
  EXPECT_LT(preview, full) << "the preview came before the full map";
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back().undo, 2u) << "one drag is one step of the history";
}

// The report: 12 wheel clicks towards the terrain from the start view in tess mode, and the near
// patches vanished behind a wall of stretched triangles (llvmpipe's 16-bit vertex numbers per draw),
// while grid mode at the same camera was right. The viewer's own camera path, in both modes.
TEST(ViewerSession, TwelveWheelClicksInTessLookLikeTheGrid) {
  auto shot_after_wheel = [](const fs::path& folder, const std::string& lod) {
    const ViewerRun run =
        run_viewer_session(folder, "--lod " + lod,
                           "view 845 347; frames 2; xdotool click --repeat 12 --delay 40 4\n"
                           "frames 4; shot wheel.png\n");
    EXPECT_EQ(run.status, 0) << run.log;
    return relief::io::read_png_rgba8(folder / "wheel.png");
  };
  const TempFolder grid_folder("relief-session-wheel-grid"), tess_folder("relief-session-wheel-tess");
  const relief::ImageRgba8 grid = shot_after_wheel(grid_folder.path, "grid");
  const relief::ImageRgba8 tess = shot_after_wheel(tess_folder.path, "tess");
  ASSERT_EQ(grid.width, tess.width);
  ASSERT_EQ(grid.height, tess.height);
  int differing = 0, blue_below = 0, below = 0;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const std::uint8_t *a = grid.pixel(x, y), *b = tess.pixel(x, y);
      const int d = std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
      differing += d > 48;
      if (y > grid.height * 2 / 3 && x > grid.width / 3 && x < grid.width * 2 / 3) {
        ++below;
        blue_below += b[2] > b[0] + 40 && b[2] > b[1] + 10;  // sea or sky where the near slope should be
      }
    }
  EXPECT_LT(differing, grid.width * grid.height * 3 / 100) << "tess differs from the grid after 12 clicks";
  EXPECT_LT(blue_below, below / 2) << "the lower middle of the tess view is sea or sky, not the hill";
}

// Typed values out of range are refused with the value named, never wrapped or clamped silently: a seed
// beyond 32 bits, an extent of 1e30.
TEST(ViewerSession, TypedValuesOutOfRangeAreRefusedNamingThem) {
  const TempFolder temp("relief-session-typed");
  const ViewerRun run = run_viewer_session(
      temp.path, "",
      // Frames between the click, the select-all and the typing: under load a key sent in the frame the
      // field becomes active was lost, and the digits were typed after the field's 0 (a flake in CI).
      "view 100 363; xdotool click 1; frames 4; xdotool key ctrl+a; frames 4; xdotool type 99999999999\n"
      "frames 2; xdotool key Return; frames 4\n"
      "view 140 503; xdotool keydown ctrl click 1 keyup ctrl; frames 4; xdotool key ctrl+a; frames 4\n"
      "xdotool type 1e30; frames 2; xdotool key Return; frames 6\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("status: seed '99999999999' is not a whole number in [0, 4294967295]")) << run.log;
  EXPECT_TRUE(run.says("'window.extent' = 1e+30 is outside")) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back().seed, 0u);
  EXPECT_FALSE(frames.back().dirty) << "nothing was taken";
}

// Ctrl+O opens the dialog in the shipped presets; the preset opened is one step of the history, clean
// until undone.
TEST(ViewerSession, OpensAShippedPresetAndUndoTakesItBack) {
  const TempFolder temp("relief-session-open");
  const ViewerRun run =
      run_viewer_session(temp.path, "",
                         "view 900 400; xdotool key ctrl+o; frames 3\n"
                         "xdotool type --delay 30 alpine.json; frames 2; xdotool key Return; frames 4\n"
                         "echo opened; frames 2; xdotool key ctrl+z; frames 4\n");
  ASSERT_EQ(run.status, 0) << run.log;
  EXPECT_TRUE(run.says("status: opened ")) << run.log;
  EXPECT_TRUE(run.says("status: undid open alpine.json")) << run.log;
  const std::vector<ViewerRun::Frame> frames = run.frames();
  ASSERT_FALSE(frames.empty());
  bool clean_after_open = false;
  for (const auto& f : frames) clean_after_open |= f.seed == 7 && !f.dirty;  // alpine's seed
  EXPECT_TRUE(clean_after_open) << run.log;
  EXPECT_EQ(frames.back().seed, 0u) << "undo went back to the default preset";
  EXPECT_TRUE(frames.back().dirty);
}
