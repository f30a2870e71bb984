// Improved Perlin noise and fBm: the GLSL twin of src/relief/noise (perlin.hpp, fbm.cpp). Same tables,
// same gradients, same order of operations in float; tests/gl/test_heightmap_gpu.cpp holds them equal.
// Tables are made on the CPU by make_noise_tables() and bound by render/noise_uniforms.cpp.

// For the z = 0 slice: per lattice cell (x, y), at y * 256 + x, the gradients of its corners (x, y),
// (x+1, y), (x, y+1), (x+1, y+1) as two-bit fields of one word (noise::cell_gradient_fields). A storage
// buffer, not a texture: llvmpipe reads a buffer word in a fraction of a texel fetch's instructions (no
// format conversion, no wrap), and a signed field extraction is the whole decoding (measured on
// llvmpipe, 1024² 8-octave fBm: 18.0 ms with an RGBA8I texture of codes, 15.3 with the buffer).
#include "bindings.glsl"
layout(std430, binding = RELIEF_BUFFER_CELL_GRADIENTS) readonly buffer ReliefCellGradients { int relief_cell_gradients[]; };
// The permutation repeated twice, 512 x 1 R8UI, for 3D noise.
layout(binding = RELIEF_UNIT_PERMUTATION) uniform usampler2D u_perm;

// RELIEF_OCTAVES is defined by the program that includes this file (render::NoiseProgramCache): a
// constant trip count lets the compiler unroll the octave loop.
#ifndef RELIEF_OCTAVES
#error "define RELIEF_OCTAVES before including noise.glsl"
#endif
#ifndef RELIEF_FRACTAL
#define RELIEF_FRACTAL 0
#endif
#ifndef RELIEF_BASIS
#error "define RELIEF_BASIS (0 perlin, 1 value, 2 simplex, 3 worley) before including noise.glsl"
#endif
#ifndef RELIEF_PERIODIC
#define RELIEF_PERIODIC 0
#endif
#ifndef RELIEF_CELLULAR_DISTANCE  // worley: 0 euclidean, 1 manhattan, 2 chebyshev
#define RELIEF_CELLULAR_DISTANCE 0
#endif
#ifndef RELIEF_CELLULAR_RETURN  // worley: 0 F1, 1 F2, 2 F2 - F1
#define RELIEF_CELLULAR_RETURN 0
#endif
#define RELIEF_MAX_OCTAVES 16

#include "hash.glsl"

uniform uint u_seed_key;          // noise::seed_key(seed), for the hashed bases
uniform float u_jitter;           // worley: feature point spread in its cell, [0, 1]
uniform float u_ridge_offset;     // ridged, hybrid, hetero: Musgrave's offset
uniform float u_ridge_gain;       // ridged: Musgrave's gain
uniform float u_lacunarity;
uniform float u_gain;
uniform float u_frequency;
uniform float u_amplitude;
uniform float u_offset;
// Octave k's anchor (noise::OctaveAnchor, fbm.hpp): the noise-space point of the pass's world anchor,
// reduced on the CPU in double to an exact lattice cell (wrapped like int addition, or modulo the
// period) and a fraction; the shader only adds the small local offset to the fraction. Simplex's are
// in its skewed lattice.
uniform ivec3 u_octave_cell[RELIEF_MAX_OCTAVES];
uniform vec3 u_octave_fraction[RELIEF_MAX_OCTAVES];
uniform float u_last_octave_weight;               // noise::last_octave_weight: fractional octave counts
uniform int u_octave_period[RELIEF_MAX_OCTAVES];  // noise::octave_period (RELIEF_PERIODIC only)

// The lattice period of the octave being evaluated (noise::wrap_lattice); set by the octave loops.
int relief_period = 0;

// c modulo relief_period in [0, period): GLSL leaves % undefined for negative operands, so negative c
// is folded with non-negative ones only.
int relief_wrap(int c) {
#if RELIEF_PERIODIC
  int p = relief_period;
  return c >= 0 ? c % p : p - 1 - ((-c - 1) % p);
#else
  return c;
#endif
}
ivec2 relief_wrap(ivec2 c) { return ivec2(relief_wrap(c.x), relief_wrap(c.y)); }
ivec3 relief_wrap(ivec3 c) { return ivec3(relief_wrap(c.x), relief_wrap(c.y), relief_wrap(c.z)); }

