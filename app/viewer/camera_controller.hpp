#pragma once

#include <glm/vec3.hpp>

#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"

struct GLFWwindow;

namespace relief::app {

// Orbit and fly controls over one state: a target point, a distance from it and a heading.
// Left drag orbits around the target; right drag looks around from where the camera stands; WASD (Q/E
// down/up, Shift faster) flies camera and target together; the wheel zooms; F frames the terrain.
class CameraController {
 public:
  void frame(const CameraSettings& settings, const noise::WorldWindow& window);
  // Reads mouse and keyboard; `ui_wants_mouse/keyboard` are true while Dear ImGui uses them.
  void update(GLFWwindow* window, float seconds, bool ui_wants_mouse, bool ui_wants_keyboard);
  void scroll(double amount);

  render::Camera camera() const;
  // Moves the whole view by -offset: the endless mode keeps the controller's floats near the origin
  // and carries the rest in a double offset of its own.
  void shift(const glm::vec3& offset) { target_ -= offset; }
  float fov_deg = 50.0f;

 private:
  glm::vec3 target_{0.0f};
  float distance_ = 1000.0f;
  float yaw_deg_ = 0.0f;
  float pitch_deg_ = 30.0f;
  float world_size_ = 4096.0f;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool dragging_ = false;
};

}  // namespace relief::app
