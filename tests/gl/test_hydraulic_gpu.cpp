// Hydraulic erosion on the GPU (issue 12): the compute passes against the C++ reference, reruns, and
// hostile parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "gl_test_environment.hpp"
#include "relief/core/hash.hpp"
#include "relief/render/hydraulic_gpu.hpp"
#include "relief/terrain/hydraulic.hpp"

using namespace relief;
using namespace relief::terrain;

namespace {
// What RecordProperty shows: 3 significant digits, small values included (std::to_string prints 0.000000).
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Rolling hills with some roughness: a few sines of different directions plus hash noise, so water
// gathers into channels and lakes.
HeightField hills(int w, int h, float amplitude) {
  HeightField field(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float x = static_cast<float>(i) / static_cast<float>(w),
                  z = static_cast<float>(j) / static_cast<float>(h);
      const std::uint32_t bits =
          hash_combine(hash_u32(static_cast<std::uint32_t>(i) + 7u), static_cast<std::uint32_t>(j));
      field.at(i, j) = amplitude * (0.5f + 0.25f * std::sin(6.1f * x + 1.3f) * std::cos(4.7f * z) +
                                    0.15f * std::sin(13.0f * (x + z)) + 0.03f * hash_to_unit_float(bits));
    }
  return field;
}

ParameterValues values(int steps, bool closed = false) {
  ParameterValues v(hydraulic_stage.parameters);
  v.set("steps", steps, "");
  v.set("closed_boundary", closed ? 1 : 0, "");
  return v;
}

struct Difference {
  double worst = 0.0;
  std::size_t at = 0;
};

Difference difference(const HeightField& a, const HeightField& b) {
  Difference d;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t c = 0; c < a.size() && c < b.size(); ++c) {
    const double e = std::abs(double(a.values()[c]) - double(b.values()[c]));
    if (!(e <= d.worst)) {
      d.worst = e;
      d.at = c;
    }
  }
  return d;
}

const char* const mask_names[] = {"water_depth", "sediment", "eroded_depth", "wetness"};
}  // namespace

// GPU and CPU run the same float operations in the same order. Measured on llvmpipe: bit-identical
// height and masks after 10 and 100 steps, open and closed edges. The tolerance, 1 mm on 60 m of relief
// (and 1e-3 of wetness), leaves room for hardware whose division or square root rounds differently.
TEST_F(GlTest, HydraulicGpuEqualsCpuReference) {
  render::HydraulicErosionGpu gpu(shaders());
  for (int steps : {10, 100}) {
    for (bool closed : {false, true}) {
      TerrainMaps start{hills(256, 256, 60.0f), 4.0, closed ? 3.0 : 4.0, {}};
      TerrainMaps cpu = start, on_gpu = start;
      ParameterValues v = values(steps, closed);
      v.set("rain_rate", 0.01, "");
      if (closed) v.set("source_rate", 40.0, "");
      hydraulic::run(cpu, v);
      gpu.run(on_gpu, v, {});
      const std::string what = std::to_string(steps) + (closed ? " steps, closed" : " steps, open");
      const Difference height = difference(cpu.height, on_gpu.height);
      RecordProperty("height_max_abs_m " + what, number(height.worst));
      EXPECT_LE(height.worst, 1e-3) << what << ", sample " << height.at;
      for (const char* name : mask_names) {
        ASSERT_TRUE(on_gpu.masks.count(name)) << name;
        const Difference d = difference(cpu.masks[name], on_gpu.masks[name]);
        RecordProperty(std::string(name) + "_max_abs " + what, number(d.worst));
        EXPECT_LE(d.worst, 1e-3) << name << ", " << what << ", sample " << d.at;
      }
      // The comparison is of a run that did something.
      float eroded = 0.0f;
      for (float e : cpu.masks["eroded_depth"].values()) eroded = std::max(eroded, e);
      EXPECT_GT(eroded, steps == 10 ? 1e-5f : 1e-3f) << what;
    }
  }
}

TEST_F(GlTest, HydraulicGpuRerunsAreBitIdentical) {
  render::HydraulicErosionGpu gpu(shaders());
  ParameterValues v = values(150);
  v.set("source_rate", 20.0, "");
  TerrainMaps a{hills(96, 80, 40.0f), 2.0, 2.5, {}}, b = a;
  gpu.run(a, v, {});
  gpu.run(b, v, {});
  for (std::size_t c = 0; c < a.height.size(); ++c)
    ASSERT_EQ(a.height.values()[c], b.height.values()[c]) << c;
  for (const char* name : mask_names)
    for (std::size_t c = 0; c < a.height.size(); ++c)
      ASSERT_EQ(a.masks[name].values()[c], b.masks[name].values()[c]) << name << " " << c;
}

// A run cancelled after 7 steps leaves what 7 steps make, and starts from the maps' water_depth mask as
// the reference does.
TEST_F(GlTest, HydraulicGpuCancelsAfterAWholeStepAndStartsFromStandingWater) {
  render::HydraulicErosionGpu gpu(shaders());
  TerrainMaps start{hills(64, 64, 30.0f), 2.0, 2.0, {}};
  start.masks["water_depth"] = HeightField(64, 64, 0.2f);
  ParameterValues v = values(50);
  v.set("rain_fraction_of_run", 1.0, "");
  TerrainMaps cancelled = start, cpu = start;
  int calls = 0;
  gpu.run(cancelled, v, [&](double) { return ++calls < 7; });
  EXPECT_EQ(calls, 7);
  v.set("steps", 7, "");
  hydraulic::run(cpu, v);
  EXPECT_LE(difference(cpu.height, cancelled.height).worst, 1e-4);
  EXPECT_LE(difference(cpu.masks["water_depth"], cancelled.masks["water_depth"]).worst, 1e-4);
  EXPECT_GT(cancelled.masks["water_depth"].at(32, 32), 0.0f);
}

// The GPU's share of the hostile-parameter check (the reference runs 10,000 steps): 2000 steps at 64²
// with every parameter at its minimum, at its maximum, and alternating; everything stays finite and
// water and sediment at least 0.
TEST_F(GlTest, HydraulicGpuExtremeParametersStayFinite) {
  render::HydraulicErosionGpu gpu(shaders());
  const auto specs = hydraulic_stage.parameters;
  for (std::uint32_t pattern : {0u, 0xffffffffu, 0x55555555u}) {
    ParameterValues v(specs);
    for (std::size_t k = 0; k < specs.size(); ++k)
      v.set(k, (pattern >> k) & 1u ? specs[k].max : specs[k].min, "");
    v.set("steps", 2000, "");
    TerrainMaps maps{hills(64, 64, 200.0f), 1.0, 1.0, {}};
    gpu.run(maps, v, {});
    for (float x : maps.height.values()) ASSERT_TRUE(std::isfinite(x)) << pattern;
    for (const char* name : mask_names)
      for (float x : maps.masks[name].values())
        ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << pattern << " " << name;
    for (float x : maps.masks["wetness"].values()) ASSERT_LE(x, 1.0f) << pattern;
  }
}