// Derivative of relief_fade (noise::fade_derivative).
float relief_fade_derivative(float t) { return 30.0 * t * t * (t * (t - 2.0) + 1.0); }

float relief_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// a + t * (b - a), the reference's lerp; GLSL's mix() rounds differently.
float relief_lerp(float t, float a, float b) { return a + t * (b - a); }

float relief_grad(uint hash, float x, float y, float z) {
  uint h = hash & 15u;
  float u = h < 8u ? x : y;
  float v = h < 4u ? y : (h == 12u || h == 14u ? x : z);
  return ((h & 1u) == 0u ? u : -u) + ((h & 2u) == 0u ? v : -v);
}

// The gradients (gx, gy) of the four corners of a cell: one word of the cell, or with a period the
// first corner's fields of each wrapped corner's own word.
int relief_cell_word(ivec2 cell) { return relief_cell_gradients[((cell.y & 255) << 8) | (cell.x & 255)]; }
void relief_corner_gradients(ivec2 cell, out vec4 gx, out vec4 gy) {
#if RELIEF_PERIODIC
  ivec2 c0 = relief_wrap(cell), c1 = relief_wrap(cell + 1);
  ivec4 words = ivec4(relief_cell_word(c0), relief_cell_word(ivec2(c1.x, c0.y)), relief_cell_word(ivec2(c0.x, c1.y)),
                      relief_cell_word(c1));
  gx = vec4((words << 30) >> 30);
  gy = vec4((words << 28) >> 30);
#else
  ivec4 word = ivec4(relief_cell_word(cell));
  gx = vec4((word << ivec4(30, 26, 22, 18)) >> 30);
  gy = vec4((word << ivec4(28, 24, 20, 16)) >> 30);
#endif
}

// The z = 0 slice of improved noise, equal to noise::perlin2.
// Every basis takes its point as a lattice cell `base` plus a small offset `p` (noise::LatticePoint2).
float relief_perlin2(ivec2 base, vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  vec4 gx, gy;
  relief_corner_gradients(base + ivec2(cell), gx, gy);
  float u = relief_fade(f.x);
  float v = relief_fade(f.y);
  float x1 = f.x - 1.0, y1 = f.y - 1.0;
  float n00 = gx.x * f.x + gy.x * f.y;
  float n10 = gx.y * x1 + gy.y * f.y;
  float n01 = gx.z * f.x + gy.z * y1;
  float n11 = gx.w * x1 + gy.w * y1;
  return relief_lerp(v, relief_lerp(u, n00, n10), relief_lerp(u, n01, n11));
}

// noise::perlin2_derivative: (value, d/dx, d/dy).
vec3 relief_perlin2_derivative(ivec2 base, vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  vec4 gx, gy;
  relief_corner_gradients(base + ivec2(cell), gx, gy);
  float u = relief_fade(f.x);
  float v = relief_fade(f.y);
  float x1 = f.x - 1.0, y1 = f.y - 1.0;
  float n00 = gx.x * f.x + gy.x * f.y;
  float n10 = gx.y * x1 + gy.y * f.y;
  float n01 = gx.z * f.x + gy.z * y1;
  float n11 = gx.w * x1 + gy.w * y1;
  float near = relief_lerp(u, n00, n10), far = relief_lerp(u, n01, n11);
  float du = relief_fade_derivative(f.x), dv = relief_fade_derivative(f.y);
  float dx = relief_lerp(v, du * (n10 - n00) + relief_lerp(u, gx.x, gx.y), du * (n11 - n01) + relief_lerp(u, gx.z, gx.w));
  float dy = dv * (far - near) + relief_lerp(v, relief_lerp(u, gy.x, gy.y), relief_lerp(u, gy.z, gy.w));
  return vec3(relief_lerp(v, near, far), dx, dy);
}

int relief_perm(int i) { return int(texelFetch(u_perm, ivec2(i, 0), 0).r); }

int relief_perm_hash3(ivec3 c) {
  c &= 255;
  return relief_perm(relief_perm(relief_perm(c.x) + c.y) + c.z);
}

