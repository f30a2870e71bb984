#pragma once

#include <glm/vec3.hpp>

#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"

struct GLFWwindow;

namespace relief::app {

// The mouse since the last call: which button drags (outside the UI) and how far the cursor moved.
struct MouseDrag {
  bool left = false, right = false;
  double dx = 0.0, dy = 0.0;  // pixels; 0 on the first frame of a drag
};
class DragTracker {
 public:
  MouseDrag update(GLFWwindow* window, bool ui_wants_mouse);

 private:
  double last_x_ = 0.0, last_y_ = 0.0;
  bool dragging_ = false;
};

// The fly keys held: W/S forward and back, D/A right and left, E/Q up and down (each -1, 0 or 1), Shift.
struct FlyKeys {
  double forward = 0.0, right = 0.0, up = 0.0;
  bool fast = false;
};
FlyKeys read_fly_keys(GLFWwindow* window);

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
  DragTracker drag_;
};

}  // namespace relief::app
