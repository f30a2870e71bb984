// Hydraulic erosion on the GPU (issue 12): the compute passes against the C++ reference, reruns, and
// hostile parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gl_test_environment.hpp"
#include "relief/core/hash.hpp"
#include "relief/render/hydraulic_gpu.hpp"
#include "relief/terrain/hydraulic.hpp"

using namespace relief;
using namespace relief::terrain;

namespace {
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
// height and masks; the tolerance allows for hardware whose division or square root rounds differently.
TEST_F(GlTest, HydraulicGpuEqualsCpuReference) {
  render::HydraulicErosionGpu gpu(shaders());
  for (int steps : {10, 100}) {
    for (bool closed : {false, true}) {
      TerrainMaps start{hills(256, 256, 60.0f), 4.0, 4.0, {}};
      TerrainMaps cpu = start, on_gpu = start;
      ParameterValues v = values(steps, closed);
      if (closed) v.set("source_rate", 40.0, "");
      hydraulic::run(cpu, v);
      gpu.run(on_gpu, v, {});
      const Difference height = difference(cpu.height, on_gpu.height);
      RecordProperty("height_max_abs_m_" + std::to_string(steps) + (closed ? "_closed" : "_open"),
                     std::to_string(height.worst));
      EXPECT_LE(height.worst, 1e-3) << steps << " steps, closed " << closed << ", sample " << height.at;
      for (const char* name : mask_names) {
        ASSERT_TRUE(on_gpu.masks.count(name)) << name;
        const Difference d = difference(cpu.masks[name], on_gpu.masks[name]);
        EXPECT_LE(d.worst, 1e-3) << name << ", " << steps << " steps, closed " << closed << ", sample "
                                 << d.at;
        std::printf("%s %d steps closed %d: worst %g at %zu\n", name, steps, int(closed), d.worst, d.at);
      }
      std::printf("height %d steps closed %d: worst %g at %zu\n", steps, int(closed), height.worst,
                  height.at);
    }
  }
}
