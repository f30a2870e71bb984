#include "terrain_pipeline.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace relief::app {

void PipelineOptions::add_to(CLI::App& command) {
  command.add_flag("--no-stages", no_stages, "Skip the preset's stages (erosion): the layer stack alone");
  command.add_flag("--quiet", quiet, "No progress on stderr while the stages run");
}

namespace {
// Progress on stderr: on a terminal one line redrawn in place, else plain lines at every tenth, so logs
// stay readable. Shows the percentage, the stages and the time left at the rate so far.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string what)
      : what_(std::move(what)), terminal_(isatty(STDERR_FILENO) == 1) {}

  bool operator()(double fraction) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int tenth = static_cast<int>(std::floor(fraction * 10.0));
    if (!terminal_ && tenth <= last_tenth_) return true;
    last_tenth_ = tenth;
    const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    if (terminal_) {
      std::fprintf(stderr, "\r%s [%s] %3.0f%%, %.1f s left  ", what_.c_str(), bar.c_str(), fraction * 100.0,
                   left);
      if (fraction >= 1.0) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s: %3.0f%%, %.1f s left\n", what_.c_str(), fraction * 100.0, left);
    }
    return true;
  }

 private:
  std::string what_;
  bool terminal_;
  int last_tenth_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};
}  // namespace

terrain::TerrainMaps run_pipeline(const TerrainPreset& preset, HeightField heights, double spacing_x,
                                  double spacing_z, const PipelineOptions& options,
                                  render::StageRunnerGpu* gpu) {
  terrain::TerrainMaps maps{std::move(heights), spacing_x, spacing_z, {}, world_sea_level(preset)};
  if (options.no_stages || preset.stages.empty()) return maps;
  std::string names;
  for (const terrain::Stage& stage : preset.stages)
    names += (names.empty() ? "" : ", ") + std::string(stage.kind->name);
  ProgressPrinter printer("stages (" + names + ")");
  terrain::StageProgress progress;
  if (!options.quiet) progress = [&printer](double fraction) { return printer(fraction); };
  if (gpu)
    gpu->run(maps, preset.stages, progress);
  else
    terrain::run_stages(maps, preset.stages, progress);
  return maps;
}

terrain::StageProgress stage_progress_for(TerrainPreset& preset, const PipelineOptions& options) {
  if (options.no_stages) preset.stages.clear();
  if (options.quiet || preset.stages.empty()) return {};
  std::string names;
  for (const terrain::Stage& stage : preset.stages)
    names += (names.empty() ? "" : ", ") + std::string(stage.kind->name);
  auto printer = std::make_shared<ProgressPrinter>("stages (" + names + ")");
  return [printer](double fraction) { return (*printer)(fraction); };
}

nlohmann::json describe_pipeline(const TerrainPreset& preset, const PipelineOptions& options,
                                 const render::StageRunnerGpu* gpu) {
  nlohmann::json ran = nlohmann::json::array();
  if (options.no_stages) return ran;
  for (const terrain::Stage& stage : preset.stages)
    ran.push_back({{"kind", std::string(stage.kind->name)},
                   {"path", gpu && gpu->has_gpu_pass(*stage.kind) ? "gpu" : "cpu"}});
  return ran;
}

}  // namespace relief::app
