// Ground colours by height and slope, shared by the window terrain and the tiled surfaces.
#include "horizon.glsl"
// Programs including it define RELIEF_WIREFRAME (1: the lines of the mesh in one dark colour, no shading):
// a compile-time switch, not a uniform, because llvmpipe pays for both sides of a branch on a uniform.


// Display colours; with the atmosphere the bands blend their linear values (folded at compile time).
#if RELIEF_ATMOSPHERE
#define RELIEF_GROUND_COLOUR(r, g, b) pow(vec3(r, g, b), vec3(2.2))
#else
#define RELIEF_GROUND_COLOUR(r, g, b) vec3(r, g, b)
#endif
const vec3 sand = RELIEF_GROUND_COLOUR(0.76, 0.70, 0.50);
const vec3 grass = RELIEF_GROUND_COLOUR(0.24, 0.42, 0.15);
const vec3 forest = RELIEF_GROUND_COLOUR(0.13, 0.28, 0.10);
const vec3 rock = RELIEF_GROUND_COLOUR(0.42, 0.38, 0.34);
const vec3 snow = RELIEF_GROUND_COLOUR(0.94, 0.95, 0.98);
const vec3 seabed = RELIEF_GROUND_COLOUR(0.50, 0.46, 0.34);

// smoothstep that stays defined when a preset makes the band empty or reversed (GLSL leaves
// smoothstep(a, b, x) undefined for a >= b).
float band(float low, float high, float x) {
  float width = max(high - low, 1e-3);
  float t = clamp((x - low) / width, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

vec3 ground_colour(float height, float slope_cos) {
  float h = height - frame.sea_level;
  vec3 colour = mix(seabed, sand, band(-20.0, 0.0, h));
  colour = mix(colour, grass, band(frame.beach_height * 0.6, frame.beach_height * 1.4, h));
  colour = mix(colour, forest, band(frame.beach_height * 3.0, frame.rock_height * 0.6, h) * 0.6);
  colour = mix(colour, rock, band(frame.rock_height * 0.85, frame.rock_height * 1.15, h));
  float steep = 1.0 - band(frame.rock_slope_cos - 0.06, frame.rock_slope_cos + 0.06, slope_cos);
  colour = mix(colour, rock, steep * band(0.0, frame.beach_height, h));
  float snow_cover = band(frame.snow_height * 0.92, frame.snow_height * 1.08, h) *
                     band(frame.rock_slope_cos - 0.15, frame.rock_slope_cos + 0.05, slope_cos);
  return mix(colour, snow, snow_cover);
}


// Lambert diffuse from the sun plus the sky's light, each scaled by how much of it reaches the point
// (horizon.glsl: shadows and ambient occlusion); `albedo` of ground_colour (linear with the
// atmosphere), `sun` the sun's light at the point (Air.sun). With the atmosphere `ambient` scales the
// sky's light (0.22, the default, as it is); without, it is the sky's share of the light.
vec3 lit_ground(vec3 albedo, vec3 normal, vec3 sun, SurfaceLight light, out float diffuse) {
  diffuse = max(dot(normal, frame.sun_direction), 0.0) * light.sun;
#if RELIEF_ATMOSPHERE
  return albedo / 3.14159265 * (sun * diffuse + sky_light() * light.sky * (frame.ambient / 0.22));
#else
  return albedo * (sun * diffuse * (1.0 - frame.ambient) + sky_light() * frame.ambient * light.sky);
#endif
}

// Blue (level 1) through green to red (the maximum), lit like the ground.
vec3 level_colour(float level, float max_level, float diffuse) {
  float t = clamp(log2(level) / log2(max(max_level, 2.0)), 0.0, 1.0);
  vec3 colour = t < 0.5 ? mix(vec3(0.1, 0.2, 1.0), vec3(0.1, 0.9, 0.2), t * 2.0)
                        : mix(vec3(0.1, 0.9, 0.2), vec3(1.0, 0.15, 0.1), t * 2.0 - 1.0);
  return colour * (0.35 + 0.65 * diffuse);
}
