#pragma once

#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "relief/gl/shader.hpp"
#include "relief/noise/layered_terrain.hpp"
#include "relief/render/noise_program.hpp"

namespace relief::render {

// A world point to evaluate: dimensions 2 means the height at ground point (x, y) (y standing for
// the z axis), 3 means the 3D fBm at (x, y, z): noise::Fbm::at with two or three arguments.
struct SamplePoint {
  float x = 0, y = 0, z = 0;
  int dimensions = 2;
};

// Evaluates the generator at arbitrary points in a compute shader that includes the same noise.glsl as
// the height-map pass: the GPU side of `relief sample --gpu`.
class GpuSampler {
 public:
  explicit GpuSampler(const gl::ShaderLibrary& library);
  // A plain FbmParams is the one-layer terrain. One dispatch per layer and per mask.
  std::vector<float> evaluate(const noise::LayeredTerrain& terrain, std::span<const SamplePoint> points);

 private:
  NoiseProgramCache programs_;
  NoiseTextureCache noise_textures_;
};

}  // namespace relief::render
