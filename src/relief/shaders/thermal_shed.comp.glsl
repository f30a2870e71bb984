#version 450 core
// Thermal erosion, first half of a step (terrain/thermal.cpp, same float operations in the same order):
// what each cell sheds towards each of its eight neighbours, from the previous step's heights only.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) readonly buffer Heights { float heights[]; };
layout(std430, binding = 1) writeonly buffer Shed { float shed[]; };  // 8 per cell, pipe k = direction k
uniform float u_limit[8];  // talus drop allowed along each pipe: its length times tan(talus angle)
uniform float u_rate;

#include "thermal_common.glsl"

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (!inside(cell)) return;
  int c = index_of(cell);
  float excess[8];
  float total = 0.0, largest = 0.0;
  for (int k = 0; k < 8; ++k) {
    ivec2 n = cell + pipe_offset[k];
    excess[k] = 0.0;
    if (!inside(n)) continue;
    precise float drop = heights[c] - heights[index_of(n)];
    excess[k] = max(drop - u_limit[k], 0.0);
    total += excess[k];
    largest = max(largest, excess[k]);
  }
  precise float moved = u_rate * 0.5 * largest;
  for (int k = 0; k < 8; ++k) shed[c * 8 + k] = total > 0.0 ? moved * (excess[k] / total) : 0.0;
}
