#pragma once

#include <functional>
#include <vector>

#include "relief/terrain/stage.hpp"

namespace relief::terrain {

// Fluvial erosion by the stream-power law with uplift and hillslope diffusion,
//   dh/dt = U - K A^m S^n + k_h laplacian(h),
// where A is the drainage area and S the slope towards the D8 receiver. The C++ reference: each step
// fills closed depressions (the fill is deposited sediment), routes flow by steepest descent, accumulates
// the area, and solves the erosion term implicitly from the outlets upstream (Braun & Willett 2013: O(n),
// stable at any time step; Newton's method per cell where n != 1). The border and the world's sea
// (TerrainMaps::sea_level) are base level. Hillslopes steeper than the slope limit fail: what stands
// above the limit from its receiver is removed in the same upstream sweep (threshold hillslopes).
// Masks: drainage_area (m², of the last step), eroded_depth and sediment (m below or above the start
// plus its uplift: the net change, so material moved twice counts once).
extern const StageKind stream_power_stage;

// The stage's parameters as its solvers read them.
struct StreamPowerSettings {
  double time_step = 0, uplift = 0, erodibility = 0, area_exponent = 0, slope_exponent = 1;
  double diffusion = 0;
  double max_slope = 0;  // tan of the slope limit; infinite when there is none
  double sea_level = 0;  // the world's: ground at or below it is base level
  bool uplift_from_terrain = true, deposit_in_depressions = true;
  int steps = 0, levels = 1, finest_steps = 0;
};
StreamPowerSettings stream_power_settings(const ParameterValues& values, double sea_level);

// The explicit diffusion of one step: sub-steps of `sub_time` years each, as stability needs
// (dt k (2/dx² + 2/dz²) <= 1/2 a sub-step). Throws relief::Error, naming the values, where a step needs
// more than 1024 (capping them instead would blow up).
struct DiffusionSchedule {
  int substeps = 0;  // 0 without diffusion
  double sub_time = 0;
};
DiffusionSchedule diffusion_schedule(double diffusion, double time_step, double dx, double dz);

// One level of the multi-scale schedule, handed to a solver.
struct StreamPowerLevel {
  int width = 0, height = 0;
  double dx = 0, dz = 0;
  // dx dz minus a finest cell's area: a coarse cell counts its own area as one finest cell.
  double own_area_excess = 0;
  const std::vector<double>* uplift_rate = nullptr;  // m/yr a cell, 0 on base level
  int steps = 0;
};
// Runs level.steps steps on the level's heights h, calling step_done after each (false: stop at once).
// Returns the drainage area (m² a cell) of the last step's network, or nothing if no step ran.
using StreamPowerSolver = std::function<std::vector<double>(
    std::vector<double>& h, const StreamPowerLevel& level, const StreamPowerSettings& settings,
    const std::function<bool()>& step_done)>;

// The stage around any solver of its levels (the reference's, or the GPU's): the checks, the level
// pyramid, the resampling between levels, progress and cancelling, the masks.
void run_stream_power(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress,
                      const StreamPowerSolver& solver);

}  // namespace relief::terrain
