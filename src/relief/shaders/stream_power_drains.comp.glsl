#version 450 core
// Whether the depression fill has anything to do: the reference skips it when every cell that is not an
// outlet has a strictly lower neighbour (fill_depressions), and then routes on the heights as they are,
// rises or not. Sets `closed` for a cell without one.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 12) buffer Control { uint no_receiver; uint closed; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= u_size.x || p.y >= u_size.y) return;
  double h = heights[cell_index(p)];
  if (is_outlet(p, h)) return;
  for (int n = 0; n < 8; ++n)
    if (heights[cell_index(p + neighbour_offset[n])] < h) return;
  atomicOr(closed, 1u);
}
