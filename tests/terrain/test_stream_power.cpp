// Stream-power erosion (issue 12): the steady state of the implicit solver is the stream-power law
// itself, the network drains every cell, and the run is reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/terrain/drainage_network.hpp"
#include "relief/terrain/stage.hpp"
#include "relief/terrain/stream_power.hpp"

using namespace relief;
using namespace relief::terrain;

namespace {
// A bumpy start: heights from our hash, so every run starts the same.
HeightField bumpy(int w, int h, float amplitude) {
  HeightField field(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::uint32_t bits =
          hash_combine(hash_u32(static_cast<std::uint32_t>(i)), static_cast<std::uint32_t>(j));
      field.at(i, j) = amplitude * static_cast<float>(bits & 0xffffu) / 65535.0f;
    }
  return field;
}

Stage stream_power(double m, double n, int steps, double dt) {
  Stage stage(stream_power_stage);
  stage.values.set("area_exponent", m, "");
  stage.values.set("slope_exponent", n, "");
  stage.values.set("steps", steps, "");
  stage.values.set("time_step", dt, "");
  stage.values.set("uplift_from_terrain", 0, "");
  stage.values.set("diffusion", 0, "");  // the maps have no sea: only the border is base level
  return stage;
}
}  // namespace

// After enough steps the landscape stops changing and every inner cell satisfies U = K A^m S^n, that is
// S = (U / K)^(1/n) A^(-m/n), with S the slope to its receiver: checked within 1e-3 for n = 1 and 2.
TEST(StreamPower, SteadyStateIsTheStreamPowerLaw) {
  for (const auto& [m, n] : {std::pair{0.45, 1.0}, std::pair{0.9, 2.0}}) {
    TerrainMaps maps{bumpy(48, 40, 5.0f), 30.0, 40.0, {}};
    const Stage stage = stream_power(m, n, 1500, 2e4);
    run_stages(maps, std::span(&stage, 1));
    // The network of the result, as the last step saw it.
    const std::vector<double> heights(maps.height.values().begin(), maps.height.values().end());
    const DrainageNetwork net = drainage_network(fill_depressions(maps.height), 48, 40, 30.0, 40.0);
    const double u = stage.values["uplift"], k = stage.values["erodibility"];
    double worst = 0.0;
    int checked = 0;
    for (std::size_t c = 0; c < heights.size(); ++c) {
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r == c) continue;
      const double slope = (heights[c] - heights[r]) / net.distance[c];
      const double expected = std::pow(u / k, 1.0 / n) * std::pow(net.area[c], -m / n);
      worst = std::max(worst, std::abs(slope / expected - 1.0));
      ++checked;
    }
    EXPECT_EQ(checked, 46 * 38);
    EXPECT_LE(worst, 1e-3) << "m " << m << ", n " << n;
  }
}

// Every cell drains to the border, areas add up: the outlets receive the whole domain.
TEST(StreamPower, NetworkDrainsEveryCellAndConservesArea) {
  const HeightField field = bumpy(37, 29, 50.0f);
  const DrainageNetwork net = drainage_network(fill_depressions(field), 37, 29, 2.0, 3.0);
  double outlet_area = 0.0;
  for (std::size_t c = 0; c < net.receiver.size(); ++c)
    if (net.receiver[c] == static_cast<std::int32_t>(c)) outlet_area += net.area[c];
  EXPECT_NEAR(outlet_area, 37 * 29 * 6.0, 1e-6);
  EXPECT_EQ(net.order.size(), net.receiver.size());
  // Receivers come before their donors.
  std::vector<std::size_t> position(net.order.size());
  for (std::size_t k = 0; k < net.order.size(); ++k) position[static_cast<std::size_t>(net.order[k])] = k;
  for (std::size_t c = 0; c < net.receiver.size(); ++c)
    EXPECT_LE(position[static_cast<std::size_t>(net.receiver[c])], position[c]);
}

