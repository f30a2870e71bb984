#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <optional>

#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"
#include "viewer/input.hpp"

namespace relief::app {

// The height of what is drawn at world (x, z) in metres (the terrain times its height scale, or the
// water where it is higher); nullopt where nothing is drawn (outside the window).
using GroundQuery = std::function<std::optional<float>(float x, float z)>;

// The fly keys of a frame: W/S forward and back, D/A right and left, E/Q up and down (each -1, 0 or 1).
struct FlyKeys {
  double forward = 0.0, right = 0.0, up = 0.0;
  bool fast = false;  // Shift
  bool any() const { return forward != 0.0 || right != 0.0 || up != 0.0; }
};
FlyKeys fly_keys(const InputFrame& input);

// Frame times above this are taken as this: a slow frame (a regeneration, a shader compile) must not
// throw the camera kilometres away.
inline constexpr float max_step_seconds = 0.1f;

// The window's and the endless terrain's camera, with the habits of Unity's and Unreal's editors:
// - left drag orbits around the target; middle drag pans; the wheel zooms towards the target;
// - the right button held is fly mode: the mouse looks around, WASD/QE fly, Shift is faster, and the
//   wheel changes the fly speed instead of zooming;
// - F frames the terrain; a double click orbits around the clicked ground (orbit_around).
// Motion is in metres per second of capped frame time, and the eye stays `clearance` above the ground.
class CameraController {
 public:
  void frame(const CameraSettings& settings, const noise::WorldWindow& window);
  void update(const InputFrame& input, const GroundQuery& ground);
  // Keeps the eye where it is and turns to look at `point`, which becomes the orbit target.
  void orbit_around(const glm::vec3& point);

  render::Camera camera() const;
  // Moves the whole view by -offset: the endless mode keeps the controller's floats near the origin
  // and carries the rest in a double offset of its own.
  void shift(const glm::vec3& offset) { target_ -= offset; }
  bool flying() const { return flying_; }
  float fly_speed() const { return fly_speed_; }  // metres per second, before Shift
  // The eye's height above the ground under it, after the last update (nullopt off the terrain).
  std::optional<float> height_above_ground() const { return above_ground_; }
  float fov_deg = 50.0f;

  static constexpr float clearance = 2.0f;  // metres the eye keeps above the ground
  static constexpr float min_fly_speed = 0.5f, max_fly_speed = 20000.0f;

 private:
  void keep_above(const GroundQuery& ground);

  glm::vec3 target_{0.0f};
  float distance_ = 1000.0f;
  float yaw_deg_ = 0.0f;
  float pitch_deg_ = 30.0f;
  float world_size_ = 4096.0f;
  float fly_speed_ = 100.0f;
  bool flying_ = false;
  std::optional<float> above_ground_;
};

// Where the ray from `eye` along `direction` (unit) first meets the ground, marching up to `max_distance`
// metres and refining the crossing by bisection; nullopt if it does not within that.
std::optional<glm::vec3> ray_ground_hit(const glm::vec3& eye, const glm::vec3& direction, float max_distance,
                                        const GroundQuery& ground);
// The unit direction through window pixel `cursor` (y down) of a view `view_size` pixels wide and high.
glm::vec3 ray_through_pixel(const render::Camera& camera, glm::dvec2 cursor, glm::ivec2 view_size);

}  // namespace relief::app
