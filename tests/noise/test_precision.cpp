// Precision far from the origin (issue 11): the octaves are anchored in double (fbm.hpp), so a row of
// samples 1 cm apart at 1e7 m is as smooth as one near the origin, for every basis and fractal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "relief/noise/heightmap.hpp"
#include "relief/noise/planet.hpp"

using namespace relief;

namespace {
struct Named {
  std::string name;
  noise::FbmParams params;
};

std::vector<Named> configurations() {
  std::vector<Named> all;
  for (noise::Basis basis :
       {noise::Basis::perlin, noise::Basis::value, noise::Basis::simplex, noise::Basis::worley}) {
    noise::FbmParams p;
    p.basis = basis;
    p.seed = 7;
    all.push_back({std::string(noise::to_string(basis)) + " fbm", p});
  }
  for (noise::Fractal fractal : {noise::Fractal::ridged, noise::Fractal::warp, noise::Fractal::derivative}) {
    noise::FbmParams p;
    p.fractal = fractal;
    p.seed = 7;
    all.push_back({"perlin " + std::string(noise::to_string(fractal)), p});
  }
  noise::FbmParams periodic;
  periodic.period = 16;
  periodic.seed = 7;
  all.push_back({"perlin periodic", periodic});
  return all;
}

// Row 0 of a 65-sample map 1 cm apart (0.64 m) from `origin`, along +x; and the same along the diagonal
// (the map's own diagonal: samples (i, i)).
struct RowStats {
  int equal_neighbours = 0;
  double max_second_difference = 0.0;
};
RowStats stats_of(const std::vector<float>& row) {
  RowStats s;
  for (std::size_t i = 1; i < row.size(); ++i) s.equal_neighbours += row[i] == row[i - 1];
  for (std::size_t i = 2; i < row.size(); ++i)
    s.max_second_difference = std::max(
        s.max_second_difference, std::abs(double(row[i]) - 2.0 * double(row[i - 1]) + double(row[i - 2])));
  return s;
}
std::vector<std::vector<float>> rows_of(const noise::FbmParams& params, double x, double z) {
  const HeightField map = noise::generate_heightmap_cpu(params, noise::WorldWindow{x, z, 0.64f}, 65);
  std::vector<float> along_x, diagonal;
  for (int i = 0; i < 65; ++i) {
    along_x.push_back(map.at(i, 0));
    diagonal.push_back(map.at(i, i));
  }
  return {along_x, diagonal};
}
}  // namespace

// The first of a few rows near (x, z) (3.1 m apart) that is sloped: every 16th sample rises (or falls)
// by 2 mm or more from the one before, so no extremum lies on it where neighbours may round equal.
// Far out in float every row was flat or stepped, so this alone can fail.
std::optional<std::vector<float>> sloped_row(const noise::FbmParams& params, double x, double z) {
  for (int m = 0; m < 10; ++m) {
    for (const std::vector<float>& row : rows_of(params, x + 3.1 * m, z)) {
      const double sign = row.back() > row.front() ? 1.0 : -1.0;
      bool sloped = true;
      for (std::size_t i = 16; i < row.size(); i += 16)
        sloped = sloped && sign * (double(row[i]) - double(row[i - 16])) >= 0.002;
      if (sloped) return row;
    }
  }
  return std::nullopt;
}

// Far out no two neighbours 1 cm apart on a sloped row are equal, and the largest second difference
// stays within 1.5x of the largest over rows near the origin (offsets below 1 km, as far out within one
// anchor square). At 1 cm both are float rounding of the octave sum (measured 1e-4 to 2e-2 m by
// configuration, the curvature term h^2 f'' being ~1e-5 m), so 1.5x allows for which rows the noise
// happens to curve most on; the float code far out was 100x rougher (steps of 1 m at 1e7).
TEST(Precision, RowsOneCentimetreApartAreSmoothFarFromTheOrigin) {
  for (const Named& c : configurations()) {
    double near_worst = 0.0;
    for (const auto& [x, z] :
         {std::pair{37.3, 11.9}, std::pair{-210.5, 96.25}, std::pair{512.0, -700.1}, std::pair{1.7, 3.3}}) {
      for (const std::vector<float>& row : rows_of(c.params, x, z))
        near_worst = std::max(near_worst, stats_of(row).max_second_difference);
    }
    for (const auto& [x, z] : {std::pair{1e7 - 100.0, 1e7 - 100.0}, std::pair{-1e7, -1e7},
                               std::pair{1e6 + 0.3, 1e6 + 0.3}, std::pair{-1e6 - 7.7, 1e6 + 0.25}}) {
      const std::optional<std::vector<float>> row = sloped_row(c.params, x, z);
      ASSERT_TRUE(row) << c.name << ": no sloped row near " << x << "," << z;
      const RowStats s = stats_of(*row);
      EXPECT_EQ(s.equal_neighbours, 0)
          << c.name << " at " << x << "," << z << " " << testing::PrintToString(*row);
      EXPECT_LE(s.max_second_difference, 1.5 * near_worst) << c.name << " at " << x << "," << z;
    }
  }
}

