#version 450 core
// The air volume of this frame (lighting.glsl's Air through the view): for 32 x 32 directions across
// the screen and 32 distances (quadratic in the slice, out to frame.air_distance), the transmittance
// and the light scattered in between the eye and that point, so surfaces read their aerial perspective
// from one texture instead of working it out (after Hillaire 2020's aerial perspective volume).
#define RELIEF_AIR_VOLUME_PASS 1
#define RELIEF_ATMOSPHERE 1
#include "lighting.glsl"
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(rgba16f, binding = 0) writeonly uniform image3D u_air_transmittance_out;
layout(rgba16f, binding = 1) writeonly uniform image3D u_air_in_scattered_out;

void main() {
  ivec3 cell = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(cell, ivec3(air_volume_size)))) return;
  vec3 f = (vec3(cell) + 0.5) / vec3(air_volume_size);
  vec4 far_point = frame.inverse_view_projection * vec4(f.xy * 2.0 - 1.0, 1.0, 1.0);
  vec3 direction = normalize(far_point.xyz / far_point.w - frame.eye);
  float distance = frame.air_distance * f.z * f.z;
  Air air = air_at(direction * distance);
  imageStore(u_air_transmittance_out, cell, vec4(air.transmittance, 1.0));
  imageStore(u_air_in_scattered_out, cell, vec4(air.in_scattered, 1.0));
}
