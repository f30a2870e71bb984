#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "relief/core/image.hpp"
#include "relief/core/mesh.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/solid_texture.hpp"
#include "relief/render/atmosphere.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/frame_uniforms.hpp"

namespace relief::render {

// A mesh on the GPU: interleaved position, normal, uv and 32-bit indices.
class GpuMesh {
 public:
  explicit GpuMesh(const Mesh& mesh);
  void draw_instanced(GLsizei instances) const;
  std::size_t triangles() const { return static_cast<std::size_t>(index_count_) / 3; }

 private:
  gl::Buffer vertices_;
  gl::Buffer indices_;
  gl::VertexArray array_;
  GLsizei index_count_ = 0;
};

// One placed copy of a mesh as mesh.vert.glsl reads it.
struct MeshInstance {
  glm::vec4 position_scale{0.0f, 0.0f, 0.0f, 1.0f};  // relative to the eye; uniform scale
  glm::vec4 turn{0.0f};                              // x: radians about +y
};

struct MeshSurface {
  glm::vec3 base_colour{0.6f};
  bool two_sided = false;
  const gl::Texture* picture = nullptr;  // set: drawn unlit from the picture, cut out by its alpha
  std::optional<noise::SolidTextureParams> material;  // set: a solid texture in object space instead
};

// Sets the uniforms of materials.glsl (and the noise it reads) on a program built with
// material_defines of the same material; none: nothing to set.
void set_material_uniforms(const gl::Program& program,
                           const std::optional<noise::SolidTextureParams>& material);
// The define that selects the material's code in materials.glsl (RELIEF_MATERIAL; -1: none).
std::string material_defines(const std::optional<noise::SolidTextureParams>& material);

// Draws instanced meshes with the sun and sky of the shading settings; camera-relative (instance
// positions are from the eye).
class MeshRenderer {
 public:
  explicit MeshRenderer(const gl::ShaderLibrary& library);
  struct Frame {
    glm::mat4 view_projection{1.0f};  // of the rotation-only view
    ShadingSettings shading;
    float fog_distance = 1e9f;
    float eye_height = 0.0f;  // metres above sea level: the atmosphere's air around the eye
  };
  // Uploads `instances` and draws them all.
  void draw(const GpuMesh& mesh, const MeshSurface& surface, const std::vector<MeshInstance>& instances,
            const Frame& frame);
  // For many draws a frame: upload every instance once, then draw ranges of them.
  void upload(const std::vector<MeshInstance>& instances);
  void draw(const GpuMesh& mesh, const MeshSurface& surface, std::size_t first, std::size_t count,
            const Frame& frame);

 private:
  gl::ProgramVariants programs_;  // by picture, two-sidedness and material
  FrameBlock frame_block_;
  Atmosphere atmosphere_;
  std::unique_ptr<gl::Buffer> instances_;  // grown to the largest draw so far
};

// A picture of meshes standing at the origin (a tree, say) over a plain sky, the camera framing their
// bounds from `yaw_deg`, slightly above. For `relief lsystem --render` and the manual.
struct MeshPart {
  const Mesh* mesh = nullptr;
  MeshSurface surface;
};
// A side view of meshes (looking along -z, orthographic, exactly the box low-high in x and y) into an
// RGBA texture with a transparent background: the picture on a tree's billboard cards.
std::unique_ptr<gl::Texture> render_impostor(MeshRenderer& renderer, const std::vector<MeshPart>& parts,
                                             const glm::vec3& low, const glm::vec3& high, int size,
                                             const ShadingSettings& shading);

// The solid textures side by side: for wood, marble and granite (left to right) a log standing on end
// (the top shows the rings) and a boulder, on a plain floor.
ImageRgba8 render_material_showcase(const gl::ShaderLibrary& library, const MaterialSettings& materials,
                                    int width, int height, int samples = 4);

ImageRgba8 render_mesh_preview(const gl::ShaderLibrary& library, const std::vector<MeshPart>& parts,
                               int width, int height, float yaw_deg = 30.0f, int samples = 4);

}  // namespace relief::render