// noise::perlin3_derivative: (value, gradient), from per-corner hashes of the wrapped lattice.
vec4 relief_perlin3_derivative(ivec3 base, vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = base + ivec3(cell);
  float n[8];
  vec3 g[8];
  for (int k = 0; k < 8; ++k) {
    ivec3 corner = ivec3(k & 1, (k >> 1) & 1, k >> 2);
    uint h = uint(relief_perm_hash3(relief_wrap(c + corner)));
    n[k] = relief_grad(h, f.x - float(corner.x), f.y - float(corner.y), f.z - float(corner.z));
    g[k] = vec3(relief_grad(h, 1.0, 0.0, 0.0), relief_grad(h, 0.0, 1.0, 0.0), relief_grad(h, 0.0, 0.0, 1.0));
  }
  float u = relief_fade(f.x), v = relief_fade(f.y), w = relief_fade(f.z);
  float x00 = relief_lerp(u, n[0], n[1]), x10 = relief_lerp(u, n[2], n[3]);
  float x01 = relief_lerp(u, n[4], n[5]), x11 = relief_lerp(u, n[6], n[7]);
  float near = relief_lerp(v, x00, x10), far = relief_lerp(v, x01, x11);
  vec3 blend;
  for (int a = 0; a < 3; ++a) {
    blend[a] = relief_lerp(w, relief_lerp(v, relief_lerp(u, g[0][a], g[1][a]), relief_lerp(u, g[2][a], g[3][a])),
                           relief_lerp(v, relief_lerp(u, g[4][a], g[5][a]), relief_lerp(u, g[6][a], g[7][a])));
  }
  float du = relief_fade_derivative(f.x), dv = relief_fade_derivative(f.y), dw = relief_fade_derivative(f.z);
  float dx = du * relief_lerp(w, relief_lerp(v, n[1] - n[0], n[3] - n[2]), relief_lerp(v, n[5] - n[4], n[7] - n[6])) + blend.x;
  float dy = dv * relief_lerp(w, x10 - x00, x11 - x01) + blend.y;
  float dz = dw * (far - near) + blend.z;
  return vec4(relief_lerp(w, near, far), dx, dy, dz);
}

