#version 450 core
// The light a surface's samples get for the frame's sun and height scale, from their horizons
// (horizon.comp.glsl): R the share of the sun, G the share of the sky (horizon_shares.glsl). Made again
// only when the sun or the height scale change, so a frame reads one RG8 texel per pixel. Slot s reads
// horizon layers 2s and 2s + 1 and writes layer s.
layout(local_size_x = 8, local_size_y = 8) in;
#include "bindings.glsl"
#include "horizon_shares.glsl"
layout(binding = RELIEF_UNIT_HORIZONS) uniform sampler2DArray u_horizons;
layout(rg8, binding = 0) writeonly uniform image2DArray u_light;
uniform vec3 u_sun_direction;  // towards the sun
uniform float u_height_scale;
uniform int u_first_slot;

void main() {
  ivec3 size = imageSize(u_light);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  int slot = u_first_slot + int(gl_GlobalInvocationID.z);
  if (texel.x >= size.x || texel.y >= size.y) return;
  vec4 first = texelFetch(u_horizons, ivec3(texel, 2 * slot), 0);
  vec4 second = texelFetch(u_horizons, ivec3(texel, 2 * slot + 1), 0);
  float horizons[8] = float[8](first.x, first.y, first.z, first.w, second.x, second.y, second.z, second.w);
  vec2 shares = horizon_shares(horizons, u_sun_direction, u_height_scale);
  imageStore(u_light, ivec3(texel, slot), vec4(shares, 0.0, 0.0));
}
