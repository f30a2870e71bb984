#include "relief/terrain/thermal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace relief::terrain {

namespace {
constexpr std::array<ParameterSpec, 3> parameters = {{
    {"steps", "Steps", ParameterType::integer, 1, 100000, 100, "",
     "Steps to run; slopes settle within a few hundred."},
    {"talus_angle", "Talus angle", ParameterType::real, 5, 80, 34, "deg",
     "Angle of repose: steeper slopes shed material until they lie at it (dry scree: 30-40 degrees)."},
    {"rate", "Rate", ParameterType::real, 0.01, 1, 0.5, "",
     "Share of the excess moved each step; 1 settles fastest, smaller values move it more gradually."},
}};
constexpr std::array<std::string_view, 1> masks = {"talus"};

void run(TerrainMaps& maps, const ParameterValues& v, const StageProgress& progress) {
  const int w = maps.height.width(), ht = maps.height.height();
  const auto steps = static_cast<int>(v["steps"]);
  const auto tangent = static_cast<float>(std::tan(v["talus_angle"] * std::numbers::pi / 180.0));
  const auto rate = static_cast<float>(v["rate"]);
  std::vector<float> h(maps.height.values().begin(), maps.height.values().end());
  const std::vector<float> start = h;
  std::vector<float> shed(h.size() * 8);
  for (int step = 0; step < steps; ++step) {
    thermal_step(h, shed, w, ht, static_cast<float>(maps.spacing_x), static_cast<float>(maps.spacing_z),
                 tangent, rate);
    if (maps.watch) maps.watch([&] { return grid_of<float>(w, ht, h); });
    if (progress && !progress(static_cast<double>(step + 1) / steps)) break;
  }
  HeightField talus(w, ht);
  for (std::size_t c = 0; c < h.size(); ++c) {
    maps.height.values()[c] = h[c];
    talus.values()[c] = std::max(0.0f, h[c] - start[c]);
  }
  maps.masks["talus"] = std::move(talus);
}
}  // namespace

void thermal_step(std::vector<float>& h, std::vector<float>& shed, int w, int ht, float dx, float dz,
                  float talus_tangent, float rate) {
  float limit[8];
  for (int k = 0; k < 8; ++k)
    limit[k] = std::sqrt(static_cast<float>(thermal_dx[k] * thermal_dx[k]) * dx * dx +
                         static_cast<float>(thermal_dz[k] * thermal_dz[k]) * dz * dz) *
               talus_tangent;
  // What each cell sheds towards each neighbour, from the previous step only.
  for (int j = 0; j < ht; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t c =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      float excess[8];
      float total = 0.0f, largest = 0.0f;
      for (int k = 0; k < 8; ++k) {
        const int ni = i + thermal_dx[k], nj = j + thermal_dz[k];
        excess[k] = 0.0f;
        if (ni < 0 || nj < 0 || ni >= w || nj >= ht) continue;
        const float drop =
            h[c] -
            h[static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ni)];
        excess[k] = std::max(drop - limit[k], 0.0f);
        total += excess[k];
        largest = std::max(largest, excess[k]);
      }
      const float moved = rate * 0.5f * largest;
      for (int k = 0; k < 8; ++k)
        shed[c * 8 + static_cast<std::size_t>(k)] = total > 0.0f ? moved * (excess[k] / total) : 0.0f;
    }
  }
  // Each cell loses what it shed and gains what its neighbours shed towards it (their pipe k ^ 1).
  for (int j = 0; j < ht; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t c =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      float change = 0.0f;
      for (int k = 0; k < 8; ++k) {
        change -= shed[c * 8 + static_cast<std::size_t>(k)];
        const int ni = i + thermal_dx[k], nj = j + thermal_dz[k];
        if (ni < 0 || nj < 0 || ni >= w || nj >= ht) continue;
        const std::size_t n =
            static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ni);
        change += shed[n * 8 + static_cast<std::size_t>(k ^ 1)];
      }
      h[c] += change;
    }
  }
}

const StageKind thermal_stage = {
    "thermal",  "Scree: material slides off slopes steeper than the talus angle and settles below them.",
    parameters, masks,
    run,
};

}  // namespace relief::terrain
