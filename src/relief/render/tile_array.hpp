#pragma once

#include <cstddef>
#include <glm/vec2.hpp>

#include "relief/core/grid.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"

namespace relief::render {

// The resident tiles of a tiled surface (the endless terrain, the planet): one R32F array texture with a
// layer per cache slot, each tile_samples + 2 samples across (a one-sample apron for normals), and each
// slot's lowest and highest sample, found on the GPU when a tile is stored, for culling without a wait.
// The texture binds to unit 4 and the ranges to storage binding 6 (tile_common.glsl).
class TileArray {
 public:
  // Throws relief::Error for tile_samples not 2^k + 1 in [3, 1025] or capacity outside [1, 2048].
  TileArray(const gl::ShaderLibrary& library, int tile_samples, std::size_t capacity);

  // Copies a (tile_samples + 2)² R32F texture into `slot` and finds its height range.
  void store(const gl::Texture& source, std::size_t slot);
  void bind() const;
  // Reads a slot's (lowest, highest) sample back: waits for the GPU, so not for every frame.
  glm::vec2 range(std::size_t slot) const;
  // Reads a slot's samples back (row 0 first): waits for the GPU.
  HeightField read(std::size_t slot) const;
  std::size_t memory_bytes() const;
  int side() const { return side_; }

 private:
  int side_;
  std::size_t capacity_;
  gl::Texture texture_;
  gl::Buffer ranges_;  // per slot: lowest and highest sample, written by tile_range.comp.glsl
  gl::ReloadableProgram range_program_;
};

}  // namespace relief::render
