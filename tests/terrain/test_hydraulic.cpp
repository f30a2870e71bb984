// Hydraulic erosion (issue 12): the water and sediment books balance, still water stays still, water runs
// downhill and carves more where it is steep, the model has no directional bias, reruns repeat, hostile
// parameters stay finite, and the stage runs from the registry and from a preset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/io/preset.hpp"
#include "relief/terrain/hydraulic.hpp"
#include "relief/terrain/stage.hpp"

using namespace relief;
using namespace relief::terrain;

namespace {
// What RecordProperty shows: 3 significant digits, small values included (std::to_string prints 0.000000).
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

float roughness(int i, int j, std::uint32_t seed) {
  return hash_to_unit_float(hash_combine(hash_combine(hash_u32(seed), static_cast<std::uint32_t>(i)),
                                         static_cast<std::uint32_t>(j)));
}

// Hills with channels to find and hollows to fill: two sines and hash roughness.
HeightField hills(int w, int h, float amplitude, std::uint32_t seed = 1) {
  HeightField field(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float x = static_cast<float>(i) / static_cast<float>(w),
                  z = static_cast<float>(j) / static_cast<float>(h);
      field.at(i, j) = amplitude * (0.5f + 0.3f * std::sin(7.0f * x + 0.4f) * std::cos(5.0f * z + 0.9f) +
                                    0.05f * roughness(i, j, seed));
    }
  return field;
}

ParameterValues hydraulic_values(int steps) {
  ParameterValues v(hydraulic_stage.parameters);
  v.set("steps", steps, "");
  return v;
}

double volume(const HeightField& field, double cell_area) {
  double sum = 0.0;
  for (float v : field.values()) sum += double(v) * cell_area;
  return sum;
}

double largest(const HeightField& field) {
  double m = 0.0;
  for (float v : field.values()) m = std::max(m, double(v));
  return m;
}

// The largest difference between a and b read through `map` (b's sample for a's (i, j)).
template <class Map>
double worst_difference(const HeightField& a, const HeightField& b, Map map) {
  double worst = 0.0;
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) {
      const auto [bi, bj] = map(i, j);
      worst = std::max(worst, std::abs(double(a.at(i, j)) - double(b.at(bi, bj))));
    }
  return worst;
}

const char* const mask_names[] = {"water_depth", "sediment", "eroded_depth", "wetness"};
}  // namespace

// In a closed box nothing leaves: bed plus suspended sediment stays what the terrain was, within 1e-5 of
// the total after 1000 steps of rain, erosion and deposition (float state: measured 3e-7), and the
// settled height map keeps it too.
TEST(Hydraulic, MassIsConservedInAClosedBox) {
  TerrainMaps maps{hills(48, 40, 40.0f), 3.0, 2.0, {}};
  const double start = volume(maps.height, 6.0);
  ParameterValues v = hydraulic_values(1000);
  v.set("closed_boundary", 1, "");
  v.set("rain_rate", 0.004, "");
  const hydraulic::Totals totals = hydraulic::run(maps, v);
  EXPECT_EQ(totals.water_outflow, 0.0);
  EXPECT_EQ(totals.sediment_outflow, 0.0);
  const double now = totals.bed + totals.suspended;
  RecordProperty("relative_mass_error", number(std::abs(now - start) / start));
  EXPECT_LE(std::abs(now - start), 1e-5 * start) << "start " << start << ", now " << now;
  EXPECT_LE(std::abs(volume(maps.height, 6.0) - start), 1e-5 * start);
  // Something moved: a conservation test of a run that does nothing would prove nothing.
  EXPECT_GT(volume(maps.masks["eroded_depth"], 6.0), 1e-4 * start);
  EXPECT_GT(totals.suspended, 0.0);
}

// With an open edge the water books balance: what stands now is what fell and sprang, less what
// evaporated and left, within 1e-6 of it (measured 9e-8); each of those terms is in play.
TEST(Hydraulic, WaterBalancesWithAnOpenEdge) {
  TerrainMaps maps{hills(50, 44, 30.0f), 2.0, 2.5, {}};
  ParameterValues v = hydraulic_values(1500);
  v.set("rain_rate", 0.003, "");
  v.set("rain_fraction_of_run", 0.6, "");
  v.set("source_rate", 2.0, "");
  v.set("source_x", 0.3, "");
  v.set("source_z", 0.7, "");
  v.set("evaporation", 0.01, "");
  const hydraulic::Totals t = hydraulic::run(maps, v);
  const double expected = t.rain + t.source - t.evaporated - t.water_outflow;
  RecordProperty("relative_water_error", number(std::abs(t.water - expected) / (t.rain + t.source)));
  EXPECT_LE(std::abs(t.water - expected), 1e-6 * (t.rain + t.source))
      << "water " << t.water << ", books " << expected;
  EXPECT_GT(t.water_outflow, 0.01 * t.rain);
  EXPECT_GT(t.evaporated, 0.01 * t.rain);
  EXPECT_GT(t.water, 0.01 * t.rain);
  EXPECT_GT(t.source, 0.0);
  EXPECT_NEAR(volume(maps.masks["water_depth"], 5.0), t.water, 1e-9 * t.water);
}

