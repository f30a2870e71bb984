#version 450 core
// One fragment per height-map texel: texel (i, j) is the world point origin + extent * (i, j) / (size - 1),
// the formula of noise::sample_coordinate, so the GPU map equals generate_heightmap_cpu. A layered
// terrain draws one such pass per layer (and per mask), each blending onto the map of the layers before.
// RELIEF_PLANET (set by HeightmapGenerator for planet tiles) makes it a part of a cube face instead, 3D
// noise on the sphere: a compile-time choice, since llvmpipe pays for both sides of a uniform branch.
#include "noise.glsl"
#include "layers.glsl"
#ifndef RELIEF_PLANET
#define RELIEF_PLANET 0
#endif
#ifndef RELIEF_SAMPLE_GRID  // 1: texel i at origin + i * spacing (noise::SampleGrid); 0: a window
#define RELIEF_SAMPLE_GRID 0
#endif

#if RELIEF_PLANET
#include "cube_sphere.glsl"
// The noise is anchored (in double, on the CPU) at the sphere point of the tile's centre, so the shader
// forms only the offset from there: precise to float rounding of the tile's size, not of the radius.
uniform int u_planet_face;          // a cube face of the planet (noise::planet_face)
uniform float u_planet_radius;      // metres
uniform vec3 u_planet_centre;       // the cube point of the centre, where the noise is anchored
uniform float u_planet_centre_texel;  // (size - 1) / 2: the centre in texels, on both axes
uniform float u_planet_uv_spacing;  // face coordinates between texels (a whole face: 2 / (size - 1))
#else
uniform vec2 u_origin;   // texel (0, 0): metres from the noise's anchor (noise::map_anchor)
uniform float u_extent;  // metres from the first to the last texel
uniform float u_inverse_last;  // 1 / (size - 1), computed on the CPU as noise::sample_coordinate does
uniform float u_spacing;  // RELIEF_SAMPLE_GRID: texel i is at origin + i * spacing, exact for tiles
#endif
layout(binding = 2) uniform sampler2D u_below;  // the height of the layers so far (RELIEF_BLEND >= 0)
layout(binding = 3) uniform sampler2D u_mask;   // this layer's blend factor (RELIEF_BLEND == mask)

layout(location = 0) out float out_height;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
#if RELIEF_PLANET
  vec2 duv = (vec2(texel) - u_planet_centre_texel) * u_planet_uv_spacing;
  vec3 step = duv.x * relief_face_right[u_planet_face] + duv.y * relief_face_up[u_planet_face];
  float noise_value = relief_fbm3(relief_sphere_step(u_planet_centre, step) * u_planet_radius);
#else
#if RELIEF_SAMPLE_GRID
  float x = u_origin.x + float(texel.x) * u_spacing;
  float z = u_origin.y + float(texel.y) * u_spacing;
#else
  float x = u_origin.x + (float(texel.x) * u_inverse_last) * u_extent;
  float z = u_origin.y + (float(texel.y) * u_inverse_last) * u_extent;
#endif
  float noise_value = relief_fbm2(vec2(x, z));
#endif
  float value = relief_shape(noise_value);
#if RELIEF_BLEND < 0
  out_height = value;
#elif RELIEF_BLEND == 4
  out_height = relief_blend(texelFetch(u_below, texel, 0).r, value, texelFetch(u_mask, texel, 0).r);
#else
  out_height = relief_blend(texelFetch(u_below, texel, 0).r, value, 0.0);
#endif
}
