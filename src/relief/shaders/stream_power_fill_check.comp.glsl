#version 450 core
// After the warm start (stream_power_fill_warm.comp.glsl): the tiles with a cell the fill's update would
// still change, the first list the fill's passes visit. Other tiles already hold the fixed point as far
// as their neighbours go; a pass that changes a neighbour queues them. One work group is one 8 x 8
// tile.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) readonly buffer Start { double start[]; };
layout(std430, binding = 9) writeonly buffer Visit { uint visit[]; };
layout(std430, binding = 11) buffer Queued { uint queued[]; };
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };
uniform uint u_pass;  // the stamp of the fill's first pass

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= u_size.x || p.y >= u_size.y) return;
  uint c = cell_index(p);
  double ground = heights[c];
  if (is_outlet(p, ground)) return;
  precise double lowest = positive_infinity();
  for (int n = 0; n < 8; ++n) {
    double neighbour = start[cell_index(p + neighbour_offset[n])];
    precise double spill = neighbour + rise_above(neighbour);
    lowest = min(lowest, spill);
  }
  if (max(ground, lowest) == start[c]) return;
  uint tile = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  if (atomicMax(queued[tile], u_pass) < u_pass) {
    uint at = atomicAdd(visits[0].count, 1u);
    if ((at & 15u) == 0u) atomicAdd(visits[0].groups, 1u);  // 16 tiles a work group
    visit[at] = tile;
  }
}
