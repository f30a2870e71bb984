#pragma once

#include <array>
#include <cstddef>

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
  // The window's height map (bound to RELIEF_UNIT_HEIGHTMAP) into layers [layer, layer + 1] of `out`.
  void run(const gl::Texture& heightmap, const Source& source, const gl::Texture& out, int layer);
  // Layer `source_layer` of the tile array bound at RELIEF_UNIT_TILES into layers of `out`.
  void run_tile(int source_layer, const Source& source, const gl::Texture& out, int layer);
  bool reload_shaders() { return programs_.reload_if_changed(); }
  std::string shader_error() const { return programs_.last_error(); }

 private:
  void sweep(const gl::Program& program, const Source& source, const gl::Texture& out, int layer);
  gl::ProgramVariants programs_;
  std::unique_ptr<gl::Buffer> hull_;  // scratch, grown to the largest map so far
  std::unique_ptr<gl::Buffer> sines_;
};

// Reads the eight direction grids of layers [layer, layer + 1] back (waits for the GPU): for tests.
std::array<Grid<float>, terrain::horizon_directions> read_horizons(const gl::Texture& texture, int layer);

// The window terrain's horizons, from true heights (horizon.glsl applies the height scale): made again
// when the height map or its window change; bound at RELIEF_UNIT_HORIZONS for terrain.frag.glsl.
class HorizonMap {
 public:
  explicit HorizonMap(const gl::ShaderLibrary& library) : pass_(library) {}
  // The horizons of `heightmap` (its contents numbered by `generation`) over `window`.
  void update(const gl::Texture& heightmap, int generation, const noise::WorldWindow& window);
  void bind() const;
  const gl::Texture* texture() const { return texture_.get(); }
  int stride() const { return stride_; }
  // Metres of the window from its origin to the horizons' last sample (the window's extent unless the
  // stride leaves a remainder).
  float covered_extent() const { return covered_extent_; }
  bool reload_shaders();

 private:
  HorizonPass pass_;
  std::unique_ptr<gl::Texture> texture_;
  const gl::Texture* source_ = nullptr;
  int generation_ = -1;
  noise::WorldWindow window_{};
  int stride_ = 1;
  float covered_extent_ = 1.0f;
};

}  // namespace relief::render
