// The stage worker (terrain/stage_worker.hpp): the viewer's live erosion. Runs on a thread give the same
// maps as run_stages, publish heights while they run, pause, cancel and report errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>

#include "relief/core/hash.hpp"
#include "relief/terrain/stage_worker.hpp"
#include "relief/terrain/stream_power.hpp"
#include "relief/terrain/thermal.hpp"

using namespace relief;
using namespace relief::terrain;
using namespace std::chrono_literals;

namespace {
HeightField bumpy(int size, float amplitude) {
  HeightField field(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      field.at(i, j) = amplitude *
                       static_cast<float>(hash_combine(hash_u32(static_cast<std::uint32_t>(i)),
                                                       static_cast<std::uint32_t>(j)) &
                                          0xffffu) /
                       65535.0f;
  return field;
}

std::vector<Stage> long_run(int steps) {
  Stage fluvial(stream_power_stage);
  fluvial.values.set("steps", steps, "");
  Stage scree(thermal_stage);
  scree.values.set("steps", 10, "");
  return {fluvial, scree};
}

// Polls until the run ends; false if it did not within the time.
bool wait_done(StageWorker& worker, std::chrono::seconds limit = 120s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (worker.status().running) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

bool same(const HeightField& a, const HeightField& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t c = 0; c < a.size(); ++c)
    if (a.values()[c] != b.values()[c]) return false;
  return true;
}
}  // namespace

// The run on the worker is run_stages' run, bit for bit, masks included; while it runs, heights arrive
// that are neither the start nor the end (rivers forming), and the status counts every step.
TEST(StageWorker, RunsTheStagesAndPublishesHeightsOnTheWay) {
  const TerrainMaps start{bumpy(160, 300.0f), 10.0, 10.0, {}};
  const std::vector<Stage> stages = long_run(150);
  TerrainMaps expected = start;
  ASSERT_TRUE(run_stages(expected, stages));

  StageWorker worker;
  worker.start(start, stages);
  std::vector<HeightField> seen;
  while (worker.status().running) {
    if (auto heights = worker.take_heights()) seen.push_back(std::move(*heights));
    std::this_thread::sleep_for(10ms);
  }
  if (auto heights = worker.take_heights()) seen.push_back(std::move(*heights));
  const StageWorker::Status status = worker.status();
  EXPECT_EQ(status.error, "");
  EXPECT_EQ(status.steps, 160);
  EXPECT_EQ(status.fraction, 1.0);
  EXPECT_GT(status.ms_per_step, 0.0);
  ASSERT_GE(seen.size(), 3u) << "the run should last several publish intervals: " << status.ms_per_step * 160
                             << " ms";
  EXPECT_TRUE(same(seen.back(), expected.height));
  int between = 0;
  for (std::size_t k = 0; k + 1 < seen.size(); ++k)
    between += !same(seen[k], start.height) && !same(seen[k], expected.height);
  EXPECT_GE(between, 1);
  const auto masks = worker.take_masks();
  ASSERT_TRUE(masks.has_value());
  for (const char* name : {"drainage_area", "eroded_depth", "sediment", "talus"}) {
    ASSERT_TRUE(masks->count(name)) << name;
    EXPECT_TRUE(same(masks->at(name), expected.masks.at(name))) << name;
  }
  EXPECT_FALSE(worker.take_masks().has_value());  // once
}

// Paused, no step finishes; resumed, the run ends. Cancelled, it stops at a step's end without masks,
// leaving the heights of that step.
TEST(StageWorker, PausesResumesAndCancels) {
  const TerrainMaps start{bumpy(160, 300.0f), 10.0, 10.0, {}};
  StageWorker worker;
  worker.start(start, long_run(400));
  while (worker.status().running && worker.status().steps < 3) std::this_thread::sleep_for(1ms);
  worker.pause(true);
  std::this_thread::sleep_for(200ms);  // the step under way ends
  const long paused_at = worker.status().steps;
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(worker.status().paused);
  EXPECT_EQ(worker.status().steps, paused_at);
  worker.pause(false);
  while (worker.status().running && worker.status().steps < paused_at + 3) std::this_thread::sleep_for(1ms);
  worker.cancel();
  ASSERT_TRUE(wait_done(worker));
  EXPECT_LT(worker.status().steps, 410);
  EXPECT_FALSE(worker.take_masks().has_value());
  const auto heights = worker.take_heights();
  ASSERT_TRUE(heights.has_value());
  EXPECT_FALSE(same(*heights, start.height));
  // A new start after a cancel runs from its own maps.
  worker.start(start, long_run(2));
  ASSERT_TRUE(wait_done(worker));
  EXPECT_EQ(worker.status().steps, 12);
  EXPECT_TRUE(worker.take_masks().has_value());
}

// A stage that refuses its maps ends the run with its message; nothing is published.
TEST(StageWorker, ReportsAStagesRefusal) {
  Stage fluvial(stream_power_stage);
  fluvial.values.set("diffusion", 10, "");
  fluvial.values.set("time_step", 1e7, "");
  StageWorker worker;
  worker.start(TerrainMaps{bumpy(16, 10.0f), 1.0, 1.0, {}}, {fluvial});
  ASSERT_TRUE(wait_done(worker));
  EXPECT_NE(worker.status().error.find("lower time_step or diffusion"), std::string::npos)
      << worker.status().error;
  EXPECT_FALSE(worker.take_heights().has_value());
  EXPECT_FALSE(worker.take_masks().has_value());
}
