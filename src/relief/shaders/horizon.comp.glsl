#version 450 core
// Heightfield horizons, the GPU twin of terrain/horizon.cpp (the same sweep, operation for operation):
// one invocation per line of samples in direction u_direction, walked back from its far end keeping the
// upper convex hull of the samples ahead in a scratch buffer; the tangent from each sample to the hull
// is its horizon, written into its channel of two RGBA8 layers (directions 0-3, 4-7).
// RELIEF_HORIZON_TILES 1 reads a layer of a tiled surface's array, 0 the window's height map.
#include "bindings.glsl"
layout(local_size_x = 64) in;
#if RELIEF_HORIZON_TILES
layout(binding = RELIEF_UNIT_TILES) uniform sampler2DArray u_source;
uniform int u_source_layer;
float source_height(ivec2 p) { return texelFetch(u_source, ivec3(p, u_source_layer), 0).r; }
#else
layout(binding = RELIEF_UNIT_HEIGHTMAP) uniform sampler2D u_source;
float source_height(ivec2 p) { return texelFetch(u_source, p, 0).r; }
#endif
layout(std430, binding = RELIEF_BUFFER_HORIZON_HULL) buffer Hull { vec2 hull[]; };  // index, height
layout(rgba8, binding = 0) uniform image2DArray u_horizons;  // directions 0-3 in one layer, 4-7 in the next
uniform int u_size;          // samples per side of the horizon grid
uniform int u_stride;        // source samples per horizon sample
uniform ivec2 u_step;        // horizon_step(direction)
uniform int u_direction;
uniform float u_step_metres;  // between neighbours along the step
uniform int u_output_layer;   // the first of the two layers written

void main() {
  int line = int(gl_GlobalInvocationID.x);
  // Lines' far ends: the column at the step's end (every row), then the row at its end (every column
  // but the corner the column had), as terrain/horizon.cpp enumerates them.
  int end_x = u_step.x > 0 ? u_size - 1 : 0, end_y = u_step.y > 0 ? u_size - 1 : 0;
  int column_lines = u_step.x != 0 ? u_size : 0;
  int row_lines = u_step.y != 0 ? (u_step.x != 0 ? u_size - 1 : u_size) : 0;
  if (line >= column_lines + row_lines) return;
  ivec2 p;
  if (line < column_lines) {
    p = ivec2(end_x, line);
  } else {
    int x = line - column_lines;
    if (u_step.x != 0 && x >= end_x) x += 1;  // skip the corner
    p = ivec2(x, end_y);
  }
  int base = line * u_size, top = 0;  // hull entries [base, base + top)
  for (int i = 0; p.x >= 0 && p.y >= 0 && p.x < u_size && p.y < u_size; ++i, p -= u_step) {
    float here = source_height(p * u_stride);
    while (top >= 2) {
      vec2 first = hull[base + top - 1], second = hull[base + top - 2];
      float slope1 = (first.y - here) / (float(i - int(first.x)) * u_step_metres);
      float slope2 = (second.y - here) / (float(i - int(second.x)) * u_step_metres);
      if (slope2 < slope1) break;
      --top;
    }
    float slope = 0.0;
    if (top > 0) {
      vec2 first = hull[base + top - 1];
      slope = max((first.y - here) / (float(i - int(first.x)) * u_step_metres), 0.0);
    }
    // Each texel lies on one line of the direction, and the directions are separate dispatches: this
    // read-modify-write of the texel's channel races with nothing.
    ivec3 texel = ivec3(p, u_output_layer + (u_direction >> 2));
    vec4 sines = imageLoad(u_horizons, texel);
    sines[u_direction & 3] = slope / sqrt(1.0 + slope * slope);
    imageStore(u_horizons, texel, sines);
    hull[base + top] = vec2(float(i), here);
    ++top;
  }
}
