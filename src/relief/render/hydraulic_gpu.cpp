#include "relief/render/hydraulic_gpu.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"
#include "relief/terrain/hydraulic.hpp"

namespace relief::render {

namespace {
namespace hydraulic = terrain::hydraulic;

void set_settings(const gl::Program& program, const hydraulic::Settings& s) {
  const GLuint id = program.id();
  glProgramUniform2i(id, program.location("u_size"), s.width, s.height);
  glProgramUniform1fv(id, program.location("u_conductance"), hydraulic::pipes, s.conductance.data());
  glProgramUniform1fv(id, program.location("u_friction"), hydraulic::pipes, s.friction.data());
  program.set("u_source_rate", s.source_rate);
  program.set("u_source_cell", static_cast<int>(s.source_cell));
  program.set("u_cell_area", s.cell_area);
  program.set("u_inv_cell_area", s.inv_cell_area);
  program.set("u_direction_x", s.direction_x);
  program.set("u_direction_z", s.direction_z);
  program.set("u_half_min_length", s.half_min_length);
  program.set("u_min_signal", s.min_signal);
  program.set("u_wave_coefficient", s.wave_coefficient);
  program.set("u_inv_two_dx", s.inv_two_dx);
  program.set("u_inv_two_dz", s.inv_two_dz);
  program.set("u_dx", s.dx);
  program.set("u_dz", s.dz);
  program.set("u_evaporation", s.evaporation);
  program.set("u_capacity", s.capacity);
  program.set("u_capacity_depth", s.capacity_depth);
  program.set("u_inv_capacity_depth", s.inv_capacity_depth);
  program.set("u_dissolving", s.dissolving);
  program.set("u_deposition", s.deposition);
}

gl::Buffer floats(std::size_t count, float value) {
  const std::vector<float> data(count, value);
  return gl::Buffer(std::span<const float>(data));
}
}  // namespace

HydraulicErosionGpu::HydraulicErosionGpu(const gl::ShaderLibrary& library) : library_(&library) {}

const HydraulicErosionGpu::Programs& HydraulicErosionGpu::programs(bool closed_boundary) {
  auto found = programs_.find(closed_boundary);
  if (found != programs_.end()) return found->second;
  const std::string defines = closed_boundary ? "#define RELIEF_CLOSED_BOUNDARY 1\n" : "";
  Programs built{gl::Program(*library_, {{GL_COMPUTE_SHADER, "hydraulic_flux.comp.glsl"}}, defines),
                 gl::Program(*library_, {{GL_COMPUTE_SHADER, "hydraulic_water.comp.glsl"}}, defines),
                 gl::Program(*library_, {{GL_COMPUTE_SHADER, "hydraulic_sediment.comp.glsl"}}, defines)};
  return programs_.emplace(closed_boundary, std::move(built)).first->second;
}

void HydraulicErosionGpu::run(terrain::TerrainMaps& maps, const ParameterValues& values,
                              const terrain::StageProgress& progress) {
  terrain::validate(maps);
  const hydraulic::Settings s = hydraulic::settings(maps, values);
  const Programs& p = programs(s.closed_boundary);
  const std::array<const gl::Program*, 3> passes = {&p.flux, &p.water, &p.sediment};
  for (const gl::Program* program : passes) set_settings(*program, s);

  const auto count = maps.height.size();
  const std::vector<float> initial(maps.height.values().begin(), maps.height.values().end());
  const gl::Buffer initial_bed{std::span<const float>(initial)};
  std::array<gl::Buffer, 2> bed = {gl::Buffer(std::span<const float>(initial)),
                                   gl::Buffer(std::span<const float>(initial))};
  const std::vector<float> water_start = hydraulic::initial_water(maps);
  gl::Buffer water{std::span<const float>(water_start)};
  gl::Buffer suspended = floats(count, 0.0f);
  gl::Buffer flux = floats(count * hydraulic::pipes, 0.0f), ratio = floats(count, 0.0f);
  gl::Buffer wetness = floats(count, 0.0f);
  // Two signal slots (uint bits of 0.0f) and each step's dt.
  std::vector<std::uint32_t> control(2 + static_cast<std::size_t>(s.steps), 0u);
  gl::Buffer control_buffer{std::span<const std::uint32_t>(control)};

  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, water.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, suspended.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, flux.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, ratio.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, wetness.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, control_buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, initial_bed.id());
  const auto groups_x = static_cast<GLuint>((s.width + 63) / 64);
  const auto groups_z = static_cast<GLuint>(s.height);
  int current = 0;  // the bed buffer holding this step's bed
  int done = 0;
  for (int step = 0; step < s.steps; ++step) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, bed[static_cast<std::size_t>(current)].id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, bed[static_cast<std::size_t>(1 - current)].id());
    const float rain = step < s.rain_steps ? s.rain_rate : 0.0f;
    for (const gl::Program* program : passes) {
      program->set("u_step", step);
      program->set("u_parity", step & 1);
      program->set("u_rain", rain);
      program->use();
      glDispatchCompute(groups_x, groups_z, 1);
      // Each pass reads what the one before wrote, neighbours' cells included.
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    current = 1 - current;
    ++done;
    // The fraction of the steps queued: the driver may still be running earlier ones.
    if (progress && !progress(static_cast<double>(step + 1) / s.steps)) break;
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::check_errors("hydraulic erosion");

  hydraulic::State state{bed[static_cast<std::size_t>(current)].read<float>(count), water.read<float>(count),
                         suspended.read<float>(count), wetness.read<float>(count)};
  const std::vector<float> steps = control_buffer.read<float>(2 + static_cast<std::size_t>(done));
  for (int k = 0; k < done; ++k) state.elapsed += double{steps[2 + static_cast<std::size_t>(k)]};
  hydraulic::finish(maps, initial, state, s);
}

}  // namespace relief::render
