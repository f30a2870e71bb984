// Shadows and ambient occlusion from heightfield horizons: the light map of surface_light.comp.glsl,
// one RG8 texel per sample (R the sun's share, G the sky's) for the frame's sun and height scale.
// RELIEF_SHADOWS and RELIEF_AMBIENT_OCCLUSION switch each on; off, that share is 1 (and with both off
// nothing is read).
#include "bindings.glsl"
#if RELIEF_SHADOWS || RELIEF_AMBIENT_OCCLUSION
layout(binding = RELIEF_UNIT_LIGHT) uniform sampler2DArray u_light;
#endif

struct SurfaceLight {
  float sun;  // share of the sun's light that reaches the point
  float sky;  // share of the sky's light
};

// `uv`: the point's texture coordinate in the light map; `layer`: its layer.
SurfaceLight horizon_light(vec2 uv, float layer) {
  SurfaceLight light = SurfaceLight(1.0, 1.0);
#if RELIEF_SHADOWS || RELIEF_AMBIENT_OCCLUSION
  vec2 shares = texture(u_light, vec3(uv, layer)).rg;
#if RELIEF_SHADOWS
  light.sun = shares.r;
#endif
#if RELIEF_AMBIENT_OCCLUSION
  light.sky = shares.g;
#endif
#endif
  return light;
}
