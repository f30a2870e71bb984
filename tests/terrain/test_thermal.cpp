// Thermal erosion (issue 12): slopes settle at the talus angle, material is conserved, and the result
// has no preferred direction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "relief/terrain/stage.hpp"
#include "relief/terrain/thermal.hpp"

using namespace relief;
using namespace relief::terrain;

namespace {
// A steep cone (60 degrees) on a flat floor, centred on the grid: symmetric under mirrors and 90-degree
// turns about its centre.
HeightField cone(int size, float spacing) {
  HeightField field(size, size);
  const float centre = 0.5f * static_cast<float>(size - 1);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const float r = std::hypot(static_cast<float>(i) - centre, static_cast<float>(j) - centre) * spacing;
      field.at(i, j) = std::max(0.0f, 60.0f - r * std::tan(60.0f * std::numbers::pi_v<float> / 180.0f));
    }
  return field;
}

Stage thermal(int steps, double angle) {
  Stage stage(thermal_stage);
  stage.values.set("steps", steps, "");
  stage.values.set("talus_angle", angle, "");
  return stage;
}

double steepest_degrees(const TerrainMaps& maps) {
  double steepest = 0.0;
  const HeightField& h = maps.height;
  for (int j = 0; j < h.height(); ++j)
    for (int i = 0; i < h.width(); ++i)
      for (int k = 0; k < 8; ++k) {
        const int ni = i + thermal_dx[k], nj = j + thermal_dz[k];
        if (ni < 0 || nj < 0 || ni >= h.width() || nj >= h.height()) continue;
        const double run = std::hypot(thermal_dx[k] * maps.spacing_x, thermal_dz[k] * maps.spacing_z);
        steepest =
            std::max(steepest, std::atan((h.at(i, j) - h.at(ni, nj)) / run) * 180.0 / std::numbers::pi);
      }
  return steepest;
}

double total(const HeightField& h) {
  double sum = 0.0;
  for (float v : h.values()) sum += v;
  return sum;
}
}  // namespace

// After convergence no slope between neighbours exceeds the talus angle by more than half a degree, for
// several angles and unequal spacings; before, the cone was far steeper.
TEST(Thermal, SlopesSettleAtTheTalusAngle) {
  for (const double angle : {25.0, 34.0, 45.0}) {
    TerrainMaps maps{cone(41, 2.0f), 2.0, 2.5, {}};
    ASSERT_GT(steepest_degrees(maps), 55.0);
    const Stage stage = thermal(2000, angle);
    run_stages(maps, std::span(&stage, 1));
    EXPECT_LE(steepest_degrees(maps), angle + 0.5) << angle;
    EXPECT_GE(steepest_degrees(maps), angle - 5.0)
        << angle << ": the slopes should lie at the angle, not below";
    // The scree lies at the foot: some cells rose.
    float deposited = 0.0f;
    for (float v : maps.masks.at("talus").values()) deposited = std::max(deposited, v);
    EXPECT_GT(deposited, 1.0f) << angle;
  }
}

// The edge is a wall: every step keeps the total volume (to float rounding of the heights).
TEST(Thermal, MaterialIsConserved) {
  TerrainMaps maps{cone(48, 1.5f), 1.5, 1.5, {}};
  const double before = total(maps.height);
  const Stage stage = thermal(300, 30.0);
  run_stages(maps, std::span(&stage, 1));
  EXPECT_NEAR(total(maps.height), before, 1e-5 * before);
}

// No preferred direction: the cone mirrored in x, and turned by 90 degrees, erodes into the mirrored and
// turned result (to float rounding: the sums visit the neighbours in a fixed order).
TEST(Thermal, MirroredAndRotatedInputsGiveMirroredAndRotatedOutputs) {
  const int n = 33;
  HeightField base = cone(n, 2.0f);
  base.at(9, 12) += 25.0f;  // break the cone's own symmetry so the test sees direction
  base.at(20, 5) += 15.0f;
  HeightField mirrored(n, n), turned(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mirrored.at(n - 1 - i, j) = base.at(i, j);
      turned.at(n - 1 - j, i) = base.at(i, j);
    }
  const Stage stage = thermal(200, 33.0);
  TerrainMaps a{base, 2.0, 2.0, {}}, b{mirrored, 2.0, 2.0, {}}, c{turned, 2.0, 2.0, {}};
  run_stages(a, std::span(&stage, 1));
  run_stages(b, std::span(&stage, 1));
  run_stages(c, std::span(&stage, 1));
  double worst_mirror = 0.0, worst_turn = 0.0, changed = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      worst_mirror = std::max(worst_mirror, double(std::abs(b.height.at(n - 1 - i, j) - a.height.at(i, j))));
      worst_turn = std::max(worst_turn, double(std::abs(c.height.at(n - 1 - j, i) - a.height.at(i, j))));
      changed = std::max(changed, double(std::abs(a.height.at(i, j) - base.at(i, j))));
    }
  EXPECT_GT(changed, 5.0);
  EXPECT_LE(worst_mirror, 1e-3);
  EXPECT_LE(worst_turn, 1e-3);
}

// The same input gives the same output bit for bit.
TEST(Thermal, RerunsAreBitIdentical) {
  const Stage stage = thermal(50, 30.0);
  TerrainMaps a{cone(40, 1.0f), 1.0, 1.0, {}}, b = a;
  run_stages(a, std::span(&stage, 1));
  run_stages(b, std::span(&stage, 1));
  for (std::size_t k = 0; k < a.height.size(); ++k)
    ASSERT_EQ(a.height.values()[k], b.height.values()[k]) << k;
}

// 10,000 steps at 32² with the talus angle and the rate at each end of their ranges: heights and the
// talus mask stay finite, the mask at least 0, and the material is still all there.
TEST(Thermal, TenThousandStepsAtTheEndsOfEveryRangeStayFinite) {
  for (const double angle : {5.0, 80.0})
    for (const double rate : {0.01, 1.0}) {
      Stage stage = thermal(10000, angle);
      stage.values.set("rate", rate, "");
      TerrainMaps maps{cone(32, 1.0f), 1.0, 1.0, {}};
      double before = 0.0, after = 0.0;
      for (float v : maps.height.values()) before += v;
      run_stages(maps, std::span(&stage, 1));
      for (float v : maps.height.values()) {
        ASSERT_TRUE(std::isfinite(v)) << angle << " deg, rate " << rate;
        after += v;
      }
      for (float v : maps.masks.at("talus").values()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
      EXPECT_NEAR(after, before, 1e-3 * before) << angle << " deg, rate " << rate;
    }
}
