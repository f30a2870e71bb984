#include "relief/terrain/stage.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "relief/core/error.hpp"
#include "relief/terrain/hydraulic.hpp"
#include "relief/terrain/stream_power.hpp"
#include "relief/terrain/thermal.hpp"

namespace relief::terrain {

std::span<const StageKind* const> stage_kinds() {
  static constexpr std::array<const StageKind*, 3> kinds = {&stream_power_stage, &thermal_stage,
                                                            &hydraulic_stage};
  return kinds;
}

const StageKind& find_stage_kind(std::string_view name) {
  std::string known;
  for (const StageKind* kind : stage_kinds()) {
    if (kind->name == name) return *kind;
    known += (known.empty() ? "" : ", ") + std::string(kind->name);
  }
  throw Error("unknown stage kind '" + std::string(name) + "' (known: " + known + ")");
}

void validate(const TerrainMaps& maps) {
  if (maps.height.width() < 3 || maps.height.height() < 3)
    throw Error("a terrain of " + std::to_string(maps.height.width()) + " x " +
                std::to_string(maps.height.height()) + " samples is too small to erode (at least 3 x 3)");
  for (double spacing : {maps.spacing_x, maps.spacing_z})
    if (!std::isfinite(spacing) || spacing <= 0.0)
      throw Error("sample spacing " + format_shortest(spacing) + " m is not a finite distance above 0");
  if (std::isnan(maps.sea_level) || maps.sea_level == std::numeric_limits<double>::infinity())
    throw Error("sea level " + format_shortest(maps.sea_level) +
                " m is not a height (a finite value, or -inf for no sea)");
  const HeightField& h = maps.height;
  for (int j = 0; j < h.height(); ++j)
    for (int i = 0; i < h.width(); ++i)
      if (!std::isfinite(h.at(i, j)))
        throw Error("height at sample (" + std::to_string(i) + ", " + std::to_string(j) + ") is " +
                    format_shortest(h.at(i, j)) + ": stages need finite heights");
}

bool run_stages(TerrainMaps& maps, std::span<const Stage> stages, const StageProgress& progress) {
  validate(maps);
  const auto count = static_cast<double>(stages.size());
  for (std::size_t s = 0; s < stages.size(); ++s) {
    bool cancelled = false;
    const StageProgress within = [&](double fraction) {
      if (!progress) return true;
      cancelled = !progress((static_cast<double>(s) + fraction) / count);
      return !cancelled;
    };
    stages[s].kind->run(maps, stages[s].values, within);
    if (cancelled) return false;
  }
  if (progress) progress(1.0);
  return true;
}

}  // namespace relief::terrain