float relief_perlin3(ivec3 base, vec3 p) {
#if RELIEF_PERIODIC
  return relief_perlin3_derivative(base, p).x;
#endif
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 l = (base + ivec3(cell)) & 255;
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

// Value noise: noise::value2 / value3 and their derivatives.
float relief_value_at(ivec2 c) { return relief_hash_to_signed_float(relief_lattice_hash(u_seed_key, relief_wrap(c))); }
float relief_value_at(ivec3 c) { return relief_hash_to_signed_float(relief_lattice_hash(u_seed_key, relief_wrap(c))); }

float relief_value2(ivec2 base, vec2 p) {
  vec2 cell = floor(p);
  ivec2 c = base + ivec2(cell);
  float u = relief_fade(p.x - cell.x), v = relief_fade(p.y - cell.y);
  float v00 = relief_value_at(c), v10 = relief_value_at(c + ivec2(1, 0));
  float v01 = relief_value_at(c + ivec2(0, 1)), v11 = relief_value_at(c + ivec2(1, 1));
  return relief_lerp(v, relief_lerp(u, v00, v10), relief_lerp(u, v01, v11));
}

vec3 relief_value2_derivative(ivec2 base, vec2 p) {
  vec2 cell = floor(p);
  ivec2 c = base + ivec2(cell);
  vec2 t = p - cell;
  float u = relief_fade(t.x), v = relief_fade(t.y);
  float v00 = relief_value_at(c), v10 = relief_value_at(c + ivec2(1, 0));
  float v01 = relief_value_at(c + ivec2(0, 1)), v11 = relief_value_at(c + ivec2(1, 1));
  float near = relief_lerp(u, v00, v10), far = relief_lerp(u, v01, v11);
  return vec3(relief_lerp(v, near, far), relief_fade_derivative(t.x) * relief_lerp(v, v10 - v00, v11 - v01),
              relief_fade_derivative(t.y) * (far - near));
}

vec4 relief_value3_derivative(ivec3 base, vec3 p) {
  vec3 cell = floor(p);
  ivec3 c = base + ivec3(cell);
  vec3 t = p - cell;
  float u = relief_fade(t.x), v = relief_fade(t.y), w = relief_fade(t.z);
  float c000 = relief_value_at(c), c100 = relief_value_at(c + ivec3(1, 0, 0));
  float c010 = relief_value_at(c + ivec3(0, 1, 0)), c110 = relief_value_at(c + ivec3(1, 1, 0));
  float c001 = relief_value_at(c + ivec3(0, 0, 1)), c101 = relief_value_at(c + ivec3(1, 0, 1));
  float c011 = relief_value_at(c + ivec3(0, 1, 1)), c111 = relief_value_at(c + ivec3(1, 1, 1));
  float x00 = relief_lerp(u, c000, c100), x10 = relief_lerp(u, c010, c110);
  float x01 = relief_lerp(u, c001, c101), x11 = relief_lerp(u, c011, c111);
  float near = relief_lerp(v, x00, x10), far = relief_lerp(v, x01, x11);
  float dx = relief_fade_derivative(t.x) * relief_lerp(w, relief_lerp(v, c100 - c000, c110 - c010), relief_lerp(v, c101 - c001, c111 - c011));
  float dy = relief_fade_derivative(t.y) * relief_lerp(w, x10 - x00, x11 - x01);
  return vec4(relief_lerp(w, near, far), dx, dy, relief_fade_derivative(t.z) * (far - near));
}

float relief_value3(ivec3 base, vec3 p) { return relief_value3_derivative(base, p).x; }

// Simplex noise: noise::simplex2 / simplex3 with their derivatives. The plain versions take .x; the
// compiler drops the unused gradient arithmetic.
vec2 relief_simplex_gradient2(uint h) {
  uint g = h & 7u;
  float gx = g < 4u ? (((g & 1u) != 0u) ? -1.0 : 1.0) : (g < 6u ? (((g & 1u) != 0u) ? -1.0 : 1.0) : 0.0);
  float gy = g < 4u ? (((g & 2u) != 0u) ? -1.0 : 1.0) : (g < 6u ? 0.0 : (((g & 1u) != 0u) ? -1.0 : 1.0));
  return vec2(gx, gy);
}

// Adds r^4 (g . d) and its gradient r^4 g - 8 r^3 (g . d) d for one corner at offset d.
void relief_simplex_corner2(inout vec3 sum, vec2 d, ivec2 lattice) {
  float r = 0.5 - d.x * d.x - d.y * d.y;
  if (r <= 0.0) return;
  vec2 g = relief_simplex_gradient2(relief_lattice_hash(u_seed_key, lattice));
  float gd = g.x * d.x + g.y * d.y;
  float r2 = r * r;
  float r4 = r2 * r2;
  float k = -8.0 * r2 * r * gd;
  sum += vec3(r4 * gd, r4 * g.x + k * d.x, r4 * g.y + k * d.y);
}

const float relief_simplex_skew2 = 0.366025403784;
const float relief_simplex_skew3 = 1.0 / 3.0;

// `p` is in the skewed lattice (noise::simplex2_skewed_derivative): cell `base` plus a skewed offset.
vec3 relief_simplex2_derivative(ivec2 base, vec2 p) {
  const float unskew = 0.211324865405;
  vec2 fs = floor(p);
  int i = base.x + int(fs.x), j = base.y + int(fs.y);
  float sx = p.x - fs.x, sy = p.y - fs.y;
  float t = (sx + sy) * unskew;
  float x0 = sx - t, y0 = sy - t;
  int i1 = x0 > y0 ? 1 : 0, j1 = 1 - i1;
  vec2 d1 = vec2(x0 - float(i1) + unskew, y0 - float(j1) + unskew);
  vec2 d2 = vec2(x0 - 1.0 + 2.0 * unskew, y0 - 1.0 + 2.0 * unskew);
  vec3 sum = vec3(0.0);
  relief_simplex_corner2(sum, vec2(x0, y0), ivec2(i, j));
  relief_simplex_corner2(sum, d1, ivec2(i + i1, j + j1));
  relief_simplex_corner2(sum, d2, ivec2(i + 1, j + 1));
  return 70.0 * sum;
}

float relief_simplex2(ivec2 base, vec2 p) { return relief_simplex2_derivative(base, p).x; }

void relief_simplex_corner3(inout vec4 sum, vec3 d, ivec3 lattice) {
  float r = 0.5 - d.x * d.x - d.y * d.y - d.z * d.z;
  if (r <= 0.0) return;
  uint h = relief_lattice_hash(u_seed_key, lattice) & 15u;
  vec3 g = vec3(relief_grad(h, 1.0, 0.0, 0.0), relief_grad(h, 0.0, 1.0, 0.0), relief_grad(h, 0.0, 0.0, 1.0));
  float gd = relief_grad(h, d.x, d.y, d.z);
  float r2 = r * r;
  float r4 = r2 * r2;
  float k = -8.0 * r2 * r * gd;
  sum += vec4(r4 * gd, r4 * g.x + k * d.x, r4 * g.y + k * d.y, r4 * g.z + k * d.z);
}

vec4 relief_simplex3_derivative(ivec3 base, vec3 p) {
  const float unskew = 1.0 / 6.0;
  vec3 fs = floor(p);
  ivec3 c = base + ivec3(fs);
  vec3 sp = p - fs;
  float t = (sp.x + sp.y + sp.z) * unskew;
  vec3 d0 = vec3(sp.x - t, sp.y - t, sp.z - t);
  ivec3 o1, o2;
  if (d0.x >= d0.y) {
    if (d0.y >= d0.z) { o1 = ivec3(1, 0, 0); o2 = ivec3(1, 1, 0); }
    else if (d0.x >= d0.z) { o1 = ivec3(1, 0, 0); o2 = ivec3(1, 0, 1); }
    else { o1 = ivec3(0, 0, 1); o2 = ivec3(1, 0, 1); }
  } else {
    if (d0.y < d0.z) { o1 = ivec3(0, 0, 1); o2 = ivec3(0, 1, 1); }
    else if (d0.x < d0.z) { o1 = ivec3(0, 1, 0); o2 = ivec3(0, 1, 1); }
    else { o1 = ivec3(0, 1, 0); o2 = ivec3(1, 1, 0); }
  }
  vec3 d1 = vec3(d0.x - float(o1.x) + unskew, d0.y - float(o1.y) + unskew, d0.z - float(o1.z) + unskew);
  vec3 d2 = vec3(d0.x - float(o2.x) + 2.0 * unskew, d0.y - float(o2.y) + 2.0 * unskew, d0.z - float(o2.z) + 2.0 * unskew);
  vec3 d3 = vec3(d0.x - 1.0 + 3.0 * unskew, d0.y - 1.0 + 3.0 * unskew, d0.z - 1.0 + 3.0 * unskew);
  vec4 sum = vec4(0.0);
  relief_simplex_corner3(sum, d0, c);
  relief_simplex_corner3(sum, d1, c + o1);
  relief_simplex_corner3(sum, d2, c + o2);
  relief_simplex_corner3(sum, d3, c + ivec3(1));
  return 76.0 * sum;
}

float relief_simplex3(ivec3 base, vec3 p) { return relief_simplex3_derivative(base, p).x; }
// At an unskewed point near the origin (noise::simplex3): the solid textures of materials.glsl.
float relief_simplex3(vec3 p) {
  float s = (p.x + p.y + p.z) * relief_simplex_skew3;
  return relief_simplex3(ivec3(0), vec3(p.x + s, p.y + s, p.z + s));
}

// Worley noise: noise::cellular2 / cellular3.
float relief_cell_distance(vec3 d) {
#if RELIEF_CELLULAR_DISTANCE == 1
  return abs(d.x) + abs(d.y) + abs(d.z);
#elif RELIEF_CELLULAR_DISTANCE == 2
  return max(max(abs(d.x), abs(d.y)), abs(d.z));
#else
  return d.x * d.x + d.y * d.y + d.z * d.z;
#endif
}

float relief_cellular_result(float f1, float f2) {
#if RELIEF_CELLULAR_DISTANCE == 0
  f1 = sqrt(f1);
  f2 = sqrt(f2);
#endif
#if RELIEF_CELLULAR_RETURN == 1
  return f2;
#elif RELIEF_CELLULAR_RETURN == 2
  return f2 - f1;
#else
  return f1;
#endif
}

float relief_feature_offset(uint h) { return 0.5 + u_jitter * (relief_hash_to_unit_float(h) - 0.5); }

float relief_cellular2(ivec2 base, vec2 p) {
  vec2 cell = floor(p);
  ivec2 c = base + ivec2(cell);
  vec2 f = p - cell;
  float f1 = 1e30, f2 = 1e30;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      uint h = relief_lattice_hash(u_seed_key, relief_wrap(c + ivec2(dx, dy)));
      float ox = float(dx) + relief_feature_offset(h) - f.x;
      float oy = float(dy) + relief_feature_offset(relief_hash_u32(h)) - f.y;
      float d = relief_cell_distance(vec3(ox, oy, 0.0));
      f2 = min(f2, max(f1, d));
      f1 = min(f1, d);
    }
  }
  return relief_cellular_result(f1, f2);
}

