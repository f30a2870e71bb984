#include "relief/render/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "relief/gl/debug.hpp"

namespace relief::render {

namespace {
gl::TextureDesc volume_desc() {
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA16F;
  desc.width = desc.height = 32;
  desc.depth = 32;
  return desc;
}

gl::TextureDesc table_desc(int width, int height) {
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA16F;
  desc.width = width;
  desc.height = height;
  return desc;
}
}  // namespace

Atmosphere::Atmosphere(const gl::ShaderLibrary& library)
    : transmittance_program_(library, {{GL_COMPUTE_SHADER, "atmosphere_transmittance.comp.glsl"}}),
      sky_programs_(library, {{GL_COMPUTE_SHADER, "atmosphere_sky_view.comp.glsl"}}),
      transmittance_(table_desc(256, 64)),
      sky_view_(table_desc(192, 108)),
      background_view_(table_desc(192, 108)),
      air_program_(library, {{GL_COMPUTE_SHADER, "atmosphere_air.comp.glsl"}}),
      air_transmittance_(volume_desc()),
      air_in_scattered_(volume_desc()),
      sky_ambient_(table_desc(1, 1)) {}

void Atmosphere::prepare(const gpu::FrameUniforms& frame, bool air_volume) {
  const float air[4] = {frame.bottom_radius, frame.top_radius, frame.atmosphere_scale, frame.haze};
  if (!std::equal(std::begin(air), std::end(air), std::begin(air_))) {
    const gl::Program& program = transmittance_program_.program();
    glBindImageTexture(0, transmittance_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    program.use();
    glDispatchCompute(256 / 8, 64 / 8, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    std::copy(std::begin(air), std::end(air), std::begin(air_));
    sky_view_valid_ = false;
    ++transmittance_builds_;
  }
  // The sky view depends on the eye's height and the sun's angle to its vertical: the eye moving across
  // flat ground changes neither.
  const float view[7] = {frame.sun_direction.x,
                         frame.sun_direction.y,
                         frame.sun_direction.z,
                         frame.planet_centre.x,
                         frame.planet_centre.y,
                         frame.planet_centre.z,
                         0.0f};
  if (!sky_view_valid_ || !std::equal(std::begin(view), std::end(view), std::begin(view_))) {
    transmittance_.bind(RELIEF_UNIT_TRANSMITTANCE);
    const gl::Program& table = sky_programs_.get(gl::shader_defines({{"RELIEF_SKY_AMBIENT", 0}}));
    glBindImageTexture(0, sky_view_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(1, background_view_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    table.use();
    glDispatchCompute((192 + 7) / 8, (108 + 7) / 8, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    sky_view_.bind(RELIEF_UNIT_SKY_VIEW);
    const gl::Program& ambient = sky_programs_.get(gl::shader_defines({{"RELIEF_SKY_AMBIENT", 1}}));
    glBindImageTexture(0, sky_ambient_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    ambient.use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    std::copy(std::begin(view), std::end(view), std::begin(view_));
    sky_view_valid_ = true;
    air_valid_ = false;
    ++sky_view_builds_;
  }
  // The air volume follows the camera: made again when the view, the eye or its reach change.
  if (air_volume && (!air_valid_ || frame.view_projection != air_frame_.view_projection ||
                     frame.eye != air_frame_.eye || frame.air_distance != air_frame_.air_distance)) {
    transmittance_.bind(RELIEF_UNIT_TRANSMITTANCE);
    sky_view_.bind(RELIEF_UNIT_SKY_VIEW);
    const gl::Program& volume = air_program_.program();
    glBindImageTexture(0, air_transmittance_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(1, air_in_scattered_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    volume.use();
    glDispatchCompute(32 / 4, 32 / 4, 32 / 4);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    air_frame_ = frame;
    air_valid_ = true;
    ++air_volume_builds_;
  }
  bind();
  gl::check_errors("atmosphere tables");
}

void Atmosphere::bind() const {
  transmittance_.bind(RELIEF_UNIT_TRANSMITTANCE);
  sky_view_.bind(RELIEF_UNIT_SKY_VIEW);
  sky_ambient_.bind(RELIEF_UNIT_SKY_AMBIENT);
  background_view_.bind(RELIEF_UNIT_BACKGROUND_VIEW);
  air_transmittance_.bind(RELIEF_UNIT_AIR_TRANSMITTANCE);
  air_in_scattered_.bind(RELIEF_UNIT_AIR_IN_SCATTERED);
}

bool Atmosphere::reload_shaders() {
  const bool transmittance = transmittance_program_.reload_if_changed();
  const bool sky = sky_programs_.reload_if_changed();
  const bool air = air_program_.reload_if_changed();
  if (transmittance) air_[0] = -1.0f;
  if (sky) sky_view_valid_ = false;
  if (air) air_valid_ = false;
  return transmittance || sky || air;
}

std::string Atmosphere::shader_error() const {
  if (std::string error = transmittance_program_.last_error(); !error.empty()) return error;
  if (std::string error = air_program_.last_error(); !error.empty()) return error;
  return sky_programs_.last_error();
}

void set_atmosphere(gpu::FrameUniforms& frame, double radius_m, const glm::vec3& planet_centre,
                    float fog_density, float exposure_ev) {
  const double radius_km = radius_m / 1000.0;
  // Earth's air is 100 km deep over 6360 km; a smaller planet's layers shrink with its radius (and grow
  // denser to keep their optical depth), so its sky still looks like a sky.
  const double scale = std::min(1.0, radius_km / 6360.0);
  frame.planet_centre = planet_centre;
  frame.bottom_radius = static_cast<float>(radius_km);
  frame.top_radius = static_cast<float>(radius_km + 100.0 * scale);
  frame.atmosphere_scale = static_cast<float>(scale);
  // The fog density of the classic look becomes aerosols: 0.35 (the default) a hazy summer day, about
  // ten times a clear day's near the ground, thinning with their 1.2 km scale height.
  frame.haze = 1.0f + 25.0f * std::max(fog_density, 0.0f);
  // Radiance is in units of the sun's irradiance: sunlit grass near 0.03, exposed to the middle of the
  // tone curve.
  frame.exposure = 8.0f * std::exp2(exposure_ev);
}

}  // namespace relief::render
