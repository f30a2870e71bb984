#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "relief/io/preset.hpp"

namespace relief::app {

// Undo and redo over whole presets: every step is the preset as it was after one change (a widget let
// go, a layer added, a preset loaded, the defaults). Presets are a few kilobytes, so snapshots are
// simpler and safer than inverse operations. It also knows whether the current state is what was last
// saved or loaded (the dirty marker).
class EditHistory {
 public:
  explicit EditHistory(TerrainPreset initial);

  // Makes `state` the current step, labelled `what` ("Layers", "load alpine.json"), if it differs from
  // the current one; the steps that could be redone are dropped. True if a step was added.
  bool record(const TerrainPreset& state, std::string what);
  bool can_undo() const { return current_ > 0; }
  bool can_redo() const { return current_ + 1 < steps_.size(); }
  // Step back or forward; returns the preset to show. Without a step to go to, the current one.
  const TerrainPreset& undo();
  const TerrainPreset& redo();
  const TerrainPreset& current() const { return steps_[current_].preset; }
  // What undo() and redo() would take back or do again (empty when they cannot).
  std::string undo_label() const;
  std::string redo_label() const;
  std::size_t size() const { return steps_.size(); }

  // The current state is the one in the file (after a load or a save).
  void mark_saved() { saved_ = steps_[current_].preset; }
  bool dirty() const { return !(steps_[current_].preset == saved_); }

  static constexpr std::size_t max_steps = 256;  // the oldest steps go first

 private:
  struct Step {
    TerrainPreset preset;
    std::string what;
  };
  std::vector<Step> steps_;
  std::size_t current_ = 0;
  TerrainPreset saved_;
};

// Which part of the preset differs between `before` and `after`, as a label for the history ("Layers",
// "Erosion", "Window", "Shading", ...; "Preset" when several differ).
std::string describe_change(const TerrainPreset& before, const TerrainPreset& after);

}  // namespace relief::app
