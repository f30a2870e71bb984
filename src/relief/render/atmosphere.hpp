#pragma once

#include <string>

#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/render/gpu_layout.hpp"

namespace relief::render {

// The look-up tables of atmosphere.glsl: the transmittance table, made again when the air changes
// (the planet's radius, the layers' scale, the haze), and the sky-view table and the sky's irradiance,
// made again when the eye's height or the sun move. prepare() reads the frame block bound now (so set
// it first) and binds the tables for the frame's passes.
class Atmosphere {
 public:
  explicit Atmosphere(const gl::ShaderLibrary& library);
  // `air_volume`: make the frame's air volume too (for RELIEF_AIR_VOLUME 1 surfaces).
  void prepare(const gpu::FrameUniforms& frame, bool air_volume = true);
  void bind() const;
  bool reload_shaders();
  std::string shader_error() const;
  // Tables made so far (for tests: a still frame makes none).
  int transmittance_builds() const { return transmittance_builds_; }
  int sky_view_builds() const { return sky_view_builds_; }
  int air_volume_builds() const { return air_volume_builds_; }

 private:
  gl::ReloadableProgram transmittance_program_;
  gl::ProgramVariants sky_programs_;  // the sky view, and the irradiance from it
  gl::Texture transmittance_;
  gl::Texture sky_view_;
  gl::Texture background_view_;  // the sky view and the far ground below the horizon (the background)
  gl::ReloadableProgram air_program_;
  gl::Texture air_transmittance_;  // the frame's air volume (atmosphere_air.comp.glsl)
  gl::Texture air_in_scattered_;
  gpu::FrameUniforms air_frame_{};  // what the air volume was made for
  bool air_valid_ = false;
  gl::Texture sky_ambient_;
  // What the tables were made for.
  float air_[4] = {-1.0f, -1.0f, -1.0f, -1.0f};  // bottom, top, scale, haze
  float view_[7] = {};                           // sun direction, planet centre, exposure unused
  bool sky_view_valid_ = false;
  int transmittance_builds_ = 0;
  int sky_view_builds_ = 0;
  int air_volume_builds_ = 0;
};

// The atmosphere's part of a frame block: a planet of `radius_m` metres whose centre is at
// `planet_centre` from the eye, with haze from the fog density (0: a clear day's aerosols) and the
// exposure (EV) before tone mapping.
void set_atmosphere(gpu::FrameUniforms& frame, double radius_m, const glm::vec3& planet_centre,
                    float fog_density, float exposure_ev);

// Flat terrain lies on an Earth-sized planet: the centre straight below the eye, `eye_height` metres
// above sea level.
inline constexpr double flat_world_radius_m = 6360000.0;

}  // namespace relief::render
