#include "relief/render/gpu_sampler.hpp"

#include <map>
#include <string>
#include <tuple>

#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"

namespace relief::render {

GpuSampler::GpuSampler(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_COMPUTE_SHADER, "sample_points.comp.glsl"}}) {}

std::vector<float> GpuSampler::evaluate(const noise::LayeredTerrain& terrain,
                                        std::span<const SamplePoint> points) {
  noise::validate(terrain);
  if (points.empty()) return {};
  // Each group: the anchor (dimensions, x, y, z) and the indices of its points.
  std::map<std::tuple<int, double, double, double>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SamplePoint& p = points[i];
    groups[{p.dimensions, noise::snap_to_anchor(p.x), noise::snap_to_anchor(p.y),
            p.dimensions == 2 ? 0.0 : noise::snap_to_anchor(p.z)}]
        .push_back(i);
  }
  std::vector<noise::Fbm> layer_noise, mask_noise;
  for (const noise::TerrainLayer& layer : terrain.layers) {
    layer_noise.emplace_back(layer.noise);
    mask_noise.emplace_back(layer.blend == noise::LayerBlend::mask ? layer.mask_noise : layer.noise);
  }
  std::vector<float> result(points.size());
  for (const auto& group : groups) {
    // Named, not structured bindings: clang 14 cannot capture those in the lambda below.
    const std::vector<std::size_t>& indices = group.second;
    const int dimensions = std::get<0>(group.first);
    const double ax = std::get<1>(group.first), ay = std::get<2>(group.first), az = std::get<3>(group.first);
    std::vector<glm::vec4> packed;
    packed.reserve(indices.size());
    for (std::size_t i : indices) {
      const SamplePoint& p = points[i];
      packed.emplace_back(static_cast<float>(p.x - ax), static_cast<float>(p.y - ay),
                          static_cast<float>(p.z - az), 0.0f);
    }
    gl::Buffer input{std::span<const glm::vec4>(packed)};
    gl::Buffer values(indices.size() * sizeof(float), nullptr);
    gl::Buffer mask(indices.size() * sizeof(float), nullptr);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
    auto dispatch = [&](const noise::Fbm& fbm, const noise::LayerShape& shape,
                        std::optional<noise::LayerBlend> blend, const gl::Buffer& output) {
      const noise::FbmParams& noise = fbm.params();
      const gl::Program& program =
          programs_.get(noise, layer_defines(shape, noise.amplitude, blend) +
                                   "#define RELIEF_SAMPLE_DIMENSIONS " + std::to_string(dimensions) + "\n");
      // A 2D point (x, y) is the ground's (x, z): Fbm::at(x, z) anchors it in 2D.
      set_fbm_uniforms(program, noise, dimensions == 2 ? fbm.anchor(ax, ay) : fbm.anchor(ax, ay, az));
      set_layer_uniforms(program, shape, noise.amplitude);
      program.set("u_count", static_cast<unsigned>(indices.size()));
      noise_textures_.get(noise.seed).bind();
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, mask.id());
      program.use();
      glDispatchCompute(static_cast<GLuint>((indices.size() + 63) / 64), 1, 1);
      // The next layer reads what this one wrote.
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    };
    for (std::size_t i = 0; i < terrain.layers.size(); ++i) {
      const noise::TerrainLayer& layer = terrain.layers[i];
      if (i > 0 && layer.blend == noise::LayerBlend::mask) {
        dispatch(mask_noise[i], layer.mask_shape, std::nullopt, mask);
      }
      dispatch(layer_noise[i], layer.shape, i == 0 ? std::nullopt : std::optional(layer.blend), values);
    }
    gl::check_errors("GPU sampling");
    const std::vector<float> group_values = values.read<float>(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) result[indices[k]] = group_values[k];
  }
  return result;
}

}  // namespace relief::render
