#pragma once

#include <CLI/CLI.hpp>

#include "relief/core/grid.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::app {

// How a command runs the preset's stages (erosion) on the layer stack's height field.
struct PipelineOptions {
  bool no_stages = false;  // --no-stages: the layer stack alone
  bool quiet = false;      // --quiet: no progress on stderr

  void add_to(CLI::App& command);
};

// Runs `preset.stages` (none with --no-stages) on `heights`, samples `spacing_x` by `spacing_z` metres
// apart: on the GPU where `gpu` is given and the stage has a pass there, else on its C++ reference.
// Progress goes to stderr (a bar redrawn in place on a terminal, a line every 10 % otherwise).
// Returns the maps, heights included.
terrain::TerrainMaps run_pipeline(const TerrainPreset& preset, HeightField heights, double spacing_x,
                                  double spacing_z, const PipelineOptions& options,
                                  render::StageRunnerGpu* gpu = nullptr);
// What the commands that draw (render, view) hand to render::TerrainScene: a progress printer on
// stderr, or nothing with --quiet. Also drops the stages with --no-stages.
terrain::StageProgress stage_progress_for(TerrainPreset& preset, const PipelineOptions& options);

// For the sidecar: each stage's kind, its parameters and where it ran ("gpu" or "cpu").
nlohmann::json describe_pipeline(const TerrainPreset& preset, const PipelineOptions& options,
                                 const render::StageRunnerGpu* gpu);

}  // namespace relief::app
