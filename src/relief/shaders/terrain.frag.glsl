#version 450 core
// Per-pixel normals by central differences of the height map in world units, Lambert diffuse plus
// ambient, and a colour by height and slope.
#include "terrain_common.glsl"

#include "ground.glsl"
#include "air_in.glsl"

in vec3 v_world;
out vec4 out_colour;
#ifdef RELIEF_TESSELLATED
in float v_level;  // the patch's largest tessellation level
// RELIEF_SHOW_LEVELS 1: colour by level, blue (1) through green to red (the maximum).
#endif

#if RELIEF_MASK_OVERLAY
// A mask of the terrain pipeline over the ground: 0 at u_mask_range.x, 1 at .y (both log10 with
// RELIEF_MASK_OVERLAY 2), dark blue through cyan and yellow to red.
layout(binding = RELIEF_UNIT_MASK_OVERLAY) uniform sampler2D u_mask;
uniform vec2 u_mask_range;
vec3 mask_ramp(float t) {
  vec3 low = mix(vec3(0.05, 0.1, 0.45), vec3(0.1, 0.8, 0.9), clamp(t * 2.0, 0.0, 1.0));
  vec3 high = mix(vec3(0.95, 0.9, 0.2), vec3(0.85, 0.1, 0.05), clamp(t * 2.0 - 1.0, 0.0, 1.0));
  return t < 0.5 ? low : high;
}
#endif

#if RELIEF_SHADOWS || RELIEF_AMBIENT_OCCLUSION
// The horizon map may have fewer samples than the height map (HorizonMap's stride): its own texel
// centres on the same world points, the last at u_horizon_extent from the origin.
uniform float u_horizon_extent;
vec2 horizon_uv(vec2 world_xz) {
  vec2 size = vec2(textureSize(u_light, 0).xy);
  vec2 t = (world_xz - u_origin) / u_horizon_extent;
  return (t * (size - 1.0) + 0.5) / size;
}
#else
vec2 horizon_uv(vec2 world_xz) { return vec2(0.0); }
#endif

vec3 terrain_normal(vec2 uv) {
  vec2 size = vec2(textureSize(u_heightmap, 0));
  vec2 texel = 1.0 / size;
  float spacing = u_extent / (size.x - 1.0);  // metres between neighbouring samples
  float dhdx = (terrain_height(uv + vec2(texel.x, 0.0)) - terrain_height(uv - vec2(texel.x, 0.0))) / (2.0 * spacing);
  float dhdz = (terrain_height(uv + vec2(0.0, texel.y)) - terrain_height(uv - vec2(0.0, texel.y))) / (2.0 * spacing);
  return normalize(vec3(-dhdx, 1.0, -dhdz));
}

void main() {
#if RELIEF_WIREFRAME
  out_colour = vec4(0.05, 0.05, 0.05, 1.0);
#else
  vec2 uv = heightmap_uv(v_world.xz);
  vec3 normal = terrain_normal(uv);
  // Colour bands follow the unexaggerated height, so the height scale changes relief, not vegetation.
  float height = v_world.y / max(frame.height_scale, 1e-6);
  vec3 albedo = ground_colour(height, normal.y);
#if RELIEF_MASK_OVERLAY
  float mask = texture(u_mask, uv).r;
#if RELIEF_MASK_OVERLAY == 2
  mask = log(max(mask, 1e-30)) * 0.43429448;  // log10
#endif
  float t = clamp((mask - u_mask_range.x) / max(u_mask_range.y - u_mask_range.x, 1e-30), 0.0, 1.0);
  albedo = mix(albedo, albedo_from_display(mask_ramp(t)), 0.85);
#endif
  float diffuse;
  Air air = vertex_air();
  vec3 lit = lit_ground(albedo, normal, air.sun, horizon_light(horizon_uv(v_world.xz), 0.0), diffuse);
#ifdef RELIEF_TESSELLATED
#if RELIEF_SHOW_LEVELS
  lit = mix(lit, level_colour(v_level, frame.max_level, diffuse), 0.6);
#endif
#endif
  out_colour = display(through_air(lit, air), 1.0);
#endif
}
