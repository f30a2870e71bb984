#include "relief/render/tile_array.hpp"

#include <string>

#include "relief/core/error.hpp"
#include "relief/render/gpu_layout.hpp"

namespace relief::render {

namespace {
gl::TextureDesc tile_array_desc(int tile_samples, std::size_t capacity) {
  if (tile_samples < 3 || tile_samples > 1025 || ((tile_samples - 1) & (tile_samples - 2)) != 0) {
    throw Error("tile samples " + std::to_string(tile_samples) + " must be 2^k + 1 in [3, 1025]");
  }
  if (capacity < 1 || capacity > 2048) {
    throw Error("tile capacity " + std::to_string(capacity) + " is outside [1, 2048]");
  }
  gl::TextureDesc desc;
  desc.internal_format = GL_R32F;
  desc.width = desc.height = tile_samples + 2;
  desc.layers = static_cast<int>(capacity);
  desc.min_filter = desc.mag_filter = GL_LINEAR;
  return desc;
}
}  // namespace

TileArray::TileArray(const gl::ShaderLibrary& library, int tile_samples, std::size_t capacity)
    : side_(tile_samples + 2),
      capacity_(capacity),
      texture_(tile_array_desc(tile_samples, capacity)),
      ranges_(capacity * 2 * sizeof(float), nullptr),
      range_program_(library, {{GL_COMPUTE_SHADER, "tile_range.comp.glsl"}}) {}

void TileArray::store(const gl::Texture& source, std::size_t slot) {
  glCopyImageSubData(source.id(), GL_TEXTURE_2D, 0, 0, 0, 0, texture_.id(), GL_TEXTURE_2D_ARRAY, 0, 0, 0,
                     static_cast<GLint>(slot), side_, side_, 1);
  const gl::Program& range = range_program_.program();
  range.set("u_slot", static_cast<int>(slot));
  bind();
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  range.use();
  glDispatchCompute(1, 1, 1);
}

void TileArray::bind() const {
  texture_.bind(RELIEF_UNIT_TILES);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_TILE_RANGES, ranges_.id());
}

glm::vec2 TileArray::range(std::size_t slot) const {
  glm::vec2 range(0.0f);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(ranges_.id(), static_cast<GLintptr>(slot * sizeof(glm::vec2)), sizeof(glm::vec2),
                          &range);
  return range;
}

HeightField TileArray::read(std::size_t slot) const {
  HeightField heights(side_, side_);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  glGetTextureSubImage(texture_.id(), 0, 0, 0, static_cast<GLint>(slot), side_, side_, 1, GL_RED, GL_FLOAT,
                       static_cast<GLsizei>(heights.size() * sizeof(float)), heights.data());
  return heights;
}

std::size_t TileArray::memory_bytes() const {
  return capacity_ * static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_) * sizeof(float);
}

}  // namespace relief::render
