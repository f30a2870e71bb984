#version 450 core
// Hydraulic erosion, pass 3: the suspended load leaves along each pipe with the water that leaves
// through it, and arrives with the neighbours' (flux form: what one cell loses another gains).
#include "hydraulic_common.glsl"

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (!inside(p)) return;
  uint c = cell(p);
  uint count = cell_count();
  float r = ratio[c];
  precise float out_[8], in_[8];
#define RELIEF_PIPE(k)                                                        \
  out_[k] = r * flux[uint(k) * count + c];                                    \
  in_[k] = inside(p + OFFSET[k])                                              \
               ? ratio[cell(p + OFFSET[k])] * flux[uint(k ^ 1) * count + cell(p + OFFSET[k])] \
               : 0.0;
  RELIEF_EACH_PIPE(RELIEF_PIPE)
#undef RELIEF_PIPE
  precise float out_sum = RELIEF_SUM8(out_);
  precise float in_sum = RELIEF_SUM8(in_);
  precise float next = max(0.0, (suspended[c] - out_sum) + in_sum);
  suspended[c] = next;
}
