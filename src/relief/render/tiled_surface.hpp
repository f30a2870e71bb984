#pragma once

#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "relief/core/grid.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/gpu_layout.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/horizon_pass.hpp"
#include "relief/render/tessellation_lod.hpp"
#include "relief/render/tile_array.hpp"
#include "relief/render/tile_quadtree.hpp"
#include "relief/render/tree_shadows.hpp"

namespace relief::render {

// What differs between the surfaces drawn from tiles (the endless terrain, the planet): which tiles an
// eye needs, where a tile's samples lie, the tile's record for the shaders and the geometry the shaders
// are compiled for. TiledSurface does the rest.
class TilePolicy {
 public:
  virtual ~TilePolicy() = default;
  // The leaves of the quadtree an eye wants, nearest first, and the quadtree's root level.
  virtual std::vector<TileKey> wanted_tiles(const glm::dvec3& eye) const = 0;
  virtual int top_level() const = 0;
  // Makes the samples of `key` ((tile_samples + 2)² with the apron) in the generator's texture.
  virtual void generate(HeightmapGenerator& generator, const TileKey& key, int tile_samples) = 0;
  // The tile's record for an eye at `eye` (anchor relative to it, computed in double), without the
  // array layer, which the surface fills in.
  virtual gpu::SurfaceTile record(const TileKey& key, const glm::dvec3& eye, int tile_samples) const = 0;
  // RELIEF_SURFACE_FLAT or RELIEF_SURFACE_SPHERE.
  virtual int geometry() const = 0;
  // Metres between the tile's samples on the ground (for its horizons).
  virtual double sample_spacing(const TileKey& key, int tile_samples) const = 0;
};

struct SurfaceSettings {
  int tile_samples = 129;      // samples across a tile (2^k + 1: a power-of-two spacing, exact)
  std::size_t capacity = 640;  // tiles kept on the GPU: the memory budget, see memory_bytes()
  std::size_t budget = 8;      // tiles generated per frame at most
  int patches_per_tile = 4;    // per side, plus the ring of skirt patches
};

// The tiled surface's part of a surface's own settings (EndlessSettings, PlanetTerrain::Settings).
template <class Settings>
SurfaceSettings surface_settings_of(const Settings& settings) {
  return {settings.tile_samples, settings.capacity, settings.budget, settings.patches_per_tile};
}

// A surface drawn from tiles: the tiles of a TilePolicy generated into one R32F array texture
// (TileArray), kept in an LRU cache of fixed size and generated a bounded number per update; a tile not
// generated yet is drawn from its nearest ready ancestor. All drawn tiles go in one instanced draw of
// tessellated patches (surface.*.glsl), eye-relative, with skirts hanging from every tile edge to close
// the gaps where tiles of different levels meet. Each tile's horizons (shadows, ambient occlusion) are
// made with it, from its own samples: relief beyond the tile casts no shadow into it.
class TiledSurface {
 public:
  TiledSurface(const gl::ShaderLibrary& library, const SurfaceSettings& settings,
               std::unique_ptr<TilePolicy> policy);

  // Forgets every tile (the terrain changed): they are made again, coarse first, from the next update.
  void clear();
  // Selects the tiles for `eye` and generates missing ones: at most the budget, or every wanted tile
  // when `fill` is set (the first frame, a jump).
  void update(const glm::dvec3& eye, bool fill);

