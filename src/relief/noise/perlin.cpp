#include "relief/noise/perlin.hpp"

#include <utility>

namespace relief::noise {

namespace {
// Corner (dx, dy) of cell (X, Y): its gradient in the z = 0 plane, and the dot product with the offset.
struct Corner {
  float gx, gy, n;
};
Corner corner(const NoiseTables& tables, int X, int Y, int dx, int dy, int period, float x, float y) {
  const auto& g =
      tables.gradient2(wrap_lattice(lattice_add(X, dx), period), wrap_lattice(lattice_add(Y, dy), period));
  const float gx = g[0], gy = g[1];
  return {gx, gy, gx * (x - static_cast<float>(dx)) + gy * (y - static_cast<float>(dy))};
}
}  // namespace

float perlin2(const NoiseTables& tables, float x, float y, int period) {
  return perlin2(tables, LatticePoint2{0, 0, x, y}, period);
}

float perlin2(const NoiseTables& tables, const LatticePoint2& p, int period) {
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  const int X = lattice_add(p.cell_x, static_cast<int>(fx)), Y = lattice_add(p.cell_y, static_cast<int>(fy));
  const float x = p.x - fx, y = p.y - fy;
  const float u = fade(x), v = fade(y);
  const float n00 = corner(tables, X, Y, 0, 0, period, x, y).n;
  const float n10 = corner(tables, X, Y, 1, 0, period, x, y).n;
  const float n01 = corner(tables, X, Y, 0, 1, period, x, y).n;
  const float n11 = corner(tables, X, Y, 1, 1, period, x, y).n;
  return lerp(v, lerp(u, n00, n10), lerp(u, n01, n11));
}

namespace {
struct Gradient3 {
  float x, y, z;
};
Gradient3 gradient_vector(int hash) {
  return {grad(hash, 1.0f, 0.0f, 0.0f), grad(hash, 0.0f, 1.0f, 0.0f), grad(hash, 0.0f, 0.0f, 1.0f)};
}
}  // namespace

NoiseDerivative2 perlin2_derivative(const NoiseTables& tables, float x, float y, int period) {
  return perlin2_derivative(tables, LatticePoint2{0, 0, x, y}, period);
}

NoiseDerivative2 perlin2_derivative(const NoiseTables& tables, const LatticePoint2& p, int period) {
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  const int X = lattice_add(p.cell_x, static_cast<int>(fx)), Y = lattice_add(p.cell_y, static_cast<int>(fy));
  const float x = p.x - fx, y = p.y - fy;
  const float u = fade(x), v = fade(y);
  const Corner c00 = corner(tables, X, Y, 0, 0, period, x, y), c10 = corner(tables, X, Y, 1, 0, period, x, y),
               c01 = corner(tables, X, Y, 0, 1, period, x, y), c11 = corner(tables, X, Y, 1, 1, period, x, y);
  const float near = lerp(u, c00.n, c10.n), far = lerp(u, c01.n, c11.n);
  // d/dx of lerp(u(x), a(x), b(x)) = u' (b - a) + lerp(u, a', b'), and likewise along y.
  const float du = fade_derivative(x), dv = fade_derivative(y);
  const float dx =
      lerp(v, du * (c10.n - c00.n) + lerp(u, c00.gx, c10.gx), du * (c11.n - c01.n) + lerp(u, c01.gx, c11.gx));
  const float dy = dv * (far - near) + lerp(v, lerp(u, c00.gy, c10.gy), lerp(u, c01.gy, c11.gy));
  return {lerp(v, near, far), dx, dy};
}

NoiseDerivative3 perlin3_derivative(const NoiseTables& tables, float x, float y, float z, int period) {
  return perlin3_derivative(tables, LatticePoint3{0, 0, 0, x, y, z}, period);
}

float perlin3(const NoiseTables& tables, const LatticePoint3& p, int period) {
  if (period != 0) return perlin3_derivative(tables, p, period).value;
  // The reference algorithm of perlin3<float> with the cell carried in: the same floats.
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int X = lattice_add(p.cell_x, static_cast<int>(fx)) & 255,
            Y = lattice_add(p.cell_y, static_cast<int>(fy)) & 255,
            Z = lattice_add(p.cell_z, static_cast<int>(fz)) & 255;
  const float x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const float u = fade(x), v = fade(y), w = fade(z);
  auto h = [&tables](int i) { return tables.p(i); };
  const int A = h(X) + Y, AA = h(A) + Z, AB = h(A + 1) + Z;
  const int B = h(X + 1) + Y, BA = h(B) + Z, BB = h(B + 1) + Z;
  return lerp(
      w,
      lerp(v, lerp(u, grad(h(AA), x, y, z), grad(h(BA), x - 1.0f, y, z)),
           lerp(u, grad(h(AB), x, y - 1.0f, z), grad(h(BB), x - 1.0f, y - 1.0f, z))),
      lerp(v, lerp(u, grad(h(AA + 1), x, y, z - 1.0f), grad(h(BA + 1), x - 1.0f, y, z - 1.0f)),
           lerp(u, grad(h(AB + 1), x, y - 1.0f, z - 1.0f), grad(h(BB + 1), x - 1.0f, y - 1.0f, z - 1.0f))));
}

NoiseDerivative3 perlin3_derivative(const NoiseTables& tables, const LatticePoint3& p, int period) {
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int X = lattice_add(p.cell_x, static_cast<int>(fx)), Y = lattice_add(p.cell_y, static_cast<int>(fy)),
            Z = lattice_add(p.cell_z, static_cast<int>(fz));
  const float x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const float u = fade(x), v = fade(y), w = fade(z);
  // Per-corner hashes p[p[p[x] + y] + z] equal the reference's chained offsets (A + 1 and so on).
  auto hash = [&](int dx, int dy, int dz) {
    return tables.hash3(wrap_lattice(lattice_add(X, dx), period), wrap_lattice(lattice_add(Y, dy), period),
                        wrap_lattice(lattice_add(Z, dz), period));
  };
  float n[8];
  Gradient3 g[8];
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
    const int h = hash(dx, dy, dz);
    n[c] = grad(h, x - static_cast<float>(dx), y - static_cast<float>(dy), z - static_cast<float>(dz));
    g[c] = gradient_vector(h);
  }
  const float x00 = lerp(u, n[0], n[1]), x10 = lerp(u, n[2], n[3]);
  const float x01 = lerp(u, n[4], n[5]), x11 = lerp(u, n[6], n[7]);
  const float near = lerp(v, x00, x10), far = lerp(v, x01, x11);
  auto blend = [&](float Gradient3::*axis) {
    return lerp(w, lerp(v, lerp(u, g[0].*axis, g[1].*axis), lerp(u, g[2].*axis, g[3].*axis)),
                lerp(v, lerp(u, g[4].*axis, g[5].*axis), lerp(u, g[6].*axis, g[7].*axis)));
  };
  const float du = fade_derivative(x), dv = fade_derivative(y), dw = fade_derivative(z);
  const float dx = du * lerp(w, lerp(v, n[1] - n[0], n[3] - n[2]), lerp(v, n[5] - n[4], n[7] - n[6])) +
                   blend(&Gradient3::x);
  const float dy = dv * lerp(w, x10 - x00, x11 - x01) + blend(&Gradient3::y);
  const float dz = dw * (far - near) + blend(&Gradient3::z);
  return {lerp(w, near, far), dx, dy, dz};
}

