// The stream-power stage on the GPU (issue 12) against its C++ reference (terrain/stream_power.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "gl_test_environment.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/stream_power_gpu.hpp"
#include "relief/terrain/drainage_network.hpp"
#include "relief/terrain/stream_power.hpp"

using namespace relief;

namespace {
// Mountains from our fBm, from below sea level (0 m) to about 600 m: valleys, ridges, coasts and closed
// depressions for the fill.
HeightField mountains(int size, double spacing) {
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

std::vector<char> below(const std::vector<double>& heights, double sea_level) {
  std::vector<char> sea(heights.size());
  for (std::size_t c = 0; c < heights.size(); ++c) sea[c] = heights[c] <= sea_level ? 1 : 0;
  return sea;
}

// The fill's fixed point W_c = max(h_c, min over neighbours of W_n + rise(W_n)) by a plain priority flood
// (every cell through the queue in order of its filled height): the order-independent fill the GPU
// computes (skipped, as the reference's, when every cell drains already). Written here apart from the
// reference's fill_depressions, which must reach the same heights: it once took raised cells through a
// FIFO first (Barnes' "pit" queue), which on exact flats drained them towards the spill cell its queue
// reached first, and the tests below caught the difference.
std::vector<double> fixed_point_fill(const std::vector<double>& heights, int w, int h,
                                     const std::vector<char>& outlets) {
  constexpr int dx[8] = {1, -1, 0, 0, 1, -1, 1, -1}, dz[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  // Like fill_depressions, nothing to do when every cell that is not an outlet has a lower neighbour.
  bool drains = true;
  for (int j = 1; j < h - 1 && drains; ++j)
    for (int i = 1; i < w - 1 && drains; ++i) {
      const auto c = static_cast<std::size_t>(j * w + i);
      bool lower = outlets[c] != 0;
      for (int k = 0; k < 8 && !lower; ++k)
        lower = heights[static_cast<std::size_t>((j + dz[k]) * w + i + dx[k])] < heights[c];
      drains = lower;
    }
  if (drains) return heights;
  std::vector<double> filled = heights;
  std::vector<char> done(filled.size(), 0);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const auto c = static_cast<std::size_t>(j * w + i);
      if (i == 0 || j == 0 || i == w - 1 || j == h - 1 || outlets[c]) {
        open.push({filled[c], static_cast<std::int32_t>(c)});
        done[c] = 1;
      }
    }
  while (!open.empty()) {
    const auto [level, c] = open.top();
    open.pop();
    const double spill = level + std::max(1e-9, std::abs(level) * 1e-9);
    for (int k = 0; k < 8; ++k) {
      const int i = c % w + dx[k], j = c / w + dz[k];
      if (i < 0 || j < 0 || i >= w || j >= h) continue;
      const auto n = static_cast<std::size_t>(j * w + i);
      if (done[n]) continue;
      done[n] = 1;
      filled[n] = std::max(filled[n], spill);
      open.push({filled[n], static_cast<std::int32_t>(n)});
    }
  }
  return filled;
}

struct Config {
  double n = 1.0;
  double diffusion = 0.001;
  bool follow = true;
  bool deposit = true;
  int levels = 1;
  double sea_level = 0.0;     // the world's (TerrainMaps::sea_level)
  double slope_limit = 90.0;  // degrees; 90: none
};

terrain::TerrainMaps maps_of(const HeightField& field, double dx, double dz, double sea_level) {
  terrain::TerrainMaps maps{field, dx, dz, {}};
  maps.sea_level = sea_level;
  return maps;
}

terrain::Stage stream_power(const Config& config, int steps) {
  terrain::Stage stage(terrain::stream_power_stage);
  stage.values.set("steps", steps, "");
  stage.values.set("slope_exponent", config.n, "");
  stage.values.set("area_exponent", 0.45 * config.n, "");
  stage.values.set("diffusion", config.diffusion, "");
  stage.values.set("uplift_from_terrain", config.follow ? 1 : 0, "");
  stage.values.set("deposit_in_depressions", config.deposit ? 1 : 0, "");
  stage.values.set("levels", config.levels, "");
  stage.values.set("finest_steps", steps, "");
  stage.values.set("slope_limit", config.slope_limit, "");
  return stage;
}

std::string describe(const Config& c, int steps) {
  return "n " + std::to_string(c.n) + ", diffusion " + std::to_string(c.diffusion) +
         ", uplift_from_terrain " + std::to_string(c.follow) + ", deposit " + std::to_string(c.deposit) +
         ", levels " + std::to_string(c.levels) + ", slope limit " + std::to_string(c.slope_limit) + ", " +
         std::to_string(steps) + " steps";
}

struct Difference {
  double worst = 0.0;      // metres
  std::size_t differ = 0;  // samples not bit-identical
};
Difference compare(const HeightField& a, const HeightField& b) {
  Difference d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d.worst = std::max(d.worst, std::abs(double(a.values()[k]) - double(b.values()[k])));
    d.differ += a.values()[k] != b.values()[k];
  }
  return d;
}
}  // namespace

