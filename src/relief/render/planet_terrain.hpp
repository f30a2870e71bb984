#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

#include "relief/core/image.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/planet.hpp"
#include "relief/render/atmosphere.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/planet_camera.hpp"
#include "relief/render/tessellation_lod.hpp"
#include "relief/render/tile_quadtree.hpp"
#include "relief/render/tiled_surface.hpp"

namespace relief::render {

// The planet's tiles: each cube face a quadtree whose root (level levels - 1) is the whole face;
// tile (face, level, x, y) covers face coordinates [-1 + x s, -1 + (x + 1) s] x [-1 + y s, ...] with
// s = 2 / 2^(levels - 1 - level). A tile splits while its samples would look larger than
// `texel_px` pixels from the eye (screen-space error), down to level 0.
struct PlanetLayout {
  double radius = 6371000.0;
  int levels = 17;  // the finest tiles of an Earth are about 240 m across
  int tile_samples = 129;
  double texel_px = 8.0;
  double pixels_per_radian = 772.0;  // a 720-pixel-high view of 50 degrees

  double uv_size(int level) const;
  double metres(int level) const;  // about the size of a tile on the ground
};
std::vector<TileKey> select_planet_tiles(const PlanetLayout& layout, const glm::dvec3& eye);

// The planet's tiles (a TilePolicy): select_planet_tiles of the layout, each generated on the GPU (3D
// noise on the sphere, a one-sample apron) and placed on its cube face.
class SphereTilePolicy final : public TilePolicy {
 public:
  SphereTilePolicy(const PlanetLayout& layout, const noise::PlanetParams& planet)
      : layout_(layout), planet_(planet) {}
  void set_planet(const noise::PlanetParams& planet) { planet_ = planet; }
  const PlanetLayout& layout() const { return layout_; }

  std::vector<TileKey> wanted_tiles(const glm::dvec3& eye) const override;
  int top_level() const override { return layout_.levels - 1; }
  void generate(HeightmapGenerator& generator, const TileKey& key, int tile_samples) override;
  gpu::SurfaceTile record(const TileKey& key, const glm::dvec3& eye, int tile_samples) const override;
  int geometry() const override { return RELIEF_SURFACE_SPHERE; }
  double sample_spacing(const TileKey& key, int tile_samples) const override {
    return layout_.metres(key.level) / (tile_samples - 1);
  }

 private:
  PlanetLayout layout_;
  noise::PlanetParams planet_;
};

// The planet near the ground: a TiledSurface of SphereTilePolicy tiles. Positions are computed in
// double on the CPU and handed on relative to the eye, so the camera can stand 2 m above the ground at
// Earth radius without jitter; behind it space and the atmosphere's glow.
class PlanetTerrain {
 public:
  struct Settings {
    int tile_samples = 129;      // 2^k + 1 across a tile
    std::size_t capacity = 640;  // tiles on the GPU: 41.9 MiB at 131² samples
    std::size_t budget = 2;      // generated per frame: ~20 ms each on llvmpipe (three 3D layers)
    int patches_per_tile = 2;    // 2 x 2 patches of up to level 64: a vertex per sample at 129 samples
    float target_edge_px = 6.0f;
  };
  PlanetTerrain(const gl::ShaderLibrary& library, const noise::PlanetParams& planet,
                const Settings& settings);

  // Changes the terrain (not the radius): the tiles are made again, coarse first, from the next update.
  void set_planet(const noise::PlanetParams& planet);
  // Rebuilds the programs whose files changed on disk (viewer --shader-dir); a changed generator makes
  // the tiles again. True if one was rebuilt.
  bool reload_shaders();
  // The error of the last reload that failed (the previous program stays in use), or empty.
  std::string shader_error() const;
  const noise::PlanetParams& planet() const { return planet_; }
  void update(const glm::dvec3& eye, bool fill = false);

  struct Frame {
    glm::dvec3 eye;
    Camera camera;  // orientation and lens
    // The view's up vector (PlanetCamera::view_up); without it the local vertical near the ground and
    // the world's +y from afar.
    std::optional<glm::vec3> view_up;
    float aspect = 16.0f / 9.0f;
    ShadingSettings shading;
    bool wireframe = false;
    bool cull = true;  // frustum and horizon culling of patches (off only to test that it keeps what is seen)
    bool count_triangles = false;  // last_triangle_count() then holds this frame's triangles
    bool background = true;  // space and sky; without, undrawn pixels keep alpha 0 (tests look for holes)
    bool skirts = true;      // off only to show that the hole test can fail
  };
  void draw(const Frame& frame);
  std::size_t drawn_tiles() const { return surface_.drawn_tiles(); }
  // Tiles the eye wants that are not generated yet (drawn from a coarser ancestor meanwhile).
  std::size_t pending_tiles() const { return surface_.pending_tiles(); }
  const std::vector<TileKey>& drawn() const { return surface_.drawn(); }
  std::size_t resident_tiles() const { return surface_.resident_tiles(); }
  std::size_t generated_last_update() const { return surface_.generated_last_update(); }
  std::size_t memory_bytes() const { return surface_.memory_bytes(); }
  // Metres above the radius of the drawn surface under a unit direction: the terrain times the height
  // scale, or the sea where that is higher (CPU reference; for cameras and near planes).
  double surface_height(const glm::dvec3& direction, const ShadingSettings& shading) const;
  std::size_t last_triangle_count() const { return surface_.last_triangle_count(); }
  // The radius of a sphere that all the drawn surface lies outside: the sea's with water, otherwise
  // below the lowest ground the six face tiles found (less their height spread); 0 while not known.
  double occluder_radius(const ShadingSettings& shading) const;

 private:
  void find_lowest_ground();
  SphereTilePolicy& policy() { return static_cast<SphereTilePolicy&>(surface_.policy()); }
  noise::PlanetParams planet_;
  noise::PlanetEvaluator ground_;  // the height under the eye, for the near plane
  Settings settings_;
  PlanetLayout layout_;
  TiledSurface surface_;
  FrameBlock frame_block_;
  std::optional<double> lowest_ground_;  // metres, from the face tiles: see occluder_radius
  Atmosphere atmosphere_;
  gl::ReloadableProgram space_program_;  // the classic background (without the atmosphere)
  gl::ProgramVariants sky_programs_;     // the atmosphere's, from the ground and from space
  gl::VertexArray empty_array_;
};

// The background of a planet view with `program` = sky.vert + space.frag: black space, the limb's glow,
// the sky inside the atmosphere; drawn at the far plane behind what was drawn before.
// The frame block bound must be the frame's.
void draw_planet_background(const gl::Program& program, const gl::VertexArray& empty_array,
                            const glm::vec3& centre, double radius);

// The default terrain of a planet: continents of simplex fBm a few thousand km across, ridged mountain
// ranges masked onto them, below and above a sea level of 0.
noise::LayeredTerrain default_planet_terrain();

// The frame a PlanetCamera sees (eye, view direction and up), with a lens of `fov_deg`.
PlanetTerrain::Frame planet_frame(const PlanetCamera& camera, float fov_deg);

ImageRgba8 render_planet_terrain_image(PlanetTerrain& planet, const PlanetTerrain::Frame& frame, int width,
                                       int height, int samples = 1);

}  // namespace relief::render
