#version 450 core
// A tiled surface's pixels: normals from the tile's samples (its apron covers the edges), the ground
// colours of ground.glsl, water where the ground is below sea level (RELIEF_WATER 1), fog towards the
// horizon; RELIEF_SHOW_LEVELS 1 tints by tessellation level. The sphere adds the planet's shading
// (planet_shading.glsl: polar ice, night side, the atmosphere's rim).
#include "lighting.glsl"
#include "ground.glsl"
#include "surface_common.glsl"
#include "air_in.glsl"
#include "tree_shadows.glsl"
#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
#include "planet_shading.glsl"
#endif

in vec3 v_relative;
in vec3 v_tile;
in float v_ground;
in float v_level;
#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
in vec3 v_up;
in vec3 v_tangent_u;
in vec3 v_tangent_v;
#else
flat in float v_spacing;
#endif
out vec4 out_colour;

// The material's inputs at this pixel (ground.glsl); `spacing` the metres between the tile's samples.
GroundPoint surface_ground(vec3 normal, vec3 up, float spacing) {
  GroundPoint ground;
  ground.position = v_relative + frame.detail_origin;
  ground.height = v_ground;
  ground.normal = normal;
  ground.up = up;
#if RELIEF_MATERIALS
  ground.exposure = tile_height_over_neighbours(v_tile) / spacing;
#else
  ground.exposure = 0.0;
#endif
  ground.masks = vec4(0.0);
  ground.footprint = length(fwidth(v_relative));
  return ground;
}

void main() {
#if RELIEF_WIREFRAME
  out_colour = vec4(0.05, 0.05, 0.05, 1.0);
#else
  float diffuse = 1.0;
  Air air = vertex_air();
#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
  // The normal per pixel from the tile's neighbouring samples and the sphere's tangents: the surface is
  // up * height over the tangent plane.
  vec3 up = normalize(v_up);
  vec2 rise = tile_height_step(v_tile) * frame.height_scale;
  vec3 normal = normalize(cross(v_tangent_u + up * rise.x, v_tangent_v + up * rise.y));
  if (dot(normal, up) < 0.0) normal = -normal;
  GroundPoint ground = surface_ground(normal, up, length(v_tangent_u));
  vec3 colour = planet_colour(ground, v_relative, air.sun, horizon_light(v_tile.xy, v_tile.z));
  diffuse = max(dot(normal, frame.sun_direction), 0.0);
#else
  vec2 slope = tile_height_step(v_tile) / v_spacing;
  vec3 normal = normalize(vec3(-slope.x * frame.height_scale, 1.0, -slope.y * frame.height_scale));
  vec3 colour;
#if RELIEF_WATER
  if (v_ground < frame.sea_level) {
    // Water: coloured by depth, Fresnel reflection of the sky (as water.frag.glsl).
    float depth = frame.sea_level - v_ground;
    vec3 body = mix(vec3(0.10, 0.42, 0.46), vec3(0.02, 0.10, 0.22), 1.0 - exp(-depth / 40.0));
    colour = water_surface(body, normalize(-v_relative), vec3(0.0, 1.0, 0.0), air.sun);
  } else
#endif
  {
    SurfaceLight light = horizon_light(v_tile.xy, v_tile.z);
    light.sun *= tree_shadow(v_relative);
    colour = lit_ground(ground_albedo(surface_ground(normal, vec3(0.0, 1.0, 0.0), v_spacing)), normal, air.sun,
                        light, diffuse);
  }
#endif
#if RELIEF_SHOW_LEVELS
  colour = mix(colour, level_colour(v_level, frame.max_level, diffuse), 0.6);
#endif
  out_colour = display(through_air(colour, air), 1.0);
#endif
}