// The fill, receivers and drainage area of one step equal fill_depressions and drainage_network bit for
// bit, with and without a sea (inner outlets).
TEST_F(GlTest, StreamPowerNetworkOnGpuEqualsReference) {
  render::StreamPowerGpu gpu(shaders());
  const std::vector<double> heights = as_double(mountains(256, 16.0));
  for (const double sea_level : {-1e4, 0.0}) {
    const std::vector<char> sea = below(heights, sea_level);
    const std::vector<double> filled = terrain::fill_depressions(heights, 256, 256, &sea);
    const terrain::DrainageNetwork net = terrain::drainage_network(filled, 256, 256, 16.0, 20.0, &sea);
    const render::StreamPowerGpu::Network got = gpu.network(heights, 256, 256, 16.0, 20.0, sea_level);
    std::size_t raised = 0, filled_differ = 0, receivers_differ = 0, areas_differ = 0, outlets = 0;
    for (std::size_t c = 0; c < heights.size(); ++c) {
      raised += filled[c] > heights[c];
      filled_differ += got.filled[c] != filled[c];
      receivers_differ += got.receiver[c] != net.receiver[c];
      areas_differ += static_cast<double>(got.area_cells[c]) * 320.0 != net.area[c];
      outlets += net.receiver[c] == static_cast<std::int32_t>(c);
    }
    EXPECT_GT(raised, 1000u) << sea_level;  // there were depressions to fill
    EXPECT_GT(outlets, sea_level > -1e4 ? 5000u : 1000u);
    EXPECT_EQ(filled_differ, 0u) << sea_level;
    EXPECT_EQ(receivers_differ, 0u) << sea_level;
    EXPECT_EQ(areas_differ, 0u) << sea_level;
  }
}

// On terraced ground (heights rounded to whole metres), full of exact flats and equal slopes, the GPU
// fill is the order-independent fixed point bit for bit, and receivers and areas follow it with the
// reference's slopes and tie order; the reference's fill_depressions reaches the same heights.
TEST_F(GlTest, StreamPowerFillOnFlatsIsTheFixedPoint) {
  render::StreamPowerGpu gpu(shaders());
  std::vector<double> heights = as_double(mountains(256, 16.0));
  for (double& h : heights) h = std::round(h);
  const std::vector<char> sea = below(heights, 0.0);
  const std::vector<double> filled = fixed_point_fill(heights, 256, 256, sea);
  const terrain::DrainageNetwork net = terrain::drainage_network(filled, 256, 256, 16.0, 16.0, &sea);
  const render::StreamPowerGpu::Network got = gpu.network(heights, 256, 256, 16.0, 16.0, 0.0);
  const std::vector<double> reference = terrain::fill_depressions(heights, 256, 256, &sea);
  std::size_t flat = 0, filled_differ = 0, receivers_differ = 0, areas_differ = 0, reference_differs = 0;
  for (std::size_t c = 0; c < heights.size(); ++c) {
    flat += filled[c] != heights[c];
    filled_differ += got.filled[c] != filled[c];
    receivers_differ += got.receiver[c] != net.receiver[c];
    areas_differ += static_cast<double>(got.area_cells[c]) * 256.0 != net.area[c];
    reference_differs += reference[c] != filled[c];
  }
  EXPECT_GT(flat, 2000u);
  EXPECT_EQ(filled_differ, 0u);
  EXPECT_EQ(receivers_differ, 0u);
  EXPECT_EQ(areas_differ, 0u);
  EXPECT_EQ(reference_differs, 0u);
}

