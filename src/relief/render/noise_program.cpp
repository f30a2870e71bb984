#include "relief/render/noise_program.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "relief/noise/perlin.hpp"
#include "relief/noise/permutation.hpp"

namespace relief::render {

namespace {
gl::TextureDesc table_desc(int width, int height, GLenum format = GL_R8UI) {
  gl::TextureDesc desc;
  desc.internal_format = format;
  desc.width = width;
  desc.height = height;
  desc.min_filter = GL_NEAREST;  // integer textures are incomplete with linear filtering
  desc.mag_filter = GL_NEAREST;
  desc.wrap = GL_REPEAT;  // the tables are periodic
  return desc;
}
}  // namespace

NoiseTextures::NoiseTextures(std::uint32_t seed)
    : seed_(seed),
      cell_gradients_(std::span<const std::uint32_t>(noise::cell_gradient_fields(noise::noise_tables(seed)))),
      perm_(table_desc(512, 1)) {
  perm_.upload(GL_RED_INTEGER, GL_UNSIGNED_BYTE, noise::noise_tables(seed).perm.data());
}

void NoiseTextures::bind() const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, cell_gradients_.id());
  perm_.bind(1);
}

const NoiseTextures& NoiseTextureCache::get(std::uint32_t seed) {
  if (!textures_ || textures_->seed() != seed) textures_ = std::make_unique<NoiseTextures>(seed);
  return *textures_;
}

NoiseProgramCache::NoiseProgramCache(const gl::ShaderLibrary& library, std::vector<gl::ShaderStage> stages)
    : library_(&library), stages_(std::move(stages)) {}

std::string noise_defines(const noise::FbmParams& params) {
  const int count = noise::octave_count(params);
  const bool warp = params.fractal == noise::Fractal::warp;
  const int warp_octaves = warp ? std::min(params.warp_octaves, count) : 0;
  const int warp_levels = warp ? params.warp_levels : 0;
  const bool worley = params.basis == noise::Basis::worley;
  // Choices a program does not use are left at their defaults, so they do not multiply the programs.
  return "#define RELIEF_OCTAVES " + std::to_string(count) + "\n#define RELIEF_BASIS " +
         std::to_string(static_cast<int>(params.basis)) + "\n#define RELIEF_FRACTAL " +
         std::to_string(static_cast<int>(params.fractal)) + "\n#define RELIEF_PERIODIC " +
         (params.period > 0 ? "1" : "0") + "\n#define RELIEF_WARP_OCTAVES " +
         std::to_string(std::max(warp_octaves, 1)) + "\n#define RELIEF_WARP_LEVELS " +
         std::to_string(std::max(warp_levels, 1)) + "\n#define RELIEF_CELLULAR_DISTANCE " +
         std::to_string(worley ? static_cast<int>(params.cellular.distance) : 0) +
         "\n#define RELIEF_CELLULAR_RETURN " +
         std::to_string(worley ? static_cast<int>(params.cellular.result) : 0) + "\n";
}

std::string layer_defines(const noise::LayerShape& shape, float amplitude,
                          std::optional<noise::LayerBlend> blend) {
  // The same conditions as noise::apply_shape's steps.
  const bool power = shape.power != 1.0f && std::abs(amplitude) > 0.0f;
  const bool clamped = shape.clamp_low.has_value() || shape.clamp_high.has_value();
  return std::string("#define RELIEF_SHAPE_ABSOLUTE ") + (shape.absolute ? "1" : "0") +
         "\n#define RELIEF_SHAPE_INVERT " + (shape.invert ? "1" : "0") + "\n#define RELIEF_SHAPE_POWER " +
         (power ? "1" : "0") + "\n#define RELIEF_TERRACE " + (shape.terrace_step > 0.0f ? "1" : "0") +
         "\n#define RELIEF_SHAPE_CLAMP " + (clamped ? "1" : "0") + "\n#define RELIEF_BLEND " +
         std::to_string(blend ? static_cast<int>(*blend) : -1) + "\n";
}

const gl::Program& NoiseProgramCache::get(const noise::FbmParams& params, std::string_view pass_defines) {
  std::string defines = noise_defines(params) + std::string(pass_defines);
  auto& slot = programs_[defines];
  if (!slot) slot = std::make_unique<gl::ReloadableProgram>(*library_, stages_, std::move(defines));
  return slot->program();
}

bool NoiseProgramCache::reload_if_changed() {
  bool changed = false;
  for (auto& [key, program] : programs_) changed = program->reload_if_changed() || changed;
  return changed;
}

std::string NoiseProgramCache::last_error() const {
  for (const auto& [key, program] : programs_)
    if (!program->last_error().empty()) return program->last_error();
  return {};
}

void set_fbm_uniforms(const gl::Program& program, const noise::FbmParams& params,
                      const noise::NoiseAnchor& anchor) {
  noise::validate(params);
  program.set("u_lacunarity", params.lacunarity);
  program.set("u_gain", params.gain);
  program.set("u_frequency", params.frequency);
  program.set("u_amplitude", params.amplitude);
  program.set("u_offset", params.offset);
  program.set("u_seed_key", noise::seed_key(params.seed));
  program.set("u_jitter", params.cellular.jitter);
  program.set("u_ridge_offset", params.ridge_offset);
  program.set("u_ridge_gain", params.ridge_gain);
  program.set("u_warp_strength", params.warp_strength);
  program.set("u_last_octave_weight", noise::last_octave_weight(params));
  for (int k = 0; k < noise::octave_count(params); ++k) {
    const noise::OctaveAnchor& octave = anchor.octave[k];
    const std::string index = "[" + std::to_string(k) + "]";
    glProgramUniform3i(program.id(), program.location("u_octave_cell" + index), octave.cell[0],
                       octave.cell[1], octave.cell[2]);
    program.set("u_octave_fraction" + index,
                glm::vec3(octave.fraction[0], octave.fraction[1], octave.fraction[2]));
    if (params.period > 0) program.set("u_octave_period" + index, noise::octave_period(params, k));
  }
}

void set_layer_uniforms(const gl::Program& program, const noise::LayerShape& shape, float amplitude) {
  noise::validate(shape);
  constexpr float unbounded = std::numeric_limits<float>::max();
  program.set("u_shape_power", shape.power);
  program.set("u_shape_reference", std::abs(amplitude));
  program.set("u_terrace_step", shape.terrace_step);
  program.set("u_terrace_sharpness", shape.terrace_sharpness);
  program.set("u_shape_scale", shape.scale);
  program.set("u_shape_offset", shape.offset);
  program.set("u_shape_clamp",
              glm::vec2(shape.clamp_low.value_or(-unbounded), shape.clamp_high.value_or(unbounded)));
}

}  // namespace relief::render
