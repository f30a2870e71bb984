#version 450 core
// A warm start for the depression fill, one level of the previous step's outlet-first order per pass:
//   D_c = h_c at an outlet, else max(h_c, D_r + rise(D_r)) with r the previous step's receiver.
// Every cell of D then has a neighbour it drains to within the rise, so D lies above the new fill's
// fixed point and the fill's passes (which only lower) reach that fixed point from it; D already equals
// it wherever the step moved no spill point, so few passes remain. Outlets only grow from step to step
// (the sea is never raised), so every chain still ends at one.
layout(local_size_x = 64) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) buffer FillA { double fill_a[]; };
layout(std430, binding = 2) writeonly buffer FillB { double fill_b[]; };
layout(std430, binding = 5) readonly buffer Receiver { uint receiver_direction[]; };  // the previous step's
layout(std430, binding = 7) readonly buffer Order { uint order[]; };
layout(std430, binding = 8) readonly buffer Levels { CellList levels[]; };
uniform uint u_level;

void main() {
  if (gl_GlobalInvocationID.x >= levels[u_level].count) return;
  uint c = order[levels[u_level].first + gl_GlobalInvocationID.x];
  ivec2 p = cell_position(c);
  double h = heights[c];
  double start = h;
  uint direction = receiver_direction[c];
  if (direction != outlet && !is_outlet(p, h)) {
    double below = fill_a[cell_index(p + neighbour_offset[direction])];
    precise double spill = below + rise_above(below);
    start = max(h, spill);
  }
  fill_a[c] = start;
  fill_b[c] = start;
}
