// Shared by the terrain, water and sky passes: the height map, the world window it covers, the light.
layout(binding = 2) uniform sampler2D u_heightmap;  // R32F metres, texel i at origin + extent * i / (size - 1)

uniform vec2 u_origin;
uniform float u_extent;
uniform float u_height_scale;
uniform vec3 u_sun_direction;  // towards the sun, unit length
uniform vec3 u_eye;
uniform float u_fog_density;   // per window extent
uniform float u_sea_level;
uniform float u_ambient;

const vec3 sun_colour = vec3(1.0, 0.96, 0.88);
const vec3 sky_zenith = vec3(0.22, 0.42, 0.75);
const vec3 sky_horizon = vec3(0.70, 0.80, 0.92);

// Texture coordinate of the world point (x, z), such that texel centres sit on their sample points.
vec2 heightmap_uv(vec2 world_xz) {
  vec2 size = vec2(textureSize(u_heightmap, 0));
  vec2 t = (world_xz - u_origin) / u_extent;
  return (t * (size - 1.0) + 0.5) / size;
}

float terrain_height(vec2 uv) { return texture(u_heightmap, uv).r * u_height_scale; }

vec3 sky_colour(vec3 direction) {
  float up = clamp(direction.y, 0.0, 1.0);
  vec3 sky = mix(sky_horizon, sky_zenith, pow(up, 0.6));
  float sun = max(dot(direction, u_sun_direction), 0.0);
  return sky + sun_colour * (pow(sun, 800.0) * 4.0 + pow(sun, 12.0) * 0.15);
}

// Aerial perspective: the haze takes the horizon colour, warmer towards the sun. Cheaper than
// sky_colour (no pow), which matters on software renderers where this runs for every terrain pixel.
vec3 apply_fog(vec3 colour, vec3 world) {
  vec3 to_point = world - u_eye;
  float distance = length(to_point);
  float fog = 1.0 - exp2(-1.442695 * distance / u_extent * u_fog_density);
  float towards_sun = max(dot(to_point / max(distance, 1e-6), u_sun_direction), 0.0);
  towards_sun *= towards_sun;
  towards_sun *= towards_sun;
  vec3 haze = sky_horizon + sun_colour * (towards_sun * 0.25);
  return mix(colour, haze, fog);
}
