#version 450 core
// Per-pixel normals by central differences of the height map in world units, Lambert diffuse plus
// ambient, and a colour by height and slope.
#include "terrain_common.glsl"

#include "ground.glsl"
#include "air_in.glsl"
#include "tree_shadows.glsl"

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

#if RELIEF_GROUND_MASKS
// The terrain pipeline's masks for the materials (TerrainScene::update_ground_masks): sediment, wetness,
// scree and water depth, each stored as x / (x + k); decoded back to metres (wetness as it is).
layout(binding = RELIEF_UNIT_GROUND_MASKS) uniform sampler2D u_ground_masks;
vec4 ground_masks(vec2 uv) {
  vec4 stored = min(texture(u_ground_masks, uv), vec4(254.0 / 255.0));
  vec4 k = vec4(0.5, 0.0, 0.3, 1.0);
  return vec4(k.x, 1.0, k.z, k.w) * stored / mix(vec4(1.0), vec4(1.0) - stored, vec4(1.0, 0.0, 1.0, 1.0));
}
#else
vec4 ground_masks(vec2 uv) { return vec4(0.0); }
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

// The normal (xyz) by central differences and, in w, the exposure of ground.glsl's GroundPoint: the
// height over the four neighbours' mean, over their spacing (unexaggerated).
vec4 terrain_relief(vec2 uv) {
  vec2 size = vec2(textureSize(u_heightmap, 0));
  vec2 texel = 1.0 / size;
  float spacing = u_extent / (size.x - 1.0);  // metres between neighbouring samples
  float east = terrain_height(uv + vec2(texel.x, 0.0)), west = terrain_height(uv - vec2(texel.x, 0.0));
  float south = terrain_height(uv + vec2(0.0, texel.y)), north = terrain_height(uv - vec2(0.0, texel.y));
  vec3 normal = normalize(vec3(-(east - west) / (2.0 * spacing), 1.0, -(south - north) / (2.0 * spacing)));
#if RELIEF_MATERIALS
  float exposure = (terrain_height(uv) - 0.25 * (east + west + south + north)) / (spacing * max(frame.height_scale, 1e-6));
#else
  float exposure = 0.0;
#endif
  return vec4(normal, exposure);
}

void main() {
#if RELIEF_WIREFRAME
  out_colour = vec4(0.05, 0.05, 0.05, 1.0);
#else
  vec2 uv = heightmap_uv(v_world.xz);
  vec4 relief = terrain_relief(uv);
  vec3 normal = relief.xyz;
  // Materials follow the unexaggerated height, so the height scale changes relief, not vegetation.
  GroundPoint ground;
  ground.position = v_world;
  ground.height = v_world.y / max(frame.height_scale, 1e-6);
  ground.normal = normal;
  ground.up = vec3(0.0, 1.0, 0.0);
  ground.exposure = relief.w;
  ground.masks = ground_masks(uv);
  ground.footprint = length(fwidth(v_world));
  vec3 albedo = ground_albedo(ground);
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
  SurfaceLight light = horizon_light(horizon_uv(v_world.xz), 0.0);
  light.sun *= tree_shadow(v_world - frame.eye);
  vec3 lit = lit_ground(albedo, normal, air.sun, light, diffuse);
#if RELIEF_GROUND_MASKS
  // Rivers and lakes of the hydraulic stage: its water over the ground, coloured by depth and
  // reflecting the sky as the sea does; films thinner than a few centimetres only wet the ground.
  float river = smoothstep(0.05, 0.5, ground.masks.w);
  if (river > 0.0) {
    vec3 body = mix(vec3(0.12, 0.38, 0.36), vec3(0.03, 0.12, 0.20), 1.0 - exp(-ground.masks.w / 3.0));
    lit = mix(lit, water_surface(body, normalize(frame.eye - v_world), vec3(0.0, 1.0, 0.0), air.sun), river);
  }
#endif
#ifdef RELIEF_TESSELLATED
#if RELIEF_SHOW_LEVELS
  lit = mix(lit, level_colour(v_level, frame.max_level, diffuse), 0.6);
#endif
#endif
  out_colour = display(through_air(lit, air), 1.0);
#endif
}
