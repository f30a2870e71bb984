// The viewer's controllers, history and preset library without a window: an InputFrame filled in by the
// test stands for what the user did during one frame.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "../support/temp_folder.hpp"
#include "relief/render/planet_terrain.hpp"
#include "viewer/camera_controller.hpp"
#include "viewer/edit_history.hpp"
#include "viewer/planet_controller.hpp"
#include "viewer/preset_library.hpp"

namespace fs = std::filesystem;
using namespace relief;
using namespace relief::app;

namespace {
InputFrame frame_of(float seconds) {
  InputFrame input;
  input.seconds = seconds;
  input.window_size = {1280, 720};
  return input;
}

InputFrame holding(float seconds, int key, bool right_button = true) {
  InputFrame input = frame_of(seconds);
  input.held[InputFrame::right] = right_button;
  input.keys_held.set(static_cast<std::size_t>(key));
  return input;
}

// A flat ground at `level` metres everywhere.
GroundQuery flat_ground(float level) {
  return [level](float, float) -> std::optional<float> { return level; };
}

CameraController framed() {
  CameraController camera;
  noise::WorldWindow window;
  window.origin_x = 0.0;
  window.origin_z = 0.0;
  window.extent = 4096.0f;
  camera.frame(CameraSettings{}, window);
  return camera;
}

// Where world point `p` lands on screen (pixels, y down) for `camera`.
glm::dvec2 project(const render::Camera& camera, const glm::vec3& p, glm::ivec2 size) {
  const glm::vec4 clip = camera.projection(static_cast<float>(size.x) / static_cast<float>(size.y)) *
                         camera.view() * glm::vec4(p, 1.0f);
  return {(clip.x / clip.w * 0.5 + 0.5) * size.x, (0.5 - clip.y / clip.w * 0.5) * size.y};
}
}  // namespace

TEST(CameraController, FliesOnlyWithTheRightButtonHeld) {
  CameraController camera = framed();
  const glm::vec3 start = camera.camera().position;
  camera.update(holding(0.05f, GLFW_KEY_W, false), flat_ground(0.0f));
  EXPECT_EQ(camera.camera().position, start) << "W without the right button must not move (typing)";
  camera.update(holding(0.05f, GLFW_KEY_W, true), flat_ground(0.0f));
  EXPECT_TRUE(camera.flying());
  const float moved = glm::length(camera.camera().position - start);
  EXPECT_NEAR(moved, camera.fly_speed() * 0.05f, 0.01f * moved);
}

TEST(CameraController, KeysDoNothingWhileATextFieldHasTheKeyboard) {
  CameraController camera = framed();
  const glm::vec3 start = camera.camera().position;
  InputFrame input = holding(0.05f, GLFW_KEY_W);
  input.ui_wants_keyboard = true;
  camera.update(input, flat_ground(0.0f));
  EXPECT_EQ(camera.camera().position, start);
}

TEST(CameraController, MotionFollowsTimeAndASlowFrameIsCapped) {
  CameraController a = framed(), b = framed();
  const glm::vec3 start = a.camera().position;
  // Ten frames of 10 ms and one of 100 ms go as far; a 5 s frame goes no further than 100 ms.
  for (int i = 0; i < 10; ++i) a.update(holding(0.01f, GLFW_KEY_W), flat_ground(-1e4f));
  b.update(holding(0.1f, GLFW_KEY_W), flat_ground(-1e4f));
  EXPECT_NEAR(glm::length(a.camera().position - start), glm::length(b.camera().position - start), 0.05f);
  CameraController c = framed();
  c.update(holding(5.0f, GLFW_KEY_W), flat_ground(-1e4f));
  EXPECT_NEAR(glm::length(c.camera().position - start), c.fly_speed() * max_step_seconds, 0.05f);
}

TEST(CameraController, ATapShorterThanAFrameStillMoves) {
  CameraController camera = framed();
  const glm::vec3 start = camera.camera().position;
  InputFrame input = frame_of(0.05f);
  input.held[InputFrame::right] = true;
  input.keys_pressed.set(GLFW_KEY_D);  // pressed and released between two frames
  camera.update(input, flat_ground(-1e4f));
  EXPECT_GT(glm::length(camera.camera().position - start), 0.5f);
}

TEST(CameraController, TheWheelWhileFlyingSetsTheSpeedAndOtherwiseZooms) {
  CameraController camera = framed();
  const float speed = camera.fly_speed();
  InputFrame input = frame_of(0.016f);
  input.held[InputFrame::right] = true;
  input.scroll = 2.0;
  const glm::vec3 start = camera.camera().position;
  camera.update(input, flat_ground(0.0f));
  EXPECT_NEAR(camera.fly_speed(), speed * 1.5625f, 1e-3f * speed);
  EXPECT_NEAR(glm::length(camera.camera().position - start), 0.0f, 0.01f);
  input.held[InputFrame::right] = false;
  camera.update(input, flat_ground(0.0f));
  EXPECT_NEAR(camera.fly_speed(), speed * 1.5625f, 1e-3f * speed);
  EXPECT_GT(glm::length(camera.camera().position - start), 100.0f) << "the wheel zooms outside fly mode";
}