float relief_cellular3(ivec3 base, vec3 p) {
  vec3 cell = floor(p);
  ivec3 c = base + ivec3(cell);
  vec3 f = p - cell;
  float f1 = 1e30, f2 = 1e30;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        uint h = relief_lattice_hash(u_seed_key, relief_wrap(c + ivec3(dx, dy, dz)));
        uint h2 = relief_hash_u32(h);
        float ox = float(dx) + relief_feature_offset(h) - f.x;
        float oy = float(dy) + relief_feature_offset(h2) - f.y;
        float oz = float(dz) + relief_feature_offset(relief_hash_u32(h2)) - f.z;
        float d = relief_cell_distance(vec3(ox, oy, oz));
        f2 = min(f2, max(f1, d));
        f1 = min(f1, d);
      }
    }
  }
  return relief_cellular_result(f1, f2);
}

// At a point near the origin (noise::cellular3 at cell 0): the solid textures of materials.glsl.
float relief_cellular3(vec3 p) { return relief_cellular3(ivec3(0), p); }

// Octave k's basis (chosen at compile time by RELIEF_BASIS, noise::Basis order) at the local noise-space
// offset d from the octave's anchor: noise::Fbm::basis. The offset's whole cells move the cell and only
// its exact fraction is added to the anchor's (split_offset in fbm.cpp). Simplex skews the offset (its
// anchor is skewed).
float relief_basis2(int k, vec2 d) {
  ivec2 base = u_octave_cell[k].xy;
#if RELIEF_BASIS == 2
  float s = (d.x + d.y) * relief_simplex_skew2;
  return relief_simplex2(base, vec2(u_octave_fraction[k].x + (d.x + s), u_octave_fraction[k].y + (d.y + s)));
#else
  vec2 whole = floor(d);
  base += ivec2(whole);
  vec2 p = vec2(u_octave_fraction[k].x + (d.x - whole.x), u_octave_fraction[k].y + (d.y - whole.y));
#if RELIEF_BASIS == 1
  return relief_value2(base, p);
#elif RELIEF_BASIS == 3
  return relief_cellular2(base, p);
#else
  return relief_perlin2(base, p);
#endif
#endif
}

