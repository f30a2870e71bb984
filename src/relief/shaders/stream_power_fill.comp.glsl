#version 450 core
// One pass of the depression fill: Planchon & Darboux (2001) iterated to the fixed point
//   W_c = max(h_c, min over the 8 neighbours n of W_n + rise(W_n)),
// which is unique. Jacobi: the pass reads `before` and writes `after`, so the result does not depend on
// the order cells run in. Only cells in the visit list run; the two buffers then differ only where this
// pass changed a cell, and such a cell queues itself (so that the next pass writes its new value into
// the other buffer) and the neighbours it can lower. No cell queued: the fill is done.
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

void main() {
  GROUP_APPEND_BEGIN();
  uint queue[9];
  uint queued_here = 0u;
  if (gl_GlobalInvocationID.x < visits[u_slot].count) {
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
      if (atomicMax(queued[c], u_pass + 1u) < u_pass + 1u) queue[queued_here++] = c;
      // A neighbour changes only if this cell now offers it a spill below its level (and its ground
      // lets it go lower); a neighbour consistent with the old values stays consistent otherwise.
      precise double offer = value + rise_above(value);
      for (int n = 0; n < 8; ++n) {
        ivec2 q = p + neighbour_offset[n];
        uint d = cell_index(q);
        double ground = heights[d];
        if (is_outlet(q, ground) || max(ground, offer) >= before[d]) continue;
        if (atomicMax(queued[d], u_pass + 1u) < u_pass + 1u) queue[queued_here++] = d;
      }
    }
  }
  uint local;
  GROUP_APPEND_RESERVE(queued_here, local);
  GROUP_APPEND_END(visits[u_slot + 1u]);
  for (uint k = 0u; k < queued_here; ++k) visit_next[group_base + local + k] = queue[k];
}
