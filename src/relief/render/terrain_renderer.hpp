#pragma once

#include <memory>

#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"

namespace relief::render {

// Draws sky, terrain and water from a height-map texture: a regular N x N vertex grid in a VBO with a
// 32-bit index buffer (triangle strips, one per row), displaced in the vertex shader.
class TerrainRenderer {
 public:
  TerrainRenderer(const gl::ShaderLibrary& library, int grid_size);

  // Rebuilds the grid buffers when the size changes (and only then).
  void set_grid_size(int grid_size);
  int grid_size() const { return grid_size_; }
  std::size_t triangle_count() const;

  struct Frame {
    const gl::Texture* heightmap = nullptr;
    noise::WorldWindow window;
    ShadingSettings shading;
    Camera camera;
    float aspect = 16.0f / 9.0f;
    bool wireframe = false;
  };
  // Draws into the framebuffer and viewport currently bound.
  void draw(const Frame& frame);

  bool reload_shaders();
  std::string shader_error() const;

 private:
  void set_common_uniforms(const gl::Program& program, const Frame& frame) const;

  gl::ReloadableProgram terrain_program_;
  gl::ReloadableProgram water_program_;
  gl::ReloadableProgram sky_program_;
  int grid_size_ = 0;
  std::unique_ptr<gl::Buffer> grid_vertices_;
  std::unique_ptr<gl::Buffer> grid_indices_;
  gl::VertexArray grid_array_;
  std::size_t index_count_ = 0;
  std::size_t triangle_count_ = 0;
  gl::Buffer water_vertices_;
  gl::VertexArray water_array_;
  gl::VertexArray empty_array_;  // the sky triangle needs no attributes, but core profile needs a VAO
};

}  // namespace relief::render
