#include "relief/noise/planet.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/noise/heightmap.hpp"

namespace relief::noise {

namespace {
struct FaceAxes {
  Direction normal, right, up;
};
// Right-handed per face (right x up = normal), so every face seen from outside is wound the same way.
constexpr std::array<FaceAxes, 6> face_axes = {{
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // +x
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // -x
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // +y
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // -y
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // +z
    {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // -z
}};

template <class Rows>
HeightField fill_rows(int width, int height, Rows row) {
  HeightField field(width, height);
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 64);
  auto work = [&](int first) {
    for (int j = first; j < height; j += threads) row(j, field);
  };
  std::vector<std::jthread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  return field;
}
}  // namespace

void validate(const PlanetParams& planet) {
  if (!std::isfinite(planet.radius) || planet.radius < 1.0 || planet.radius > 1e8) {
    throw Error("planet radius " + std::to_string(planet.radius) + " m is outside [1, 1e8]");
  }
  validate(planet.terrain);
}

Direction cube_point(CubeFace face, double u, double v) {
  const FaceAxes& a = face_axes[static_cast<std::size_t>(face)];
  return {a.normal.x + u * a.right.x + v * a.up.x, a.normal.y + u * a.right.y + v * a.up.y,
          a.normal.z + u * a.right.z + v * a.up.z};
}

Direction cube_to_sphere(const Direction& c) {
  const double x2 = c.x * c.x, y2 = c.y * c.y, z2 = c.z * c.z;
  return {c.x * std::sqrt(1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0),
          c.y * std::sqrt(1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0),
          c.z * std::sqrt(1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0)};
}

Direction direction_at(double latitude, double longitude) {
  const double c = std::cos(latitude);
  return {c * std::sin(longitude), std::sin(latitude), -c * std::cos(longitude)};
}

PlanetEvaluator::PlanetEvaluator(const PlanetParams& planet) : planet_(planet), terrain_(planet.terrain) {
  validate(planet);
}

float PlanetEvaluator::height(const Direction& d) const {
  AnchorCache cache;
  return height(d, cache);
}

float PlanetEvaluator::height(const Direction& d, AnchorCache& cache) const {
  const double x = d.x * planet_.radius, y = d.y * planet_.radius, z = d.z * planet_.radius;
  const double ax = snap_to_anchor(x), ay = snap_to_anchor(y), az = snap_to_anchor(z);
  if (!cache.anchors || ax != cache.x || ay != cache.y || az != cache.z) {
    cache = {ax, ay, az, terrain_.anchor(ax, ay, az)};
  }
  return terrain_.at(*cache.anchors, static_cast<float>(x - ax), static_cast<float>(y - ay),
                     static_cast<float>(z - az));
}

HeightField planet_equirectangular(const PlanetParams& planet, int rows) {
  validate_heightmap_size(rows);
  if (2 * rows > max_heightmap_size) {
    throw Error("rows " + std::to_string(rows) + " make a map " + std::to_string(2 * rows) + " wide, above " +
                std::to_string(max_heightmap_size));
  }
  const PlanetEvaluator evaluator(planet);
  const int width = 2 * rows;
  return fill_rows(width, rows, [&](int j, HeightField& field) {
    PlanetEvaluator::AnchorCache cache;
    const double latitude = std::numbers::pi / 2.0 - std::numbers::pi * (j + 0.5) / rows;
    for (int i = 0; i < width; ++i) {
      const double longitude = -std::numbers::pi + 2.0 * std::numbers::pi * (i + 0.5) / width;
      field.at(i, j) = evaluator.height(direction_at(latitude, longitude), cache);
    }
  });
}

float sample_equirectangular(const HeightField& map, double latitude, double longitude) {
  const int width = map.width(), rows = map.height();
  // Continuous texel coordinates: texel centres at whole numbers.
  const double x = (longitude + std::numbers::pi) / (2.0 * std::numbers::pi) * width - 0.5;
  const double y = std::clamp((std::numbers::pi / 2.0 - latitude) / std::numbers::pi * rows - 0.5, 0.0,
                              static_cast<double>(rows - 1));
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  auto column = [&](double i) {
    const auto wrapped = static_cast<int>(i - std::floor(i / width) * width);
    return std::min(wrapped, width - 1);
  };
  const int i0 = column(x0), i1 = column(x0 + 1.0);
  const int j0 = static_cast<int>(y0), j1 = std::min(j0 + 1, rows - 1);
  auto at = [&](int i, int j) { return static_cast<double>(map.at(i, j)); };
  const double top = at(i0, j0) * (1.0 - fx) + at(i1, j0) * fx;
  const double bottom = at(i0, j1) * (1.0 - fx) + at(i1, j1) * fx;
  return static_cast<float>(top * (1.0 - fy) + bottom * fy);
}

HeightField planet_face(const PlanetParams& planet, CubeFace face, int size) {
  validate_heightmap_size(size);
  const PlanetEvaluator evaluator(planet);
  return fill_rows(size, size, [&](int j, HeightField& field) {
    PlanetEvaluator::AnchorCache cache;
    const double v = -1.0 + 2.0 * j / (size - 1);
    for (int i = 0; i < size; ++i) {
      const double u = -1.0 + 2.0 * i / (size - 1);
      field.at(i, j) = evaluator.height(cube_to_sphere(cube_point(face, u, v)), cache);
    }
  });
}

HeightField planet_tile(const PlanetParams& planet, CubeFace face, double u0, double v0, double spacing,
                        int size) {
  validate_heightmap_size(size);
  if (!std::isfinite(u0) || !std::isfinite(v0) || !std::isfinite(spacing) || spacing <= 0.0)
    throw Error("planet tile at (" + std::to_string(u0) + ", " + std::to_string(v0) + ") with spacing " +
                std::to_string(spacing) + " is not a finite tile");
  const PlanetEvaluator evaluator(planet);
  return fill_rows(size, size, [&](int j, HeightField& field) {
    PlanetEvaluator::AnchorCache cache;
    const double v = v0 + j * spacing;
    for (int i = 0; i < size; ++i)
      field.at(i, j) = evaluator.height(cube_to_sphere(cube_point(face, u0 + i * spacing, v)), cache);
  });
}

}  // namespace relief::noise
