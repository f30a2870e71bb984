#pragma once

#include <map>

#include "relief/core/parameter.hpp"
#include "relief/gl/shader.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::render {

// The hydraulic stage (terrain/hydraulic.hpp) in compute shaders: the state lives in storage buffers for
// the whole run, three passes a step, each cell writing only itself (no float atomics), the same float
// operations in the same order as the C++ reference. The step's dt stays on the GPU: pass 2 reduces the
// fastest signal with an order-independent atomicMax on its float bits, and the next step reads it.
class HydraulicErosionGpu {
 public:
  explicit HydraulicErosionGpu(const gl::ShaderLibrary& library);
  // Uploads the height field, runs every step, reads the height field and the masks back into `maps`.
  // A cancelled run (progress returning false) keeps what the last whole step made.
  void run(terrain::TerrainMaps& maps, const ParameterValues& values, const terrain::StageProgress& progress);

 private:
  struct Programs {
    gl::Program flux, water, sediment;
  };
  const Programs& programs(bool closed_boundary);

  const gl::ShaderLibrary* library_;
  std::map<bool, Programs> programs_;  // built for each boundary on first use
};

}  // namespace relief::render
