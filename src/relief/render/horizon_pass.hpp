#pragma once

#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>
#include <string>

#include "relief/core/grid.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/terrain/horizon.hpp"

namespace relief::render {

// The GPU pass of terrain/horizon.hpp (horizon.comp.glsl): a height map's horizons in the eight lattice
// directions, swept exactly, written as two RGBA8 layers of an array texture (the sines of directions
// 0-3 and 4-7), for shadows and ambient occlusion at any sun.
class HorizonPass {
 public:
  explicit HorizonPass(const gl::ShaderLibrary& library);

  struct Source {
    float spacing = 1.0f;  // metres between source samples
    int stride = 1;        // source samples per output sample; `out` is (side - 1) / stride + 1 across
  };
  // The window's height map (bound to RELIEF_UNIT_HEIGHTMAP) into layers [layer, layer + 1] of `out`:
  // directions [first, first + count) swept into their channels (a map can be swept over several
  // calls, a few directions each, none in between with another map).
  void run(const gl::Texture& heightmap, const Source& source, const gl::Texture& out, int layer,
           int first = 0, int count = terrain::horizon_directions);
  // Layer `source_layer` of the tile array bound at RELIEF_UNIT_TILES into layers of `out`.
  void run_tile(int source_layer, const Source& source, const gl::Texture& out, int layer);
  // The light maps (surface_light.comp.glsl) of slots [first_slot, first_slot + slots): layer s of the
  // RG8 array `light` from layers 2s, 2s + 1 of `horizons`, for the sun towards `sun_direction` and the
  // drawn height scale.
  void light(const gl::Texture& horizons, const gl::Texture& light, int first_slot, int slots,
             const glm::vec3& sun_direction, float height_scale);
  bool reload_shaders();
  std::string shader_error() const;

 private:
  void sweep(const gl::Program& program, const Source& source, const gl::Texture& out, int layer, int first,
             int count);
  gl::ProgramVariants programs_;
  gl::ReloadableProgram light_program_;
  std::unique_ptr<gl::Buffer> hull_;  // scratch, grown to the largest map so far
};

// Reads the eight direction grids of layers [layer, layer + 1] back (waits for the GPU): for tests.
std::array<Grid<float>, terrain::horizon_directions> read_horizons(const gl::Texture& texture, int layer);

// The window terrain's horizons, from true heights, made again when the height map or its window
// change, and their light map for the sun and height scale, made again when those change; the light
// map is bound at RELIEF_UNIT_LIGHT for terrain.frag.glsl.
class HorizonMap {
 public:
  explicit HorizonMap(const gl::ShaderLibrary& library) : pass_(library) {}
  // The horizons of `heightmap` (its contents numbered by `generation`) over `window`.
  void update(const gl::Texture& heightmap, int generation, const noise::WorldWindow& window,
              const glm::vec3& sun_direction, float height_scale);
  void bind() const;
  const gl::Texture* texture() const { return texture_.get(); }
  // Metres of the window from its origin to the horizons' last sample (the window's extent unless the
  // stride leaves a remainder).
  float covered_extent() const { return covered_extent_; }
  bool reload_shaders();
  // A live view (the viewer): sweep a new map's horizons a few directions per update, into a second
  // texture, and keep drawing the last map's light until they are done, so no frame takes the whole
  // sweep (a 4097² map's took most of a second on llvmpipe). 8: all at once (the default).
  void set_directions_per_update(int directions) { directions_per_update_ = directions; }

 private:
  void make_horizons(const gl::Texture& heightmap, int generation, const noise::WorldWindow& window);
  int directions_per_update_ = terrain::horizon_directions;
  std::unique_ptr<gl::Texture> pending_;  // the horizons being swept
  const gl::Texture* job_source_ = nullptr;
  int job_generation_ = -1;
  noise::WorldWindow job_window_{};
  int job_next_ = terrain::horizon_directions;  // the next direction to sweep; 8: no job
  HorizonPass pass_;
  std::unique_ptr<gl::Texture> texture_;
  std::unique_ptr<gl::Texture> light_;
  glm::vec3 lit_sun_{0.0f};
  float lit_height_scale_ = -1.0f;
  const gl::Texture* source_ = nullptr;
  int generation_ = -1;
  noise::WorldWindow window_{};
  float covered_extent_ = 1.0f;
};

}  // namespace relief::render