TEST(CameraController, TheEyeStaysAboveTheGround) {
  CameraController camera = framed();
  // Fly down (Q) for a long time over ground at 300 m: the eye stops at the clearance above it.
  for (int i = 0; i < 400; ++i) camera.update(holding(0.1f, GLFW_KEY_Q), flat_ground(300.0f));
  EXPECT_NEAR(camera.camera().position.y, 300.0f + CameraController::clearance, 0.01f);
  ASSERT_TRUE(camera.height_above_ground());
  EXPECT_NEAR(*camera.height_above_ground(), CameraController::clearance, 0.01f);
  // Zooming in as far as it goes, looking down, does not go under either.
  for (int i = 0; i < 200; ++i) {
    InputFrame input = frame_of(0.016f);
    input.scroll = 3.0;
    camera.update(input, flat_ground(300.0f));
  }
  EXPECT_GE(camera.camera().position.y, 300.0f + CameraController::clearance - 0.01f);
  // The near plane does not reach the ground under the eye.
  EXPECT_LT(camera.camera().near_plane, CameraController::clearance);
}

TEST(CameraController, MiddleDragMovesTheGroundWithTheCursor) {
  CameraController camera = framed();
  const glm::ivec2 size(1280, 720);
  const render::Camera before = camera.camera();
  // The ground point at the screen centre (the target, at 0 m).
  const glm::vec3 ray = ray_through_pixel(before, {640.0, 360.0}, size);
  const auto hit = ray_ground_hit(before.position, ray, 1e5f, flat_ground(0.0f));
  ASSERT_TRUE(hit);
  InputFrame input = frame_of(0.016f);
  input.window_size = size;
  input.held[InputFrame::middle] = true;
  input.cursor_delta = {100.0, 0.0};
  camera.update(input, flat_ground(0.0f));
  const glm::dvec2 moved = project(camera.camera(), *hit, size);
  EXPECT_NEAR(moved.x, 740.0, 3.0) << "the grabbed point follows the cursor to the right";
  EXPECT_NEAR(moved.y, 360.0, 3.0);
}

TEST(CameraController, ADoubleClickedPointBecomesTheOrbitCentre) {
  CameraController camera = framed();
  const glm::ivec2 size(1280, 720);
  const render::Camera before = camera.camera();
  const glm::vec3 ray = ray_through_pixel(before, {900.0, 500.0}, size);
  const auto hit = ray_ground_hit(before.position, ray, 1e5f, flat_ground(0.0f));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->y, 0.0f, 0.05f);
  // The ray through that pixel projects back onto it.
  const glm::dvec2 back = project(before, *hit, size);
  EXPECT_NEAR(back.x, 900.0, 1.0);
  EXPECT_NEAR(back.y, 500.0, 1.0);
  camera.orbit_around(*hit);
  EXPECT_LT(glm::length(camera.camera().position - before.position), 0.05f) << "the eye stays put";
  const glm::dvec2 centred = project(camera.camera(), *hit, size);
  EXPECT_NEAR(centred.x, 640.0, 1.0);
  EXPECT_NEAR(centred.y, 360.0, 1.0);
  // And a left drag now turns around it: it stays at the centre.
  InputFrame input = frame_of(0.016f);
  input.held[InputFrame::left] = true;
  input.cursor_delta = {80.0, 20.0};
  camera.update(input, flat_ground(0.0f));
  const glm::dvec2 orbited = project(camera.camera(), *hit, size);
  EXPECT_NEAR(orbited.x, 640.0, 1.0);
  EXPECT_NEAR(orbited.y, 360.0, 1.0);
}

// Near the ground looking down, and far out in orbit (where the camera looks at the centre).
class PlanetDrag : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(PlanetDrag, TheGrabbedGroundFollowsTheCursor) {
  const double radius = 200000.0;
  const auto [altitude, tilt] = GetParam();
  PlanetController controller(radius, [](const glm::dvec3&) { return 0.0; });
  controller.camera().place(0.3, 0.2, altitude, tilt);
  const glm::ivec2 size(1280, 720);
  auto screen_of = [&](const glm::dvec3& point) {
    const render::PlanetTerrain::Frame f =
        render::planet_frame(controller.camera(), static_cast<float>(PlanetController::view_fov_deg));
    const glm::vec3 up = f.view_up.value_or(glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), f.camera.forward(), up);
    const glm::vec4 clip = f.camera.projection(static_cast<float>(size.x) / static_cast<float>(size.y)) *
                           view * glm::vec4(glm::vec3(point - f.eye), 1.0f);
    return glm::dvec2((clip.x / clip.w * 0.5 + 0.5) * size.x, (0.5 - clip.y / clip.w * 0.5) * size.y);
  };
  // The ground at the screen centre: straight down, or the point the orbit camera looks at.
  const render::PlanetTerrain::Frame start =
      render::planet_frame(controller.camera(), static_cast<float>(PlanetController::view_fov_deg));
  const glm::dvec3 forward = glm::normalize(glm::dvec3(start.camera.forward()));
  const double b = glm::dot(start.eye, forward), c = glm::dot(start.eye, start.eye) - radius * radius;
  const glm::dvec3 under = start.eye + forward * (-b - std::sqrt(b * b - c));
  const glm::dvec2 before = screen_of(under);
  ASSERT_NEAR(before.x, 640.0, 3.0);
  ASSERT_NEAR(before.y, 360.0, 3.0);
  InputFrame input = frame_of(0.016f);
  input.window_size = size;
  input.held[InputFrame::left] = true;
  input.cursor_delta = {100.0, 0.0};
  controller.update(input);
  const glm::dvec2 after = screen_of(under);
  EXPECT_NEAR(after.x, 740.0, 15.0) << "the grabbed ground follows the cursor";
  EXPECT_NEAR(after.y, 360.0, 15.0);
  input.cursor_delta = {0.0, 100.0};
  controller.update(input);
  const glm::dvec2 below = screen_of(under);
  EXPECT_NEAR(below.x, after.x, 15.0);
  EXPECT_NEAR(below.y, after.y + 100.0, 15.0) << "and down with it";
}