// A pit is filled to its spill height (plus the tiny drainage rise) and nothing else moves.
TEST(StreamPower, FillRaisesOnlyTheDepression) {
  HeightField field(9, 9, 10.0f);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) field.at(i, j) = 10.0f + static_cast<float>(i);  // a ramp down to x = 0
  field.at(4, 4) = 2.0f;                                                         // a pit below its neighbours
  const std::vector<double> filled = fill_depressions(field);
  EXPECT_GT(filled[4 * 9 + 4], 13.0);  // at least its lowest neighbour (x = 3)
  EXPECT_LT(filled[4 * 9 + 4], 13.001);
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 9; ++i) {
      if (i == 4 && j == 4) continue;
      EXPECT_NEAR(filled[static_cast<std::size_t>(j * 9 + i)], field.at(i, j), 1e-6);
    }
  }
}

// The same input gives the same output bit for bit; the masks are written and finite.
TEST(StreamPower, RerunsAreBitIdenticalAndMasksAreWritten) {
  Stage stage(stream_power_stage);
  stage.values.set("steps", 20, "");
  TerrainMaps a{bumpy(64, 64, 300.0f), 10.0, 10.0, {}}, b = a;
  run_stages(a, std::span(&stage, 1));
  run_stages(b, std::span(&stage, 1));
  ASSERT_EQ(a.height.size(), b.height.size());
  for (std::size_t c = 0; c < a.height.size(); ++c)
    ASSERT_EQ(a.height.values()[c], b.height.values()[c]) << c;
  for (const char* name : {"drainage_area", "eroded_depth", "sediment"}) {
    ASSERT_TRUE(a.masks.count(name)) << name;
    for (float v : a.masks[name].values()) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  // The valleys cut: some rock was removed, and the largest drainage area is a good part of the map.
  float most_eroded = 0.0f, largest_area = 0.0f;
  for (float v : a.masks["eroded_depth"].values()) most_eroded = std::max(most_eroded, v);
  for (float v : a.masks["drainage_area"].values()) largest_area = std::max(largest_area, v);
  EXPECT_GT(most_eroded, 1.0f);
  EXPECT_GT(largest_area, 0.02f * 64 * 64 * 100);
}

// Parameters are checked against their descriptions, naming the value and the range.
TEST(StreamPower, ParametersOutsideTheirRangeAreRefused) {
  Stage stage(stream_power_stage);
  try {
    stage.values.set("erodibility", -1.0, "stages[0].erodibility");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stages[0].erodibility = -1 is outside [1e-09, 0.01]"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(stage.values.set("steps", 2.5, ""), Error);
  EXPECT_THROW(stage.values.set("steps", std::nan(""), ""), Error);
  EXPECT_THROW(stage.values.set("no_such", 1.0, ""), Error);
  TerrainMaps tiny{HeightField(2, 2), 1.0, 1.0, {}};
  EXPECT_THROW(run_stages(tiny, std::span(&stage, 1)), Error);
  TerrainMaps bad{HeightField(8, 8), 1.0, 0.0, {}};
  EXPECT_THROW(run_stages(bad, std::span(&stage, 1)), Error);
  // Diffusion too strong for explicit substeps on this grid: refused, not blown up.
  stage.values.set("diffusion", 10, "");
  stage.values.set("time_step", 1e7, "");
  TerrainMaps fine{HeightField(8, 8), 1.0, 1.0, {}};
  try {
    run_stages(fine, std::span(&stage, 1));
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lower time_step or diffusion"), std::string::npos) << e.what();
  }
}

// Multi-scale: coarse levels first, then the full map. With few steps at full size it ends closer to a
// long single-scale run than the same few steps alone do.
TEST(StreamPower, MultiScaleReachesTheLongRunsLandscapeInFewerFineSteps) {
  noise::FbmParams fbm;  // what the layer stack makes: detail at every scale, most relief at the largest
  fbm.frequency = 1.0f / 600.0f;
  fbm.amplitude = 200.0f;
  const HeightField start = noise::generate_heightmap_cpu(fbm, noise::WorldWindow{0.0, 0.0, 1280.0f}, 129);
  auto run_with = [&](int levels, int steps, int finest) {
    Stage stage(stream_power_stage);
    stage.values.set("levels", levels, "");
    stage.values.set("steps", steps, "");
    stage.values.set("finest_steps", finest, "");
    stage.values.set("time_step", 5000, "");
    stage.values.set("diffusion", 0.01, "");
    TerrainMaps maps{start, 10.0, 10.0, {}};
    run_stages(maps, std::span(&stage, 1));
    return maps;
  };
  const TerrainMaps reference = run_with(1, 400, 1);  // the long run
  const TerrainMaps short_single = run_with(1, 40, 1);
  const TerrainMaps multi = run_with(4, 100, 40);  // 100 steps on each coarse level, 40 at full size
  ASSERT_EQ(multi.height.width(), 129);
  auto distance = [&](const TerrainMaps& a) {
    double sum = 0.0;
    for (std::size_t c = 0; c < a.height.size(); ++c) {
      const double d = double(a.height.values()[c]) - double(reference.height.values()[c]);
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(a.height.size()));
  };
  // Measured: 23.9 m against 29.2 m (the coarse levels still cut somewhat deeper than the full map).
  EXPECT_LT(distance(multi), 0.9 * distance(short_single))
      << "multi " << distance(multi) << " m, single " << distance(short_single) << " m from the long run";
  for (float v : multi.height.values()) ASSERT_TRUE(std::isfinite(v));
  EXPECT_EQ(multi.masks.at("drainage_area").width(), 129);
}

// Rivers end in the sea: ground at or below sea level is base level, neither cut nor filled, and the
// land drains into it (the sea basin is not filled up to the map's edge).
TEST(StreamPower, TheSeaIsBaseLevel) {
  HeightField start = bumpy(48, 48, 60.0f);
  for (int j = 10; j < 30; ++j)
    for (int i = 12; i < 36; ++i) start.at(i, j) = -40.0f - static_cast<float>((i + j) % 5);  // an inland sea
  Stage stage(stream_power_stage);
  stage.values.set("steps", 30, "");
  TerrainMaps maps{start, 10.0, 10.0, {}};
  maps.sea_level = 0.0;
  run_stages(maps, std::span(&stage, 1));
  for (int j = 10; j < 30; ++j)
    for (int i = 12; i < 36; ++i) ASSERT_EQ(maps.height.at(i, j), start.at(i, j)) << i << "," << j;
  // Some land next to the sea drains into it: its drainage reaches the sea's cells' neighbours.
  float largest_coastal_area = 0.0f;
  for (int j = 10; j < 30; ++j)
    largest_coastal_area = std::max(largest_coastal_area, maps.masks["drainage_area"].at(11, j));
  EXPECT_GT(largest_coastal_area, 300.0f);
}

// Threshold hillslopes: with a slope limit no cell stands above its receiver by more than the limit
// allows (to 2 %: a neighbour solved after the cell may end lower than its receiver), while the same run
// without it leaves slopes far steeper; rivers, far below the limit, are as high with it as without.
TEST(StreamPower, SlopeLimitCapsHillslopesAndLeavesGentleRiversAlone) {
  auto run_with = [](double limit_deg) {
    Stage stage(stream_power_stage);
    stage.values.set("steps", 40, "");
    stage.values.set("time_step", 10000, "");
    stage.values.set("uplift_from_terrain", 0, "");
    stage.values.set("diffusion", 0, "");
    stage.values.set("slope_limit", limit_deg, "");
    TerrainMaps maps{bumpy(64, 64, 300.0f), 10.0, 10.0, {}};
    run_stages(maps, std::span(&stage, 1));
    return maps;
  };
  const TerrainMaps limited = run_with(30.0), free = run_with(90.0);
  const double max_slope = std::tan(30.0 * std::numbers::pi / 180.0);
  auto steepest = [](const TerrainMaps& maps) {
    const DrainageNetwork net = drainage_network(fill_depressions(maps.height), maps.height.width(),
                                                 maps.height.height(), 10.0, 10.0);
    double worst = 0.0;
    for (std::size_t c = 0; c < net.receiver.size(); ++c) {
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r != c)
        worst =
            std::max(worst, (double(maps.height.values()[c]) - maps.height.values()[r]) / net.distance[c]);
    }
    return worst;
  };
  // The cap holds towards the receiver of the solve; a neighbour solved later may end a little lower.
  EXPECT_LE(steepest(limited), max_slope * 1.02);
  EXPECT_GT(steepest(free), 2.0 * max_slope);
  // Rivers (here from 100 cells of drainage) lie well below the limit: on average as high either way.
  double limited_sum = 0.0, free_sum = 0.0;
  int rivers = 0;
  for (std::size_t c = 0; c < free.height.size(); ++c)
    if (free.masks.at("drainage_area").values()[c] >= 100.0f * 100.0f) {
      limited_sum += limited.height.values()[c];
      free_sum += free.height.values()[c];
      ++rivers;
    }
  ASSERT_GT(rivers, 50);
  RecordProperty("river_mean_height_m_limited", std::to_string(limited_sum / rivers));
  RecordProperty("river_mean_height_m_free", std::to_string(free_sum / rivers));
  EXPECT_NEAR(limited_sum / rivers, free_sum / rivers, 0.05 * std::abs(free_sum / rivers) + 0.5);
}

// The world's sea level must be a height: NaN and +inf are refused, naming the value; -inf is no sea.
TEST(StreamPower, SeaLevelThatIsNotAHeightIsRefused) {
  Stage stage(stream_power_stage);
  stage.values.set("steps", 2, "");
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    TerrainMaps maps{bumpy(16, 16, 50.0f), 10.0, 10.0, {}};
    maps.sea_level = bad;
    try {
      run_stages(maps, std::span(&stage, 1));
      FAIL() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("sea level"), std::string::npos) << e.what();
    }
  }
  TerrainMaps none{bumpy(16, 16, 50.0f), 10.0, 10.0, {}};
  EXPECT_TRUE(run_stages(none, std::span(&stage, 1)));
}

