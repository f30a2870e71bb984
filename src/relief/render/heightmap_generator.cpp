#include "relief/render/heightmap_generator.hpp"

#include <array>

#include "relief/gl/debug.hpp"

namespace relief::render {

namespace {
// Two triangles from (-1, -1, 0) to (1, 1, 0).
constexpr std::array<float, 18> quad_vertices = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
}  // namespace

HeightmapGenerator::HeightmapGenerator(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_VERTEX_SHADER, "fullscreen_quad.vert.glsl"},
                          {GL_FRAGMENT_SHADER, "heightmap.frag.glsl"}}),
      quad_(std::span<const float>(quad_vertices)) {
  vertex_array_.attach_vertices(0, quad_, 3 * sizeof(float));
  vertex_array_.float_attribute(0, 0, 3, 0);
}

void HeightmapGenerator::generate(const noise::FbmParams& params, const noise::WorldWindow& window,
                                  int size) {
  noise::validate(params);
  noise::validate(window);
  noise::validate_heightmap_size(size);
  if (!texture_ || texture_->width() != size) {
    gl::TextureDesc desc;
    desc.internal_format = GL_R32F;  // unclamped float heights in metres
    desc.width = size;
    desc.height = size;
    desc.min_filter = GL_LINEAR;
    desc.mag_filter = GL_LINEAR;
    desc.wrap = GL_CLAMP_TO_EDGE;
    auto texture = std::make_unique<gl::Texture>(desc);
    auto framebuffer = std::make_unique<gl::Framebuffer>();
    framebuffer->attach_color(*texture);
    framebuffer->check_complete();
    texture_ = std::move(texture);
    framebuffer_ = std::move(framebuffer);
  }

  const gl::Program& program = programs_.get(params);
  set_fbm_uniforms(program, params);
  program.set("u_origin", glm::vec2(window.origin_x, window.origin_z));
  program.set("u_extent", window.extent);
  program.set("u_size", size);
  noise_textures_.get(params.seed).bind();

  gl::FramebufferScope restore;  // viewport and framebuffer binding come back at the end of the pass
  framebuffer_->bind();
  glViewport(0, 0, size, size);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  program.use();
  vertex_array_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  gl::check_errors("height map generation");
}

HeightField HeightmapGenerator::read_back() const {
  HeightField heights(texture_->width(), texture_->height());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture_->id(), 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(heights.size() * sizeof(float)),
                    heights.data());
  return heights;
}

}  // namespace relief::render
