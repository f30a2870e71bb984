#include "relief/render/gpu_sampler.hpp"

#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"

namespace relief::render {

GpuSampler::GpuSampler(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_COMPUTE_SHADER, "sample_points.comp.glsl"}}) {}

std::vector<float> GpuSampler::evaluate(const noise::LayeredTerrain& terrain,
                                        std::span<const SamplePoint> points) {
  noise::validate(terrain);
  if (points.empty()) return {};
  std::vector<glm::vec4> packed;
  packed.reserve(points.size());
  for (const SamplePoint& p : points) packed.emplace_back(p.x, p.y, p.z, static_cast<float>(p.dimensions));
  gl::Buffer input{std::span<const glm::vec4>(packed)};
  gl::Buffer values(points.size() * sizeof(float), nullptr);
  gl::Buffer mask(points.size() * sizeof(float), nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
  auto dispatch = [&](const noise::FbmParams& noise, const noise::LayerShape& shape,
                      std::optional<noise::LayerBlend> blend, const gl::Buffer& output) {
    const gl::Program& program = programs_.get(noise);
    set_fbm_uniforms(program, noise);
    set_layer_uniforms(program, shape, noise.amplitude, blend);
    program.set("u_count", static_cast<unsigned>(points.size()));
    noise_textures_.get(noise.seed).bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, mask.id());
    program.use();
    glDispatchCompute(static_cast<GLuint>((points.size() + 63) / 64), 1, 1);
    // The next layer reads what this one wrote.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  };
  for (std::size_t i = 0; i < terrain.layers.size(); ++i) {
    const noise::TerrainLayer& layer = terrain.layers[i];
    if (i > 0 && layer.blend == noise::LayerBlend::mask) {
      dispatch(layer.mask_noise, layer.mask_shape, std::nullopt, mask);
    }
    dispatch(layer.noise, layer.shape, i == 0 ? std::nullopt : std::optional(layer.blend), values);
  }
  gl::check_errors("GPU sampling");
  return values.read<float>(points.size());
}

}  // namespace relief::render
