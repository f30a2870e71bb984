#include "relief/noise/perlin.hpp"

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

}  // namespace relief::noise
