#version 450 core
// Thermal erosion, first half of a step (terrain/thermal.cpp, same float operations in the same order):
// what each cell sheds towards each of its eight neighbours, from the previous step's heights only.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) readonly buffer Heights { float heights[]; };
layout(std430, binding = 1) writeonly buffer Shed { float shed[]; };  // 8 per cell, pipe k = direction k
uniform ivec2 u_size;
uniform float u_limit[8];  // talus drop allowed along each pipe: its length times tan(talus angle)
uniform float u_rate;

const ivec2 pipe_offset[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                      ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1));

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  int c = cell.y * u_size.x + cell.x;
  float excess[8];
  float total = 0.0, largest = 0.0;
  for (int k = 0; k < 8; ++k) {
    ivec2 n = cell + pipe_offset[k];
    excess[k] = 0.0;
    if (n.x < 0 || n.y < 0 || n.x >= u_size.x || n.y >= u_size.y) continue;
    precise float drop = heights[c] - heights[n.y * u_size.x + n.x];
    excess[k] = max(drop - u_limit[k], 0.0);
    total += excess[k];
    largest = max(largest, excess[k]);
  }
  precise float moved = u_rate * 0.5 * largest;
  for (int k = 0; k < 8; ++k) shed[c * 8 + k] = total > 0.0 ? moved * (excess[k] / total) : 0.0;
}
