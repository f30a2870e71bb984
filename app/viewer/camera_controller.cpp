#include "viewer/camera_controller.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace relief::app {

FlyKeys fly_keys(const InputFrame& input) {
  auto axis = [&](int plus, int minus) {
    return (input.key(plus) ? 1.0 : 0.0) - (input.key(minus) ? 1.0 : 0.0);
  };
  return {axis(GLFW_KEY_W, GLFW_KEY_S), axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q),
          input.key(GLFW_KEY_LEFT_SHIFT) || input.key(GLFW_KEY_RIGHT_SHIFT)};
}

void CameraController::frame(const CameraSettings& settings, const noise::WorldWindow& window) {
  target_ = {static_cast<float>(window.origin_x) + window.extent * 0.5f, settings.target_height,
             static_cast<float>(window.origin_z) + window.extent * 0.5f};
  distance_ = settings.distance * window.extent;
  yaw_deg_ = settings.yaw_deg;
  pitch_deg_ = settings.pitch_deg;
  fov_deg = settings.fov_deg;
  world_size_ = window.extent;
  // Across the window in about 40 s: quick enough to get anywhere, slow enough to aim.
  fly_speed_ = std::clamp(window.extent / 40.0f, min_fly_speed, max_fly_speed);
}

render::Camera CameraController::camera() const {
  render::Camera camera =
      render::camera_looking_at(target_, distance_, yaw_deg_, pitch_deg_, fov_deg, world_size_);
  // The near plane follows the view distance for depth precision, but never reaches the ground under
  // the eye: flying low with a far target would clip the slope ahead.
  if (above_ground_ && *above_ground_ > 0.0f)
    camera.near_plane = std::clamp(*above_ground_ * 0.5f, 0.1f, camera.near_plane);
  return camera;
}

void CameraController::orbit_around(const glm::vec3& point) {
  const glm::vec3 eye = camera().position;
  const glm::vec3 to_point = point - eye;
  const float length = glm::length(to_point);
  if (!(length > 0.5f)) return;
  const glm::vec3 direction = to_point / length;
  yaw_deg_ = glm::degrees(std::atan2(direction.x, -direction.z));
  pitch_deg_ = std::clamp(glm::degrees(-std::asin(std::clamp(direction.y, -1.0f, 1.0f))), -89.0f, 89.0f);
  target_ = point;
  distance_ = length;
}

void CameraController::update(const InputFrame& input, const GroundQuery& ground) {
  const float seconds = std::clamp(input.seconds, 0.0f, max_step_seconds);
  const auto dx = static_cast<float>(input.cursor_delta.x), dy = static_cast<float>(input.cursor_delta.y);
  flying_ = input.held[InputFrame::right];
  if (flying_) {
    // Mouse look: turn around the eye, so the target moves instead of the camera.
    const glm::vec3 eye = camera().position;
    yaw_deg_ += dx * 0.15f;
    pitch_deg_ = std::clamp(pitch_deg_ + dy * 0.15f, -89.0f, 89.0f);
    target_ = eye + camera().forward() * distance_;
    if (input.scroll != 0.0)
      fly_speed_ = std::clamp(fly_speed_ * std::pow(1.25f, static_cast<float>(input.scroll)), min_fly_speed,
                              max_fly_speed);
    const render::Camera current = camera();
    const FlyKeys keys = fly_keys(input);
    const glm::vec3 move = current.forward() * static_cast<float>(keys.forward) +
                           current.right() * static_cast<float>(keys.right) +
                           glm::vec3(0.0f, static_cast<float>(keys.up), 0.0f);
    const float length = glm::length(move);
    if (length > 0.0f) target_ += move / length * fly_speed_ * (keys.fast ? 4.0f : 1.0f) * seconds;
  } else {
    if (input.held[InputFrame::left]) {
      yaw_deg_ += dx * 0.3f;
      pitch_deg_ = std::clamp(pitch_deg_ + dy * 0.3f, -89.0f, 89.0f);
    } else if (input.held[InputFrame::middle]) {
      // Pan: the ground under the cursor follows it at the target's distance.
      const render::Camera current = camera();
      const float metres_per_pixel = 2.0f * distance_ * std::tan(glm::radians(fov_deg) * 0.5f) /
                                     static_cast<float>(std::max(input.window_size.y, 1));
      const glm::vec3 up = glm::cross(current.right(), current.forward());
      target_ += (-current.right() * dx + up * dy) * metres_per_pixel;
    }
    if (input.scroll != 0.0)
      distance_ = std::clamp(distance_ * std::pow(0.88f, static_cast<float>(input.scroll)), 1.0f,
                             world_size_ * 20.0f);
  }
  keep_above(ground);
}

void CameraController::keep_above(const GroundQuery& ground) {
  above_ground_.reset();
  if (!ground) return;
  const glm::vec3 eye =
      render::camera_looking_at(target_, distance_, yaw_deg_, pitch_deg_, fov_deg, world_size_).position;
  const std::optional<float> under = ground(eye.x, eye.z);
  if (!under) return;
  // Lifting the target lifts the eye by as much and keeps the view's direction.
  if (eye.y < *under + clearance) target_.y += *under + clearance - eye.y;
  above_ground_ = std::max(eye.y, *under + clearance) - *under;
}

std::optional<glm::vec3> ray_ground_hit(const glm::vec3& eye, const glm::vec3& direction, float max_distance,
                                        const GroundQuery& ground) {
  if (!ground) return std::nullopt;
  // March in steps that follow the height above the ground (short near it, long above it), then bisect
  // the last step that crossed.
  float travelled = 0.0f, last_above = 0.0f;
  const float longest_step = std::max(max_distance / 256.0f, 1.0f);
  for (int step = 0; step < 4096 && travelled <= max_distance; ++step) {
    const glm::vec3 point = eye + direction * travelled;
    const std::optional<float> under = ground(point.x, point.z);
    const float height = under ? point.y - *under : longest_step;
    if (under && height <= 0.0f) {
      float low = last_above, high = travelled;
      for (int i = 0; i < 24; ++i) {
        const float middle = 0.5f * (low + high);
        const glm::vec3 p = eye + direction * middle;
        const std::optional<float> h = ground(p.x, p.z);
        (h && p.y <= *h ? high : low) = middle;
      }
      return eye + direction * high;
    }
    last_above = travelled;
    travelled += std::clamp(height * 0.5f, 0.25f, longest_step);
  }
  return std::nullopt;
}

glm::vec3 ray_through_pixel(const render::Camera& camera, glm::dvec2 cursor, glm::ivec2 view_size) {
  const float width = static_cast<float>(std::max(view_size.x, 1)),
              height = static_cast<float>(std::max(view_size.y, 1));
  const float x = 2.0f * static_cast<float>(cursor.x) / width - 1.0f;
  const float y = 1.0f - 2.0f * static_cast<float>(cursor.y) / height;
  const float half = std::tan(glm::radians(camera.fov_deg) * 0.5f);
  const glm::vec3 forward = camera.forward(), right = camera.right();
  const glm::vec3 up = glm::cross(right, forward);
  return glm::normalize(forward + right * (x * half * width / height) + up * (y * half));
}

}  // namespace relief::app
