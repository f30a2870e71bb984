#include "viewer/planet_controller.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace relief::app {

namespace {
constexpr double degree = 3.14159265358979323846 / 180.0;
}

PlanetController::PlanetController(double radius, std::function<double(const glm::dvec3&)> surface)
    : radius_(radius), camera_(radius, std::move(surface)) {}

void PlanetController::home(const glm::vec3& sun) {
  const double latitude = std::asin(std::clamp(static_cast<double>(sun.y), -1.0, 1.0));
  const double longitude =
      std::atan2(static_cast<double>(sun.x), -static_cast<double>(sun.z)) - 25.0 * degree;
  camera_.place(latitude, longitude, 1.4 * radius_, 75.0 * degree);
}

void PlanetController::scroll(double amount) {
  camera_.set_altitude(camera_.altitude() * std::pow(0.8, amount));
}

void PlanetController::update(GLFWwindow* window, float seconds, bool ui_wants_mouse,
                              bool ui_wants_keyboard) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  int width = 1, height = 1;
  glfwGetWindowSize(window, &width, &height);
  const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  if ((left || right) && !ui_wants_mouse) {
    if (dragging_) {
      const double dx = x - last_x_, dy = y - last_y_;
      if (left) {
        // The ground under the cursor follows it: a pixel is about altitude / pixels-per-radian metres.
        const double metres_per_pixel = camera_.altitude() / (0.5 * height / std::tan(25.0 * degree));
        camera_.move(dy * metres_per_pixel, -dx * metres_per_pixel);
      } else {
        camera_.turn(dx * 0.2 * degree, -dy * 0.2 * degree);
      }
    }
    dragging_ = true;
  } else {
    dragging_ = false;
  }
  last_x_ = x;
  last_y_ = y;
  if (ui_wants_keyboard) return;
  double forward = 0.0, right_move = 0.0, climb = 0.0;
  if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) forward += 1.0;
  if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) forward -= 1.0;
  if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) right_move += 1.0;
  if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) right_move -= 1.0;
  if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) climb += 1.0;
  if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) climb -= 1.0;
  const double fast = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0 : 1.0;
  const double speed = std::max(camera_.altitude(), 5.0) * 0.8 * fast * static_cast<double>(seconds);
  camera_.move(forward * speed, right_move * speed);
  if (climb != 0.0)
    camera_.set_altitude(camera_.altitude() * std::exp(climb * 0.8 * fast * static_cast<double>(seconds)));
}

}  // namespace relief::app
