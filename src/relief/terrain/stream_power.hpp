#pragma once

#include "relief/terrain/stage.hpp"

namespace relief::terrain {

// Fluvial erosion by the stream-power law with uplift and hillslope diffusion,
//   dh/dt = U - K A^m S^n + k_h laplacian(h),
// where A is the drainage area and S the slope towards the D8 receiver. The C++ reference: each step
// fills closed depressions (the fill is deposited sediment), routes flow by steepest descent, accumulates
// the area, and solves the erosion term implicitly from the outlets upstream (Braun & Willett 2013: O(n),
// stable at any time step; Newton's method per cell where n != 1). The border is base level.
// Masks: drainage_area (m², of the last step), eroded_depth and sediment (m below or above the start
// plus its uplift: the net change, so material moved twice counts once).
extern const StageKind stream_power_stage;

}  // namespace relief::terrain
