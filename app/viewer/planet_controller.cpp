#include "viewer/planet_controller.hpp"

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

double PlanetController::fly_speed() const {
  return std::max(camera_.altitude(), 5.0) * speed_factor_;
}

void PlanetController::update(const InputFrame& input) {
  const double seconds = std::clamp(static_cast<double>(input.seconds), 0.0, double{max_step_seconds});
  const double dx = input.cursor_delta.x, dy = input.cursor_delta.y;
  flying_ = input.held[InputFrame::right];
  if (flying_) {
    camera_.turn(dx * 0.2 * degree, -dy * 0.2 * degree);
    if (input.scroll != 0.0)
      speed_factor_ = std::clamp(speed_factor_ * std::pow(1.25, input.scroll), 0.01, 20.0);
    const FlyKeys keys = fly_keys(input);
    const double speed = fly_speed() * (keys.fast ? 4.0 : 1.0) * seconds;
    camera_.move(keys.forward * speed, keys.right * speed);
    if (keys.up != 0.0)
      camera_.set_altitude(camera_.altitude() *
                           std::exp(keys.up * speed_factor_ * (keys.fast ? 4.0 : 1.0) * seconds));
    return;
  }
  if (input.held[InputFrame::left]) {
    // The ground under the cursor follows it. A pixel at the ground below, `altitude` away, is
    // altitude / pixels-per-radian metres there; the camera moves along its own sphere, radius + altitude
    // from the centre, so its step is larger by that ratio.
    const double altitude = camera_.altitude();
    const double metres_per_pixel =
        altitude / (0.5 * std::max(input.window_size.y, 1) / std::tan(0.5 * view_fov_deg * degree)) *
        (radius_ + altitude) / radius_;
    // Dragging right moves the camera west (left), so the ground under the cursor goes right with it.
    camera_.move(dy * metres_per_pixel, dx * metres_per_pixel);
  }
  if (input.scroll != 0.0) camera_.set_altitude(camera_.altitude() * std::pow(0.8, input.scroll));
}

}  // namespace relief::app