// A basin filled to a flat level without rain: the surface is level to float rounding, so the flux stays
// near 0 and neither the bed nor the water moves (measured: no flux at all, nothing moved).
TEST(Hydraulic, StillWaterOnUnevenGroundStaysStill) {
  const int n = 40;
  TerrainMaps maps{HeightField(n, n), 1.5, 1.5, {}};
  HeightField water(n, n);
  const float level = 12.3456f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = static_cast<float>(i - n / 2) / n, z = static_cast<float>(j - n / 2) / n;
      // A bowl with a bumpy floor and rim above the water everywhere near the edge.
      const float ground = 2.1f + 60.0f * (x * x + z * z) + 2.7f * roughness(i, j, 9);
      maps.height.at(i, j) = ground;
      water.at(i, j) = std::max(0.0f, level - ground);
    }
  maps.masks["water_depth"] = water;
  const HeightField ground = maps.height;
  ParameterValues v = hydraulic_values(1000);
  v.set("rain_rate", 0.0, "");
  v.set("evaporation", 0.0, "");
  const hydraulic::Totals t = hydraulic::run(maps, v);
  const auto same = [](int i, int j) { return std::pair{i, j}; };
  const double ground_moved = worst_difference(maps.height, ground, same);
  const double water_moved = worst_difference(maps.masks["water_depth"], water, same);
  RecordProperty("max_speed_m_s", number(t.max_speed));
  RecordProperty("ground_moved_m", number(ground_moved));
  RecordProperty("water_moved_m", number(water_moved));
  EXPECT_GT(t.initial_water, 100.0);
  EXPECT_LE(t.max_speed, 1e-3) << "m/s";
  EXPECT_LE(ground_moved, 1e-5);
  EXPECT_LE(water_moved, 1e-4);
  EXPECT_EQ(t.water_outflow, 0.0);
}

// Rain on a plane tilted down towards x = 0 (with a gentle valley along its middle) leaves over that
// edge, none over the uphill one; a steeper plane loses more ground.
TEST(Hydraulic, WaterRunsDownhillAndCarvesMoreWhereSteep) {
  auto plane = [](double slope) {
    TerrainMaps maps{HeightField(64, 32), 2.0, 2.0, {}};
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 64; ++i)
        maps.height.at(i, j) = static_cast<float>(slope * 2.0 * i + 0.02 * 2.0 * std::abs(j - 15.5)) +
                               0.01f * roughness(i, j, 3);
    return maps;
  };
  ParameterValues v = hydraulic_values(600);
  v.set("rain_rate", 0.005, "");
  v.set("rain_fraction_of_run", 1.0, "");
  double eroded[2] = {0.0, 0.0};
  const double slopes[2] = {0.05, 0.25};
  for (int k = 0; k < 2; ++k) {
    TerrainMaps maps = plane(slopes[k]);
    const HeightField before = maps.height;
    const hydraulic::Totals t = hydraulic::run(maps, v);
    ASSERT_GT(t.water_outflow, 0.2 * t.rain) << "slope " << slopes[k];
    EXPECT_GT(t.edge_outflow[0], 0.9 * t.water_outflow) << "slope " << slopes[k];
    EXPECT_LT(t.edge_outflow[1], 1e-3 * t.water_outflow) << "uphill edge, slope " << slopes[k];
    eroded[k] = volume(before, 4.0) - volume(maps.height, 4.0);
    // The water deepens downhill, where more of the plane drains through.
    const HeightField& depth = maps.masks["water_depth"];
    double low = 0.0, high = 0.0;
    for (int j = 0; j < 32; ++j) {
      low += depth.at(2, j);
      high += depth.at(61, j);
    }
    EXPECT_GT(low, 2.0 * high) << "slope " << slopes[k];
  }
  EXPECT_GT(eroded[0], 0.0);
  EXPECT_GT(eroded[1], 2.0 * eroded[0]);
}

