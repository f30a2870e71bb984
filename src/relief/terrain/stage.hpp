#pragma once

#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "relief/core/grid.hpp"
#include "relief/core/parameter.hpp"

namespace relief::terrain {

// What the terrain pipeline works on and produces: the height field (row j = z index, metres), the
// distance between samples, and named masks of the same size that stages write (drainage area, water
// depth, deposited sediment...). Later stages may read the masks of earlier ones. The sea level is
// the world's (a preset's where it draws water): stages that need a base level end their rivers there.
struct TerrainMaps {
  HeightField height;
  double spacing_x = 1.0;  // metres between neighbouring columns
  double spacing_z = 1.0;  // and rows
  std::map<std::string, HeightField, std::less<>> masks;
  double sea_level = -std::numeric_limits<double>::infinity();  // metres; none by default
  // Optional: the stages' C++ references call it after each step with a reader of the heights reached so
  // far (full size; valid during the call, copying only when called), so a viewer can draw erosion as it
  // happens. The GPU passes do not call it.
  std::function<void(const std::function<HeightField()>& heights_so_far)> watch = {};
};

// Called by long stages between steps with the fraction done in [0, 1]; returning false cancels the
// run (the maps are then left as the last whole step made them).
using StageProgress = std::function<bool(double fraction)>;

// One kind of stage: its name (the preset's "kind"), its parameters described once, the masks it writes,
// and its C++ reference. A new stage is its own files plus one line in stage_kinds() (stage.cpp).
struct StageKind {
  std::string_view name;
  std::string_view help;
  std::span<const ParameterSpec> parameters;
  std::span<const std::string_view> masks;
  void (*run)(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress);
};

// Every stage kind, in the order the viewer lists them.
std::span<const StageKind* const> stage_kinds();
// The kind named `name`; throws relief::Error naming it and the known kinds.
const StageKind& find_stage_kind(std::string_view name);

// A stage of a pipeline: a kind and its values (the kind's defaults until set).
struct Stage {
  const StageKind* kind = nullptr;
  ParameterValues values;

  Stage() = default;
  explicit Stage(const StageKind& k) : kind(&k), values(k.parameters) {}
  bool operator==(const Stage& other) const { return kind == other.kind && values == other.values; }
};

// Runs `stages` in order on `maps`; `progress` sees the fraction of the whole run. Returns false if it
// was cancelled. Throws relief::Error for maps the stages cannot work on (smaller than 3 x 3, spacing not
// finite and positive, non-finite heights).
bool run_stages(TerrainMaps& maps, std::span<const Stage> stages, const StageProgress& progress = {});

// The checks run_stages makes before any stage runs.
void validate(const TerrainMaps& maps);

}  // namespace relief::terrain
