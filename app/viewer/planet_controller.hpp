#pragma once

#include <functional>
#include <glm/vec3.hpp>

#include "relief/render/planet_camera.hpp"
#include "viewer/camera_controller.hpp"

namespace relief::app {

// Mouse and keyboard over a render::PlanetCamera, with the habits of CameraController:
// - left drag grabs the ground and moves over it (from orbit: turns the planet), the ground following
//   the cursor;
// - the wheel changes the altitude by a factor, so orbit and ground are a few turns apart;
// - the right button held is fly mode: the mouse turns the heading and tilts, WASD fly along the
//   ground and Q/E down and up at a speed that follows the altitude (Shift faster), and the wheel
//   changes that speed instead.
// The camera keeps its altitude above the surface (PlanetCamera), so it never goes under the ground.
class PlanetController {
 public:
  PlanetController(double radius, std::function<double(const glm::dvec3&)> surface);
  // 1.4 radii out over the sunlit side: west of the point under the sun (towards `sun`), so the day and
  // the evening both show.
  void home(const glm::vec3& sun);
  void update(const InputFrame& input);
  const render::PlanetCamera& camera() const { return camera_; }
  render::PlanetCamera& camera() { return camera_; }
  bool flying() const { return flying_; }
  // Metres per second along the ground at the current altitude, before Shift.
  double fly_speed() const;

  static constexpr double view_fov_deg = 50.0;  // the lens the viewer draws the planet with

 private:
  double radius_;
  render::PlanetCamera camera_;
  double speed_factor_ = 0.8;  // fly speed in altitudes per second
  bool flying_ = false;
};

}  // namespace relief::app
