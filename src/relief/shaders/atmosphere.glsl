// A physically based atmosphere after Hillaire 2020 ("A scalable and production ready sky and atmosphere
// rendering technique"), single scattering: Rayleigh and Mie scattering with an ozone layer over a
// planet of frame.bottom_radius, the same model for the flat terrain (a planet's surface under the eye)
// and for the planet from the ground or from orbit. Look-up tables (render/atmosphere.cpp):
// - transmittance to the top of the air by (r, mu), Bruneton & Neyret's mapping, made when the air
//   changes (atmosphere_transmittance.comp.glsl);
// - the sky's radiance around the eye by (view zenith, azimuth from the sun), Hillaire's mapping that
//   crowds texels at the horizon, made each frame (atmosphere_sky_view.comp.glsl), and the sky's
//   irradiance on level ground from it.
// Distances are kilometres, radiance is in units of the sun's irradiance at the top of the air.
// Published constants (Hillaire 2020, after Bruneton's reference): per km at sea level.
#include "frame_block.glsl"

const vec3 rayleigh_scattering = vec3(5.802e-3, 13.558e-3, 33.1e-3);
const float rayleigh_height = 8.0;
const float mie_scattering = 3.996e-3;
const float mie_extinction = 4.440e-3;
const float mie_height = 1.2;
const float mie_g = 0.8;
const vec3 ozone_absorption = vec3(0.650e-3, 1.881e-3, 0.085e-3);  // a tent 30 km wide around 25 km
const float sun_angular_radius = 0.004675;  // radians
const float pi = 3.14159265;

const ivec2 transmittance_size = ivec2(256, 64);
const ivec2 sky_view_size = ivec2(192, 108);

struct Medium {
  vec3 rayleigh;  // scattering
  float mie;      // scattering
  vec3 extinction;
};

// The air at `altitude` km above the sea-level sphere. atmosphere_scale thins the layers of small
// planets and thickens their density in proportion, so their vertical optical depth is Earth's.
Medium medium_at(float altitude) {
  float s = frame.atmosphere_scale;
  float h = max(altitude, 0.0) / s;
  float rayleigh_density = exp(-h / rayleigh_height);
  float mie_density = exp(-h / mie_height) * frame.haze;
  float ozone_density = max(0.0, 1.0 - abs(h - 25.0) / 15.0);
  Medium medium;
  medium.rayleigh = rayleigh_scattering * rayleigh_density / s;
  medium.mie = mie_scattering * mie_density / s;
  medium.extinction =
      (rayleigh_scattering * rayleigh_density + vec3(mie_extinction * mie_density) + ozone_absorption * ozone_density) / s;
  return medium;
}

float rayleigh_phase(float cos_angle) { return 3.0 / (16.0 * pi) * (1.0 + cos_angle * cos_angle); }

float mie_phase(float cos_angle) {  // Cornette-Shanks
  float g2 = mie_g * mie_g;
  float k = 3.0 / (8.0 * pi) * (1.0 - g2) / (2.0 + g2);
  return k * (1.0 + cos_angle * cos_angle) / pow(1.0 + g2 - 2.0 * mie_g * cos_angle, 1.5);
}

// Distance along a ray from radius r at cos zenith mu to the sphere of `radius`: the far crossing
// when inside, the near one when outside; negative when the ray misses it.
float distance_to_sphere(float r, float mu, float radius, bool far_crossing) {
  float discriminant = r * r * (mu * mu - 1.0) + radius * radius;
  if (discriminant < 0.0) return -1.0;
  float root = sqrt(discriminant);
  return far_crossing ? -r * mu + root : -r * mu - root;
}

bool ray_hits_ground(float r, float mu) {
  return mu < 0.0 && r * r * (mu * mu - 1.0) + frame.bottom_radius * frame.bottom_radius >= 0.0;
}

// Bruneton & Neyret's transmittance mapping: (r, mu) <-> uv, precise near the horizon.
vec2 transmittance_uv(float r, float mu) {
  float rb = frame.bottom_radius, rt = frame.top_radius;
  float H = sqrt(rt * rt - rb * rb);
  float rho = sqrt(max(r * r - rb * rb, 0.0));
  float d = max(distance_to_sphere(r, mu, rt, true), 0.0);
  float d_min = rt - r, d_max = rho + H;
  float x_mu = (d - d_min) / max(d_max - d_min, 1e-6);
  float x_r = rho / H;
  vec2 texels = vec2(transmittance_size);
  return vec2(0.5 / texels.x + x_mu * (1.0 - 1.0 / texels.x), 0.5 / texels.y + x_r * (1.0 - 1.0 / texels.y));
}

