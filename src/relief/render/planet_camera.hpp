#pragma once

#include <functional>
#include <glm/vec3.hpp>

namespace relief::render {

// A camera for a planet, from orbit down to the ground, in double precision. It stands above a point of
// the sphere (`up`, a unit vector from the centre) at `altitude` metres above the surface there, faces
// `heading` (a unit vector in the tangent plane) and tilts from looking straight down (0) through the
// horizon (pi/2) up to 20 degrees above it. The tilt it uses is capped by the altitude: far out (above
// half a radius) the camera looks at the centre like an orbit camera; below, the cap opens smoothly
// until 2 km above the ground, where the camera is a fly camera. Position and heading are vectors, not
// latitude and longitude: flying over a pole is no special case.
class PlanetCamera {
 public:
  // `surface` gives the height of the drawn surface (metres above the radius: terrain times the height
  // scale, or the sea where it is higher) under a unit direction.
  PlanetCamera(double radius, std::function<double(const glm::dvec3&)> surface);

  // Places the camera over latitude/longitude (radians, noise::direction_at's convention) facing north.
  void place(double latitude, double longitude, double altitude, double tilt);

  // Moves `forward` and `right` metres along the ground (great circles; the heading is carried along).
  void move(double forward, double right);
  void turn(double heading_radians, double tilt_radians);  // heading clockwise seen from above
  void set_altitude(double altitude);                      // clamped to [0.5 m, 40 radii]

  glm::dvec3 eye() const;  // metres from the centre
  glm::dvec3 forward() const;
  glm::dvec3 view_up() const;  // the view's up vector, perpendicular to forward
  double altitude() const { return altitude_; }
  double tilt() const { return tilt_; }
  double effective_tilt() const;  // the tilt capped by the altitude
  double latitude() const;
  double longitude() const;
  const glm::dvec3& up() const { return up_; }
  const glm::dvec3& heading() const { return heading_; }

 private:
  double radius_;
  std::function<double(const glm::dvec3&)> surface_;
  glm::dvec3 up_{0.0, 0.0, -1.0};
  glm::dvec3 heading_{0.0, 1.0, 0.0};
  double altitude_ = 1.0e7;
  double tilt_ = 1.3;
};

}  // namespace relief::render
