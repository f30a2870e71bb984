#version 450 core
// Drainage area, deepest level first: each cell of level t, whose donors (level t + 1) are all done,
// adds its count of cells to its receiver. Integer atomics: the sum is the same whatever order the
// additions come in, and exact.
layout(local_size_x = 64) in;
#include "stream_power_common.glsl"
layout(std430, binding = 5) readonly buffer Receiver { uint receiver_direction[]; };
layout(std430, binding = 6) buffer Area { uint area_cells[]; };
layout(std430, binding = 7) readonly buffer Order { uint order[]; };
layout(std430, binding = 8) readonly buffer Levels { CellList levels[]; };
uniform uint u_level;

void main() {
  if (gl_GlobalInvocationID.x >= levels[u_level].count) return;
  uint c = order[levels[u_level].first + gl_GlobalInvocationID.x];
  ivec2 r = cell_position(c) + neighbour_offset[receiver_direction[c]];
  atomicAdd(area_cells[cell_index(r)], area_cells[c]);
}
