#version 450 core
// The light a surface's samples get for the frame's sun and height scale, from their horizons
// (horizon.comp.glsl): R the share of the sun (hidden below the horizon towards it, interpolated between
// the two nearest of the eight directions, with a soft edge of about two degrees), G the share of the
// sky (the mean of cos^2 of the horizons). Made again only when the sun or the height scale change, so
// a frame reads one RG8 texel per pixel. Slot s reads horizon layers 2s and 2s + 1 and writes layer s.
layout(local_size_x = 8, local_size_y = 8) in;
#include "bindings.glsl"
layout(binding = RELIEF_UNIT_HORIZONS) uniform sampler2DArray u_horizons;
layout(rg8, binding = 0) writeonly uniform image2DArray u_light;
uniform vec3 u_sun_direction;  // towards the sun
uniform float u_height_scale;
uniform int u_first_slot;

// tan^2 of a horizon stored as its sine at true heights, exaggerated by the height scale.
float scaled_tan_squared(float sine) {
  float tan_squared = sine * sine / max(1.0 - sine * sine, 1e-6);
  return tan_squared * u_height_scale * u_height_scale;
}

void main() {
  ivec3 size = imageSize(u_light);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  int slot = u_first_slot + int(gl_GlobalInvocationID.z);
  if (texel.x >= size.x || texel.y >= size.y) return;
  vec4 first = texelFetch(u_horizons, ivec3(texel, 2 * slot), 0);
  vec4 second = texelFetch(u_horizons, ivec3(texel, 2 * slot + 1), 0);
  float horizons[8] = float[8](first.x, first.y, first.z, first.w, second.x, second.y, second.z, second.w);
  float azimuth = atan(u_sun_direction.x, -u_sun_direction.z);  // 0 north (-z), pi / 2 east (+x)
  float k = mod(azimuth / 0.78539816, 8.0);
  int k0 = int(floor(k)) & 7;
  float t2 = scaled_tan_squared(mix(horizons[k0], horizons[(k0 + 1) & 7], fract(k)));
  float sun = smoothstep(-0.035, 0.035, u_sun_direction.y - sqrt(t2 / (1.0 + t2)));
  float sky = 0.0;
  for (int i = 0; i < 8; ++i) sky += 1.0 / (1.0 + scaled_tan_squared(horizons[i]));  // cos^2
  imageStore(u_light, ivec3(texel, slot), vec4(sun, sky / 8.0, 0.0, 0.0));
}
