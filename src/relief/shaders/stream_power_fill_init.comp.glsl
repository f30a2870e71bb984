#version 450 core
// Start of the depression fill (stream_power_fill.comp.glsl): the border at its height (base level),
// every inner cell at +infinity, which the fill's passes only lower. Only the ring next to the border
// can change in the first pass, so it is the first list of cells to visit.
layout(local_size_x = 8, local_size_y = 8) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) writeonly buffer FillA { double fill_a[]; };
layout(std430, binding = 2) writeonly buffer FillB { double fill_b[]; };
layout(std430, binding = 9) writeonly buffer Visit { uint visit[]; };
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= u_size.x || p.y >= u_size.y) return;
  uint c = cell_index(p);
  double start = on_border(p) ? heights[c] : positive_infinity();
  fill_a[c] = start;
  fill_b[c] = start;
  if (!on_border(p) && (p.x == 1 || p.y == 1 || p.x == u_size.x - 2 || p.y == u_size.y - 2)) {
    uint at;
    APPEND(visits[0], at);
    visit[at] = c;
  }
}