// The border is base level at its generated height; where it stood above the eroded land inside, it
// comes down to its inner neighbour at the end, so no wall of uneroded heights rims the map.
TEST(StreamPower, TheBorderDoesNotStandAsAWallAroundTheErodedMap) {
  HeightField start = bumpy(40, 40, 30.0f);
  for (int k = 0; k < 40; ++k)
    for (const auto& [i, j] : {std::pair{k, 0}, std::pair{k, 39}, std::pair{0, k}, std::pair{39, k}})
      start.at(i, j) = k == 20 ? 0.0f : 500.0f;  // a high rim with one low outlet on each side
  Stage stage(stream_power_stage);
  stage.values.set("steps", 20, "");
  TerrainMaps maps{start, 10.0, 10.0, {}};
  run_stages(maps, std::span(&stage, 1));
  int lowered = 0;
  for (int k = 0; k < 40; ++k) {
    const int inner = std::clamp(k, 1, 38);
    EXPECT_LE(maps.height.at(k, 0), maps.height.at(inner, 1)) << k;
    EXPECT_LE(maps.height.at(0, k), maps.height.at(1, inner)) << k;
    lowered += maps.height.at(k, 0) < 500.0f;
  }
  EXPECT_GT(lowered, 30);
  EXPECT_EQ(maps.height.at(20, 0), 0.0f);  // an outlet below its neighbour keeps its height
}