// The stage at 256² after 10 and 100 steps: GPU = CPU within 1e-6 m (measured: bit-identical), masks
// too, for n = 1, 2 and 1.5 (Newton with the shader's pow), with and without diffusion, uplift following
// the terrain or not, the multi-scale schedule. Without uplift_from_terrain these runs do not deposit
// in depressions: with uniform uplift the filled lakes stay flat to within the fill's rise, where the
// reference's fill is order-dependent (see StreamPowerWithFlatLakesMatchesTheFixedPointReference).
TEST_F(GlTest, StreamPowerStageOnGpuEqualsReference) {
  render::StageRunnerGpu gpu(shaders());
  const HeightField start = mountains(256, 16.0);
  // Diffusion 0.05 m²/yr needs 4 explicit sub-steps a step on this grid, the others one.
  const Config configs[] = {
      {1.0, 0.001, true, true, 1},
      {1.0, 0.0, false, false, 1},
      {2.0, 0.01, true, true, 1},
      {2.0, 0.0, false, false, 1},
      {1.0, 0.05, true, true, 1},
      {1.5, 0.001, true, true, 1},
      {1.0, 0.001, true, true, 3},
      {1.0, 0.0, false, true, 2, 0.0, 35.0},
      {2.0, 0.001, true, true, 1, 0.0, 30.0},
  };
  for (const Config& config : configs) {
    for (const int steps : {10, 100}) {
      // n = 1.5 and the multi-scale schedule only add code paths a few steps already cover.
      if ((config.n == 1.5 || config.levels > 1) && steps == 100) continue;
      const terrain::Stage stage = stream_power(config, steps);
      terrain::TerrainMaps cpu = maps_of(start, 16.0, 16.0, config.sea_level), on_gpu = cpu;
      terrain::run_stages(cpu, std::span(&stage, 1));
      ASSERT_TRUE(gpu.has_gpu_pass(*stage.kind));
      gpu.run(on_gpu, std::span(&stage, 1));
      const Difference heights = compare(on_gpu.height, cpu.height);
      const Difference moved = compare(cpu.height, start);
      RecordProperty("max_abs_error_m " + describe(config, steps), std::to_string(heights.worst));
      RecordProperty("samples_differing " + describe(config, steps), std::to_string(heights.differ));
      EXPECT_GT(moved.worst, 1.0) << describe(config, steps);
      EXPECT_LE(heights.worst, 1e-6) << describe(config, steps) << ": " << heights.differ
                                     << " samples differ";
      for (const char* mask : {"drainage_area", "eroded_depth", "sediment"}) {
        ASSERT_TRUE(on_gpu.masks.count(mask)) << mask;
        EXPECT_LE(compare(on_gpu.masks[mask], cpu.masks[mask]).worst, mask[0] == 'd' ? 0.0 : 1e-6)
            << mask << ", " << describe(config, steps);
      }
    }
  }
}

