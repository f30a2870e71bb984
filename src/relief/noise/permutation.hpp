#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace relief::noise {

// Ken Perlin's permutation from the reference implementation of improved noise (SIGGRAPH 2002).
extern const std::array<std::uint8_t, 256> reference_permutation;

// The lookup tables every gradient noise of one seed shares, on the CPU and (uploaded as textures) on
// the GPU. Seed 0 is Perlin's reference permutation; any other seed shuffles it with our own hash.
struct NoiseTables {
  std::uint32_t seed = 0;
  // perm[i] for i in [0, 512): the permutation repeated once, so that perm[perm[x] + y] needs no wrap.
  std::array<std::uint8_t, 512> perm{};
  // corner_hash[y * 256 + x] = perm[perm[perm[x] + y]]: the hash of lattice corner (x, y, 0), so 2D noise
  // needs one table read per corner (the GPU reads the four corners' gradients in one fetch, see
  // cell_gradient_codes). 256 x 256, periodic.
  std::vector<std::uint8_t> corner_hash;
  // The gradient of each corner in the z = 0 plane, (gx, gy) in {-1, 0, 1}: grad(corner_hash, x, y, 0) is
  // gx * x + gy * y, computed without the reference's branches (the same products, so the same floats).
  std::vector<std::array<std::int8_t, 2>> corner_gradient;

  int p(int i) const { return perm[static_cast<std::size_t>(i)]; }
  int hash3(int x, int y, int z) const { return p(p(p(x & 255) + (y & 255)) + (z & 255)); }
  int hash2(int x, int y) const {
    return corner_hash[static_cast<std::size_t>(((y & 255) << 8) | (x & 255))];
  }
  const std::array<std::int8_t, 2>& gradient2(int x, int y) const {
    return corner_gradient[static_cast<std::size_t>(((y & 255) << 8) | (x & 255))];
  }
};

NoiseTables make_noise_tables(std::uint32_t seed);

// Tables are 66 KiB and take ~0.3 ms to build; this returns a shared copy per seed.
const NoiseTables& noise_tables(std::uint32_t seed);

}  // namespace relief::noise
