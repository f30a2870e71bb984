#pragma once

#include <memory>
#include <string_view>

#include "relief/gl/shader.hpp"
#include "relief/render/hydraulic_gpu.hpp"
#include "relief/render/stream_power_gpu.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::render {

// The GPU passes of the terrain pipeline's stages: compute shaders doing the same operations as the
// stages' C++ references (terrain/*.cpp), so the tests hold GPU = CPU (stream power in double, as its
// reference: stream_power_gpu.hpp). A stage without a GPU pass runs on its reference.
class StageRunnerGpu {
 public:
  explicit StageRunnerGpu(const gl::ShaderLibrary& library);
  StageRunnerGpu(const StageRunnerGpu&) = delete;
  StageRunnerGpu& operator=(const StageRunnerGpu&) = delete;
  ~StageRunnerGpu();

  // True when `kind` has a GPU pass.
  bool has_gpu_pass(const terrain::StageKind& kind) const;
  // Runs the stages in order, each on the GPU where it has a pass, else on its C++ reference; the same
  // progress and cancelling as terrain::run_stages. Returns false if cancelled.
  bool run(terrain::TerrainMaps& maps, std::span<const terrain::Stage> stages,
           const terrain::StageProgress& progress = {});

 private:
  void run_thermal(terrain::TerrainMaps& maps, const ParameterValues& values,
                   const terrain::StageProgress& progress);

  const gl::ShaderLibrary* library_;
  gl::ReloadableProgram thermal_shed_;
  gl::ReloadableProgram thermal_settle_;
  std::unique_ptr<HydraulicErosionGpu> hydraulic_;  // made at its first use: three programs to compile
  std::unique_ptr<StreamPowerGpu> stream_power_;    // likewise: ten
};

}  // namespace relief::render
