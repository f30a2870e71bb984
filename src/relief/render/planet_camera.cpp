#include "relief/render/planet_camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

#include "relief/noise/planet.hpp"

namespace relief::render {

namespace {
constexpr double max_tilt = 110.0 * 3.14159265358979323846 / 180.0;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The tangent towards +y (north), or towards -z at the poles.
glm::dvec3 north_at(const glm::dvec3& up) {
  glm::dvec3 north = glm::dvec3(0.0, 1.0, 0.0) - up * up.y;
  if (glm::length(north) < 1e-9) north = glm::dvec3(0.0, 0.0, -1.0) - up * up.z;
  return glm::normalize(north);
}
}  // namespace

PlanetCamera::PlanetCamera(double radius, std::function<double(const glm::dvec3&)> surface)
    : radius_(radius), surface_(std::move(surface)) {
  place(0.0, 0.0, 1.4 * radius, tilt_);
}

void PlanetCamera::place(double latitude, double longitude, double altitude, double tilt) {
  const noise::Direction d = noise::direction_at(latitude, longitude);
  up_ = glm::normalize(glm::dvec3(d.x, d.y, d.z));
  heading_ = north_at(up_);
  tilt_ = std::clamp(tilt, 0.0, max_tilt);
  set_altitude(altitude);
}

void PlanetCamera::move(double forward, double right) {
  const glm::dvec3 east = glm::cross(up_, heading_);
  const glm::dvec3 along = forward * heading_ + right * east;
  const double distance = glm::length(along);
  if (distance <= 0.0) return;
  // Along the great circle through up_ in direction `along`, by the angle the distance subtends at the
  // height of the eye; the heading turns with it so that it stays tangent.
  const double angle = distance / (radius_ + altitude_);
  const glm::dvec3 direction = along / distance;
  const glm::dvec3 moved_up = up_ * std::cos(angle) + direction * std::sin(angle);
  const glm::dvec3 moved_direction = direction * std::cos(angle) - up_ * std::sin(angle);
  // The heading's part along `direction` turns with the circle; the part across it stays.
  const double along_part = glm::dot(heading_, direction);
  const glm::dvec3 across = heading_ - along_part * direction;
  up_ = glm::normalize(moved_up);
  heading_ = along_part * moved_direction + across;
  heading_ = glm::normalize(heading_ - up_ * glm::dot(heading_, up_));
}

void PlanetCamera::turn(double heading_radians, double tilt_radians) {
  // Clockwise seen from above: from north towards east.
  const glm::dvec3 east = glm::cross(up_, heading_);
  heading_ = glm::normalize(heading_ * std::cos(heading_radians) + east * std::sin(heading_radians));
  tilt_ = std::clamp(tilt_ + tilt_radians, 0.0, max_tilt);
}

void PlanetCamera::set_altitude(double altitude) {
  altitude_ = std::clamp(altitude, 0.5, 40.0 * radius_);
}

double PlanetCamera::effective_tilt() const {
  const double open = 1.0 - smoothstep(std::log(2.0e3), std::log(0.5 * radius_), std::log(altitude_));
  return std::min(tilt_, max_tilt * open);
}

glm::dvec3 PlanetCamera::eye() const {
  return up_ * (radius_ + std::max(surface_(up_), -radius_ * 0.5) + altitude_);
}

glm::dvec3 PlanetCamera::forward() const {
  const double t = effective_tilt();
  return glm::normalize(-std::cos(t) * up_ + std::sin(t) * heading_);
}

glm::dvec3 PlanetCamera::view_up() const {
  const double t = effective_tilt();
  return glm::normalize(std::sin(t) * up_ + std::cos(t) * heading_);
}

double PlanetCamera::latitude() const {
  return std::asin(std::clamp(up_.y, -1.0, 1.0));
}

double PlanetCamera::longitude() const {
  return std::atan2(up_.x, -up_.z);  // 0 towards -z, 90 degrees east towards +x
}

}  // namespace relief::render
