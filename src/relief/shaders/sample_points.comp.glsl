#version 450 core
// Evaluates the generator at arbitrary world points: `relief sample --gpu`. One dispatch per layer (and
// per mask), each blending onto the values of the layers before, as the height-map passes do.
#include "noise.glsl"
#include "layers.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };  // x, y, z, dimensions (2 or 3)
layout(std430, binding = 1) buffer Values { float values[]; };
layout(std430, binding = 2) readonly buffer Mask { float mask_values[]; };
uniform uint u_count;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  vec4 p = points[i];
  float value = relief_shape(p.w < 2.5 ? relief_fbm2(p.xy) : relief_fbm3(p.xyz));
  if (u_blend < 0) {
    values[i] = value;
  } else {
    values[i] = relief_blend(values[i], value, u_blend == 4 ? mask_values[i] : 0.0);
  }
}
