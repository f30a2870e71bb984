#include "viewer/edit_history.hpp"

#include <utility>

namespace relief::app {

EditHistory::EditHistory(TerrainPreset initial) : saved_(initial) {
  steps_.push_back({std::move(initial), "open"});
}

bool EditHistory::record(const TerrainPreset& state, std::string what) {
  if (state == current()) return false;
  steps_.resize(current_ + 1);
  steps_.push_back({state, std::move(what)});
  if (steps_.size() > max_steps) steps_.erase(steps_.begin());
  current_ = steps_.size() - 1;
  return true;
}

const TerrainPreset& EditHistory::undo() {
  if (can_undo()) --current_;
  return current();
}

const TerrainPreset& EditHistory::redo() {
  if (can_redo()) ++current_;
  return current();
}

std::string EditHistory::undo_label() const {
  return can_undo() ? steps_[current_].what : std::string();
}

std::string EditHistory::redo_label() const {
  return can_redo() ? steps_[current_ + 1].what : std::string();
}

std::string describe_change(const TerrainPreset& before, const TerrainPreset& after) {
  std::string label;
  int parts = 0;
  auto part = [&](bool differs, const char* name) {
    if (!differs) return;
    ++parts;
    label = name;
  };
  part(!(before.terrain == after.terrain), "Layers");
  part(!(before.stages == after.stages), "Erosion");
  part(!(before.window == after.window) || before.heightmap_size != after.heightmap_size ||
           before.grid_size != after.grid_size,
       "Window");
  part(!(before.shading == after.shading), "Shading");
  part(!(before.lod == after.lod), "Level of detail");
  part(!(before.camera == after.camera), "Camera");
  part(!(before.trees == after.trees) || !(before.materials == after.materials), "Trees");
  return parts == 1 ? label : "Preset";
}

}  // namespace relief::app
