#include "viewer/camera_controller.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

namespace relief::app {

void CameraController::frame(const CameraSettings& settings, const noise::WorldWindow& window) {
  target_ = {window.origin_x + window.extent * 0.5f, settings.target_height,
             window.origin_z + window.extent * 0.5f};
  distance_ = settings.distance * window.extent;
  yaw_deg_ = settings.yaw_deg;
  pitch_deg_ = settings.pitch_deg;
  fov_deg = settings.fov_deg;
  world_size_ = window.extent;
}

render::Camera CameraController::camera() const {
  return render::camera_looking_at(target_, distance_, yaw_deg_, pitch_deg_, fov_deg, world_size_);
}

void CameraController::scroll(double amount) {
  distance_ = std::clamp(distance_ * std::pow(0.88f, static_cast<float>(amount)), 1.0f, world_size_ * 20.0f);
}

void CameraController::update(GLFWwindow* window, float seconds, bool ui_wants_mouse,
                              bool ui_wants_keyboard) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  if ((left || right) && !ui_wants_mouse) {
    if (dragging_) {
      const auto dx = static_cast<float>(x - last_x_), dy = static_cast<float>(y - last_y_);
      if (left) {
        yaw_deg_ += dx * 0.3f;
        pitch_deg_ = std::clamp(pitch_deg_ + dy * 0.3f, -89.0f, 89.0f);
      } else {
        // Mouse look: turn around the eye, so the target moves instead of the camera.
        const glm::vec3 eye = camera().position;
        yaw_deg_ += dx * 0.15f;
        pitch_deg_ = std::clamp(pitch_deg_ + dy * 0.15f, -89.0f, 89.0f);
        render::Camera turned = camera();
        target_ = eye + turned.forward() * distance_;
      }
    }
    dragging_ = true;
  } else {
    dragging_ = false;
  }
  last_x_ = x;
  last_y_ = y;

  if (ui_wants_keyboard) return;
  const render::Camera current = camera();
  glm::vec3 move(0.0f);
  if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) move += current.forward();
  if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) move -= current.forward();
  if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) move += current.right();
  if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) move -= current.right();
  if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
  if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
  const bool fast = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
  // Speed follows the view distance so that flying feels the same close up and from far away.
  const float speed = std::max(distance_, 50.0f) * 0.6f * (fast ? 4.0f : 1.0f);
  target_ += move * speed * seconds;
}

}  // namespace relief::app
