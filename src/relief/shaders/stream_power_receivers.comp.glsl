#version 450 core
// D8 receivers on the filled surface, as drainage_network: the neighbour of steepest descent, the first
// in neighbour order among equal slopes, the same double slopes; each receiver learns its donors (a bit
// a neighbour, for the order's passes). Also starts the other per-step buffers:
// each cell's area as a count of cells (1), the outlets as level 0 of the outlet-first order, and with
// DEPOSIT the heights become the filled surface (the reference's "h = filled").
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) buffer Heights { double heights[]; };
layout(std430, binding = 1) readonly buffer Filled { double filled[]; };
layout(std430, binding = 5) writeonly buffer Receiver { uint receiver_direction[]; };
layout(std430, binding = 6) writeonly buffer Area { uint area_cells[]; };
layout(std430, binding = 7) writeonly buffer Order { uint order[]; };
layout(std430, binding = 8) buffer Levels { CellList levels[]; };  // cleared before the pass
layout(std430, binding = 19) buffer Donors { uint donors[]; };      // bit k: neighbour k drains here; cleared
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };
uniform double u_distance[8];  // metres to neighbour k, std::hypot as the reference computes them

void main() {
  GROUP_APPEND_BEGIN();
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  bool outlet_cell = false;
  uint c = 0u;
  if (p.x < u_size.x && p.y < u_size.y) {
    c = cell_index(p);
    area_cells[c] = 1u;
    outlet_cell = is_outlet(p, heights[c]);
#if DEPOSIT
    heights[c] = filled[c];
#endif
    if (c == 0u) {
      levels[0].one_y = 1u;
      levels[0].one_z = 1u;
    }
    uint direction = outlet;
    if (!outlet_cell) {
      double steepest = 0.0LF;
      for (uint k = 0u; k < 8u; ++k) {
        precise double slope = (filled[c] - filled[cell_index(p + neighbour_offset[k])]) / u_distance[k];
        if (slope > steepest) {
          steepest = slope;
          direction = k;
        }
      }
      if (direction == outlet)
        atomicOr(no_receiver, 1u);
      else
        atomicOr(donors[cell_index(p + neighbour_offset[direction])], 1u << opposite[direction]);
    }
    receiver_direction[c] = direction;
  }
  uint local;
  GROUP_APPEND_RESERVE(outlet_cell ? 1u : 0u, local);
  GROUP_APPEND_END(levels[0]);
  if (outlet_cell) order[group_base + local] = c;
}
