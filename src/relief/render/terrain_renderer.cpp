#include "relief/render/terrain_renderer.hpp"

#include <array>
#include <cmath>
#include <glm/trigonometric.hpp>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"

namespace relief::render {

namespace {
// Wound like the terrain's strips, counter-clockwise seen from above, so back-face culling keeps it.
constexpr std::array<float, 12> water_quad = {0, 0, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1};
constexpr std::uint32_t restart_index = 0xffffffffu;  // GL_PRIMITIVE_RESTART_FIXED_INDEX for 32-bit indices
}  // namespace

TerrainRenderer::TerrainRenderer(const gl::ShaderLibrary& library, int grid_size)
    : terrain_program_(library,
                       {{GL_VERTEX_SHADER, "terrain.vert.glsl"}, {GL_FRAGMENT_SHADER, "terrain.frag.glsl"}}),
      water_program_(library,
                     {{GL_VERTEX_SHADER, "water.vert.glsl"}, {GL_FRAGMENT_SHADER, "water.frag.glsl"}}),
      sky_program_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "sky.frag.glsl"}}),
      water_vertices_(std::span<const float>(water_quad)) {
  water_array_.attach_vertices(0, water_vertices_, 2 * sizeof(float));
  water_array_.float_attribute(0, 0, 2, 0);
  set_grid_size(grid_size);
}

void TerrainRenderer::set_grid_size(int grid_size) {
  if (grid_size < min_grid_size || grid_size > max_grid_size) {
    throw Error("grid size " + std::to_string(grid_size) + " is outside [" + std::to_string(min_grid_size) +
                ", " + std::to_string(max_grid_size) + "]");
  }
  if (grid_size == grid_size_) return;
  const auto n = static_cast<std::size_t>(grid_size);
  std::vector<float> vertices;
  vertices.reserve(n * n * 2);
  const float last = static_cast<float>(grid_size - 1);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      vertices.push_back(static_cast<float>(i) / last);
      vertices.push_back(static_cast<float>(j) / last);
    }
  }
  // One triangle strip per row of quads, separated by the primitive-restart index; each strip's first
  // triangle (i, j), (i, j + 1), (i + 1, j) is counter-clockwise seen from above (+y), the front face. A
  // strip shades each vertex about once where separate triangles make llvmpipe shade it up to six times.
  std::vector<std::uint32_t> indices;
  indices.reserve((n - 1) * (2 * n + 1));
  for (std::size_t j = 0; j + 1 < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      indices.push_back(static_cast<std::uint32_t>(j * n + i));
      indices.push_back(static_cast<std::uint32_t>((j + 1) * n + i));
    }
    indices.push_back(restart_index);
  }
  grid_vertices_ = std::make_unique<gl::Buffer>(std::span<const float>(vertices));
  grid_indices_ = std::make_unique<gl::Buffer>(std::span<const std::uint32_t>(indices));
  grid_array_.attach_vertices(0, *grid_vertices_, 2 * sizeof(float));
  grid_array_.float_attribute(0, 0, 2, 0);
  grid_array_.attach_indices(*grid_indices_);
  index_count_ = indices.size();
  triangle_count_ = (n - 1) * (n - 1) * 2;
  grid_size_ = grid_size;
}

std::size_t TerrainRenderer::triangle_count() const {
  return triangle_count_;
}

bool TerrainRenderer::reload_shaders() {
  const bool terrain = terrain_program_.reload_if_changed();
  const bool water = water_program_.reload_if_changed();
  const bool sky = sky_program_.reload_if_changed();
  return terrain || water || sky;
}

std::string TerrainRenderer::shader_error() const {
  for (const gl::ReloadableProgram* program : {&terrain_program_, &water_program_, &sky_program_})
    if (!program->last_error().empty()) return program->last_error();
  return {};
}

void TerrainRenderer::set_common_uniforms(const gl::Program& program, const Frame& frame) const {
  program.set("u_origin", glm::vec2(frame.window.origin_x, frame.window.origin_z));
  program.set("u_extent", frame.window.extent);
  program.set("u_height_scale", frame.shading.height_scale);
  program.set("u_sun_direction", sun_direction(frame.shading));
  program.set("u_eye", frame.camera.position);
  program.set("u_fog_density", frame.shading.fog_density);
  program.set("u_sea_level", frame.shading.sea_level);
  program.set("u_ambient", frame.shading.ambient);
}

void TerrainRenderer::draw(const Frame& frame) {
  if (!frame.heightmap) throw Error("TerrainRenderer::draw needs a height map");
  const glm::mat4 view_projection = frame.camera.projection(frame.aspect) * frame.camera.view();
  frame.heightmap->bind(2);

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  // Ground seen from below is never wanted, and culling it saves llvmpipe a quarter of the frame:
  // slopes facing away from the camera are dropped before rasterisation.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);

  const gl::Program& terrain = terrain_program_.program();
  set_common_uniforms(terrain, frame);
  terrain.set("u_view_projection", view_projection);
  terrain.set("u_beach_height", frame.shading.beach_height);
  terrain.set("u_rock_height", frame.shading.rock_height);
  terrain.set("u_snow_height", frame.shading.snow_height);
  terrain.set("u_rock_slope_cos", std::cos(glm::radians(frame.shading.rock_slope_deg)));
  terrain.set("u_wireframe", frame.wireframe ? 1 : 0);
  terrain.use();
  grid_array_.bind();
  if (frame.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
  glDrawElements(GL_TRIANGLE_STRIP, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  // The sky goes after the terrain, at the far plane: the depth test leaves only the pixels no terrain
  // covers to its (costly) shader.
  const gl::Program& sky = sky_program_.program();
  set_common_uniforms(sky, frame);
  sky.set("u_inverse_view_projection", glm::inverse(view_projection));
  sky.use();
  glDepthMask(GL_FALSE);
  empty_array_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);

  if (frame.shading.water && !frame.wireframe) {
    const gl::Program& water = water_program_.program();
    set_common_uniforms(water, frame);
    water.set("u_view_projection", view_projection);
    water.use();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    water_array_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
  gl::check_errors("terrain drawing");
}

}  // namespace relief::render
