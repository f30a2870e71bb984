#include "relief/render/gpu_sampler.hpp"

#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"

namespace relief::render {

GpuSampler::GpuSampler(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_COMPUTE_SHADER, "sample_points.comp.glsl"}}) {}

std::vector<float> GpuSampler::evaluate(const noise::FbmParams& params, std::span<const SamplePoint> points) {
  if (points.empty()) return {};
  std::vector<glm::vec4> packed;
  packed.reserve(points.size());
  for (const SamplePoint& p : points) packed.emplace_back(p.x, p.y, p.z, static_cast<float>(p.dimensions));
  gl::Buffer input{std::span<const glm::vec4>(packed)};
  gl::Buffer output(points.size() * sizeof(float), nullptr);
  const gl::Program& program = programs_.get(params);
  set_fbm_uniforms(program, params);
  program.set("u_count", static_cast<unsigned>(points.size()));
  noise_textures_.get(params.seed).bind();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
  program.use();
  glDispatchCompute(static_cast<GLuint>((points.size() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::check_errors("GPU sampling");
  return output.read<float>(points.size());
}

}  // namespace relief::render
