#version 450 core
// One explicit sub-step of hillslope diffusion, as the reference's diffuse(): outlets (the border and
// this step's sea) stay at base level: never written, both buffers hold their height.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 5) readonly buffer Receiver { uint receiver_direction[]; };
layout(std430, binding = 14) writeonly buffer Next { double next_heights[]; };
uniform double u_dx2;        // dx * dx
uniform double u_dz2;        // dz * dz
uniform double u_sub_k;      // sub-step length times k_h

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= u_size.x || p.y >= u_size.y) return;
  uint c = cell_index(p);
  if (receiver_direction[c] == outlet) return;
  uint w = uint(u_size.x);
  double h = heights[c];
  precise double lx = (heights[c - 1u] - 2.0LF * h + heights[c + 1u]) / u_dx2;
  precise double lz = (heights[c - w] - 2.0LF * h + heights[c + w]) / u_dz2;
  precise double value = h + u_sub_k * (lx + lz);
  next_heights[c] = value;
}
