// The GPU passes of the terrain pipeline against the stages' C++ references (issue 12).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gl_test_environment.hpp"
#include "relief/core/hash.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/terrain/thermal.hpp"

using namespace relief;

namespace {
// Rough ground from our hash with a steep ridge across it: plenty for the talus rule to move.
HeightField rough(int size) {
  HeightField field(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const std::uint32_t bits =
          hash_combine(hash_u32(static_cast<std::uint32_t>(i) + 17u), static_cast<std::uint32_t>(j));
      const float ridge = std::max(0.0f, 40.0f - 3.0f * std::abs(static_cast<float>(i - j)));
      field.at(i, j) = ridge + 8.0f * static_cast<float>(bits & 0xffffu) / 65535.0f;
    }
  return field;
}
}  // namespace

// 256² after 10 and 100 steps: GPU = CPU within 1e-4 m (measured: see the RecordProperty), and the GPU
// run is bit-identical when repeated.
TEST_F(GlTest, ThermalStageOnGpuEqualsCpuReference) {
  render::StageRunnerGpu gpu(shaders());
  for (const int steps : {10, 100}) {
    terrain::Stage stage(terrain::thermal_stage);
    stage.values.set("steps", steps, "");
    stage.values.set("talus_angle", 30.0, "");
    terrain::TerrainMaps cpu{rough(256), 1.0, 1.25, {}}, on_gpu = cpu, again = cpu;
    const HeightField start = cpu.height;
    terrain::run_stages(cpu, std::span(&stage, 1));
    ASSERT_TRUE(gpu.has_gpu_pass(*stage.kind));
    gpu.run(on_gpu, std::span(&stage, 1));
    gpu.run(again, std::span(&stage, 1));
    double worst = 0.0, moved = 0.0;
    for (std::size_t k = 0; k < cpu.height.size(); ++k) {
      worst = std::max(worst, double(std::abs(on_gpu.height.values()[k] - cpu.height.values()[k])));
      moved = std::max(moved, double(std::abs(cpu.height.values()[k] - start.values()[k])));
      ASSERT_EQ(on_gpu.height.values()[k], again.height.values()[k]) << k;
    }
    RecordProperty("max_abs_error_m_" + std::to_string(steps), std::to_string(worst));
    EXPECT_GT(moved, 1.0) << steps;
    EXPECT_LE(worst, 1e-4) << steps << " steps";
    ASSERT_TRUE(on_gpu.masks.count("talus"));
    double worst_mask = 0.0;
    for (std::size_t k = 0; k < cpu.height.size(); ++k)
      worst_mask = std::max(
          worst_mask, double(std::abs(on_gpu.masks["talus"].values()[k] - cpu.masks["talus"].values()[k])));
    EXPECT_LE(worst_mask, 1e-4) << steps;
  }
}

// The runner takes the hydraulic stage's GPU pass too (render/hydraulic_gpu.*, bit-identical to its
// reference on llvmpipe: tests/gl/test_hydraulic_gpu.cpp), in a pipeline with the other stages.
TEST_F(GlTest, StageRunnerRunsEveryGpuPassInAPipeline) {
  render::StageRunnerGpu gpu(shaders());
  terrain::Stage rain(terrain::find_stage_kind("hydraulic"));
  rain.values.set("steps", 20, "");
  terrain::Stage scree(terrain::thermal_stage);
  scree.values.set("steps", 10, "");
  ASSERT_TRUE(gpu.has_gpu_pass(*rain.kind));
  const std::vector<terrain::Stage> stages = {rain, scree};
  terrain::TerrainMaps cpu{rough(64), 2.0, 2.0, {}}, on_gpu = cpu;
  terrain::run_stages(cpu, stages);
  double progress = 0.0;
  gpu.run(on_gpu, stages, [&](double fraction) {
    EXPECT_GE(fraction, progress);
    progress = fraction;
    return true;
  });
  EXPECT_EQ(progress, 1.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < cpu.height.size(); ++k)
    worst = std::max(worst, double(std::abs(on_gpu.height.values()[k] - cpu.height.values()[k])));
  EXPECT_LE(worst, 1e-3);
  for (const auto& [name, mask] : cpu.masks) EXPECT_TRUE(on_gpu.masks.count(name)) << name;
}
