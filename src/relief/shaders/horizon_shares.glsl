// The shares of the sun's and of the sky's light that reach a point, from the sines of its horizons in
// the eight lattice directions (terrain/horizon.hpp; 0 north, 1 north-east, ...): the sun hidden below
// the horizon towards it (interpolated between the two nearest directions, with a soft edge of about
// two degrees), the sky as the mean of cos^2 of the horizons. The horizons are at true heights; the
// terrain is drawn `height_scale` times as high, and so are they.
#ifndef RELIEF_HORIZON_SHARES_GLSL
#define RELIEF_HORIZON_SHARES_GLSL

// tan^2 of a horizon stored as its sine, exaggerated by the height scale.
float horizon_tan_squared(float sine, float height_scale) {
  float tan_squared = sine * sine / max(1.0 - sine * sine, 1e-6);
  return tan_squared * height_scale * height_scale;
}

// x: the sun's share, y: the sky's.
vec2 horizon_shares(float horizons[8], vec3 sun_direction, float height_scale) {
  float azimuth = atan(sun_direction.x, -sun_direction.z);  // 0 north (-z), pi / 2 east (+x)
  float k = mod(azimuth / 0.78539816, 8.0);
  int k0 = int(floor(k)) & 7;
  float t2 = horizon_tan_squared(mix(horizons[k0], horizons[(k0 + 1) & 7], fract(k)), height_scale);
  float sun = smoothstep(-0.035, 0.035, sun_direction.y - sqrt(t2 / (1.0 + t2)));
  float sky = 0.0;
  for (int i = 0; i < 8; ++i) sky += 1.0 / (1.0 + horizon_tan_squared(horizons[i], height_scale));  // cos^2
  return vec2(sun, sky / 8.0);
}

#endif
