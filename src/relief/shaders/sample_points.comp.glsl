#version 450 core
// Evaluates the generator at arbitrary world points: `relief sample --gpu`. One dispatch per layer (and
// per mask), each blending onto the values of the layers before, as the height-map passes do.
#include "noise.glsl"
#include "layers.glsl"

#ifndef RELIEF_SAMPLE_DIMENSIONS  // 2: the height at ground points (x, z); 3: the 3D fBm (one group's)
#define RELIEF_SAMPLE_DIMENSIONS 2
#endif

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };  // x, y, z, unused
layout(std430, binding = 1) buffer Values { float values[]; };
layout(std430, binding = 2) readonly buffer Mask { float mask_values[]; };
uniform uint u_count;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  vec4 p = points[i];
#if RELIEF_SAMPLE_DIMENSIONS == 3
  float value = relief_shape(relief_fbm3(p.xyz));
#else
  float value = relief_shape(relief_fbm2(p.xy));
#endif
#if RELIEF_BLEND < 0
  values[i] = value;
#elif RELIEF_BLEND == 4
  values[i] = relief_blend(values[i], value, mask_values[i]);
#else
  values[i] = relief_blend(values[i], value, 0.0);
#endif
}