  struct Draw {
    glm::dvec3 eye{0.0};
    bool wireframe = false;
    bool water = false;        // the sea lifts the surface to sea level
    bool cull = true;          // culling of patches (off only to test that it keeps what is seen)
    bool show_levels = false;  // tint by tessellation level
    bool skirts = true;        // off only to show that the hole tests can fail
    bool count_triangles = false;
    bool shadows = true;            // from the tiles' horizons
    bool ambient_occlusion = true;  // from the tiles' horizons
    bool materials = true;          // ground.glsl's materials and detail; off: the colour bands
    bool atmosphere = true;
    bool air_volume = true;  // the air from the frame's volume (the planet works it out per vertex)  //
                             // lighting.glsl's physically based atmosphere (its tables bound by the caller)
    glm::vec3 sun_direction{0.0f, 1.0f, 0.0f};  // towards the sun: the tiles' light maps follow it
    float height_scale = 1.0f;
    // Uniforms of the policy's geometry (the planet's centre, say), set on the program before the draw.
    std::function<void(const gl::Program&)> set_uniforms;
    const TreeShadows* tree_shadows = nullptr;  // flat surfaces: the forest's shadows on the ground
  };
  // Draws the tiles of the last update with the frame block bound now (FrameBlock), into the
  // framebuffer bound, with the pipeline state already applied.
  void draw(const Draw& draw);
  // A draw from `eye` lit as `shading` says (water, shadows, occlusion, atmosphere, sun, height scale).
  static Draw lit_draw(const glm::dvec3& eye, const ShadingSettings& shading);
  // The frame block's description for a draw of this surface: the view, the camera's lens and reach,
  // the level rule (this surface's limit) and the viewport bound now.
  FrameDesc frame_desc(const glm::mat4& view_projection, const Camera& camera, const ShadingSettings& shading,
                       float target_edge_px) const;

  TilePolicy& policy() { return *policy_; }
  const TilePolicy& policy() const { return *policy_; }
  const SurfaceSettings& settings() const { return settings_; }
  std::size_t resident_tiles() const { return cache_.size(); }
  std::size_t drawn_tiles() const { return drawn_.size(); }
  const std::vector<TileKey>& drawn() const { return drawn_; }
  // Tiles the eye wants that are not generated yet (drawn from a coarser ancestor meanwhile).
  std::size_t pending_tiles() const { return pending_tiles_; }
  std::size_t generated_last_update() const { return generated_last_update_; }
  std::size_t last_triangle_count() const { return last_triangle_count_; }
  // The tiles' heights, horizons (8 bytes a sample) and light maps (2 bytes) on the GPU.
  std::size_t memory_bytes() const;
  // The tessellation level limit: the driver's, or the samples along a patch's edge if fewer, since
  // vertices between samples add nothing the bilinear surface does not already show.
  int max_level() const;
  // A ready tile's samples, apron included (waits for the GPU); throws relief::Error if not resident.
  HeightField read_tile(const TileKey& key) const;
  // A ready tile's (lowest, highest) sample (waits for the GPU), or nothing.
  std::optional<glm::vec2> tile_range(const TileKey& key) const;
  HeightmapGenerator& generator() { return generator_; }
  // Rebuilds the programs whose files changed; a changed generator forgets the tiles. True if one was.
  bool reload_shaders();
  std::string shader_error() const;

 private:
  SurfaceSettings settings_;
  std::unique_ptr<TilePolicy> policy_;
  HeightmapGenerator generator_;
  TileArray tiles_;
  HorizonPass horizon_pass_;
  gl::Texture horizons_;  // two RGBA8 layers per slot: the horizons of the tile in it
  gl::Texture light_;     // one RG8 layer per slot: its light for lit_sun_ and lit_height_scale_
  std::vector<std::size_t> unlit_slots_;  // stored since the last draw
  glm::vec3 lit_sun_{0.0f};
  float lit_height_scale_ = -1.0f;
  TileCache cache_;
  std::vector<TileKey> drawn_;
  std::size_t generated_last_update_ = 0;
  std::size_t last_triangle_count_ = 0;
  std::size_t pending_tiles_ = 0;
  gl::ProgramVariants programs_;  // by geometry, wireframe, water, culling, level overlay
  gl::Buffer tile_buffer_;        // the drawn tiles, rewritten each frame; capacity entries
  gl::Buffer patch_vertices_;
  gl::VertexArray patch_array_;
  int max_level_ = 64;      // GL_MAX_TESS_GEN_LEVEL, at most 64
  PatchDraws patch_draws_;  // the tile's patches, in draws Mesa can tessellate (tessellation_lod.hpp)
};

}  // namespace relief::render
