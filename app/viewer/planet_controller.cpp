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
  int width = 1, height = 1;
  glfwGetWindowSize(window, &width, &height);
  const MouseDrag drag = drag_.update(window, ui_wants_mouse);
  if (drag.left) {
    // The ground under the cursor follows it: a pixel is about altitude / pixels-per-radian metres.
    const double metres_per_pixel = camera_.altitude() / (0.5 * height / std::tan(25.0 * degree));
    camera_.move(drag.dy * metres_per_pixel, -drag.dx * metres_per_pixel);
  } else if (drag.right) {
    camera_.turn(drag.dx * 0.2 * degree, -drag.dy * 0.2 * degree);
  }
  if (ui_wants_keyboard) return;
  const FlyKeys keys = read_fly_keys(window);
  const double fast = keys.fast ? 4.0 : 1.0;
  const double speed = std::max(camera_.altitude(), 5.0) * 0.8 * fast * static_cast<double>(seconds);
  camera_.move(keys.forward * speed, keys.right * speed);
  if (keys.up != 0.0)
    camera_.set_altitude(camera_.altitude() * std::exp(keys.up * 0.8 * fast * static_cast<double>(seconds)));
}

}  // namespace relief::app
