#version 450 core
// Thermal erosion, second half of a step (terrain/thermal.cpp): each cell loses what it shed and gains
// what its neighbours shed towards it (their pipe k ^ 1 points back at it). Gather only: no atomics.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) buffer Heights { float heights[]; };
layout(std430, binding = 1) readonly buffer Shed { float shed[]; };

#include "thermal_common.glsl"

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (!inside(cell)) return;
  int c = index_of(cell);
  precise float change = 0.0;
  for (int k = 0; k < 8; ++k) {
    change -= shed[c * 8 + k];
    ivec2 n = cell + pipe_offset[k];
    if (!inside(n)) continue;
    change += shed[index_of(n) * 8 + (k ^ 1)];
  }
  heights[c] += change;
}
