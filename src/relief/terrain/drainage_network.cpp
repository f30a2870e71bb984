#include "relief/terrain/drainage_network.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>

#include "relief/core/error.hpp"

namespace relief::terrain {

namespace {
// The eight neighbours, in the order ties are broken.
constexpr int neighbour_dx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int neighbour_dz[8] = {0, 0, 1, -1, 1, 1, -1, -1};

struct Entry {
  double height;
  std::int32_t cell;
  // A min-queue on height; equal heights by cell index, so the fill is the same on every run.
  bool operator>(const Entry& other) const {
    return height > other.height || (height == other.height && cell > other.cell);
  }
};

double rise_above(double h) {
  return std::max(1e-9, std::abs(h) * 1e-9);
}
}  // namespace

std::vector<double> fill_depressions(const HeightField& heights) {
  return fill_depressions(std::vector<double>(heights.values().begin(), heights.values().end()),
                          heights.width(), heights.height());
}

namespace {
// True when every inner cell that is not an outlet has a strictly lower neighbour: then there is nothing
// to fill (and no flat to tilt), and the priority queue can be skipped. After the first steps of an
// erosion run this is the common case, and it costs a tenth of the flood.
bool drains_everywhere(const std::vector<double>& heights, int w, int h, const std::vector<char>* outlets) {
  for (int j = 1; j < h - 1; ++j) {
    for (int i = 1; i < w - 1; ++i) {
      const std::size_t c =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      if (outlets && (*outlets)[c]) continue;
      bool lower = false;
      for (int k = 0; k < 8 && !lower; ++k)
        lower = heights[static_cast<std::size_t>(j + neighbour_dz[k]) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(i + neighbour_dx[k])] < heights[c];
      if (!lower) return false;
    }
  }
  return true;
}
}  // namespace

std::vector<double> fill_depressions(const std::vector<double>& heights, int w, int h,
                                     const std::vector<char>* outlets) {
  if (heights.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    throw Error("fill_depressions: heights do not match the grid size");
  if (drains_everywhere(heights, w, h, outlets)) return heights;
  std::vector<double> filled = heights;
  std::vector<char> done(filled.size(), 0);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto cell = [w](int i, int j) { return static_cast<std::int32_t>(j * w + i); };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (i == 0 || j == 0 || i == w - 1 || j == h - 1 ||
          (outlets && (*outlets)[static_cast<std::size_t>(cell(i, j))])) {
        open.push({filled[static_cast<std::size_t>(cell(i, j))], cell(i, j)});
        done[static_cast<std::size_t>(cell(i, j))] = 1;
      }
  // Raised cells go into the same queue as the rest (no first-in first-out "pit" queue): cells then
  // leave it in the order of their filled heights, each takes its height from its lowest neighbour, and
  // the result is the unique fixed point W(c) = max(h(c), min over neighbours of W(n) + rise) whatever
  // order ties leave in. The GPU's fill, which updates cells in any order, reaches the same heights.
  while (!open.empty()) {
    const std::int32_t c = open.top().cell;
    open.pop();
    const int ci = c % w, cj = c / w;
    const double level = filled[static_cast<std::size_t>(c)];
    for (int k = 0; k < 8; ++k) {
      const int ni = ci + neighbour_dx[k], nj = cj + neighbour_dz[k];
      if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
      const auto n = static_cast<std::size_t>(cell(ni, nj));
      if (done[n]) continue;
      done[n] = 1;
      const double spill = level + rise_above(level);
      if (filled[n] <= spill) filled[n] = spill;
      open.push({filled[n], static_cast<std::int32_t>(n)});
    }
  }
  return filled;
}

DrainageNetwork drainage_network(const std::vector<double>& filled, int width, int height, double spacing_x,
                                 double spacing_z, const std::vector<char>* outlets) {
  DrainageNetwork net;
  net.width = width;
  net.height = height;
  const auto count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (filled.size() != count) throw Error("drainage_network: heights do not match the grid size");
  net.receiver.resize(count);
  net.distance.assign(count, 0.0);
  double step[8];
  for (int k = 0; k < 8; ++k) step[k] = std::hypot(neighbour_dx[k] * spacing_x, neighbour_dz[k] * spacing_z);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const auto c =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
      net.receiver[c] = static_cast<std::int32_t>(c);
      if (i == 0 || j == 0 || i == width - 1 || j == height - 1 || (outlets && (*outlets)[c])) continue;
      double steepest = 0.0;
      for (int k = 0; k < 8; ++k) {
        const auto n = static_cast<std::size_t>(j + neighbour_dz[k]) * static_cast<std::size_t>(width) +
                       static_cast<std::size_t>(i + neighbour_dx[k]);
        const double slope = (filled[c] - filled[n]) / step[k];
        if (slope > steepest) {
          steepest = slope;
          net.receiver[c] = static_cast<std::int32_t>(n);
          net.distance[c] = step[k];
        }
      }
      if (net.receiver[c] == static_cast<std::int32_t>(c))
        throw Error("drainage_network: cell (" + std::to_string(i) + ", " + std::to_string(j) +
                    ") has no lower neighbour: fill the depressions first");
    }
  }
  // Donors grouped by receiver (counting sort), then a breadth-first walk up from the outlets: every
  // cell enters the order after its receiver. O(n), no recursion.
  std::vector<std::int32_t> first(count + 1, 0), donors(count);
  for (std::size_t c = 0; c < count; ++c)
    if (net.receiver[c] != static_cast<std::int32_t>(c))
      ++first[static_cast<std::size_t>(net.receiver[c]) + 1];
  for (std::size_t c = 0; c < count; ++c) first[c + 1] += first[c];
  std::vector<std::int32_t> fill_at(first.begin(), first.end() - 1);
  for (std::size_t c = 0; c < count; ++c)
    if (net.receiver[c] != static_cast<std::int32_t>(c))
      donors[static_cast<std::size_t>(fill_at[static_cast<std::size_t>(net.receiver[c])]++)] =
          static_cast<std::int32_t>(c);
  net.order.reserve(count);
  for (std::size_t c = 0; c < count; ++c)
    if (net.receiver[c] == static_cast<std::int32_t>(c)) net.order.push_back(static_cast<std::int32_t>(c));
  for (std::size_t k = 0; k < net.order.size(); ++k) {
    const auto c = static_cast<std::size_t>(net.order[k]);
    for (std::int32_t d = first[c]; d < first[c + 1]; ++d)
      net.order.push_back(donors[static_cast<std::size_t>(d)]);
  }
  if (net.order.size() != count) throw Error("drainage_network: the receivers form a cycle");
  net.area.assign(count, spacing_x * spacing_z);
  for (std::size_t k = count; k-- > 0;) {
    const auto c = static_cast<std::size_t>(net.order[k]);
    const auto r = static_cast<std::size_t>(net.receiver[c]);
    if (r != c) net.area[r] += net.area[c];
  }
  return net;
}

}  // namespace relief::terrain
