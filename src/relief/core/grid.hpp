#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/large_allocator.hpp"

namespace relief {

// A dense row-major 2D array. Row y holds the samples of one world-space line of constant z.
template <class T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, T fill = T{}) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) {
      throw Error("grid size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
    }
    data_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return data_.size(); }
  bool empty() const { return data_.empty(); }

  T& at(int x, int y) { return data_[index(x, y)]; }
  const T& at(int x, int y) const { return data_[index(x, y)]; }

  std::span<T> values() { return data_; }
  std::span<const T> values() const { return data_; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<T, LargeAllocator<T>> data_;
};

using HeightField = Grid<float>;

// A grid holding `values` (row-major, width * height of them), each converted to T.
template <class T, class U>
Grid<T> grid_of(int width, int height, const std::vector<U>& values) {
  Grid<T> grid(width, height);
  if (values.size() != grid.size())
    throw Error(std::to_string(values.size()) + " values do not fill a " + std::to_string(width) + "x" +
                std::to_string(height) + " grid");
  for (std::size_t c = 0; c < values.size(); ++c) grid.values()[c] = static_cast<T>(values[c]);
  return grid;
}

}  // namespace relief
