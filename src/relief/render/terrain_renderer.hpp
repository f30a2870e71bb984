#pragma once

#include <memory>
#include <optional>

#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/atmosphere.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/horizon_pass.hpp"
#include "relief/render/tessellation_lod.hpp"
#include "relief/render/tree_shadows.hpp"

namespace relief::render {

// Draws sky, terrain and water from a height-map texture, in one of two level-of-detail modes:
// - grid (the reference): a regular N x N vertex grid in a VBO with a 32-bit index buffer (triangle
//   strips, one per row), displaced in the vertex shader;
// - tess: P x P patches whose tessellation control shader sets each edge's level from its projected
//   size (target pixels per edge) and drops the patches outside the frustum (bounded by their height
//   range, computed on the GPU when the height map changes); the evaluation shader displaces.
// Normals come from the height map per pixel in both, so they do not depend on the level.
class TerrainRenderer {
 public:
  TerrainRenderer(const gl::ShaderLibrary& library, int grid_size);

  // Rebuilds the grid buffers when the size changes (and only then).
  void set_grid_size(int grid_size);
  int grid_size() const { return grid_size_; }
  std::size_t triangle_count() const;

  // What a frame shows besides the terrain itself.
  struct View {
    bool wireframe = false;
    bool show_levels = false;      // tess: colour by tessellation level
    bool cull = true;              // tess: frustum culling of patches (off to compare)
    bool sky = true;               // off: the background stays as cleared (tests look for holes with it)
    bool count_triangles = false;  // count what the terrain draw produced (a query that waits)
    const TreeShadows* tree_shadows = nullptr;  // the forest's shadows on the ground, if any
  };

  // A mask of the terrain pipeline drawn over the ground (the viewer's mask view): a colour ramp from
  // `low` to `high`, of log10 of the values when logarithmic (drainage area spans decades).
  struct MaskOverlay {
    const gl::Texture* texture = nullptr;  // R32F, the height map's size; none: no overlay
    float low = 0.0f, high = 1.0f;
    bool logarithmic = false;
  };

  struct Frame {
    const gl::Texture* heightmap = nullptr;
    int heightmap_generation = 0;  // changes when the height map's contents change
    noise::WorldWindow window;
    ShadingSettings shading;
    LodSettings lod;
    Camera camera;
    float aspect = 16.0f / 9.0f;
    View view;
    MaskOverlay mask;
    // The ground materials' masks (RGBA8: sediment, wetness, scree, water depth; TerrainScene), or none.
    const gl::Texture* ground_masks = nullptr;
  };
  // Draws into the framebuffer and viewport currently bound.
  void draw(const Frame& frame);

  // The mode the last frame was drawn in: tess falls back to grid, with a message, where
  // tessellation shaders are not available.
  LodMode last_mode() const { return last_mode_; }
  // Triangles the last frame's terrain draw produced, when it was asked to count them.
  std::size_t last_triangle_count() const { return last_triangle_count_; }
  // The tessellation rule the last tess frame used (for tests and the CPU mirror).
  int max_tessellation_level() const { return max_tess_level_; }

  bool reload_shaders();
  std::string shader_error() const;
  // A live view: a new map's shadows and occlusion are swept a direction a frame (HorizonMap).
  void set_live(bool live) { horizons_.set_directions_per_update(live ? 1 : terrain::horizon_directions); }

 private:
  void set_window_uniforms(const gl::Program& program, const Frame& frame) const;
  bool tessellation_available();
  void prepare_patches(const Frame& frame);
  void draw_tessellated(const Frame& frame);

  FrameBlock frame_block_;
  gl::ProgramVariants terrain_programs_;  // grid: by wireframe
  gl::ProgramVariants water_programs_;    // by lighting (light_defines)
  gl::ProgramVariants sky_programs_;
  Atmosphere atmosphere_;
  int grid_size_ = 0;
  std::unique_ptr<gl::Buffer> grid_vertices_;
  std::unique_ptr<gl::Buffer> grid_indices_;
  gl::VertexArray grid_array_;
  std::size_t index_count_ = 0;
  std::size_t triangle_count_ = 0;
  gl::Buffer water_vertices_;
  gl::VertexArray water_array_;
  HorizonMap horizons_;          // shadows and ambient occlusion, made again with the height map
  gl::VertexArray empty_array_;  // the sky triangle needs no attributes, but core profile needs a VAO

  // tess mode, made on first use
  const gl::ShaderLibrary* library_;
  std::unique_ptr<gl::ProgramVariants> tess_programs_;  // by wireframe, level overlay and culling
  std::unique_ptr<gl::ReloadableProgram> ranges_program_;
  std::optional<bool> tessellation_available_;
  int max_tess_level_ = 0;
  int patches_ = 0;
  PatchDraws patch_draws_;  // the patches in draws small enough for Mesa's 16-bit tessellator output
  std::unique_ptr<gl::Buffer> patch_vertices_;
  std::unique_ptr<gl::Buffer> patch_ranges_;
  gl::VertexArray patch_array_;
  const gl::Texture* ranges_heightmap_ = nullptr;  // what patch_ranges_ was computed from
  int ranges_generation_ = -1;
  LodMode last_mode_ = LodMode::grid;
  std::size_t last_triangle_count_ = 0;
};

// A full-screen triangle (sky.vert.glsl) drawn at the far plane without writing depth, after the
// surfaces: only the pixels nothing covers run `program`'s fragment shader. Leaves the default
// PipelineState applied.
void draw_background(const gl::Program& program, const gl::VertexArray& empty_array);

// ground.glsl's switch (colour bands by height and slope, read from the frame block): RELIEF_WIREFRAME
// 1 draws the mesh's lines in one colour. The window terrain and the tiled surfaces colour ground alike.
std::string ground_defines(bool wireframe);
// The lighting's switches from the shading settings: RELIEF_SHADOWS and RELIEF_AMBIENT_OCCLUSION
// (horizon.glsl), RELIEF_ATMOSPHERE (lighting.glsl).
// RELIEF_AIR_VOLUME: surfaces read the air from the frame's volume (Atmosphere::prepare made it).
std::string light_defines(const ShadingSettings& shading, bool air_volume = true);
// The atmosphere's switches alone (RELIEF_ATMOSPHERE, RELIEF_AIR_VOLUME): for the passes without ground
// (sky, water, meshes), so toggling shadows builds none of theirs again.
std::string air_defines(const ShadingSettings& shading, bool air_volume = true);

// Each of `draws` (patches of 4 vertices) as one instanced draw of `instances`: the tiles' patches in
// draws small enough for Mesa's 16-bit tessellator output (tessellation_lod.hpp); gl_InstanceID is the
// same in each.
void draw_patches_instanced(const PatchDraws& draws, GLsizei instances);

// The bands of `shading` stretched to a planet's relief (kilometres, where a window's are hundreds of
// metres), for the planet renderers.
ShadingSettings planet_bands(ShadingSettings shading);

}  // namespace relief::render
