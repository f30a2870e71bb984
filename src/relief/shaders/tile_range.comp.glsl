#version 450 core
// The lowest and highest sample of one tile layer (its culling bounds), written to the tile's slot in
// a buffer, so the CPU never waits for a tile to read it back.
layout(local_size_x = 64) in;
#include "bindings.glsl"
layout(binding = RELIEF_UNIT_TILES) uniform sampler2DArray u_tiles;
layout(std430, binding = RELIEF_BUFFER_TILE_RANGES) buffer Ranges { vec2 slot_range[]; };
uniform int u_slot;

shared vec2 partial[64];

void main() {
  int side = textureSize(u_tiles, 0).x;
  vec2 range = vec2(3.4e38, -3.4e38);
  for (int y = int(gl_LocalInvocationID.x); y < side; y += 64) {
    for (int x = 0; x < side; ++x) {
      float h = texelFetch(u_tiles, ivec3(x, y, u_slot), 0).r;
      range = vec2(min(range.x, h), max(range.y, h));
    }
  }
  partial[gl_LocalInvocationID.x] = range;
  barrier();
  if (gl_LocalInvocationID.x == 0) {
    for (int i = 1; i < 64; ++i) range = vec2(min(range.x, partial[i].x), max(range.y, partial[i].y));
    slot_range[u_slot] = range;
  }
}