namespace {
// The reference's step loop (terrain/stream_power.cpp, one level) with the order-independent fill in
// place of fill_depressions: what the GPU computes where the reference's pit-first fill depends on the
// order it reaches exact flats.
HeightField fixed_point_reference(const HeightField& start, double spacing, const terrain::Stage& stage,
                                  double sea_level) {
  const ParameterValues& v = stage.values;
  const int w = start.width(), ht = start.height();
  const double dt = v["time_step"], uplift = v["uplift"], k = v["erodibility"], m = v["area_exponent"],
               n = v["slope_exponent"], kh = v["diffusion"];
  const bool follow = v["uplift_from_terrain"] != 0.0, deposit = v["deposit_in_depressions"] != 0.0;
  std::vector<double> h = as_double(start);
  const auto [low, high] = std::minmax_element(h.begin(), h.end());
  std::vector<double> rate(h.size(), uplift);
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      const auto c = static_cast<std::size_t>(j * w + i);
      if (i == 0 || j == 0 || i == w - 1 || j == ht - 1 || h[c] <= sea_level)
        rate[c] = 0.0;
      else if (follow)
        rate[c] = uplift * (h[c] - *low) / (*high - *low);
    }
  for (int step = 0; step < static_cast<int>(v["steps"]); ++step) {
    const std::vector<char> sea = below(h, sea_level);
    const std::vector<double> filled = fixed_point_fill(h, w, ht, sea);
    if (deposit) h = filled;
    const terrain::DrainageNetwork net = terrain::drainage_network(filled, w, ht, spacing, spacing, &sea);
    for (const std::int32_t cell : net.order) {
      const auto c = static_cast<std::size_t>(cell);
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r == c) continue;
      const double raised = h[c] + rate[c] * dt;
      const double f = k * dt * std::pow(net.area[c], m) / std::pow(net.distance[c], n);
      double x = raised;
      if (raised > h[r]) {
        if (n == 1.0) {
          x = (raised + f * h[r]) / (1.0 + f);
        } else {
          for (int iteration = 0; iteration < 50; ++iteration) {
            const double drop = x - h[r];
            const double g = x - raised + f * std::pow(drop, n);
            const double dg = 1.0 + n * f * std::pow(drop, n - 1.0);
            double next = x - g / dg;
            if (next <= h[r]) next = 0.5 * (x + h[r]);
            if (std::abs(next - x) <= 1e-12 * std::max(1.0, std::abs(x))) {
              x = next;
              break;
            }
            x = next;
          }
        }
      }
      h[c] = x;
    }
    if (kh > 0.0) {
      const double limit = 0.5 / (kh * (4.0 / (spacing * spacing)));
      const int substeps = static_cast<int>(std::ceil(dt / limit));
      const double sub = dt / substeps;
      std::vector<double> next = h;
      for (int s = 0; s < substeps; ++s) {
        for (int j = 1; j < ht - 1; ++j)
          for (int i = 1; i < w - 1; ++i) {
            const auto c = static_cast<std::size_t>(j * w + i), uw = static_cast<std::size_t>(w);
            if (sea[c]) continue;
            const double lx = (h[c - 1] - 2.0 * h[c] + h[c + 1]) / (spacing * spacing);
            const double lz = (h[c - uw] - 2.0 * h[c] + h[c + uw]) / (spacing * spacing);
            next[c] = h[c] + sub * kh * (lx + lz);
          }
        h.swap(next);
      }
    }
  }
  // The stage's last act: a border above the land inside it comes down to its inner neighbour.
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      if (i != 0 && j != 0 && i != w - 1 && j != ht - 1) continue;
      const auto c = static_cast<std::size_t>(j * w + i);
      if (h[c] <= sea_level) continue;
      const auto inner = static_cast<std::size_t>(std::clamp(j, 1, ht - 2) * w + std::clamp(i, 1, w - 2));
      h[c] = std::min(h[c], h[inner]);
    }
  HeightField result(w, ht);
  for (std::size_t c = 0; c < h.size(); ++c) result.values()[c] = static_cast<float>(h[c]);
  return result;
}
}  // namespace

// Uniform uplift with deposition: the filled lakes stay flat to within the fill's rise from step to
// step, where a fill that depends on the order it reaches flats would route differently. The GPU and the
// stage's reference both equal this test's own step loop with the fixed-point fill, within 1e-6 m,
// after 10 and 100 steps.
TEST_F(GlTest, StreamPowerWithFlatLakesMatchesTheFixedPointReference) {
  render::StageRunnerGpu gpu(shaders());
  const HeightField start = mountains(256, 16.0);
  // Without a sea (only the border drains) the n = 1 runs keep more lakes.
  const double no_sea = -std::numeric_limits<double>::infinity();
  for (const Config& config : {Config{1.0, 0.01, false, true, 1, no_sea}, Config{2.0, 0.0, false, true, 1}}) {
    for (const int steps : {10, 100}) {
      const terrain::Stage stage = stream_power(config, steps);
      const HeightField expected = fixed_point_reference(start, 16.0, stage, config.sea_level);
      terrain::TerrainMaps on_gpu = maps_of(start, 16.0, 16.0, config.sea_level), reference = on_gpu;
      gpu.run(on_gpu, std::span(&stage, 1));
      terrain::run_stages(reference, std::span(&stage, 1));
      const Difference heights = compare(on_gpu.height, expected);
      EXPECT_GT(compare(expected, start).worst, 1.0) << describe(config, steps);
      EXPECT_LE(heights.worst, 1e-6) << describe(config, steps) << ": " << heights.differ
                                     << " samples differ";
      RecordProperty("max_abs_error_m " + describe(config, steps), std::to_string(heights.worst));
      EXPECT_LE(compare(reference.height, expected).worst, 1e-6) << describe(config, steps);
    }
  }
}

