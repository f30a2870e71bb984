#version 450 core
// Evaluates the generator at arbitrary world points: `relief sample --gpu`.
#include "noise.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };  // x, y, z, dimensions (2 or 3)
layout(std430, binding = 1) writeonly buffer Values { float values[]; };
uniform uint u_count;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  vec4 p = points[i];
  values[i] = p.w < 2.5 ? relief_fbm2(p.xy) : relief_fbm3(p.xyz);
}
