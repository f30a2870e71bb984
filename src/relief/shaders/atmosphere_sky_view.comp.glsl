#version 450 core
// The sky-view table of atmosphere.glsl for this frame's eye and sun: per texel a view direction about
// the eye's vertical (Hillaire's mapping), the single-scattered light along it to space or the ground,
// in 24 steps. RELIEF_SKY_AMBIENT 1 instead integrates the table over the upper hemisphere into the
// sky's irradiance on level ground (one texel).
#include "atmosphere.glsl"
#if RELIEF_SKY_AMBIENT
layout(local_size_x = 1) in;
layout(rgba16f, binding = 0) writeonly uniform image2D u_ambient;

void main() {
  // Cosine-weighted over 16 zenith rings x 16 azimuths, each sample read from the table.
  vec3 sum = vec3(0.0);
  const int rings = 16, azimuths = 16;
  vec3 eye = -frame.planet_centre * 0.001;
  vec3 up = normalize(eye);
  vec3 side = abs(up.y) < 0.9 ? normalize(cross(up, vec3(0.0, 1.0, 0.0))) : normalize(cross(up, vec3(1.0, 0.0, 0.0)));
  vec3 other = cross(up, side);
  for (int i = 0; i < rings; ++i) {
    float mu = (float(i) + 0.5) / float(rings);  // cos zenith, uniform in mu: weight mu dmu dphi
    float sine = sqrt(1.0 - mu * mu);
    for (int j = 0; j < azimuths; ++j) {
      float phi = 2.0 * pi * (float(j) + 0.5) / float(azimuths);
      vec3 direction = up * mu + (side * cos(phi) + other * sin(phi)) * sine;
      sum += sky_radiance(direction) * mu;
    }
  }
  imageStore(u_ambient, ivec2(0), vec4(sum * (2.0 * pi / float(rings * azimuths)), 1.0));
}
#else
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = 0) writeonly uniform image2D u_table;
layout(rgba16f, binding = 1) writeonly uniform image2D u_background;  // the table plus the far ground

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= sky_view_size.x || texel.y >= sky_view_size.y) return;
  vec2 uv = (vec2(texel) + 0.5) / vec2(sky_view_size);
  uv = (uv - 0.5 / vec2(sky_view_size)) / (1.0 - 1.0 / vec2(sky_view_size));
  vec3 eye = -frame.planet_centre * 0.001;
  float r = max(length(eye), frame.bottom_radius + 1e-4);
  float horizon_distance = sqrt(max(r * r - frame.bottom_radius * frame.bottom_radius, 0.0));
  float beta = acos(clamp(horizon_distance / r, -1.0, 1.0));
  float zenith_horizon_angle = pi - beta;
  float view_angle;
  if (uv.y < 0.5) {
    float coord = 1.0 - 2.0 * uv.y;
    view_angle = zenith_horizon_angle * (1.0 - coord * coord);
  } else {
    float coord = uv.y * 2.0 - 1.0;
    view_angle = zenith_horizon_angle + beta * coord * coord;
  }
  float light_view_cos = 1.0 - 2.0 * uv.x * uv.x;
  // The local frame: up is +y, the sun in the x-y plane.
  vec3 up = normalize(eye);
  float mu_s = clamp(dot(frame.sun_direction, up), -1.0, 1.0);
  vec3 sun = vec3(sqrt(1.0 - mu_s * mu_s), mu_s, 0.0);
  float light_view_sin = sqrt(max(1.0 - light_view_cos * light_view_cos, 0.0));
  vec3 direction = vec3(sin(view_angle) * light_view_cos, cos(view_angle), sin(view_angle) * light_view_sin);
  float mu = direction.y;
  // The part of the ray inside the air: from where it enters (the eye, or the top seen from space) to
  // where it leaves or meets the ground.
  float start = 0.0;
  if (r > frame.top_radius) {
    start = distance_to_sphere(r, mu, frame.top_radius, false);
    if (start < 0.0) {
      imageStore(u_table, texel, vec4(0.0, 0.0, 0.0, 1.0));
      imageStore(u_background, texel, vec4(0.0, 0.0, 0.0, 1.0));
      return;
    }
  }
  bool ground = ray_hits_ground(r, mu);
  float end = ground ? distance_to_sphere(r, mu, frame.bottom_radius, false)
                     : distance_to_sphere(r, mu, frame.top_radius, true);
  const int steps = 24;
  float step_length = max(end - start, 0.0) / float(steps);
  float cos_angle = dot(direction, sun);
  float phase_r = rayleigh_phase(cos_angle), phase_m = mie_phase(cos_angle);
  vec3 radiance = vec3(0.0), transmittance = vec3(1.0);
  for (int i = 0; i < steps; ++i) {
    float t = start + (float(i) + 0.5) * step_length;
    vec3 p = vec3(0.0, r, 0.0) + direction * t;
    float radius = length(p);
    Medium medium = medium_at(radius - frame.bottom_radius);
    vec3 step_transmittance = exp(-medium.extinction * step_length);
    vec3 sun_light = sun_irradiance(radius, dot(p / radius, sun));
    vec3 scattering = medium.rayleigh * phase_r + medium.mie * phase_m;
    // The light scattered in over the step, integrated exactly for a constant medium (Hillaire's form).
    vec3 in_scattered = sun_light * scattering;
    radiance += transmittance * (in_scattered - in_scattered * step_transmittance) / max(medium.extinction, vec3(1e-9));
    transmittance *= step_transmittance;
  }
  imageStore(u_table, texel, vec4(radiance, 1.0));
  // The background below the horizon: the far ground, a plain of albedo 0.3 under the sun (the sky's
  // light on it taken as a tenth of the sun's, before this frame's irradiance exists), behind the air.
  vec3 far_ground = vec3(0.0);
  if (ground) {
    vec3 p = vec3(0.0, r, 0.0) + direction * end;
    vec3 up_there = normalize(p);
    float sun_cos = dot(up_there, sun);
    vec3 irradiance = sun_irradiance(frame.bottom_radius + 1e-3, sun_cos) * max(sun_cos, 0.0);
    far_ground = transmittance * 0.3 / pi * irradiance * 1.1;
  }
  imageStore(u_background, texel, vec4(radiance + far_ground, 1.0));
}
#endif
