#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/layered_terrain.hpp"

namespace relief::render {

// The lookup tables of one seed as noise.glsl declares them: the gradient codes of each cell's four
// corners for 2D noise (storage buffer 7), the permutation for 3D noise (texture unit 1).
class NoiseTextures {
 public:
  explicit NoiseTextures(std::uint32_t seed);
  std::uint32_t seed() const { return seed_; }
  void bind() const;

 private:
  std::uint32_t seed_;
  gl::Buffer cell_gradients_;
  gl::Texture perm_;
};

// Keeps the textures of the seed in use, rebuilding them only when the seed changes.
class NoiseTextureCache {
 public:
  const NoiseTextures& get(std::uint32_t seed);

 private:
  std::unique_ptr<NoiseTextures> textures_;
};

// The compile-time choices of noise.glsl for `params`: basis, fractal, octave count, periodicity, warp
// shape and Worley's distance and result. All are constants, so the octave loop unrolls (on llvmpipe
// that halves the cost of a height map, see docs/benchmarks.md) and only the chosen paths are compiled:
// llvmpipe runs every side of a branch on a uniform.
std::string noise_defines(const noise::FbmParams& params);
// The same for layers.glsl: which shaping steps of `shape` run (those noise::apply_shape would run for a
// layer of this amplitude) and how the pass blends (nullopt: it writes the shaped value itself, as the
// first layer and a mask do).
std::string layer_defines(const noise::LayerShape& shape, float amplitude,
                          std::optional<noise::LayerBlend> blend);

// Programs that include noise.glsl, one per set of compile-time choices.
class NoiseProgramCache {
 public:
  NoiseProgramCache(const gl::ShaderLibrary& library, std::vector<gl::ShaderStage> stages);
  // The program of noise_defines(params) followed by the pass's own choices (layer_defines, and e.g.
  // "#define RELIEF_PLANET 1\n" for the planet's height-map pass); the whole text is the key.
  const gl::Program& get(const noise::FbmParams& params, std::string_view pass_defines = {});
  bool reload_if_changed();
  // The compile error of the last failed reload, empty when every program is current.
  std::string last_error() const;
  std::size_t size() const { return programs_.size(); }

 private:
  const gl::ShaderLibrary* library_;
  std::vector<gl::ShaderStage> stages_;
  std::map<std::string, std::unique_ptr<gl::ReloadableProgram>> programs_;
};

// Sets the fBm uniforms of noise.glsl on a program that includes it, anchored at `anchor`
// (noise::Fbm::anchor of the pass's world anchor): the shader's points are offsets from it.
void set_fbm_uniforms(const gl::Program& program, const noise::FbmParams& params,
                      const noise::NoiseAnchor& anchor);

// Sets the shaping values of layers.glsl (the steps themselves are layer_defines).
void set_layer_uniforms(const gl::Program& program, const noise::LayerShape& shape, float amplitude);

}  // namespace relief::render
