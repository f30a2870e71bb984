#version 450 core
// The lowest and highest height-map sample of each patch of the tessellated terrain: its bounding box for
// frustum culling in terrain.tesc.glsl. The surface interpolates the samples, so it stays inside.
layout(local_size_x = 64) in;
#include "bindings.glsl"
layout(binding = RELIEF_UNIT_HEIGHTMAP) uniform sampler2D u_heightmap;
layout(std430, binding = RELIEF_BUFFER_PATCH_RANGES) writeonly buffer PatchRanges { vec2 patch_range[]; };
uniform int u_patches;  // per side

void main() {
  int index = int(gl_GlobalInvocationID.x);
  if (index >= u_patches * u_patches) return;
  ivec2 patch_xy = ivec2(index % u_patches, index / u_patches);
  int last = textureSize(u_heightmap, 0).x - 1;
  // Texels from the one at or before the patch's first edge to the one at or after its last.
  ivec2 first = (patch_xy * last) / u_patches;
  ivec2 end = min(((patch_xy + 1) * last + u_patches - 1) / u_patches, ivec2(last));
  float low = 3.4e38, high = -3.4e38;
  for (int y = first.y; y <= end.y; ++y) {
    for (int x = first.x; x <= end.x; ++x) {
      float h = texelFetch(u_heightmap, ivec2(x, y), 0).r;
      low = min(low, h);
      high = max(high, h);
    }
  }
  patch_range[index] = vec2(low, high);
}
