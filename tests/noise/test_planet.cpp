#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/planet.hpp"

using namespace relief::noise;

namespace {
double length(const Direction& d) {
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}
Direction cross(const Direction& a, const Direction& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Direction minus(const Direction& a, const Direction& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Direction sphere(CubeFace face, double u, double v) {
  return cube_to_sphere(cube_point(face, u, v));
}

PlanetParams small_planet() {
  PlanetParams planet;
  planet.radius = 50000.0;
  planet.terrain.layers[0].noise.basis = Basis::simplex;  // no 256-cell period of Perlin's permutation
  planet.terrain.layers[0].noise.frequency = 1.0f / 20000.0f;
  planet.terrain.layers[0].noise.octaves = 4.0f;
  planet.terrain.layers[0].noise.amplitude = 2000.0f;
  return planet;
}

constexpr CubeFace faces[] = {CubeFace::pos_x, CubeFace::neg_x, CubeFace::pos_y,
                              CubeFace::neg_y, CubeFace::pos_z, CubeFace::neg_z};
}  // namespace

TEST(CubeSphere, PointsAreOnTheUnitSphereAndFacesFaceOutwards) {
  for (CubeFace face : faces) {
    for (double u = -1.0; u <= 1.0; u += 0.125)
      for (double v = -1.0; v <= 1.0; v += 0.125) EXPECT_NEAR(length(sphere(face, u, v)), 1.0, 1e-12);
    // The face's (u, v) axes turn counter-clockwise seen from outside: du x dv points away from the centre.
    const Direction centre = sphere(face, 0, 0);
    const Direction du = minus(sphere(face, 0.01, 0), centre), dv = minus(sphere(face, 0, 0.01), centre);
    const Direction n = cross(du, dv);
    EXPECT_GT(n.x * centre.x + n.y * centre.y + n.z * centre.z, 0.0);
  }
}

// Every edge point of a face is also on another face, and there both the direction and the height are
// the same bit for bit: no seam. Found by searching the other faces' edges for the same cube point.
TEST(CubeSphere, SharedEdgesGiveTheSameDirectionAndHeightFromBothFaces) {
  const PlanetEvaluator planet(small_planet());
  int shared = 0;
  for (CubeFace face : faces) {
    for (int k = 0; k <= 64; ++k) {
      const double t = -1.0 + k / 32.0;
      for (const auto& [u, v] :
           {std::pair{1.0, t}, std::pair{-1.0, t}, std::pair{t, 1.0}, std::pair{t, -1.0}}) {
        const Direction a = sphere(face, u, v);
        bool found = false;
        for (CubeFace other : faces) {
          if (other == face) continue;
          for (int m = 0; m <= 64 && !found; ++m) {
            const double s = -1.0 + m / 32.0;
            for (const auto& [p, q] :
                 {std::pair{1.0, s}, std::pair{-1.0, s}, std::pair{s, 1.0}, std::pair{s, -1.0}}) {
              const Direction b = sphere(other, p, q);
              if (a.x == b.x && a.y == b.y && a.z == b.z) {
                EXPECT_EQ(planet.height(a), planet.height(b));
                found = true;
                break;
              }
            }
          }
        }
        EXPECT_TRUE(found) << "face " << int(face) << " (" << u << ", " << v << ")";
        shared += found;
      }
    }
  }
  EXPECT_EQ(shared, 6 * 65 * 4);
}

// No pinching: the cells of a face grid stay within a factor 1.6 of each other in area (plain
// normalisation of the cube point reaches 5.2).
TEST(CubeSphere, CellAreasStayEven) {
  const int n = 64;
  double smallest = 1e9, largest = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = -1.0 + 2.0 * i / n, v = -1.0 + 2.0 * j / n, h = 2.0 / n;
      const Direction p = sphere(CubeFace::pos_z, u, v);
      const double area = length(
          cross(minus(sphere(CubeFace::pos_z, u + h, v), p), minus(sphere(CubeFace::pos_z, u, v + h), p)));
      smallest = std::min(smallest, area);
      largest = std::max(largest, area);
    }
  RecordProperty("area_ratio", std::to_string(largest / smallest));
  EXPECT_LT(largest / smallest, 1.6);
  EXPECT_GT(largest / smallest, 1.1);  // it is a measure: not every mapping is even
}

TEST(Planet, LatitudeAndLongitudeFollowTheirConvention) {
  auto expect_direction = [](double lat, double lon, double x, double y, double z) {
    const Direction d = direction_at(lat, lon);
    EXPECT_NEAR(d.x, x, 1e-12);
    EXPECT_NEAR(d.y, y, 1e-12);
    EXPECT_NEAR(d.z, z, 1e-12);
  };
  expect_direction(std::numbers::pi / 2, 0.3, 0, 1, 0);  // the north pole is +y
  expect_direction(0, 0, 0, 0, -1);                      // longitude 0 looks along -z
  expect_direction(0, std::numbers::pi / 2, 1, 0, 0);    // 90 degrees east is +x
}

// The equirectangular export: at each texel centre it holds the planet's height at that latitude and
// longitude; the poles' rows vary little along the row (the whole row is one small circle).
TEST(Planet, EquirectangularMapHoldsTheHeightAtEachTexelCentre) {
  const PlanetParams params = small_planet();
  const int rows = 64;
  const relief::HeightField map = planet_equirectangular(params, rows);
  ASSERT_EQ(map.width(), 2 * rows);
  ASSERT_EQ(map.height(), rows);
  const PlanetEvaluator planet(params);
  for (int j = 0; j < rows; j += 7)
    for (int i = 0; i < 2 * rows; i += 5) {
      const double lat = std::numbers::pi / 2 - std::numbers::pi * (j + 0.5) / rows;
      const double lon = -std::numbers::pi + 2 * std::numbers::pi * (i + 0.5) / (2 * rows);
      EXPECT_EQ(map.at(i, j), planet.height(direction_at(lat, lon)));
    }
  float low = 1e9f, high = -1e9f, pole_low = 1e9f, pole_high = -1e9f;
  for (int i = 0; i < 2 * rows; ++i) {
    pole_low = std::min(pole_low, map.at(i, 0));
    pole_high = std::max(pole_high, map.at(i, 0));
    low = std::min(low, map.at(i, rows / 2));
    high = std::max(high, map.at(i, rows / 2));
  }
  EXPECT_LT(pole_high - pole_low, 0.2f * (high - low));
}

// The export round-trips: a bilinear lookup at any latitude/longitude (seeded, spread over the sphere,
// poles and the date line included) gives the planet's height there, to within what a map of that
// resolution can hold. A lookup half a texel off, the usual mistake of a reader, misses by far more.
TEST(Planet, EquirectangularMapSampledAnywhereGivesThePlanetsHeight) {
  const PlanetParams params = small_planet();
  const relief::HeightField map = planet_equirectangular(params, 1024);
  const PlanetEvaluator planet(params);
  const double half_texel = std::numbers::pi / 2048.0;
  double largest = 0.0, sum = 0.0, shifted_sum = 0.0, low = 1e9, high = -1e9;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double a = relief::hash_to_unit_float(relief::hash_u32(static_cast<std::uint32_t>(2 * k)));
    const double b = relief::hash_to_unit_float(relief::hash_u32(static_cast<std::uint32_t>(2 * k + 1)));
    const double latitude = std::asin(2.0 * a - 1.0), longitude = std::numbers::pi * (2.0 * b - 1.0);
    const double truth = planet.height(direction_at(latitude, longitude));
    const double error = std::abs(sample_equirectangular(map, latitude, longitude) - truth);
    largest = std::max(largest, error);
    sum += error;
    shifted_sum += std::abs(sample_equirectangular(map, latitude, longitude + half_texel) - truth);
    low = std::min(low, truth);
    high = std::max(high, truth);
  }
  const double range = high - low;
  RecordProperty("max_error_m", std::to_string(largest));
  RecordProperty("mean_error_m", std::to_string(sum / n));
  EXPECT_LT(largest, 0.01 * range);
  EXPECT_LT(sum / n, 0.001 * range);
  EXPECT_GT(shifted_sum, 3.0 * sum) << "the test cannot tell a half-texel offset";
  // Both sides of the date line and the poles: the lookup wraps and holds.
  EXPECT_NEAR(sample_equirectangular(map, 0.1, std::numbers::pi - 1e-9),
              sample_equirectangular(map, 0.1, -std::numbers::pi + 1e-9), 1e-3);
  EXPECT_EQ(sample_equirectangular(map, std::numbers::pi / 2, 0.3),
            sample_equirectangular(map, std::numbers::pi / 2 - 1e-4, 0.3));
}

// A cube face map's edge column equals the neighbouring face's edge samples.
TEST(Planet, FaceMapsMeetAtTheirEdges) {
  const PlanetParams params = small_planet();
  const int size = 33;
  const relief::HeightField pos_x = planet_face(params, CubeFace::pos_x, size);
  const relief::HeightField neg_z = planet_face(params, CubeFace::neg_z, size);
  // +x at u = 1 is the cube edge x = 1, z = -1; -z at u = -1 is the same edge (right = -x).
  for (int j = 0; j < size; ++j) EXPECT_EQ(pos_x.at(size - 1, j), neg_z.at(0, j)) << j;
}

TEST(Planet, RefusesABadRadius) {
  PlanetParams planet;
  planet.radius = 0.0;
  EXPECT_THROW(validate(planet), relief::Error);
  planet.radius = std::nan("");
  EXPECT_THROW(validate(planet), relief::Error);
}
