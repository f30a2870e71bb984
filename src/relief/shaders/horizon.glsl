// Shadows and ambient occlusion from heightfield horizons (horizon.comp.glsl): the sine of the horizon's
// elevation in eight compass directions per sample. The sun is hidden where it stands below the horizon
// towards it (interpolated between the two nearest directions), with a soft edge of about two degrees;
// the sky's share is the mean of cos^2 of the horizons. RELIEF_SHADOWS and RELIEF_AMBIENT_OCCLUSION
// switch each on; off, the light is 1. The horizons are made from true heights; the drawn height scale
// multiplies their tangents here, so changing it needs no new horizons.
#include "frame_block.glsl"
#if RELIEF_SHADOWS || RELIEF_AMBIENT_OCCLUSION
layout(binding = RELIEF_UNIT_HORIZONS) uniform sampler2DArray u_horizons;
#endif

// tan^2 of a horizon stored as its sine at true heights, exaggerated by the frame's height scale.
float scaled_tan_squared(float sine) {
  float tan_squared = sine * sine / max(1.0 - sine * sine, 1e-6);
  return tan_squared * frame.height_scale * frame.height_scale;
}

struct SurfaceLight {
  float sun;  // share of the sun's light that reaches the point
  float sky;  // share of the sky's light
};

// `uv`: the point's texture coordinate in the horizon map; `layer`: its first layer.
SurfaceLight horizon_light(vec2 uv, float layer) {
  SurfaceLight light = SurfaceLight(1.0, 1.0);
#if RELIEF_SHADOWS || RELIEF_AMBIENT_OCCLUSION
  vec4 first = texture(u_horizons, vec3(uv, layer));
  vec4 second = texture(u_horizons, vec3(uv, layer + 1.0));
  float horizons[8] = float[8](first.x, first.y, first.z, first.w, second.x, second.y, second.z, second.w);
#if RELIEF_SHADOWS
  vec3 sun = frame.sun_direction;
  float azimuth = atan(sun.x, -sun.z);  // 0 north (-z), pi / 2 east (+x)
  float k = mod(azimuth / 0.78539816, 8.0);
  int k0 = int(floor(k)) & 7;
  float t2 = scaled_tan_squared(mix(horizons[k0], horizons[(k0 + 1) & 7], fract(k)));
  float horizon = sqrt(t2 / (1.0 + t2));
  light.sun = smoothstep(-0.035, 0.035, sun.y - horizon);
#endif
#if RELIEF_AMBIENT_OCCLUSION
  float sky = 0.0;
  for (int i = 0; i < 8; ++i) sky += 1.0 / (1.0 + scaled_tan_squared(horizons[i]));  // cos^2
  light.sky = sky / 8.0;
#endif
#endif
  return light;
}