INSTANTIATE_TEST_SUITE_P(NearAndFar, PlanetDrag,
                         ::testing::Values(std::pair{20000.0, 0.0}, std::pair{280000.0, 1.3}));

TEST(EditHistory, UndoesAndRedoesEveryStepAndKnowsWhatIsSaved) {
  TerrainPreset a;
  EditHistory history(a);
  EXPECT_FALSE(history.dirty());
  EXPECT_FALSE(history.can_undo());
  TerrainPreset b = a;
  b.terrain.layers[0].noise.seed = 7;
  TerrainPreset c = b;
  c.shading.sun_elevation_deg = 10.0f;
  EXPECT_TRUE(history.record(b, describe_change(a, b)));
  EXPECT_FALSE(history.record(b, "again")) << "an unchanged state is no step";
  EXPECT_TRUE(history.record(c, describe_change(b, c)));
  EXPECT_TRUE(history.dirty());
  EXPECT_EQ(history.undo_label(), "Shading");
  EXPECT_EQ(history.undo(), b);
  EXPECT_EQ(history.undo_label(), "Layers");
  EXPECT_EQ(history.undo(), a);
  EXPECT_FALSE(history.dirty()) << "back at the state that was opened";
  EXPECT_FALSE(history.can_undo());
  EXPECT_EQ(history.redo(), b);
  history.mark_saved();
  EXPECT_FALSE(history.dirty());
  // A new edit after an undo drops the redo steps.
  TerrainPreset d = b;
  d.window.extent = 1000.0f;
  history.record(d, describe_change(b, d));
  EXPECT_FALSE(history.can_redo());
  EXPECT_TRUE(history.dirty());
  EXPECT_EQ(history.undo_label(), "Window");
}

TEST(EditHistory, KeepsAtMostItsLimitOfSteps) {
  TerrainPreset preset;
  EditHistory history(preset);
  for (std::uint32_t i = 1; i < EditHistory::max_steps + 50; ++i) {
    preset.terrain.layers[0].noise.seed = i;
    history.record(preset, "Layers");
  }
  EXPECT_EQ(history.size(), EditHistory::max_steps);
  std::size_t undone = 0;
  while (history.can_undo()) {
    history.undo();
    ++undone;
  }
  EXPECT_EQ(undone, EditHistory::max_steps - 1);
  EXPECT_EQ(history.current().terrain.layers[0].noise.seed, 50u);
}

TEST(PresetLibrary, ListsShippedThenOwnPresetsAndNeverSavesOverAShippedOne) {
  const TempFolder temp("relief-presets");
  const fs::path shipped = temp.path / "shipped", own = temp.path / "own";
  fs::create_directories(shipped);
  fs::create_directories(own);
  for (const char* name : {"b.json", "a.json", "notes.txt"}) std::ofstream(shipped / name) << "{}";
  std::ofstream(own / "mine.json") << "{}";
  const PresetLibrary library(shipped, own);
  const std::vector<PresetEntry> entries = library.list();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "a");
  EXPECT_TRUE(entries[0].shipped);
  EXPECT_EQ(entries[1].name, "b");
  EXPECT_EQ(entries[2].name, "mine");
  EXPECT_FALSE(entries[2].shipped);
  EXPECT_TRUE(library.is_shipped(shipped / "a.json"));
  EXPECT_TRUE(library.is_shipped(own / ".." / "shipped" / "a.json")) << "'..' resolved";
  EXPECT_FALSE(library.is_shipped(own / "mine.json"));
  EXPECT_FALSE(library.is_shipped(temp.path / "shipped-copy" / "a.json")) << "a prefix is not the folder";
  EXPECT_EQ(library.save_target(shipped / "a.json"), own / "a.json");
  EXPECT_EQ(library.save_target(own / "mine.json"), own / "mine.json");
}
