#pragma once

#include <memory>
#include <optional>

#include "relief/core/grid.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/noise_program.hpp"

namespace relief::render {

// Generates height maps on the GPU as the assignment describes: a full-screen quad of two triangles
// drawn into a framebuffer whose only attachment is a GL_R32F texture, the fragment shader evaluating
// fBm per texel. The viewport and framebuffer binding in force before are restored afterwards.
// A layered terrain takes one pass per layer (plus one per mask): each layer's noise is its own
// specialised program, and the pass blends it onto the previous pass's texture (ping-pong between
// two R32F textures, so no pass reads the texture it writes).
class HeightmapGenerator {
 public:
  explicit HeightmapGenerator(const gl::ShaderLibrary& library);

  // Renders the height map of `window` at `size` x `size` texels into texture(); reuses the textures and
  // framebuffers while the size stays the same. Throws relief::Error for out-of-range parameters.
  // A plain FbmParams is the one-layer terrain.
  void generate(const noise::LayeredTerrain& terrain, const noise::WorldWindow& window, int size);
  // The same on a sample grid (texel i at origin + i * spacing), as generate_heightmap_cpu does.
  void generate(const noise::LayeredTerrain& terrain, const noise::SampleGrid& grid);
  // Part of a planet's cube face (3D noise on the sphere): texel (i, j) at face coordinates
  // (u0 + i * spacing, v0 + j * spacing); the whole face as noise::planet_face has u0 = v0 = -1 and
  // spacing 2 / (size - 1).
  void generate_planet_tile(const noise::LayeredTerrain& terrain, double radius, int face, double u0,
                            double v0, double spacing, int size);

  // Generates rows [first_row, first_row + row_count) of a map into a staging texture, not the one
  // texture() shows: a viewer spreads a large map over several frames this way and keeps drawing the
  // previous map meanwhile. A band of another size or terrain than the bands before starts a new map.
  // publish_staged() then makes the staged map the one texture() shows (texture() refers to another
  // texture afterwards: take it again for each draw).
  void generate_rows(const noise::LayeredTerrain& terrain, const noise::WorldWindow& window, int size,
                     int first_row, int row_count);
  void publish_staged();
  // Allocates the staging texture for maps of `size` (generate_rows and upload_staged_rows do it when
  // needed): a viewer gives the allocation a frame of its own.
  void reserve_staging(int size);
  // Rows of `heights` (a whole map) into the staging texture, and rows of the staging texture into
  // `heights`: a large map crosses between CPU and GPU a band a frame this way.
  void upload_staged_rows(const HeightField& heights, int first_row, int row_count);
  void read_staged_rows(HeightField& heights, int first_row, int row_count) const;

  const gl::Texture& texture() const { return *front_.result.texture; }
  // Replaces the height map with `heights` (square, a valid height-map size): what the terrain pipeline's
  // stages made of the generated one. texture() and read_back() then hold it.
  void upload(const HeightField& heights);
  // Copies the last height map back to the CPU (row j = z index).
  HeightField read_back() const;

  // Rebuilds the program when shader files changed on disk (viewer --shader-dir); true if rebuilt.
  bool reload_shaders() { return programs_.reload_if_changed(); }
  std::string shader_error() const { return programs_.last_error(); }

 private:
  struct Target {
    std::unique_ptr<gl::Texture> texture;
    std::unique_ptr<gl::Framebuffer> framebuffer;
  };
  static Target make_target(int size);
  // One full-screen pass of `noise` shaped by `shape` into `target`, blended onto `below` when given.
  // Where the texels are: a window (spacing 0) or a sample grid (origin and spacing).
  // The noise is anchored at (anchor_x, anchor_z) (noise::map_anchor) and the first texel lies at
  // (origin_x, origin_z) metres from it.
  struct Placement {
    double anchor_x, anchor_z;
    float origin_x, origin_z, extent, spacing;
    int size;
    // A planet tile: face coordinates of its centre (in double: the noise is anchored there) and of
    // the step between texels.
    int planet_face = -1;
    double planet_radius = 0.0;
    double planet_u_centre = 0.0, planet_v_centre = 0.0;
    float planet_spacing = 0.0f;
  };
  // The textures one map is made in: the result, the other half of the ping-pong (made for terrains of
  // two layers or more) and the mask (for terrains with a mask).
  struct Targets {
    Target result, scratch, mask;
  };
  struct Rows {
    int first, count;
  };
  void generate(const noise::LayeredTerrain& terrain, const Placement& placement, Targets& targets,
                std::optional<Rows> rows = std::nullopt);
  void draw_pass(const noise::FbmParams& noise, const noise::LayerShape& shape,
                 std::optional<noise::LayerBlend> blend, const gl::Texture* below, const gl::Texture* mask,
                 const Placement& placement, const Target& target, std::optional<Rows> rows);

  NoiseProgramCache programs_;
  gl::Buffer quad_;
  gl::VertexArray vertex_array_;
  NoiseTextureCache noise_textures_;
  Targets front_;    // texture() and read_back()
  Targets staging_;  // generate_rows()
};

}  // namespace relief::render
