#version 450 core
// The outlet-first order, one level per pass: level t + 1 holds the donors of level t's cells, that is
// the cells t + 1 receivers away from an outlet. Within a level cells land in any order; no later pass
// depends on that order, only on the levels.
layout(local_size_x = 64) in;
#include "stream_power_common.glsl"
layout(std430, binding = 19) readonly buffer Donors { uint donors[]; };  // bit k: neighbour k drains here
layout(std430, binding = 7) buffer Order { uint order[]; };
layout(std430, binding = 8) buffer Levels { CellList levels[]; };
uniform uint u_level;

void main() {
  uint first = levels[u_level].first, count = levels[u_level].count;
  uint next_first = first + count;
  if (gl_GlobalInvocationID.x == 0u) {
    levels[u_level + 1u].first = next_first;
    levels[u_level + 1u].one_y = 1u;
    levels[u_level + 1u].one_z = 1u;
  }
  GROUP_APPEND_BEGIN();
  uint found_cells[8];
  uint found = 0u;
  if (gl_GlobalInvocationID.x < count) {
    uint c = order[first + gl_GlobalInvocationID.x];
    ivec2 p = cell_position(c);
    for (uint mask = donors[c]; mask != 0u; mask &= mask - 1u)
      found_cells[found++] = cell_index(p + neighbour_offset[findLSB(mask)]);
  }
  uint local;
  GROUP_APPEND_RESERVE(found, local);
  GROUP_APPEND_END(levels[u_level + 1u]);
  for (uint k = 0u; k < found; ++k) order[next_first + group_base + local + k] = found_cells[k];
}
