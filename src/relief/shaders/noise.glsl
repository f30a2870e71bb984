// Improved Perlin noise and fBm: the GLSL twin of src/relief/noise (perlin.hpp, fbm.cpp). Same tables,
// same gradients, same order of operations in float; tests/gl/test_heightmap_gpu.cpp holds them equal.
// Tables are made on the CPU by make_noise_tables() and bound by render/noise_uniforms.cpp.

// For the z = 0 slice: per lattice cell (x, y) the gradient codes (noise::gradient_code_2d) of its corners
// (x, y), (x+1, y), (x, y+1), (x+1, y+1); 256 x 256 RGBA8I, made by noise::cell_gradient_codes.
layout(binding = 0) uniform isampler2D u_cell_gradients;
// The permutation repeated twice, 512 x 1 R8UI, for 3D noise.
layout(binding = 1) uniform usampler2D u_perm;

// RELIEF_OCTAVES is defined by the program that includes this file (render::NoiseProgramCache): a
// constant trip count lets the compiler unroll the octave loop.
#ifndef RELIEF_OCTAVES
#error "define RELIEF_OCTAVES before including noise.glsl"
#endif
#define RELIEF_MAX_OCTAVES 16
uniform float u_lacunarity;
uniform float u_gain;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_offset;
uniform vec3 u_octave_shift[RELIEF_MAX_OCTAVES];  // octave_shift(seed, k) from fbm.cpp

float relief_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// a + t * (b - a), the reference's lerp; GLSL's mix() rounds differently.
float relief_lerp(float t, float a, float b) { return a + t * (b - a); }

float relief_grad(uint hash, float x, float y, float z) {
  uint h = hash & 15u;
  float u = h < 8u ? x : y;
  float v = h < 4u ? y : (h == 12u || h == 14u ? x : z);
  return ((h & 1u) == 0u ? u : -u) + ((h & 2u) == 0u ? v : -v);
}

// The z = 0 slice of improved noise, equal to noise::perlin2. One fetch brings the four corner gradients
// as codes gx * 4 + gy, decoded without branches.
float relief_perlin2(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  ivec4 code = texelFetch(u_cell_gradients, ivec2(cell) & 255, 0);
  ivec4 gx_int = (code + 1) >> 2;
  vec4 gx = vec4(gx_int);
  vec4 gy = vec4(code - 4 * gx_int);
  float u = relief_fade(f.x);
  float v = relief_fade(f.y);
  float x1 = f.x - 1.0, y1 = f.y - 1.0;
  float n00 = gx.x * f.x + gy.x * f.y;
  float n10 = gx.y * x1 + gy.y * f.y;
  float n01 = gx.z * f.x + gy.z * y1;
  float n11 = gx.w * x1 + gy.w * y1;
  return relief_lerp(v, relief_lerp(u, n00, n10), relief_lerp(u, n01, n11));
}

int relief_perm(int i) { return int(texelFetch(u_perm, ivec2(i, 0), 0).r); }

float relief_perlin3(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 l = ivec3(cell) & 255;
  int A = relief_perm(l.x) + l.y, AA = relief_perm(A) + l.z, AB = relief_perm(A + 1) + l.z;
  int B = relief_perm(l.x + 1) + l.y, BA = relief_perm(B) + l.z, BB = relief_perm(B + 1) + l.z;
  float u = relief_fade(f.x), v = relief_fade(f.y), w = relief_fade(f.z);
  float x = f.x, y = f.y, z = f.z;
  float x00 = relief_lerp(u, relief_grad(uint(relief_perm(AA)), x, y, z), relief_grad(uint(relief_perm(BA)), x - 1.0, y, z));
  float x10 = relief_lerp(u, relief_grad(uint(relief_perm(AB)), x, y - 1.0, z),
                          relief_grad(uint(relief_perm(BB)), x - 1.0, y - 1.0, z));
  float x01 = relief_lerp(u, relief_grad(uint(relief_perm(AA + 1)), x, y, z - 1.0),
                          relief_grad(uint(relief_perm(BA + 1)), x - 1.0, y, z - 1.0));
  float x11 = relief_lerp(u, relief_grad(uint(relief_perm(AB + 1)), x, y - 1.0, z - 1.0),
                          relief_grad(uint(relief_perm(BB + 1)), x - 1.0, y - 1.0, z - 1.0));
  return relief_lerp(w, relief_lerp(v, x00, x10), relief_lerp(v, x01, x11));
}

float relief_fbm2(vec2 world) {
  vec2 p = world * u_frequency;
  float weight = 1.0;
  float sum = 0.0;
  for (int k = 0; k < RELIEF_OCTAVES; ++k) {
    sum += weight * relief_perlin2(p + u_octave_shift[k].xy);
    p *= u_lacunarity;
    weight *= u_gain;
  }
  return u_offset + u_amplitude * sum;
}

float relief_fbm3(vec3 world) {
  vec3 p = world * u_frequency;
  float weight = 1.0;
  float sum = 0.0;
  for (int k = 0; k < RELIEF_OCTAVES; ++k) {
    sum += weight * relief_perlin3(p + u_octave_shift[k]);
    p *= u_lacunarity;
    weight *= u_gain;
  }
  return u_offset + u_amplitude * sum;
}
