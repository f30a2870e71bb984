// The window terrain's passes (terrain, water; the sky through lighting.glsl): the height map and the
// world window it covers.
#include "lighting.glsl"
layout(binding = RELIEF_UNIT_HEIGHTMAP) uniform sampler2D u_heightmap;  // R32F metres, texel i at origin + extent * i / (size - 1)

uniform vec2 u_origin;
uniform float u_extent;

// Texture coordinate of the world point (x, z), such that texel centres sit on their sample points.
vec2 heightmap_uv(vec2 world_xz) {
  vec2 size = vec2(textureSize(u_heightmap, 0));
  vec2 t = (world_xz - u_origin) / u_extent;
  return (t * (size - 1.0) + 0.5) / size;
}

float terrain_height(vec2 uv) { return texture(u_heightmap, uv).r * frame.height_scale; }
