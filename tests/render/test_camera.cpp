#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "relief/render/camera.hpp"

using namespace relief;

namespace {
void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}
}  // namespace

// The conventions docs/manual.md promises: yaw 0 looks north (-z), 90 east (+x); pitch looks down.
TEST(Camera, YawAndPitchFollowTheCompass) {
  render::Camera camera;
  camera.pitch_deg = 0.0f;
  camera.yaw_deg = 0.0f;
  expect_near(camera.forward(), {0.0f, 0.0f, -1.0f});
  camera.yaw_deg = 90.0f;
  expect_near(camera.forward(), {1.0f, 0.0f, 0.0f});
  camera.yaw_deg = 0.0f;
  camera.pitch_deg = 90.0f;
  expect_near(camera.forward(), {0.0f, -1.0f, 0.0f});
  camera.pitch_deg = 0.0f;
  expect_near(camera.right(), {1.0f, 0.0f, 0.0f});  // facing north, east is to the right
}

TEST(Camera, OrbitLooksAtTheWindowCentreFromItsDistance) {
  CameraSettings settings;
  settings.distance = 0.5f;
  settings.target_height = 30.0f;
  const noise::WorldWindow window{100.0f, -400.0f, 2000.0f};
  const render::Camera camera = render::orbit_camera(settings, window);
  const glm::vec3 target(1100.0f, 30.0f, 600.0f);
  EXPECT_NEAR(glm::length(target - camera.position), 1000.0f, 1e-2f);
  expect_near(glm::normalize(target - camera.position), camera.forward(), 1e-4f);
  EXPECT_GT(camera.position.y, target.y);  // positive pitch: above the target, looking down
}

TEST(Camera, TargetProjectsToTheScreenCentre) {
  const render::Camera camera =
      render::camera_looking_at({10.0f, 5.0f, -20.0f}, 300.0f, 40.0f, 25.0f, 60.0f, 4096.0f);
  const glm::vec4 clip =
      camera.projection(16.0f / 9.0f) * camera.view() * glm::vec4(10.0f, 5.0f, -20.0f, 1.0f);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-4f);
  EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-4f);
  EXPECT_GT(clip.z / clip.w, -1.0f);
  EXPECT_LT(clip.z / clip.w, 1.0f);
}

TEST(Camera, SunDirectionPointsTowardsTheSun) {
  ShadingSettings shading;
  shading.sun_azimuth_deg = 90.0f;  // from the east
  shading.sun_elevation_deg = 0.0f;
  expect_near(render::sun_direction(shading), {1.0f, 0.0f, 0.0f});
  shading.sun_azimuth_deg = 0.0f;  // from the north
  expect_near(render::sun_direction(shading), {0.0f, 0.0f, -1.0f});
  shading.sun_elevation_deg = 90.0f;
  expect_near(render::sun_direction(shading), {0.0f, 1.0f, 0.0f});
}