float relief_basis3(int k, vec3 d) {
  ivec3 base = u_octave_cell[k];
#if RELIEF_BASIS == 2
  float s = (d.x + d.y + d.z) * relief_simplex_skew3;
  return relief_simplex3(base, vec3(u_octave_fraction[k].x + (d.x + s), u_octave_fraction[k].y + (d.y + s),
                                    u_octave_fraction[k].z + (d.z + s)));
#else
  vec3 whole = floor(d);
  base += ivec3(whole);
  vec3 p = vec3(u_octave_fraction[k].x + (d.x - whole.x), u_octave_fraction[k].y + (d.y - whole.y),
                u_octave_fraction[k].z + (d.z - whole.z));
#if RELIEF_BASIS == 1
  return relief_value3(base, p);
#elif RELIEF_BASIS == 3
  return relief_cellular3(base, p);
#else
  return relief_perlin3(base, p);
#endif
#endif
}

// The basis with its gradient (noise::Fbm::basis_derivative); worley has none.
vec3 relief_basis2_derivative(int k, vec2 d) {
  ivec2 base = u_octave_cell[k].xy;
#if RELIEF_BASIS == 2
  float s = (d.x + d.y) * relief_simplex_skew2;
  return relief_simplex2_derivative(base, vec2(u_octave_fraction[k].x + (d.x + s), u_octave_fraction[k].y + (d.y + s)));
#else
  vec2 whole = floor(d);
  base += ivec2(whole);
  vec2 p = vec2(u_octave_fraction[k].x + (d.x - whole.x), u_octave_fraction[k].y + (d.y - whole.y));
#if RELIEF_BASIS == 1
  return relief_value2_derivative(base, p);
#else
  return relief_perlin2_derivative(base, p);
#endif
#endif
}

