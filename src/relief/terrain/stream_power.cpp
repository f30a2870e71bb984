#include "relief/terrain/stream_power.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "relief/terrain/drainage_network.hpp"

namespace relief::terrain {

namespace {
constexpr std::array<ParameterSpec, 9> parameters = {{
    {"steps", "Steps", ParameterType::integer, 1, 100000, 200, "", "Time steps to run."},
    {"time_step", "Time step", ParameterType::real, 1, 1e7, 2000, "yr",
     "Years per step; the implicit solver is stable at any step, larger ones converge in fewer steps.", true},
    {"uplift", "Uplift", ParameterType::real, 0, 0.1, 5e-4, "m/yr", "Rock uplift rate U.", true},
    {"uplift_from_terrain", "Uplift follows terrain", ParameterType::boolean, 0, 1, 1, "",
     "Scale the uplift by the generated height (0 at the lowest sample, U at the highest), so mountains "
     "stay where the layers put them."},
    {"erodibility", "Erodibility", ParameterType::real, 1e-9, 1e-2, 2e-5, "m^(1-2m)/yr",
     "K: how fast water cuts rock for a given drainage area and slope.", true},
    {"area_exponent", "Area exponent", ParameterType::real, 0.1, 2, 0.45, "",
     "m; together with n it sets the concavity of river profiles, theta = m / n (real rivers: about 0.45)."},
    {"slope_exponent", "Slope exponent", ParameterType::real, 0.5, 4, 1, "", "n in K A^m S^n."},
    {"diffusion", "Hillslope diffusion", ParameterType::real, 0, 10, 0.01, "m²/yr",
     "k_h: soil creep rounding ridges and hillslopes.", true},
    {"deposit_in_depressions", "Fill depressions", ParameterType::boolean, 0, 1, 1, "",
     "Fill closed depressions with sediment each step (lakes silt up); otherwise water crosses them and "
     "they stay."},
}};

constexpr std::array<std::string_view, 3> masks = {"drainage_area", "eroded_depth", "sediment"};

// Hillslope diffusion, explicit, in as many sub-steps as stability needs (dt k (2/dx² + 2/dz²) <= 1/2);
// the border stays at base level.
void diffuse(std::vector<double>& h, int w, int ht, double dx, double dz, double k, double dt) {
  if (k <= 0.0) return;
  const double limit = 0.5 / (k * (2.0 / (dx * dx) + 2.0 / (dz * dz)));
  const int substeps = static_cast<int>(std::min(1024.0, std::ceil(dt / limit)));
  const double sub = dt / substeps;
  std::vector<double> next = h;
  for (int s = 0; s < substeps; ++s) {
    for (int j = 1; j < ht - 1; ++j) {
      for (int i = 1; i < w - 1; ++i) {
        const auto c =
            static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
        const double lx = (h[c - 1] - 2.0 * h[c] + h[c + 1]) / (dx * dx);
        const double lz =
            (h[c - static_cast<std::size_t>(w)] - 2.0 * h[c] + h[c + static_cast<std::size_t>(w)]) /
            (dz * dz);
        next[c] = h[c] + sub * k * (lx + lz);
      }
    }
    h.swap(next);  // the loop writes no border sample, and both buffers start with the same border
  }
}

void run(TerrainMaps& maps, const ParameterValues& v, const StageProgress& progress) {
  HeightField& field = maps.height;
  const int w = field.width(), ht = field.height();
  const auto count = static_cast<std::size_t>(w) * static_cast<std::size_t>(ht);
  const double dx = maps.spacing_x, dz = maps.spacing_z;
  const auto steps = static_cast<int>(v["steps"]);
  const double dt = v["time_step"], uplift = v["uplift"], k = v["erodibility"], m = v["area_exponent"],
               n = v["slope_exponent"], kh = v["diffusion"];
  const bool follow = v["uplift_from_terrain"] != 0.0, deposit = v["deposit_in_depressions"] != 0.0;

  std::vector<double> h(field.values().begin(), field.values().end());
  const auto [low, high] = std::minmax_element(h.begin(), h.end());
  std::vector<double> rate(count, uplift);
  if (follow && *high > *low)
    for (std::size_t c = 0; c < count; ++c) rate[c] = uplift * (h[c] - *low) / (*high - *low);
  const std::vector<double> initial = h;
  std::vector<double> uplifted(count, 0.0);  // metres of uplift each cell received
  DrainageNetwork net;
  for (int step = 0; step < steps; ++step) {
    std::vector<double> filled = fill_depressions(h, w, ht);
    if (deposit) h = filled;
    net = drainage_network(filled, w, ht, dx, dz);
    // Outlets first: each receiver's new height is known before its donors are solved.
    for (const std::int32_t cell : net.order) {
      const auto c = static_cast<std::size_t>(cell);
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r == c) continue;
      const double raised = h[c] + rate[c] * dt;
      const double f = k * dt * std::pow(net.area[c], m) / std::pow(net.distance[c], n);
      double x = raised;
      if (raised > h[r]) {
        if (n == 1.0) {
          x = (raised + f * h[r]) / (1.0 + f);
        } else {
          // x - raised + f (x - h_r)^n = 0 has one root in (h_r, raised]: Newton from above stays there.
          for (int iteration = 0; iteration < 50; ++iteration) {
            const double drop = x - h[r];
            const double g = x - raised + f * std::pow(drop, n);
            const double dg = 1.0 + n * f * std::pow(drop, n - 1.0);
            double next = x - g / dg;
            if (next <= h[r]) next = 0.5 * (x + h[r]);  // n < 1 can overshoot: stay above the receiver
            if (std::abs(next - x) <= 1e-12 * std::max(1.0, std::abs(x))) {
              x = next;
              break;
            }
            x = next;
          }
        }
      }
      h[c] = x;
      uplifted[c] += rate[c] * dt;
    }
    diffuse(h, w, ht, dx, dz, kh, dt);
    if (progress && !progress(static_cast<double>(step + 1) / steps)) break;
  }
  for (std::size_t c = 0; c < count; ++c) field.values()[c] = static_cast<float>(h[c]);
  // Net change against the uplifted start: below it rock was removed, above it sediment lies (filled
  // depressions, diffused soil); material eroded and later deposited again counts once.
  HeightField area(w, ht), eroded_map(w, ht), sediment_map(w, ht);
  for (std::size_t c = 0; c < count; ++c) {
    const double change = h[c] - (initial[c] + uplifted[c]);
    area.values()[c] = net.area.empty() ? static_cast<float>(dx * dz) : static_cast<float>(net.area[c]);
    eroded_map.values()[c] = static_cast<float>(std::max(0.0, -change));
    sediment_map.values()[c] = static_cast<float>(std::max(0.0, change));
  }
  maps.masks["drainage_area"] = std::move(area);
  maps.masks["eroded_depth"] = std::move(eroded_map);
  maps.masks["sediment"] = std::move(sediment_map);
}
}  // namespace

const StageKind stream_power_stage = {
    "stream_power",
    "Rivers carve valleys: stream-power fluvial erosion with uplift and hillslope diffusion.",
    parameters,
    masks,
    run,
};

}  // namespace relief::terrain
