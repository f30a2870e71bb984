#pragma once

#include <cstdint>
#include <memory>

#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/noise/fbm.hpp"

namespace relief::render {

// The lookup tables of one seed as textures (units 0 and 1, as noise.glsl declares them).
class NoiseTextures {
 public:
  explicit NoiseTextures(std::uint32_t seed);
  std::uint32_t seed() const { return seed_; }
  void bind() const;

 private:
  std::uint32_t seed_;
  gl::Texture corner_hash_;
  gl::Texture perm_;
};

// Keeps the textures of the seed in use, rebuilding them only when the seed changes.
class NoiseTextureCache {
 public:
  const NoiseTextures& get(std::uint32_t seed);

 private:
  std::unique_ptr<NoiseTextures> textures_;
};

// Sets the fBm uniforms of noise.glsl on a program that includes it.
void set_fbm_uniforms(const gl::Program& program, const noise::FbmParams& params);

}  // namespace relief::render
