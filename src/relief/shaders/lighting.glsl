// The light of a frame, shared by every surface pass (terrain, tiles, water, sky, meshes): the sun, the
// sky's gradient and the haze, read from the frame block.
#include "frame_block.glsl"

const vec3 sun_colour = vec3(1.0, 0.96, 0.88);
const vec3 sky_zenith = vec3(0.22, 0.42, 0.75);
const vec3 sky_horizon = vec3(0.70, 0.80, 0.92);

vec3 sky_colour(vec3 direction) {
  float up = clamp(direction.y, 0.0, 1.0);
  vec3 sky = mix(sky_horizon, sky_zenith, pow(up, 0.6));
  float sun = max(dot(direction, frame.sun_direction), 0.0);
  return sky + sun_colour * (pow(sun, 800.0) * 4.0 + pow(sun, 12.0) * 0.15);
}

// Aerial perspective at `to_point` (the point minus the eye): the haze takes the horizon colour, warmer
// towards the sun. Cheaper than sky_colour (no pow), which matters on software renderers where this
// runs for every terrain pixel.
vec3 apply_fog(vec3 colour, vec3 to_point) {
  float distance = length(to_point);
  float fog = 1.0 - exp2(-1.442695 * distance / frame.fog_distance * frame.fog_density);
  float towards_sun = max(dot(to_point / max(distance, 1e-6), frame.sun_direction), 0.0);
  towards_sun *= towards_sun;
  towards_sun *= towards_sun;
  vec3 haze = sky_horizon + sun_colour * (towards_sun * 0.25);
  return mix(colour, haze, fog);
}
