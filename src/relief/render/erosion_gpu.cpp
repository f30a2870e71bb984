#include "relief/render/erosion_gpu.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"
#include "relief/terrain/hydraulic.hpp"
#include "relief/terrain/stream_power.hpp"
#include "relief/terrain/thermal.hpp"

namespace relief::render {

StageRunnerGpu::StageRunnerGpu(const gl::ShaderLibrary& library)
    : library_(&library),
      thermal_shed_(library, {{GL_COMPUTE_SHADER, "thermal_shed.comp.glsl"}}),
      thermal_settle_(library, {{GL_COMPUTE_SHADER, "thermal_settle.comp.glsl"}}) {}

StageRunnerGpu::~StageRunnerGpu() = default;

bool StageRunnerGpu::has_gpu_pass(const terrain::StageKind& kind) const {
  return &kind == &terrain::thermal_stage || &kind == &terrain::hydraulic_stage ||
         &kind == &terrain::stream_power_stage;
}

bool StageRunnerGpu::run(terrain::TerrainMaps& maps, std::span<const terrain::Stage> stages,
                         const terrain::StageProgress& progress) {
  terrain::validate(maps);
  const auto count = static_cast<double>(stages.size());
  for (std::size_t s = 0; s < stages.size(); ++s) {
    bool cancelled = false;
    const terrain::StageProgress within = [&](double fraction) {
      if (!progress) return true;
      cancelled = !progress((static_cast<double>(s) + fraction) / count);
      return !cancelled;
    };
    const terrain::Stage& stage = stages[s];
    if (stage.kind == &terrain::thermal_stage) {
      run_thermal(maps, stage.values, within);
    } else if (stage.kind == &terrain::hydraulic_stage) {
      if (!hydraulic_) hydraulic_ = std::make_unique<HydraulicErosionGpu>(*library_);
      hydraulic_->run(maps, stage.values, within);
    } else if (stage.kind == &terrain::stream_power_stage) {
      if (!stream_power_) stream_power_ = std::make_unique<StreamPowerGpu>(*library_);
      stream_power_->run(maps, stage.values, within);
    } else {
      stage.kind->run(maps, stage.values, within);
    }
    if (cancelled) return false;
  }
  if (progress) progress(1.0);
  return true;
}

void StageRunnerGpu::run_thermal(terrain::TerrainMaps& maps, const ParameterValues& v,
                                 const terrain::StageProgress& progress) {
  const int w = maps.height.width(), ht = maps.height.height();
  const auto steps = static_cast<int>(v["steps"]);
  const auto tangent = static_cast<float>(std::tan(v["talus_angle"] * std::numbers::pi / 180.0));
  const auto dx = static_cast<float>(maps.spacing_x), dz = static_cast<float>(maps.spacing_z);
  // The same limits, computed the same way, as terrain::thermal_step.
  float limit[8];
  for (int k = 0; k < 8; ++k)
    limit[k] = std::sqrt(static_cast<float>(terrain::thermal_dx[k] * terrain::thermal_dx[k]) * dx * dx +
                         static_cast<float>(terrain::thermal_dz[k] * terrain::thermal_dz[k]) * dz * dz) *
               tangent;
  const std::vector<float> start(maps.height.values().begin(), maps.height.values().end());
  gl::Buffer heights{std::span<const float>(start)};
  gl::Buffer shed(start.size() * 8 * sizeof(float), nullptr);
  const gl::Program& shed_program = thermal_shed_.program();
  const gl::Program& settle_program = thermal_settle_.program();
  for (const gl::Program* program : {&shed_program, &settle_program})
    glProgramUniform2i(program->id(), program->location("u_size"), w, ht);
  for (int k = 0; k < 8; ++k) shed_program.set("u_limit[" + std::to_string(k) + "]", limit[k]);
  shed_program.set("u_rate", static_cast<float>(v["rate"]));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, heights.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, shed.id());
  const auto groups_x = static_cast<GLuint>((w + 7) / 8), groups_z = static_cast<GLuint>((ht + 7) / 8);
  // Progress is reported between batches of steps: asking after every step would stall the GPU.
  const int batch = std::max(1, steps / 20);
  for (int step = 0; step < steps; ++step) {
    shed_program.use();
    glDispatchCompute(groups_x, groups_z, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    settle_program.use();
    glDispatchCompute(groups_x, groups_z, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if ((step + 1) % batch == 0 || step + 1 == steps) {
      glFinish();
      if (progress && !progress(static_cast<double>(step + 1) / steps)) break;
    }
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::check_errors("thermal erosion");
  const std::vector<float> result = heights.read<float>(start.size());
  HeightField talus(w, ht);
  for (std::size_t c = 0; c < result.size(); ++c) {
    maps.height.values()[c] = result[c];
    talus.values()[c] = std::max(0.0f, result[c] - start[c]);
  }
  maps.masks["talus"] = std::move(talus);
}

}  // namespace relief::render
