#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "relief/noise/basis.hpp"
#include "relief/noise/permutation.hpp"

namespace relief::noise {

// Improved Perlin noise (Perlin, "Improving Noise", SIGGRAPH 2002). The templates follow the reference
// implementation operation for operation, so perlin3<double> with seed 0 reproduces its published values.
// Terrain uses float, the precision of the GLSL version in src/relief/shaders/noise.glsl.

// The same value as perlin3 (bit for bit) with its analytic gradient; `period` as for perlin3.
NoiseDerivative3 perlin3_derivative(const NoiseTables& tables, float x, float y, float z, int period = 0);

template <class T>
constexpr T fade(T t) {
  return t * t * t * (t * (t * T(6) - T(15)) + T(10));
}

template <class T>
constexpr T lerp(T t, T a, T b) {
  return a + t * (b - a);
}

// The 12 gradient directions of the reference implementation (plus 4 repeats), picked by hash & 15.
template <class T>
constexpr T grad(int hash, T x, T y, T z) {
  const int h = hash & 15;
  const T u = h < 8 ? x : y;
  const T v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

// `period` > 0 makes the noise repeat every `period` cells along each axis: corner hashes are taken
// of the wrapped lattice coordinates. Period 0 is the reference algorithm, operation for operation.
template <class T>
T perlin3(const NoiseTables& tables, T x, T y, T z, int period = 0) {
  if (period != 0)
    return static_cast<T>(perlin3_derivative(tables, float(x), float(y), float(z), period).value);
  const T fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int X = static_cast<int>(fx) & 255, Y = static_cast<int>(fy) & 255, Z = static_cast<int>(fz) & 255;
  x -= fx;
  y -= fy;
  z -= fz;
  const T u = fade(x), v = fade(y), w = fade(z);
  auto p = [&tables](int i) { return tables.p(i); };
  const int A = p(X) + Y, AA = p(A) + Z, AB = p(A + 1) + Z;
  const int B = p(X + 1) + Y, BA = p(B) + Z, BB = p(B + 1) + Z;
  const T one = T(1);
  return lerp(
      w,
      lerp(v, lerp(u, grad(p(AA), x, y, z), grad(p(BA), x - one, y, z)),
           lerp(u, grad(p(AB), x, y - one, z), grad(p(BB), x - one, y - one, z))),
      lerp(v, lerp(u, grad(p(AA + 1), x, y, z - one), grad(p(BA + 1), x - one, y, z - one)),
           lerp(u, grad(p(AB + 1), x, y - one, z - one), grad(p(BB + 1), x - one, y - one, z - one))));
}

// The z = 0 slice of perlin3, computed from the four corners that contribute there (w = fade(0) = 0).
// Equal to perlin3(x, y, 0) to the last bit; half the work. `period` as for perlin3.
float perlin2(const NoiseTables& tables, float x, float y, int period = 0);

// The same values (bit for bit) with their analytic gradients.
NoiseDerivative2 perlin2_derivative(const NoiseTables& tables, float x, float y, int period = 0);

// At a point given as lattice cell + local offset (basis.hpp); the plain forms are cell 0.
float perlin2(const NoiseTables& tables, const LatticePoint2& p, int period = 0);
NoiseDerivative2 perlin2_derivative(const NoiseTables& tables, const LatticePoint2& p, int period = 0);
float perlin3(const NoiseTables& tables, const LatticePoint3& p, int period = 0);
NoiseDerivative3 perlin3_derivative(const NoiseTables& tables, const LatticePoint3& p, int period = 0);

// The GPU form of the z = 0 slice. In that slice grad(h, x, y, 0) is always gx * x + gy * y with gx, gy
// in {-1, 0, 1}; the code gx * 4 + gy stores both in one signed byte, decoded in noise.glsl as
// gx = (code + 1) >> 2, gy = code - 4 * gx. Products with -1, 0, 1 are exact, so the GPU sum rounds
// exactly like the reference's (+-u) + (+-v).
int gradient_code_2d(int hash);

// 256 x 256 cells, 4 codes each (corners (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)): one RGBA8I texel
// per cell, so a noise evaluation needs a single texture fetch per octave.
std::vector<std::int8_t> cell_gradient_codes(const NoiseTables& tables);

// The same gradients for the GPU's storage buffer, one word per cell (y * 256 + x): corner k's gx in
// bits 4k..4k+1 and gy in bits 4k+2..4k+3, each a two-bit two's complement number, so that a shader
// gets each component with one signed bit-field extraction.
std::vector<std::uint32_t> cell_gradient_fields(const NoiseTables& tables);

// Largest |perlin3| over all inputs (a published bound for improved noise); perlin2 stays below it.
inline constexpr double perlin3_bound = 1.0363539;

}  // namespace relief::noise