// Every run of the same input is the same bit for bit, heights and masks, though cells run in any order
// within a pass.
TEST_F(GlTest, StreamPowerGpuRerunsAreBitIdentical) {
  render::StageRunnerGpu gpu(shaders());
  const terrain::Stage stage = stream_power(Config{2.0, 0.01, true, true, 1}, 20);
  terrain::TerrainMaps first = maps_of(mountains(192, 20.0), 20.0, 20.0, 0.0), second = first;
  gpu.run(first, std::span(&stage, 1));
  gpu.run(second, std::span(&stage, 1));
  ASSERT_GT(compare(first.height, mountains(192, 20.0)).worst, 1.0);
  EXPECT_EQ(compare(first.height, second.height).differ, 0u);
  for (const char* mask : {"drainage_area", "eroded_depth", "sediment"})
    EXPECT_EQ(compare(first.masks[mask], second.masks[mask]).differ, 0u) << mask;
}

// Every cell drains to an outlet: the outlets' areas add up to the whole map, and each receiver drains
// more than its donor; in the stage's mask, the border (the only outlet without a sea) receives it all.
TEST_F(GlTest, StreamPowerGpuDrainsEveryCell) {
  render::StreamPowerGpu gpu(shaders());
  const std::vector<double> heights = as_double(mountains(200, 20.0));
  const render::StreamPowerGpu::Network net = gpu.network(heights, 200, 200, 20.0, 20.0, 0.0);
  std::uint64_t at_outlets = 0;
  for (std::size_t c = 0; c < heights.size(); ++c) {
    const auto r = static_cast<std::size_t>(net.receiver[c]);
    if (r == c)
      at_outlets += net.area_cells[c];
    else
      ASSERT_GT(net.area_cells[r], net.area_cells[c]) << c;
  }
  EXPECT_EQ(at_outlets, heights.size());

  const terrain::Stage stage = stream_power(Config{}, 5);
  terrain::TerrainMaps maps{mountains(200, 20.0), 20.0, 25.0, {}};
  gpu.run(maps, stage.values, {});
  const HeightField& area = maps.masks.at("drainage_area");
  double border = 0.0;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i)
      if (i == 0 || j == 0 || i == 199 || j == 199) border += area.at(i, j);
  EXPECT_EQ(border, 200.0 * 200.0 * 500.0);
}

