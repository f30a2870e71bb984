#pragma once

#include <functional>
#include <glm/vec3.hpp>

#include "relief/render/planet_camera.hpp"
#include "viewer/camera_controller.hpp"

struct GLFWwindow;

namespace relief::app {

// Mouse and keyboard over a render::PlanetCamera. Left drag grabs the ground and moves over it (from
// orbit: turns the planet); right drag turns the heading and tilts; the wheel changes the altitude by
// a factor, so orbit and ground are a few turns apart; WASD flies along the ground, Q/E down and up,
// at a speed that follows the altitude (Shift faster).
class PlanetController {
 public:
  PlanetController(double radius, std::function<double(const glm::dvec3&)> surface);
  // 1.4 radii out over the sunlit side: west of the point under the sun (towards `sun`), so the day and
  // the evening both show.
  void home(const glm::vec3& sun);
  void update(GLFWwindow* window, float seconds, bool ui_wants_mouse, bool ui_wants_keyboard);
  void scroll(double amount);
  const render::PlanetCamera& camera() const { return camera_; }

 private:
  double radius_;
  render::PlanetCamera camera_;
  DragTracker drag_;
};

}  // namespace relief::app