// 10,000 steps (on each level) at 24² with every parameter at an end of its range: all at the minimum,
// all at the maximum, alternating both ways. Each run either ends with finite heights and masks (no
// negative area or depth) or is refused before it starts, naming the diffusion it cannot run.
TEST(StreamPower, TenThousandStepsAtTheEndsOfEveryRangeStayFiniteOrAreRefused) {
  const auto specs = stream_power_stage.parameters;
  for (const std::uint32_t pattern : {0u, 0xffffffffu, 0x55555555u, 0xaaaaaaaau}) {
    Stage stage(stream_power_stage);
    for (std::size_t k = 0; k < specs.size(); ++k)
      stage.values.set(k, (pattern >> k) & 1u ? specs[k].max : specs[k].min, "");
    stage.values.set("steps", 10000, "");
    stage.values.set("finest_steps", 10000, "");
    TerrainMaps maps{bumpy(24, 24, 300.0f), 10.0, 10.0, {}};
    maps.sea_level = 20.0;
    try {
      run_stages(maps, std::span(&stage, 1));
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("lower time_step or diffusion"), std::string::npos)
          << "pattern " << pattern << ": " << e.what();
      continue;
    }
    for (float v : maps.height.values()) ASSERT_TRUE(std::isfinite(v)) << "pattern " << pattern;
    for (const auto& [name, mask] : maps.masks)
      for (float v : mask.values())
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << name << ", pattern " << pattern;
  }
}
