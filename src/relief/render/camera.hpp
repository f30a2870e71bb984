#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "relief/io/preset.hpp"

namespace relief::render {

// A perspective camera given by its position and heading. Yaw 0 looks north (-z), positive yaw turns
// east (+x); positive pitch looks down. Orbit and fly controls both drive these same numbers.
struct Camera {
  glm::vec3 position{0.0f, 100.0f, 0.0f};
  float yaw_deg = 0.0f;
  float pitch_deg = 30.0f;
  float fov_deg = 50.0f;
  float near_plane = 1.0f;
  float far_plane = 20000.0f;

  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

// The camera a preset describes: orbiting the window centre at distance * extent.
Camera orbit_camera(const CameraSettings& settings, const noise::WorldWindow& window);
// The camera at `distance` from `target`, looking at it with the given heading.
Camera camera_looking_at(const glm::vec3& target, float distance, float yaw_deg, float pitch_deg,
                         float fov_deg, float world_size);

// The heading and pitch that look from `eye` towards `target` (doubles, for places far from the origin);
// the position is set to the float nearest the eye. Throws relief::Error when they coincide.
Camera camera_looking_from(const glm::dvec3& eye, const glm::dvec3& target, float fov_deg);

glm::vec3 sun_direction(const ShadingSettings& shading);

}  // namespace relief::render
