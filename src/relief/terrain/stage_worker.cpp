#include "relief/terrain/stage_worker.hpp"

#include <utility>

#include "relief/core/error.hpp"

namespace relief::terrain {

StageWorker::~StageWorker() {
  cancel();
  join();
}

void StageWorker::join() {
  if (thread_.joinable()) thread_.join();
}

void StageWorker::start(TerrainMaps maps, std::vector<Stage> stages) {
  cancel();
  join();
  {
    const std::lock_guard lock(mutex_);
    cancel_ = false;
    status_ = Status{};
    status_.running = true;
    heights_.reset();
    masks_.reset();
  }
  thread_ = std::thread([this, maps = std::move(maps), stages = std::move(stages)]() mutable {
    using clock = std::chrono::steady_clock;
    clock::duration busy{};  // time spent running, not paused
    clock::time_point since = clock::now(), last_publish = since;
    maps.watch = [&](const std::function<HeightField()>& heights_so_far) {
      if (clock::now() - last_publish < publish_interval) return;
      HeightField copy = heights_so_far();  // outside the lock: the owner never waits for a copy
      last_publish = clock::now();
      const std::lock_guard lock(mutex_);
      heights_ = std::move(copy);
    };
    const StageProgress progress = [&](double fraction) {
      std::unique_lock lock(mutex_);
      busy += clock::now() - since;
      // run_stages reports 1 again after its last stage's last step: not a step of its own.
      if (fraction != status_.fraction || status_.steps == 0) ++status_.steps;
      status_.fraction = fraction;
      status_.ms_per_step =
          std::chrono::duration<double, std::milli>(busy).count() / static_cast<double>(status_.steps);
      resume_.wait(lock, [&] { return !status_.paused || cancel_; });
      since = clock::now();
      return !cancel_;
    };
    std::string error;
    bool finished = false;
    try {
      finished = run_stages(maps, stages, progress);
    } catch (const Error& e) {
      error = e.what();
    }
    const std::lock_guard lock(mutex_);
    status_.running = false;
    status_.paused = false;
    status_.error = error;
    if (error.empty()) heights_ = std::move(maps.height);
    if (finished) masks_ = std::move(maps.masks);
  });
}

void StageWorker::pause(bool paused) {
  {
    const std::lock_guard lock(mutex_);
    if (!status_.running) return;
    status_.paused = paused;
  }
  resume_.notify_all();
}

void StageWorker::cancel() {
  {
    const std::lock_guard lock(mutex_);
    cancel_ = true;
  }
  resume_.notify_all();
}

void StageWorker::stop() {
  cancel();
  join();
  const std::lock_guard lock(mutex_);
  heights_.reset();
  masks_.reset();
}

StageWorker::Status StageWorker::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

std::optional<HeightField> StageWorker::take_heights() {
  const std::lock_guard lock(mutex_);
  return std::exchange(heights_, std::nullopt);
}

std::optional<std::map<std::string, HeightField, std::less<>>> StageWorker::take_masks() {
  const std::lock_guard lock(mutex_);
  return std::exchange(masks_, std::nullopt);
}

}  // namespace relief::terrain
