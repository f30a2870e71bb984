#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "relief/terrain/stage.hpp"

namespace relief::terrain {

// Runs a pipeline's stages (their C++ references) on a thread of its own, so a viewer stays responsive
// and can draw the heights as the stages reach them: start, pause, resume, cancel, and take the newest
// heights (about ten times a second while it runs, and the final ones). Every call comes from one
// thread, the owner's; the worker only touches what the mutex guards.
class StageWorker {
 public:
  StageWorker() = default;
  ~StageWorker();  // cancels the run and waits for it
  StageWorker(const StageWorker&) = delete;
  StageWorker& operator=(const StageWorker&) = delete;

  // Starts running `stages` on `maps` (a run in progress is cancelled first).
  void start(TerrainMaps maps, std::vector<Stage> stages);
  void pause(bool paused);
  // Stops at the end of the current step; the heights reached so far stay the last taken ones.
  void cancel();
  // Cancels, waits for the thread, and drops what the run published but was not taken.
  void stop();

  struct Status {
    bool running = false;  // started and not finished, cancelled or failed
    bool paused = false;
    double fraction = 0.0;     // of the whole run
    long steps = 0;            // steps finished
    double ms_per_step = 0.0;  // wall time while not paused, over the steps so far
    std::string error;         // why the last run failed (a stage refused the maps or its values)
  };
  Status status() const;

  // The newest heights published since the last call, if any: during the run, then the final ones.
  std::optional<HeightField> take_heights();
  // The masks of a run that finished (not cancelled), once.
  std::optional<std::map<std::string, HeightField, std::less<>>> take_masks();

  // Least time between two heights published during a run.
  static constexpr std::chrono::milliseconds publish_interval{100};

 private:
  void join();

  mutable std::mutex mutex_;
  std::condition_variable resume_;
  std::thread thread_;
  bool cancel_ = false;  // guarded, as everything below
  Status status_;
  std::optional<HeightField> heights_;
  std::optional<std::map<std::string, HeightField, std::less<>>> masks_;
};

}  // namespace relief::terrain
