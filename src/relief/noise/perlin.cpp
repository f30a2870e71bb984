#include "relief/noise/perlin.hpp"

#include <utility>

namespace relief::noise {

float perlin2(const NoiseTables& tables, float x, float y) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int X = static_cast<int>(fx), Y = static_cast<int>(fy);
  x -= fx;
  y -= fy;
  const float u = fade(x), v = fade(y);
  const float n00 = grad(tables.hash2(X, Y), x, y, 0.0f);
  const float n10 = grad(tables.hash2(X + 1, Y), x - 1.0f, y, 0.0f);
  const float n01 = grad(tables.hash2(X, Y + 1), x, y - 1.0f, 0.0f);
  const float n11 = grad(tables.hash2(X + 1, Y + 1), x - 1.0f, y - 1.0f, 0.0f);
  return lerp(v, lerp(u, n00, n10), lerp(u, n01, n11));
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

}  // namespace relief::noise
