#pragma once

#include <CLI/CLI.hpp>

#include "relief/core/grid.hpp"
#include "relief/io/preset.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::app {

// How a command runs the preset's stages (erosion) on the layer stack's height field.
struct PipelineOptions {
  bool no_stages = false;  // --no-stages: the layer stack alone
  bool quiet = false;      // --quiet: no progress on stderr

  void add_to(CLI::App& command);
};

// Runs `preset.stages` (none with --no-stages) on `heights`, samples `spacing_x` by `spacing_z` metres
// apart; progress goes to stderr (a bar redrawn in place on a terminal, a line every 10 % otherwise).
// Returns the maps, heights included.
terrain::TerrainMaps run_pipeline(const TerrainPreset& preset, HeightField heights, double spacing_x,
                                  double spacing_z, const PipelineOptions& options);

}  // namespace relief::app