#ifndef RELIEF_ATMOSPHERE_TABLES_ONLY
layout(binding = RELIEF_UNIT_TRANSMITTANCE) uniform sampler2D u_transmittance;
layout(binding = RELIEF_UNIT_SKY_VIEW) uniform sampler2D u_sky_view;
layout(binding = RELIEF_UNIT_SKY_AMBIENT) uniform sampler2D u_sky_ambient;
layout(binding = RELIEF_UNIT_BACKGROUND_VIEW) uniform sampler2D u_background_view;

// Transmittance from radius r along mu to the top of the air (rays through the ground excepted: see
// transmittance_between).
vec3 transmittance_to_top(float r, float mu) {
  r = min(r, frame.top_radius);
  return textureLod(u_transmittance, transmittance_uv(r, mu), 0.0).rgb;
}

// Transmittance over `d` km from radius r along mu, by the ratio of two rays to the top; a ray going
// down (to the ground) is taken reversed, so both of its rays stay above the horizon.
vec3 transmittance_between(float r, float mu, float d) {
  float r_d = clamp(sqrt(d * d + 2.0 * r * mu * d + r * r), frame.bottom_radius, frame.top_radius);
  float mu_d = clamp((r * mu + d) / r_d, -1.0, 1.0);
  r = min(r, frame.top_radius);
  if (mu < 0.0) {
    return min(transmittance_to_top(r_d, -mu_d) / max(transmittance_to_top(r, -mu), vec3(1e-6)), vec3(1.0));
  }
  return min(transmittance_to_top(r, mu) / max(transmittance_to_top(r_d, mu_d), vec3(1e-6)), vec3(1.0));
}

// The sun's irradiance reaching a point at radius r where the sun stands at cos zenith mu_s: dimmed and
// reddened by the air it crosses, gone once the planet hides it (a soft edge as the disc sets).
vec3 sun_irradiance(float r, float mu_s) {
  float horizon = -sqrt(max(1.0 - (frame.bottom_radius * frame.bottom_radius) / (r * r), 0.0));
  float visible = smoothstep(horizon - sun_angular_radius, horizon + sun_angular_radius, mu_s);
  return transmittance_to_top(r, max(mu_s, horizon + sun_angular_radius)) * visible;
}

// A point `to_point` metres from the eye in the atmosphere's frame: radius (km) and its local up.
vec3 atmosphere_position(vec3 to_point) { return (to_point - frame.planet_centre) * 0.001; }

// Hillaire's sky-view mapping, from the eye at radius r: view zenith crowded at the horizon (v) and
// azimuth from the sun (u, more texels towards the sun).
vec2 sky_view_uv(float r, float view_zenith_cos, float light_view_cos, bool hits_ground) {
  float horizon_distance = sqrt(max(r * r - frame.bottom_radius * frame.bottom_radius, 0.0));
  float beta = acos(clamp(horizon_distance / r, -1.0, 1.0));
  float zenith_horizon_angle = pi - beta;
  float v;
  float view_angle = acos(clamp(view_zenith_cos, -1.0, 1.0));
  if (!hits_ground) {
    float coord = clamp(view_angle / zenith_horizon_angle, 0.0, 1.0);
    v = (1.0 - sqrt(1.0 - coord)) * 0.5;
  } else {
    float coord = clamp((view_angle - zenith_horizon_angle) / max(beta, 1e-6), 0.0, 1.0);
    v = sqrt(coord) * 0.5 + 0.5;
  }
  float u = sqrt(clamp(-light_view_cos * 0.5 + 0.5, 0.0, 1.0));
  vec2 texels = vec2(sky_view_size);
  return vec2(0.5 / texels.x + u * (1.0 - 1.0 / texels.x), 0.5 / texels.y + v * (1.0 - 1.0 / texels.y));
}

// A table of the sky-view mapping seen from the eye along unit `direction`.
vec3 sky_radiance_from(sampler2D table, vec3 direction) {
  vec3 eye = -frame.planet_centre * 0.001;
  float r = length(eye);
  vec3 up = eye / r;
  float mu = dot(direction, up);
  vec3 sun = frame.sun_direction;
  vec3 direction_flat = direction - up * mu, sun_flat = sun - up * dot(sun, up);
  float light_view_cos = dot(direction_flat, sun_flat) / max(length(direction_flat) * length(sun_flat), 1e-6);
  float r_view = max(r, frame.bottom_radius + 1e-4);
  return textureLod(table, sky_view_uv(r_view, mu, light_view_cos, ray_hits_ground(r_view, mu)), 0.0).rgb;
}

// The sky's radiance seen from the eye along unit `direction` (the sun's disc not included): the light
// the air scatters towards the eye on the way to space or to the ground.
vec3 sky_radiance(vec3 direction) { return sky_radiance_from(u_sky_view, direction); }

// The sky's irradiance on level ground near the eye, cosine-weighted over the upper hemisphere.
vec3 sky_irradiance() { return texelFetch(u_sky_ambient, ivec2(0), 0).rgb; }
#endif
