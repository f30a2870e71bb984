#version 450 core
// One pass of the depression fill: Planchon & Darboux (2001) iterated to the fixed point
//   W_c = max(h_c, min over the 8 neighbours n of W_n + rise(W_n)),
// which is unique and equals the reference's priority flood with the same rise (fill_depressions), bit
// for bit. Jacobi: the pass reads `before` and writes `after`, so the result does not depend on the
// order cells run in. Only cells in the visit list run; the two buffers then differ only where this pass
// changed a cell, and such a cell queues itself and its neighbours for the next pass (itself too, so that
// the next pass writes its new value into the other buffer). No cell queued: the fill is done.
layout(local_size_x = 64) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) readonly buffer Before { double before[]; };
layout(std430, binding = 2) writeonly buffer After { double after[]; };
layout(std430, binding = 9) readonly buffer Visit { uint visit[]; };
layout(std430, binding = 10) writeonly buffer VisitNext { uint visit_next[]; };
layout(std430, binding = 11) buffer Queued { uint queued[]; };  // the last pass each cell was queued for
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };
uniform uint u_pass;  // counts up over the whole run, so `queued` never needs clearing
uniform uint u_slot;  // this pass's list in `visits`; the next pass's is the one after

void queue(uint c) {
  if (atomicMax(queued[c], u_pass + 1u) < u_pass + 1u) {
    uint at;
    APPEND(visits[u_slot + 1u], at);
    visit_next[at] = c;
  }
}

void main() {
  if (gl_GlobalInvocationID.x >= visits[u_slot].count) return;
  uint c = visit[gl_GlobalInvocationID.x];
  ivec2 p = cell_position(c);
  precise double lowest = positive_infinity();
  for (int n = 0; n < 8; ++n) {
    double level = before[cell_index(p + neighbour_offset[n])];
    precise double spill = level + rise_above(level);
    lowest = min(lowest, spill);
  }
  double value = max(heights[c], lowest);
  after[c] = value;
  if (value != before[c]) {
    queue(c);
    for (int n = 0; n < 8; ++n) {
      ivec2 q = p + neighbour_offset[n];
      if (!on_border(q)) queue(cell_index(q));
    }
  }
}
