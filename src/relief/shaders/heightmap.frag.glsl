#version 450 core
// One fragment per height-map texel: texel (i, j) is the world point origin + extent * (i, j) / (size - 1),
// the formula of noise::sample_coordinate, so the GPU map equals generate_heightmap_cpu.
#include "noise.glsl"

uniform vec2 u_origin;   // world x, z of texel (0, 0)
uniform float u_extent;  // metres from the first to the last texel
uniform int u_size;

layout(location = 0) out float out_height;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  float last = float(u_size - 1);
  float x = u_origin.x + (float(texel.x) / last) * u_extent;
  float z = u_origin.y + (float(texel.y) / last) * u_extent;
  out_height = relief_fbm2(vec2(x, z));
}
