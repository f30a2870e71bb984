#version 450 core
// Start of the depression fill (stream_power_fill.comp.glsl): outlets (border, sea) at their height,
// every other cell at +infinity, which the fill's passes only lower. Only cells next to an outlet can
// change in the first pass, so they are the first list of cells to visit.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) writeonly buffer FillA { double fill_a[]; };
layout(std430, binding = 2) writeonly buffer FillB { double fill_b[]; };
layout(std430, binding = 9) writeonly buffer Visit { uint visit[]; };
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };

void main() {
  GROUP_APPEND_BEGIN();
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  bool first_visit = false;
  uint c = 0u;
  if (p.x < u_size.x && p.y < u_size.y) {
    c = cell_index(p);
    bool outlet_cell = is_outlet(p, heights[c]);
    double start = outlet_cell ? heights[c] : positive_infinity();
    fill_a[c] = start;
    fill_b[c] = start;
    for (int n = 0; n < 8 && !outlet_cell && !first_visit; ++n) {
      ivec2 q = p + neighbour_offset[n];
      first_visit = is_outlet(q, heights[cell_index(q)]);
    }
  }
  uint local;
  GROUP_APPEND_RESERVE(first_visit ? 1u : 0u, local);
  GROUP_APPEND_END(visits[0]);
  if (first_visit) visit[group_base + local] = c;
}
