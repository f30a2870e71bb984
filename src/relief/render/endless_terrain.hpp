#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "relief/core/image.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/layered_terrain.hpp"
#include "relief/render/atmosphere.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/terrain_renderer.hpp"
#include "relief/render/tile_quadtree.hpp"
#include "relief/render/tiled_surface.hpp"

namespace relief::render {

struct EndlessSettings {
  TileLayout layout;           // 256 m tiles at level 0, 10 levels, 3 x 3 roots of 131 km
  int tile_samples = 129;      // samples across a tile (2^k + 1: a power-of-two spacing, exact)
  std::size_t capacity = 640;  // tiles kept on the GPU: the memory budget, see memory_bytes()
  std::size_t budget = 8;      // tiles generated per frame at most
  int patches_per_tile = 4;    // per side, plus the ring of skirt patches
  float target_edge_px = 6.0f;
  // The point of the noise's world that the terrain's (0, 0) shows: tiles sample the noise at their
  // position plus this. Whole multiples of the coarsest tile size keep the samples exactly those of
  // the terrain seen from there (the test of far-from-origin rendering relies on it).
  double noise_origin_x = 0.0;
  double noise_origin_z = 0.0;
  // Tiles made by the CPU's SIMD path (noise::generate_heightmap_cpu, bit for bit the C++ reference)
  // and uploaded, instead of the GPU pass: the faster choice where the GPU is a software renderer.
  bool cpu_generation = false;
};

// The tiles of the endless terrain (a TilePolicy): the quadtree of tile_quadtree.hpp, each tile generated
// on an exact sample grid in world coordinates (so neighbours share their border samples bit for bit),
// on the GPU or by the CPU's SIMD path.
class FlatTilePolicy final : public TilePolicy {
 public:
  explicit FlatTilePolicy(const EndlessSettings& settings) : settings_(settings) {}
  void set_terrain(const noise::LayeredTerrain& terrain) { terrain_ = terrain; }
  const std::optional<noise::LayeredTerrain>& terrain() const { return terrain_; }
  void forget_terrain() { terrain_.reset(); }

  std::vector<TileKey> wanted_tiles(const glm::dvec3& eye) const override;
  int top_level() const override { return settings_.layout.levels - 1; }
  void generate(HeightmapGenerator& generator, const TileKey& key, int tile_samples) override;
  gpu::SurfaceTile record(const TileKey& key, const glm::dvec3& eye, int tile_samples) const override;
  int geometry() const override { return RELIEF_SURFACE_FLAT; }
  double sample_spacing(const TileKey& key, int tile_samples) const override {
    return settings_.layout.tile_size(key.level) / (tile_samples - 1);
  }

 private:
  EndlessSettings settings_;
  std::optional<noise::LayeredTerrain> terrain_;
};

// An endless terrain around the camera: a TiledSurface of FlatTilePolicy tiles, drawn eye-relative (the
// tile origins relative to the eye are computed in double, so a million metres out nothing jitters),
// under the sky.
class EndlessTerrain {
 public:
  explicit EndlessTerrain(const gl::ShaderLibrary& library, const EndlessSettings& settings = {});

  // Selects the tiles for an eye at (x, z) metres and generates missing ones: at most the budget, or
  // every wanted tile when `fill` is set (the first frame, a jump). A different terrain empties the cache.
  void update(const noise::LayeredTerrain& terrain, double eye_x, double eye_z, bool fill = false);

  struct Frame {
    glm::dvec3 eye{0.0, 500.0, 0.0};  // metres, double precision
    Camera camera;                    // orientation and lens; its position is ignored
    float aspect = 16.0f / 9.0f;
    ShadingSettings shading;
    float fog_distance = 4096.0f;  // metres per unit of fog density
    TerrainRenderer::View view;
  };
  // Draws sky and terrain into the framebuffer bound (clearing it); the tiles of the last update.
  void draw(const Frame& frame);

  std::size_t resident_tiles() const { return surface_.resident_tiles(); }
  std::size_t drawn_tiles() const { return surface_.drawn_tiles(); }
  // Tiles the eye wants that are not generated yet (drawn from a coarser ancestor meanwhile).
  std::size_t pending_tiles() const { return surface_.pending_tiles(); }
  const std::vector<TileKey>& drawn() const { return surface_.drawn(); }
  // A drawn tile's samples, apron included, and the world window they cover (for placing things on it).
  HeightField read_tile(const TileKey& key) const { return surface_.read_tile(key); }
  noise::WorldWindow tile_window(const TileKey& key) const;
  std::size_t generated_last_update() const { return surface_.generated_last_update(); }
  std::size_t last_triangle_count() const { return surface_.last_triangle_count(); }
  std::size_t memory_bytes() const { return surface_.memory_bytes(); }
  const EndlessSettings& settings() const { return settings_; }
  bool reload_shaders();
  std::string shader_error() const;

 private:
  FlatTilePolicy& policy() { return static_cast<FlatTilePolicy&>(surface_.policy()); }
  EndlessSettings settings_;
  TiledSurface surface_;
  FrameBlock frame_block_;
  Atmosphere atmosphere_;
  gl::ProgramVariants sky_programs_;  // by lighting
  gl::VertexArray empty_array_;
};

// Renders one frame of the endless terrain offscreen, rows top to bottom.
// `also` draws more into the frame after the terrain (trees, say), with the frame's aspect.
ImageRgba8 render_endless_image(EndlessTerrain& terrain, const EndlessTerrain::Frame& frame, int width,
                                int height, int samples = 4,
                                const std::function<void(const EndlessTerrain::Frame&)>& also = nullptr);

}  // namespace relief::render
