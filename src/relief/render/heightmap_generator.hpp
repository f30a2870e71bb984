#pragma once

#include <memory>

#include "relief/core/grid.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/noise_program.hpp"

namespace relief::render {

// Generates height maps on the GPU as the assignment describes: a full-screen quad of two triangles
// drawn into a framebuffer whose only attachment is a GL_R32F texture, the fragment shader evaluating
// fBm per texel. The viewport and framebuffer binding in force before are restored afterwards.
class HeightmapGenerator {
 public:
  explicit HeightmapGenerator(const gl::ShaderLibrary& library);

  // Renders the height map of `window` at `size` x `size` texels into texture(); reuses the texture and
  // framebuffer while the size stays the same. Throws relief::Error for out-of-range parameters.
  void generate(const noise::FbmParams& params, const noise::WorldWindow& window, int size);

  const gl::Texture& texture() const { return *texture_; }
  // Copies the last height map back to the CPU (row j = z index).
  HeightField read_back() const;

  // Rebuilds the program when shader files changed on disk (viewer --shader-dir); true if rebuilt.
  bool reload_shaders() { return programs_.reload_if_changed(); }
  std::string shader_error() const { return programs_.last_error(); }

 private:
  NoiseProgramCache programs_;
  gl::Buffer quad_;
  gl::VertexArray vertex_array_;
  NoiseTextureCache noise_textures_;
  std::unique_ptr<gl::Texture> texture_;
  std::unique_ptr<gl::Framebuffer> framebuffer_;
};

}  // namespace relief::render
