// The planet camera: where it stands, where it looks, how it moves (no GL).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "relief/noise/planet.hpp"
#include "relief/render/planet_camera.hpp"

namespace relief {
namespace {

constexpr double radius = 6371000.0;

// A bumpy surface so that "above the ground" differs from "above the sphere".
double bumps(const glm::dvec3& d) {
  return 800.0 * std::sin(40.0 * d.x) * std::cos(30.0 * d.z) + 300.0;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

TEST(PlanetCamera, StandsAtItsAltitudeAboveTheSurface) {
  render::PlanetCamera camera(radius, bumps);
  camera.place(glm::radians(35.0), glm::radians(-120.0), 2.0, glm::radians(80.0));
  const noise::Direction d = noise::direction_at(glm::radians(35.0), glm::radians(-120.0));
  const glm::dvec3 up(d.x, d.y, d.z);
  EXPECT_NEAR(glm::length(camera.eye()), radius + bumps(up) + 2.0, 1e-6);
  EXPECT_LT(angle_between(camera.eye(), up), 1e-12);
  EXPECT_NEAR(camera.latitude(), glm::radians(35.0), 1e-12);
  EXPECT_NEAR(camera.longitude(), glm::radians(-120.0), 1e-12);
  // Facing north: the heading is the tangent towards +y.
  EXPECT_GT(camera.heading().y, 0.0);
  EXPECT_NEAR(glm::dot(camera.heading(), up), 0.0, 1e-12);
}

TEST(PlanetCamera, FromOrbitLooksAtTheCentreAndNearTheGroundAtTheHorizon) {
  render::PlanetCamera camera(radius, bumps);
  camera.place(0.3, 1.1, 2.0 * radius, glm::radians(90.0));
  EXPECT_LT(angle_between(camera.forward(), -camera.eye()), 1e-9) << "an orbit camera looks at the centre";
  camera.set_altitude(10.0);
  EXPECT_NEAR(camera.effective_tilt(), glm::radians(90.0), 1e-12);
  EXPECT_NEAR(glm::dot(camera.forward(), camera.up()), 0.0, 1e-9) << "tilt 90 looks at the horizon";
  // The view's up is perpendicular to the view and leans towards the sky.
  EXPECT_NEAR(glm::dot(camera.view_up(), camera.forward()), 0.0, 1e-12);
  EXPECT_GT(glm::dot(camera.view_up(), camera.up()), 0.99);
}

TEST(PlanetCamera, TheTransitionFromOrbitToGroundIsSmooth) {
  render::PlanetCamera camera(radius, bumps);
  camera.place(0.3, 1.1, 20.0 * radius, glm::radians(90.0));
  glm::dvec3 previous = camera.forward();
  double largest_step = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 20 radii down to 1 m in steps of 1.2 %
    camera.set_altitude(camera.altitude() * 0.988);
    largest_step = std::max(largest_step, angle_between(previous, camera.forward()));
    previous = camera.forward();
    ASSERT_FALSE(std::isnan(camera.forward().x));
  }
  EXPECT_LT(largest_step, glm::radians(1.5));
  EXPECT_NEAR(camera.effective_tilt(), glm::radians(90.0), 1e-12);
}

TEST(PlanetCamera, MovesAlongTheGroundOverThePoleAndBack) {
  render::PlanetCamera camera(radius, bumps);
  camera.place(glm::radians(80.0), 0.0, 100.0, glm::radians(90.0));  // facing north
  const glm::dvec3 start = camera.eye();
  // 20 degrees of arc north crosses the pole; the heading then points south, away from it.
  const double arc = glm::radians(20.0) * (radius + 100.0);
  for (int k = 0; k < 100; ++k) camera.move(arc / 100.0, 0.0);
  EXPECT_NEAR(camera.latitude(), glm::radians(80.0), 1e-9);
  EXPECT_NEAR(std::abs(camera.longitude()), glm::radians(180.0), 1e-9);
  EXPECT_LT(camera.heading().y, 0.0);
  EXPECT_NEAR(glm::length(camera.up()), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(camera.heading(), camera.up()), 0.0, 1e-12);
  EXPECT_NEAR(camera.altitude(), 100.0, 0.0) << "moving keeps the height above the ground";
  // Back the way it came: where it started, to a micrometre.
  for (int k = 0; k < 100; ++k) camera.move(-arc / 100.0, 0.0);
  EXPECT_LT(glm::length(camera.eye() - start), 1e-6);
}

TEST(PlanetCamera, TurnsClockwiseFromNorthToEast) {
  render::PlanetCamera camera(radius, bumps);
  camera.place(0.0, 0.0, 10.0, glm::radians(90.0));  // over (0, 0, -1): north +y, east +x
  camera.turn(glm::radians(90.0), 0.0);
  EXPECT_NEAR(camera.heading().x, 1.0, 1e-12);
  camera.move(1000.0, 0.0);
  EXPECT_GT(camera.longitude(), 0.0) << "moving east increases the longitude";
  EXPECT_NEAR(camera.latitude(), 0.0, 1e-12);
  camera.turn(0.0, glm::radians(90.0));
  EXPECT_NEAR(camera.tilt(), glm::radians(110.0), 1e-12) << "tilt stops 20 degrees above the horizon";
  camera.set_altitude(-5.0);
  EXPECT_EQ(camera.altitude(), 0.5);
}

}  // namespace
}  // namespace relief