vec4 relief_basis3_derivative(int k, vec3 d) {
  ivec3 base = u_octave_cell[k];
#if RELIEF_BASIS == 2
  float s = (d.x + d.y + d.z) * relief_simplex_skew3;
  return relief_simplex3_derivative(base, vec3(u_octave_fraction[k].x + (d.x + s), u_octave_fraction[k].y + (d.y + s),
                                               u_octave_fraction[k].z + (d.z + s)));
#else
  vec3 whole = floor(d);
  base += ivec3(whole);
  vec3 p = vec3(u_octave_fraction[k].x + (d.x - whole.x), u_octave_fraction[k].y + (d.y - whole.y),
                u_octave_fraction[k].z + (d.z - whole.z));
#if RELIEF_BASIS == 1
  return relief_value3_derivative(base, p);
#else
  return relief_perlin3_derivative(base, p);
#endif
#endif
}

// The octave combination of noise::Fractal, chosen at compile time by RELIEF_FRACTAL (enum order):
// the same operations in the same order as combine_octaves in fbm.cpp.
float relief_fade_in(int k) { return k == RELIEF_OCTAVES - 1 ? u_last_octave_weight : 1.0; }

float relief_combine(float n[RELIEF_OCTAVES]) {
  float weight = 1.0;
  float sum = 0.0;
#if RELIEF_FRACTAL == 1
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) sum += weight * abs(n[k]) * relief_fade_in(k);
#elif RELIEF_FRACTAL == 2
  float previous = 1.0;
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) {
    float signal = u_ridge_offset - abs(n[k]);
    signal *= signal;
    if (k > 0) signal *= clamp(previous * u_ridge_gain, 0.0, 1.0);
    sum += weight * signal * relief_fade_in(k);
    previous = signal;
  }
#elif RELIEF_FRACTAL == 3
  float running = 1.0;
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) {
    float signal = (n[k] + u_ridge_offset) * weight;
    if (k == 0) {
      sum = signal;
      running = signal;
    } else {
      running = min(running, 1.0);
      sum += running * signal * relief_fade_in(k);
      running *= signal;
    }
  }
#elif RELIEF_FRACTAL == 4
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) {
    if (k == 0) {
      sum = u_ridge_offset + n[0];
    } else {
      sum += (n[k] + u_ridge_offset) * weight * sum * relief_fade_in(k);
    }
  }
#else
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) sum += weight * n[k] * relief_fade_in(k);
#endif
  return u_offset + u_amplitude * sum;
}

// The warp fractal (noise::Fractal::warp): the plain octave sum and the displaced domain, as
// Fbm::octave_sum and Fbm::at do it.
uniform float u_warp_strength;
// The warp field's octave count and level count are compile-time constants too (set by
// NoiseProgramCache for the warp fractal), so its loops unroll like the main one.
#ifndef RELIEF_WARP_OCTAVES
#define RELIEF_WARP_OCTAVES 1
#endif
#ifndef RELIEF_WARP_LEVELS
#define RELIEF_WARP_LEVELS 1
#endif
const vec3 relief_warp_a = vec3(5.2, 1.3, 2.9);
const vec3 relief_warp_b = vec3(1.7, 9.2, 4.1);
const vec3 relief_warp_c = vec3(8.3, 2.8, 6.5);

float relief_octave_sum2(vec2 p) {
  float weight = 1.0, sum = 0.0;
  for (int k = 0; k < RELIEF_WARP_OCTAVES; ++k) {
    relief_period = u_octave_period[k];
    sum += weight * relief_basis2(k, p);
    p *= u_lacunarity;
    weight *= u_gain;
  }
  return sum;
}

