// The values every pass of a frame reads (camera, sun, fog, ground bands, sea level, level-of-detail
// rule), in one std140 uniform block at binding RELIEF_BLOCK_FRAME, written once a frame from C++
// (render/frame_uniforms.cpp). Declared once for both languages: C++ includes this file through
// relief/render/gpu_layout.hpp, which static_asserts every offset. Each vec3 is followed by a float so
// that both layouts agree without padding members.
#ifndef RELIEF_FRAME_BLOCK_GLSL
#define RELIEF_FRAME_BLOCK_GLSL
#include "bindings.glsl"

#ifdef __cplusplus
struct FrameUniforms {
#else
layout(std140, binding = RELIEF_BLOCK_FRAME) uniform FrameUniforms {
#endif
  mat4 view_projection;
  mat4 inverse_view_projection;
  vec4 frustum[6];       // left, right, bottom, top, near, far: (n, d), n . p + d >= 0 inside
  vec3 eye;              // world position; the origin where positions are eye-relative
  float fog_density;     // per fog distance
  vec3 sun_direction;    // towards the sun, unit length
  float ambient;         // share of sky light
  float sea_level;       // metres, before the height scale
  float height_scale;
  float fog_distance;    // metres per unit of fog density
  float eye_height;      // eye-relative surfaces: the eye's height above zero (heights stay absolute)
  float beach_height;    // the ground bands (ground.glsl)
  float rock_height;
  float snow_height;
  float rock_slope_cos;  // cos of the slope beyond which the ground is rock
  float pixels_per_radian;  // tessellation.glsl: viewport height / (2 tan(fov / 2))
  float target_edge_px;     // wanted on-screen length of a tessellated edge
  float max_level;          // GL_MAX_TESS_GEN_LEVEL, at most 64
  float unused;
  // The atmosphere (atmosphere.glsl): flat terrain lies on a planet of bottom_radius, the eye above it.
  vec3 planet_centre;       // metres from the eye
  float bottom_radius;      // km: the planet's sea-level sphere
  float top_radius;         // km: where the atmosphere ends
  float atmosphere_scale;   // the air's layer heights relative to Earth's (thinner on small planets)
  float haze;               // aerosol (Mie) density relative to a clear day
  float exposure;           // multiplies the radiance before tone mapping
  vec2 viewport_px;         // the viewport's width and height (tessellation.glsl's projected lengths)
  float air_distance;       // metres the air volume reaches (the far plane): atmosphere_air.comp.glsl
  float unused_air;
  // Eye-relative surfaces: the eye's position modulo the ground detail's period (ground.glsl), worked
  // out in double, so the detail at eye + relative is that of the world position at any distance.
  vec3 detail_origin;
  float unused_end;
#ifdef __cplusplus
};
#else
} frame;
#endif

#endif
