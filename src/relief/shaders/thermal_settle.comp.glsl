#version 450 core
// Thermal erosion, second half of a step (terrain/thermal.cpp): each cell loses what it shed and gains
// what its neighbours shed towards it (their pipe k ^ 1 points back at it). Gather only: no atomics.
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) buffer Heights { float heights[]; };
layout(std430, binding = 1) readonly buffer Shed { float shed[]; };
uniform ivec2 u_size;

const ivec2 pipe_offset[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                      ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1));

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  int c = cell.y * u_size.x + cell.x;
  precise float change = 0.0;
  for (int k = 0; k < 8; ++k) {
    change -= shed[c * 8 + k];
    ivec2 n = cell + pipe_offset[k];
    if (n.x < 0 || n.y < 0 || n.x >= u_size.x || n.y >= u_size.y) continue;
    change += shed[(n.y * u_size.x + n.x) * 8 + (k ^ 1)];
  }
  heights[c] += change;
}
