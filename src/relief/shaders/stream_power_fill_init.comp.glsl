#version 450 core
// Start of the depression fill (stream_power_fill.comp.glsl): outlets (border, sea) at their height,
// every other cell at +infinity, which the fill's passes only lower.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) writeonly buffer FillA { double fill_a[]; };
layout(std430, binding = 2) writeonly buffer FillB { double fill_b[]; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= u_size.x || p.y >= u_size.y) return;
  uint c = cell_index(p);
  double start = is_outlet(p, heights[c]) ? heights[c] : positive_infinity();
  fill_a[c] = start;
  fill_b[c] = start;
}