// Periodic noise still repeats exactly far out: the anchor reduces each octave's cell modulo its period.
TEST(Precision, PeriodicNoiseTilesExactlyFarFromTheOrigin) {
  noise::FbmParams params;
  params.period = 16;
  params.seed = 7;
  const double repeat = params.period / double(params.frequency);  // 16384 m
  for (noise::Basis basis : {noise::Basis::perlin, noise::Basis::value, noise::Basis::worley}) {
    params.basis = basis;
    const noise::Fbm fbm(params);
    for (int k = 0; k < 50; ++k) {
      const double x = -1e7 + 0.37 * k, z = -1e7 + 1.9 * k;
      ASSERT_EQ(fbm.at(x + 600 * repeat, z + 3 * repeat), fbm.at(x, z))
          << noise::to_string(basis) << " " << k;
    }
  }
}

namespace {
// 65 heights 1 cm apart on the sphere of `radius`, along face u from (u, v) (or along v): the face step
// that moves the sphere point by 1 cm there, measured in double.
std::vector<float> planet_row(const noise::FbmParams& params, double radius, noise::CubeFace face, double u,
                              double v, bool along_u) {
  noise::PlanetParams planet;
  planet.radius = radius;
  planet.terrain.layers[0].noise = params;
  const noise::PlanetEvaluator evaluator(planet);
  auto point = [&](double t) {
    return noise::cube_to_sphere(noise::cube_point(face, along_u ? u + t : u, along_u ? v : v + t));
  };
  const noise::Direction a = point(0.0), b = point(1e-7);
  const double metres_per_unit =
      radius * std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z)) /
      1e-7;
  const double step = 0.01 / metres_per_unit;
  std::vector<float> row;
  for (int i = 0; i < 65; ++i) row.push_back(evaluator.height(point(i * step)));
  return row;
}
bool is_sloped(const std::vector<float>& row) {
  const double sign = row.back() > row.front() ? 1.0 : -1.0;
  bool sloped = true;
  for (std::size_t i = 16; i < row.size(); i += 16)
    sloped = sloped && sign * (double(row[i]) - double(row[i - 16])) >= 0.002;
  return sloped;
}
}  // namespace

// The planet at Earth's radius resolves 1 cm: rows 1 cm apart on the sphere are as smooth as on a planet
// of 1000 m, all of whose points lie within the origin's anchor square (offsets up to 1 km there as far
// out, so the same float rounding of the offsets). In float the sphere point of
// radius 6.371e6 m steps by 0.5 m, so a row of 64 cm held one or two values.
TEST(Precision, PlanetRowsOneCentimetreApartAreSmoothAtEarthRadius) {
  using noise::CubeFace;
  for (const Named& c : configurations()) {
    double near_worst = 0.0;
    for (const auto& [face, u, v] :
         {std::tuple{CubeFace::pos_x, 0.1, 0.2}, std::tuple{CubeFace::neg_y, -0.7, 0.4},
          std::tuple{CubeFace::pos_z, 0.95, -0.9}, std::tuple{CubeFace::pos_y, 0.31, -0.52},
          std::tuple{CubeFace::neg_x, -0.2, 0.66}, std::tuple{CubeFace::neg_z, 0.5, 0.5},
          std::tuple{CubeFace::pos_x, -0.8, -0.1}, std::tuple{CubeFace::pos_y, 0.0, 0.9}})
      for (bool along_u : {true, false})
        near_worst = std::max(
            near_worst, stats_of(planet_row(c.params, 1000.0, face, u, v, along_u)).max_second_difference);
    for (const auto& [face, u, v] :
         {std::tuple{CubeFace::pos_y, 0.31, -0.52}, std::tuple{CubeFace::neg_x, -0.99, 0.98},
          std::tuple{CubeFace::neg_z, 0.0004, 0.6}}) {
      std::optional<std::vector<float>> found;
      for (int m = 0; m < 10 && !found; ++m) {
        for (bool along_u : {true, false}) {
          std::vector<float> row = planet_row(c.params, 6371000.0, face, u + 1e-6 * m, v, along_u);
          if (is_sloped(row)) {
            found = std::move(row);
            break;
          }
        }
      }
      ASSERT_TRUE(found) << c.name << ": no sloped row near face " << int(face) << " " << u << "," << v;
      const RowStats s = stats_of(*found);
      EXPECT_EQ(s.equal_neighbours, 0)
          << c.name << " on face " << int(face) << " " << testing::PrintToString(*found);
      EXPECT_LE(s.max_second_difference, 1.5 * near_worst) << c.name << " on face " << int(face);
    }
  }
}