// After enough steps the landscape stops changing and every inner cell satisfies U = K A^m S^n, with S the
// slope to its receiver: within 1e-3 for n = 1 and 2, as the reference's test checks on the CPU.
TEST_F(GlTest, StreamPowerGpuReachesTheSteadyState) {
  render::StreamPowerGpu gpu(shaders());
  for (const auto& [m, n] : {std::pair{0.45, 1.0}, std::pair{0.9, 2.0}}) {
    HeightField field(48, 40);
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i)
        field.at(i, j) = 5.0f *
                         static_cast<float>(hash_combine(hash_u32(static_cast<std::uint32_t>(i)),
                                                         static_cast<std::uint32_t>(j)) &
                                            0xffffu) /
                         65535.0f;
    terrain::Stage stage(terrain::stream_power_stage);
    stage.values.set("area_exponent", m, "");
    stage.values.set("slope_exponent", n, "");
    // The reference's test runs 1500 steps of 2e4 yr; the implicit solve is stable at any step and its
    // steady state does not depend on the step, so 300 of 1e5 yr reach it in a fifth of the passes.
    stage.values.set("steps", 300, "");
    stage.values.set("time_step", 1e5, "");
    stage.values.set("uplift_from_terrain", 0, "");
    stage.values.set("diffusion", 0, "");
    terrain::TerrainMaps maps{field, 30.0, 40.0, {}};
    gpu.run(maps, stage.values, {});
    const std::vector<double> heights = as_double(maps.height);
    const terrain::DrainageNetwork net =
        terrain::drainage_network(terrain::fill_depressions(maps.height), 48, 40, 30.0, 40.0);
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

// Cancelling between steps keeps the last whole step, as the reference does, masks included.
TEST_F(GlTest, StreamPowerGpuCancelsBetweenSteps) {
  render::StageRunnerGpu gpu(shaders());
  const terrain::Stage stage = stream_power(Config{}, 50);
  terrain::TerrainMaps cpu = maps_of(mountains(128, 32.0), 32.0, 32.0, 0.0), on_gpu = cpu;
  int calls_cpu = 0, calls_gpu = 0;
  EXPECT_FALSE(terrain::run_stages(cpu, std::span(&stage, 1), [&](double) { return ++calls_cpu < 4; }));
  EXPECT_FALSE(gpu.run(on_gpu, std::span(&stage, 1), [&](double) { return ++calls_gpu < 4; }));
  EXPECT_EQ(calls_gpu, calls_cpu);
  EXPECT_EQ(compare(on_gpu.height, cpu.height).differ, 0u);
  for (const char* mask : {"drainage_area", "eroded_depth", "sediment"})
    EXPECT_EQ(compare(on_gpu.masks[mask], cpu.masks[mask]).differ, 0u) << mask;
}

// A river that snakes through the whole map (walls between its reaches, a gap at alternate ends) is far
// longer than the map is wide: the outlet-first order then needs more levels than the GPU first makes
// room for, and grows. Network and a few steps still equal the reference.
TEST_F(GlTest, StreamPowerGpuFollowsARiverLongerThanTheMap) {
  const int size = 64;
  HeightField field(size, size, 500.0f);  // walls
  int rank = 0;                           // cells from the outlet along the river
  for (int j = 1; j < size - 1; j += 2) {
    for (int k = 0; k < size - 2; ++k) {
      const int i = (j / 2) % 2 == 0 ? 1 + k : size - 2 - k;
      field.at(i, j) = 0.01f * static_cast<float>(++rank);
    }
    if (j + 1 < size - 1)
      field.at((j / 2) % 2 == 0 ? size - 2 : 1, j + 1) = 0.01f * static_cast<float>(++rank);
  }
  field.at(0, 1) = 0.0f;  // the mouth, on the border
  const std::vector<double> heights = as_double(field);
  const std::vector<char> sea = below(heights, -1e4);
  const terrain::DrainageNetwork net = terrain::drainage_network(
      terrain::fill_depressions(heights, size, size, &sea), size, size, 10.0, 10.0, &sea);
  render::StreamPowerGpu gpu(shaders());
  const render::StreamPowerGpu::Network got = gpu.network(heights, size, size, 10.0, 10.0);
  EXPECT_GT(got.levels, 1500);  // a level a cell but where the river cuts a corner at a gap
  std::size_t receivers_differ = 0, areas_differ = 0;
  for (std::size_t c = 0; c < heights.size(); ++c) {
    receivers_differ += got.receiver[c] != net.receiver[c];
    areas_differ += static_cast<double>(got.area_cells[c]) * 100.0 != net.area[c];
  }
  EXPECT_EQ(receivers_differ, 0u);
  EXPECT_EQ(areas_differ, 0u);

  const terrain::Stage stage = stream_power(Config{1.0, 0.0, false, true, 1}, 5);
  terrain::TerrainMaps cpu{field, 10.0, 10.0, {}}, on_gpu = cpu;
  terrain::run_stages(cpu, std::span(&stage, 1));
  gpu.run(on_gpu, stage.values, {});
  EXPECT_GT(compare(cpu.height, field).worst, 0.1);
  EXPECT_LE(compare(on_gpu.height, cpu.height).worst, 1e-6);
}
