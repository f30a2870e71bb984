#include "relief/render/frame_uniforms.hpp"

#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "relief/render/atmosphere.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/tessellation_lod.hpp"

namespace relief::render {

gpu::FrameUniforms frame_uniforms(const FrameDesc& desc) {
  gpu::FrameUniforms u{};
  u.view_projection = desc.view_projection;
  u.inverse_view_projection = glm::inverse(desc.view_projection);
  const std::array<glm::vec4, 6> planes = frustum_planes(desc.view_projection);
  for (std::size_t i = 0; i < planes.size(); ++i) u.frustum[i] = planes[i];
  u.eye = desc.eye;
  u.fog_density = desc.shading.fog_density;
  u.sun_direction = sun_direction(desc.shading);
  u.ambient = desc.shading.ambient;
  u.sea_level = desc.shading.sea_level;
  u.height_scale = desc.shading.height_scale;
  u.fog_distance = desc.fog_distance;
  u.eye_height = desc.eye_height;
  u.beach_height = desc.shading.beach_height;
  u.rock_height = desc.shading.rock_height;
  u.snow_height = desc.shading.snow_height;
  u.rock_slope_cos = std::cos(glm::radians(desc.shading.rock_slope_deg));
  u.pixels_per_radian = desc.viewport_height / (2.0f * std::tan(glm::radians(desc.fov_deg) * 0.5f));
  u.target_edge_px = desc.target_edge_px;
  u.max_level = desc.max_level;
  u.viewport_px = glm::vec2(desc.viewport_width, desc.viewport_height);
  u.air_distance = desc.air_distance;
  const glm::dvec3 wrapped = glm::mod(desc.world_eye, glm::dvec3(RELIEF_GROUND_DETAIL_PERIOD));
  u.detail_origin = glm::vec3(wrapped);
  const glm::vec3 centre =
      desc.planet_centre
          ? *desc.planet_centre
          : glm::vec3(0.0f,
                      -static_cast<float>(desc.planet_radius_m + static_cast<double>(desc.eye.y) +
                                          static_cast<double>(desc.eye_height)),
                      0.0f);
  set_atmosphere(u, desc.planet_radius_m, centre, desc.shading.fog_density, desc.shading.exposure_ev);
  return u;
}

glm::vec2 bound_viewport_size() {
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  return {static_cast<float>(viewport[2]), static_cast<float>(viewport[3])};
}

FrameBlock::FrameBlock() : buffer_(gl::Buffer::dynamic(sizeof(gpu::FrameUniforms))) {}

void FrameBlock::set(const gpu::FrameUniforms& uniforms) {
  uniforms_ = uniforms;
  buffer_.update(0, sizeof uniforms, &uniforms);
  bind();
}

void FrameBlock::bind() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, RELIEF_BLOCK_FRAME, buffer_.id());
}

void apply(const PipelineState& state) {
  if (state.depth_test) {
    glEnable(GL_DEPTH_TEST);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDepthFunc(state.depth_func);
  glDepthMask(state.depth_write ? GL_TRUE : GL_FALSE);
  if (state.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }
  if (state.blend) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  glPolygonMode(GL_FRONT_AND_BACK, state.wireframe ? GL_LINE : GL_FILL);
  glClearColor(state.clear_colour.r, state.clear_colour.g, state.clear_colour.b, state.clear_colour.a);
}

void apply_and_clear(const PipelineState& state) {
  apply(state);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace relief::render
