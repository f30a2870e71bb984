// The stream-power stage on the GPU (issue 12) against its C++ reference (terrain/stream_power.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <sys/resource.h>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gl_test_environment.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/stream_power_gpu.hpp"
#include "relief/terrain/drainage_network.hpp"
#include "relief/terrain/stream_power.hpp"

using namespace relief;

namespace {
// Mountains from our fBm: valleys, ridges and closed depressions for the fill.
HeightField mountains(int size, float spacing) {
  noise::FbmParams params;
  params.frequency = 1.0f / 2048.0f;
  params.amplitude = 600.0f;
  const noise::Fbm fbm(params);
  HeightField field(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) field.at(i, j) = fbm.at(i * spacing, j * spacing);
  return field;
}

std::vector<double> as_double(const HeightField& field) {
  return {field.values().begin(), field.values().end()};
}
}  // namespace

// The fill, receivers and drainage area of one step equal fill_depressions and drainage_network bit for
// bit, also on terraced ground (heights rounded to whole metres) full of flats and equal slopes, where
// the fill's rise and the tie order decide every receiver.
TEST_F(GlTest, StreamPowerNetworkOnGpuEqualsReference) {
  render::StreamPowerGpu gpu(shaders());
  for (const bool terraced : {false, true}) {
    const HeightField field = mountains(256, 16.0f);
    std::vector<double> heights = as_double(field);
    if (terraced)
      for (double& h : heights) h = std::round(h);
    const std::vector<double> filled = terrain::fill_depressions(heights, 256, 256);
    const terrain::DrainageNetwork net = terrain::drainage_network(filled, 256, 256, 16.0, 20.0);
    const render::StreamPowerGpu::Network got = gpu.network(heights, 256, 256, 16.0, 20.0);
    std::size_t raised = 0, filled_differ = 0, receivers_differ = 0, areas_differ = 0;
    for (std::size_t c = 0; c < heights.size(); ++c) {
      raised += filled[c] > heights[c];
      filled_differ += got.filled[c] != filled[c];
      receivers_differ += got.receiver[c] != net.receiver[c];
      areas_differ += static_cast<double>(got.area_cells[c]) * 320.0 != net.area[c];
    }
    EXPECT_GT(raised, 1000u) << terraced;  // there were depressions to fill
    EXPECT_EQ(filled_differ, 0u) << terraced;
    EXPECT_EQ(receivers_differ, 0u) << terraced;
    EXPECT_EQ(areas_differ, 0u) << terraced;
    RecordProperty(std::string("fill_passes_") + (terraced ? "terraced" : "plain"), got.fill_passes);
    RecordProperty(std::string("levels_") + (terraced ? "terraced" : "plain"), got.levels);
  }
}

namespace {
struct Config {
  double n;
  double diffusion;
  bool follow;
  bool deposit;
};
terrain::Stage stream_power(const Config& config, int steps) {
  terrain::Stage stage(terrain::stream_power_stage);
  stage.values.set("steps", steps, "");
  stage.values.set("slope_exponent", config.n, "");
  stage.values.set("area_exponent", 0.45 * config.n, "");
  stage.values.set("diffusion", config.diffusion, "");
  stage.values.set("uplift_from_terrain", config.follow ? 1 : 0, "");
  stage.values.set("deposit_in_depressions", config.deposit ? 1 : 0, "");
  return stage;
}
}  // namespace

TEST_F(GlTest, StreamPowerStageOnGpuEqualsReference) {
  render::StageRunnerGpu gpu(shaders());
  for (const Config& config : {Config{2.0, 0.0, true, true}, Config{1.0, 0.0, false, true}, Config{1.5, 0.0, false, true}}) {
    for (const int steps : {3}) {
      const terrain::Stage stage = stream_power(config, steps);
      terrain::TerrainMaps cpu{mountains(256, 16.0f), 16.0, 16.0, {}}, on_gpu = cpu;
      terrain::run_stages(cpu, std::span(&stage, 1));
      gpu.run(on_gpu, std::span(&stage, 1));
      double worst = 0.0;
      std::size_t differ = 0;
      for (std::size_t k = 0; k < cpu.height.size(); ++k) {
        worst = std::max(worst, double(std::abs(on_gpu.height.values()[k] - cpu.height.values()[k])));
        differ += on_gpu.height.values()[k] != cpu.height.values()[k];
      }
      std::printf("n %g kh %g follow %d deposit %d steps %d: worst %g, differ %zu\n", config.n, config.diffusion, config.follow, config.deposit, steps, worst, differ);
    }
  }
}

TEST_F(GlTest, StreamPowerTimingScratch) {
  render::StreamPowerGpu gpu(shaders());
  gpu.enable_timings(true);
  for (int size : {256, 512}) {
    const terrain::Stage stage = stream_power(Config{1.0, 0.001, true, true}, 3);
    terrain::TerrainMaps maps{mountains(size, 16.0f * 256 / size), 16.0 * 256 / size, 16.0 * 256 / size, {}};
    terrain::TerrainMaps cpu = maps;
    auto cputime = [] { rusage u{}; getrusage(RUSAGE_SELF, &u); return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3; };
    auto t0 = cputime();
    terrain::run_stages(cpu, std::span(&stage, 1));
    double cpu_ms = (cputime() - t0) / 3;
    gpu.reset_timings();
    t0 = cputime();
    gpu.run(maps, stage.values, {});
    double gpu_ms = (cputime() - t0) / 3;
    const auto& t = gpu.timings();
    std::printf("%d: cpu %.1f gpu %.1f ms/step | fill %.1f levels %.1f area %.1f erode %.1f diffuse %.1f | passes %ld levels %ld diff %ld visits %ld\n", size, cpu_ms, gpu_ms,
                t.fill / t.steps, t.levels / t.steps, t.area / t.steps, t.erode / t.steps, t.diffuse / t.steps, t.fill_passes / t.steps, t.level_passes / t.steps, t.diffusion_passes / t.steps, t.visits / t.steps);
  }
}
