#include "relief/terrain/horizon.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "relief/core/error.hpp"

namespace relief::terrain {

LatticeStep horizon_step(int direction) {
  static constexpr LatticeStep steps[horizon_directions] = {{0, -1}, {1, -1}, {1, 0},  {1, 1},
                                                            {0, 1},  {-1, 1}, {-1, 0}, {-1, -1}};
  return steps[direction & 7];
}

namespace {
// Sweeps one line of samples, first = its far end (the last sample in the horizon's direction), walking
// back by -step; writes each sample's horizon sine. `hull` is scratch: (index along the line, height).
void sweep_line(const HeightField& heights, int stride, int size, int x, int y, LatticeStep step,
                float step_metres, Grid<float>& out, std::vector<std::pair<int, float>>& hull) {
  hull.clear();
  for (int i = 0; x >= 0 && y >= 0 && x < size && y < size; ++i, x -= step.x, y -= step.y) {
    const float here = heights.at(x * stride, y * stride);
    // Drop hull points that the next one ahead hides from here: the tangent point is the last kept.
    while (hull.size() >= 2) {
      const auto& [i1, h1] = hull[hull.size() - 1];
      const auto& [i2, h2] = hull[hull.size() - 2];
      const float slope1 = (h1 - here) / (static_cast<float>(i - i1) * step_metres);
      const float slope2 = (h2 - here) / (static_cast<float>(i - i2) * step_metres);
      if (slope2 < slope1) break;
      hull.pop_back();
    }
    float slope = 0.0f;
    if (!hull.empty()) {
      const auto& [i1, h1] = hull.back();
      slope = std::fmax((h1 - here) / (static_cast<float>(i - i1) * step_metres), 0.0f);
    }
    out.at(x, y) = slope / std::sqrt(1.0f + slope * slope);
    hull.emplace_back(i, here);
  }
}
}  // namespace

std::array<Grid<float>, horizon_directions> compute_horizons(const HeightField& heights, float spacing,
                                                             int stride) {
  if (!(spacing > 0.0f) || !std::isfinite(spacing))
    throw Error("horizon spacing " + std::to_string(spacing) + " must be positive");
  if (heights.width() != heights.height())
    throw Error("horizons need a square map, not " + std::to_string(heights.width()) + "x" +
                std::to_string(heights.height()));
  if (stride < 1 || (heights.width() - 1) % stride != 0)
    throw Error("horizon stride " + std::to_string(stride) + " does not divide the map's " +
                std::to_string(heights.width() - 1) + " intervals");
  const int size = (heights.width() - 1) / stride + 1;
  const float metres = spacing * static_cast<float>(stride);
  std::array<Grid<float>, horizon_directions> result;
  std::vector<std::pair<int, float>> hull;
  for (int k = 0; k < horizon_directions; ++k) {
    Grid<float>& out = result[static_cast<std::size_t>(k)];
    out = Grid<float>(size, size);
    const LatticeStep step = horizon_step(k);
    const float step_metres = metres * ((step.x != 0 && step.y != 0) ? std::sqrt(2.0f) : 1.0f);
    // Every line's far end: the samples whose next one along the step is off the map.
    const int end_x = step.x > 0 ? size - 1 : 0, end_y = step.y > 0 ? size - 1 : 0;
    if (step.x != 0)
      for (int y = 0; y < size; ++y)
        sweep_line(heights, stride, size, end_x, y, step, step_metres, out, hull);
    if (step.y != 0)
      for (int x = 0; x < size; ++x) {
        if (step.x != 0 && x == end_x) continue;  // that line was swept from its column end
        sweep_line(heights, stride, size, x, end_y, step, step_metres, out, hull);
      }
  }
  return result;
}

float sky_visibility(const std::array<float, horizon_directions>& horizon_sines) {
  float sum = 0.0f;
  for (float s : horizon_sines) sum += 1.0f - s * s;
  return sum / static_cast<float>(horizon_directions);
}

}  // namespace relief::terrain
