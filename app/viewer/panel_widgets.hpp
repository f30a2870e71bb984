#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "relief/io/preset.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/stage_worker.hpp"

namespace relief::app {

// The panel's editors of the preset's parts, each drawing Dear ImGui widgets for one part in place.
// Every widget has a tooltip: what it does, its unit and range.

// The layer list (select, add, remove, reorder), then the selected layer's blend, noise, shape, mask.
void edit_layers(std::size_t& selected_layer, noise::LayeredTerrain& terrain);

// The stages: each one's parameters from its description (core/parameter.hpp); changes reach `preset`
// when a widget is let go, so the scene erodes again once per edit, not at each step of a drag.
struct StagesDraft {
  std::vector<terrain::Stage> stages;
  bool valid = false;
};
void edit_stages(StagesDraft& draft, TerrainPreset& preset);
// The live run of the stages: progress, speed, pause, stop and run again.
void stage_controls(terrain::StageWorker& worker, render::TerrainScene& scene);

void edit_shading(ShadingSettings& shading);

// The tooltip of the item just drawn, when hovered.
void tooltip(const char* text);

// A message from a widget that refused what was typed (the viewer shows it in the status bar and clears
// it).
std::string& widget_message();

}  // namespace relief::app