// Eight pipes and sums that mirrors only permute: a mirrored input gives the mirrored output and a quarter
// turn the turned output (measured: exactly; 1e-6 m allowed for float rounding).
TEST(Hydraulic, MirrorsAndQuarterTurnsGiveTheSameTerrain) {
  ParameterValues v = hydraulic_values(300);
  v.set("rain_rate", 0.004, "");
  {
    const int w = 41, h = 30;
    TerrainMaps maps{hills(w, h, 25.0f, 4), 1.5, 2.5, {}};
    for (int j = 0; j < h; ++j)
      for (int i = w / 2 + 1; i < w; ++i) maps.height.at(i, j) = maps.height.at(w - 1 - i, j);
    hydraulic::run(maps, v);
    const auto mirror = [=](int i, int j) { return std::pair{w - 1 - i, j}; };
    EXPECT_LE(worst_difference(maps.height, maps.height, mirror), 1e-6);
    for (const char* name : mask_names)
      EXPECT_LE(worst_difference(maps.masks[name], maps.masks[name], mirror), 1e-6) << name;
    EXPECT_GT(largest(maps.masks["eroded_depth"]), 1e-3);
  }
  {
    const int n = 36;
    TerrainMaps maps{hills(n, n, 25.0f, 5), 2.0, 2.0, {}}, turned = maps;
    // turned(i, j) = maps(j, n - 1 - i): a quarter turn.
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) turned.height.at(i, j) = maps.height.at(j, n - 1 - i);
    hydraulic::run(maps, v);
    hydraulic::run(turned, v);
    const auto turn = [=](int i, int j) { return std::pair{n - 1 - j, i}; };
    EXPECT_LE(worst_difference(maps.height, turned.height, turn), 1e-6);
    for (const char* name : mask_names)
      EXPECT_LE(worst_difference(maps.masks[name], turned.masks[name], turn), 1e-6) << name;
  }
}

TEST(Hydraulic, RerunsAreBitIdentical) {
  ParameterValues v = hydraulic_values(200);
  v.set("source_rate", 5.0, "");
  TerrainMaps a{hills(45, 37, 30.0f), 2.0, 3.0, {}}, b = a;
  hydraulic::run(a, v);
  hydraulic::run(b, v);
  for (std::size_t c = 0; c < a.height.size(); ++c)
    ASSERT_EQ(a.height.values()[c], b.height.values()[c]) << c;
  for (const char* name : mask_names)
    for (std::size_t c = 0; c < a.height.size(); ++c)
      ASSERT_EQ(a.masks[name].values()[c], b.masks[name].values()[c]) << name << " " << c;
}

// Heights, water and masks stay finite, water and sediment at least 0, wetness within [0, 1], the step
// above 0.
void expect_sane(const TerrainMaps& start, const ParameterValues& v, const std::string& what) {
  TerrainMaps maps = start;
  const hydraulic::Totals t = hydraulic::run(maps, v);
  EXPECT_TRUE(std::isfinite(t.water) && std::isfinite(t.suspended) && std::isfinite(t.bed)) << what;
  for (float x : maps.height.values()) ASSERT_TRUE(std::isfinite(x)) << what;
  for (const char* name : mask_names)
    for (float x : maps.masks.at(name).values())
      ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << what << ": " << name;
  for (float x : maps.masks.at("wetness").values()) ASSERT_LE(x, 1.0f) << what;
  EXPECT_GT(t.min_time_step, 0.0) << what;
}

// Every parameter at the ends of its range: parameter k at its maximum where the pattern's bit k is set,
// at its minimum elsewhere.
ParameterValues at_ends(std::uint32_t pattern, int steps) {
  ParameterValues v(hydraulic_stage.parameters);
  const auto specs = hydraulic_stage.parameters;
  for (std::size_t k = 0; k < specs.size(); ++k)
    v.set(k, (pattern >> k) & 1u ? specs[k].max : specs[k].min, "");
  v.set("steps", steps, "");
  return v;
}

class HydraulicExtremes : public ::testing::TestWithParam<std::uint32_t> {};

// 10,000 steps at 64² with every parameter at an end of its range: all at the minimum, all at the
// maximum, alternating both ways, and the wettest, least damped corner (the most rain and source, no
// friction, evaporation or deposition, the longest step, the shallowest capacity depth, closed edges).
TEST_P(HydraulicExtremes, TenThousandStepsStayFinite) {
  const TerrainMaps start{hills(64, 64, 200.0f, 7), 1.0, 1.0, {}};
  expect_sane(start, at_ends(GetParam(), 10000), "pattern " + std::to_string(GetParam()));
}

std::uint32_t wettest_pattern() {
  std::uint32_t pattern = 0;
  const auto specs = hydraulic_stage.parameters;
  for (std::size_t k = 0; k < specs.size(); ++k)
    for (const char* key : {"max_time_step", "rain_rate", "rain_fraction_of_run", "sediment_capacity",
                            "dissolving", "closed_boundary", "source_rate", "source_x"})
      if (specs[k].key == key) pattern |= 1u << k;
  return pattern;
}