float relief_octave_sum3(vec3 p) {
  float weight = 1.0, sum = 0.0;
  for (int k = 0; k < RELIEF_WARP_OCTAVES; ++k) {
    relief_period = u_octave_period[k];
    sum += weight * relief_basis3(k, p);
    p *= u_lacunarity;
    weight *= u_gain;
  }
  return sum;
}

vec2 relief_warp2(vec2 p) {
  float s = u_warp_strength;
  vec2 q = vec2(relief_octave_sum2(p), relief_octave_sum2(vec2(p.x + relief_warp_a.x, p.y + relief_warp_a.y)));
  vec2 w = vec2(p.x + s * q.x, p.y + s * q.y);
  if (RELIEF_WARP_LEVELS == 2) {
    vec2 r = vec2(relief_octave_sum2(vec2(w.x + relief_warp_b.x, w.y + relief_warp_b.y)),
                  relief_octave_sum2(vec2(w.x + relief_warp_c.x, w.y + relief_warp_c.y)));
    w = vec2(p.x + s * r.x, p.y + s * r.y);
  }
  return w;
}

vec3 relief_warp3(vec3 p) {
  float s = u_warp_strength;
  vec3 q = vec3(relief_octave_sum3(p), relief_octave_sum3(p + relief_warp_a), relief_octave_sum3(p + relief_warp_b));
  vec3 w = vec3(p.x + s * q.x, p.y + s * q.y, p.z + s * q.z);
  if (RELIEF_WARP_LEVELS == 2) {
    vec3 r = vec3(relief_octave_sum3(w + relief_warp_c),
                  relief_octave_sum3(w + vec3(relief_warp_a.z, relief_warp_b.x, relief_warp_c.y)),
                  relief_octave_sum3(w + vec3(relief_warp_b.y, relief_warp_c.x, relief_warp_a.x)));
    w = vec3(p.x + s * r.x, p.y + s * r.y, p.z + s * r.z);
  }
  return w;
}

// `local` is the point's offset in metres from the pass's world anchor (u_octave_cell/fraction).
float relief_fbm2(vec2 local) {
  vec2 p = local * u_frequency;
#if RELIEF_FRACTAL == 5
  p = relief_warp2(p);
#endif
#if RELIEF_FRACTAL == 6
  // Derivative-damped fBm, as Fbm::at: octaves damped by the slope gathered so far.
  float weight = 1.0, sum = 0.0;
  vec2 slope = vec2(0.0);
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) {
    relief_period = u_octave_period[k];
    vec3 n = relief_basis2_derivative(k, p);
    slope += n.yz;
    sum += weight * n.x / (1.0 + (slope.x * slope.x + slope.y * slope.y)) * relief_fade_in(k);
    p *= u_lacunarity;
  }
  return u_offset + u_amplitude * sum;
#else
  float n[RELIEF_OCTAVES];
  for (int k = 0; k < RELIEF_OCTAVES; ++k) {
    relief_period = u_octave_period[k];
    n[k] = relief_basis2(k, p);
    p *= u_lacunarity;
  }
  return relief_combine(n);
#endif
}

float relief_fbm3(vec3 local) {
  vec3 p = local * u_frequency;
#if RELIEF_FRACTAL == 5
  p = relief_warp3(p);
#endif
#if RELIEF_FRACTAL == 6
  float weight = 1.0, sum = 0.0;
  vec3 slope = vec3(0.0);
  for (int k = 0; k < RELIEF_OCTAVES; ++k, weight *= u_gain) {
    relief_period = u_octave_period[k];
    vec4 n = relief_basis3_derivative(k, p);
    slope += n.yzw;
    sum += weight * n.x / (1.0 + (slope.x * slope.x + slope.y * slope.y + slope.z * slope.z)) * relief_fade_in(k);
    p *= u_lacunarity;
  }
  return u_offset + u_amplitude * sum;
#else
  float n[RELIEF_OCTAVES];
  for (int k = 0; k < RELIEF_OCTAVES; ++k) {
    relief_period = u_octave_period[k];
    n[k] = relief_basis3(k, p);
    p *= u_lacunarity;
  }
  return relief_combine(n);
#endif
}