int gradient_code_2d(int hash) {
  const int gx = static_cast<int>(grad(hash, 1.0f, 0.0f, 0.0f));
  const int gy = static_cast<int>(grad(hash, 0.0f, 1.0f, 0.0f));
  return gx * 4 + gy;
}

std::vector<std::int8_t> cell_gradient_codes(const NoiseTables& tables) {
  std::vector<std::int8_t> codes(256 * 256 * 4);
  std::size_t k = 0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}}) {
        codes[k++] = static_cast<std::int8_t>(gradient_code_2d(tables.hash2(x + dx, y + dy)));
      }
    }
  }
  return codes;
}

std::vector<std::uint32_t> cell_gradient_fields(const NoiseTables& tables) {
  const std::vector<std::int8_t> codes = cell_gradient_codes(tables);
  std::vector<std::uint32_t> fields(codes.size() / 4, 0);
  for (std::size_t cell = 0; cell < fields.size(); ++cell) {
    for (unsigned corner = 0; corner < 4; ++corner) {
      const int code = codes[cell * 4 + corner];
      const int gx = (code + 1) >> 2, gy = code - 4 * gx;
      const unsigned bits = (static_cast<unsigned>(gx) & 3U) | ((static_cast<unsigned>(gy) & 3U) << 2);
      fields[cell] |= bits << (4 * corner);
    }
  }
  return fields;
}

}  // namespace relief::noise