INSTANTIATE_TEST_SUITE_P(Hydraulic, HydraulicExtremes,
                         ::testing::Values(0u, 0xffffffffu, 0x55555555u, 0xaaaaaaaau, wettest_pattern()));

// Each parameter alone at either end, the others at their defaults (1000 steps at 64²).
TEST(Hydraulic, EachParameterAtEitherEndStaysFinite) {
  const TerrainMaps start{hills(64, 64, 200.0f, 7), 1.0, 1.0, {}};
  const auto specs = hydraulic_stage.parameters;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    if (specs[k].key == "steps") continue;
    for (double value : {specs[k].min, specs[k].max}) {
      ParameterValues v = hydraulic_values(1000);
      v.set(k, value, "");
      expect_sane(start, v, std::string(specs[k].key) + " = " + std::to_string(value));
    }
  }
}

// The stage is in the registry and in presets, whose reader reads its parameter table.
TEST(Hydraulic, RunsThroughTheRegistryAndAPreset) {
  nlohmann::json document = to_json(TerrainPreset{});
  document["stages"] = nlohmann::json::array(
      {{{"kind", "hydraulic"}, {"steps", 120}, {"rain_rate", 0.01}, {"closed_boundary", true}}});
  const TerrainPreset preset = preset_from_json(document);
  ASSERT_EQ(preset.stages.size(), 1u);
  EXPECT_EQ(preset.stages[0].kind, &find_stage_kind("hydraulic"));
  EXPECT_EQ(preset.stages[0].values["steps"], 120);
  EXPECT_EQ(preset.stages[0].values["closed_boundary"], 1.0);
  EXPECT_EQ(to_json(preset).at("stages").at(0).at("rain_rate"), 0.01);

  TerrainMaps maps{hills(40, 40, 20.0f), 2.0, 2.0, {}}, direct = maps;
  double last = -1.0;
  bool increasing = true;
  ASSERT_TRUE(run_stages(maps, preset.stages, [&](double f) {
    increasing = increasing && f >= last;
    last = f;
    return true;
  }));
  EXPECT_TRUE(increasing);
  EXPECT_EQ(last, 1.0);
  for (std::string_view name : hydraulic_stage.masks) ASSERT_TRUE(maps.masks.count(name)) << name;
  hydraulic::run(direct, preset.stages[0].values);
  for (std::size_t c = 0; c < maps.height.size(); ++c)
    ASSERT_EQ(maps.height.values()[c], direct.height.values()[c]);
  EXPECT_GT(largest(maps.masks["water_depth"]), 0.0);

  // Cancelled after the 10th step: the maps are what 10 steps make.
  TerrainMaps cancelled{hills(40, 40, 20.0f), 2.0, 2.0, {}}, ten = cancelled;
  int calls = 0;
  EXPECT_FALSE(run_stages(cancelled, preset.stages, [&](double) { return ++calls < 10; }));
  ParameterValues v = preset.stages[0].values;
  v.set("steps", 10, "");
  v.set("rain_fraction_of_run", 1.0, "");  // rain stops at the same step in both
  ASSERT_GE(hydraulic::settings(ten, preset.stages[0].values).rain_steps, 10);
  hydraulic::run(ten, v);
  for (std::size_t c = 0; c < ten.height.size(); ++c)
    ASSERT_EQ(cancelled.height.values()[c], ten.height.values()[c]) << c;
}

// Every parameter is described: a range, a default inside it, a help text; bad values are refused.
TEST(Hydraulic, ParametersAreDescribedAndChecked) {
  for (const ParameterSpec& spec : hydraulic_stage.parameters) {
    EXPECT_LT(spec.min, spec.max) << spec.key;
    EXPECT_NO_THROW(check_parameter(spec, spec.default_value, spec.key));
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    EXPECT_FALSE(spec.label.empty()) << spec.key;
  }
  ParameterValues v(hydraulic_stage.parameters);
  EXPECT_THROW(v.set("rain_rate", -0.1, ""), Error);
  EXPECT_THROW(v.set("closed_boundary", 0.5, ""), Error);
  EXPECT_THROW(v.set("max_time_step", 0.0, ""), Error);
  TerrainMaps maps{hills(8, 8, 1.0f), 1.0, 1.0, {}};
  maps.masks["water_depth"] = HeightField(8, 8, -1.0f);
  try {
    hydraulic::run(maps, v);
    FAIL() << "accepted negative water";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("water_depth at sample (0, 0) is -1 m"), std::string::npos)
        << e.what();
  }
}
