#include "relief/terrain/stream_power.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/terrain/drainage_network.hpp"

namespace relief::terrain {

namespace {
constexpr std::array<ParameterSpec, 12> parameters = {{
    {"steps", "Steps", ParameterType::integer, 1, 100000, 200, "",
     "Time steps to run (on each coarser level when levels > 1)."},
    {"levels", "Levels", ParameterType::integer, 1, 8, 1, "",
     "Multi-scale: solve on maps of 1/2, 1/4... the size first, then carry the result up with the layer "
     "stack's finer detail; large maps reach a drained landscape in far fewer fine steps."},
    {"finest_steps", "Finest steps", ParameterType::integer, 1, 100000, 50, "",
     "With levels > 1: the steps on the full-size map, after the coarser levels."},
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
    {"diffusion", "Diffusion", ParameterType::real, 0, 10, 0.001, "m²/yr",
     "k_h: soil creep rounding ridges and hillslopes.", true},
    {"sea_level", "Sea level", ParameterType::real, -10000, 10000, 0, "m",
     "Rivers end in the sea: ground at or below this height is base level, neither eroded nor filled."},
    {"deposit_in_depressions", "Fill depressions", ParameterType::boolean, 0, 1, 1, "",
     "Fill closed depressions with sediment each step (lakes silt up); otherwise water crosses them and "
     "they stay."},
}};

constexpr std::array<std::string_view, 3> masks = {"drainage_area", "eroded_depth", "sediment"};

// Hillslope diffusion, explicit, in as many sub-steps as stability needs (dt k (2/dx² + 2/dz²) <= 1/2);
// the border and the sea stay at base level.
constexpr double max_diffusion_substeps = 1024;

// Explicit diffusion needs dt k (2/dx² + 2/dz²) <= 1/2 per substep; refused beyond max substeps a step
// (rather than capped, which would blow up), naming the values.
void check_diffusion_substeps(double k, double dt, double dx, double dz) {
  if (k <= 0.0) return;
  const double substeps = std::ceil(dt * k * (2.0 / (dx * dx) + 2.0 / (dz * dz)) / 0.5);
  if (substeps > max_diffusion_substeps)
    throw Error("stream_power: diffusion " + format_shortest(k) + " m²/yr over time_step " +
                format_shortest(dt) + " yr on samples " + format_shortest(dx) + " x " + format_shortest(dz) +
                " m apart needs " + format_shortest(substeps) + " explicit substeps a step, more than " +
                format_shortest(max_diffusion_substeps) + ": lower time_step or diffusion");
}

void diffuse(std::vector<double>& h, const std::vector<char>& sea, int w, int ht, double dx, double dz,
             double k, double dt) {
  if (k <= 0.0) return;
  const double limit = 0.5 / (k * (2.0 / (dx * dx) + 2.0 / (dz * dz)));
  const int substeps = static_cast<int>(std::ceil(dt / limit));  // bounded: check_diffusion_substeps
  const double sub = dt / substeps;
  std::vector<double> next = h;
  for (int s = 0; s < substeps; ++s) {
    for (int j = 1; j < ht - 1; ++j) {
      for (int i = 1; i < w - 1; ++i) {
        const auto c =
            static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
        if (sea[c]) continue;  // base level; both buffers keep its height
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

struct Settings {
  double dt, uplift, k, m, n, kh, sea_level;
  bool follow, deposit;
};

// The uplift rate of each cell: U, or U scaled by the generated height (0 at the lowest, U at the
// highest sample); none on the border, which is base level.
std::vector<double> uplift_rates(const std::vector<double>& h0, int w, int ht, const Settings& s) {
  const auto [low, high] = std::minmax_element(h0.begin(), h0.end());
  std::vector<double> rate(h0.size(), s.uplift);
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      const auto c = static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
      if (i == 0 || j == 0 || i == w - 1 || j == ht - 1 || h0[c] <= s.sea_level)
        rate[c] = 0.0;
      else if (s.follow && *high > *low)
        rate[c] = s.uplift * (h0[c] - *low) / (*high - *low);
    }
  return rate;
}

// `steps` steps on h (w x ht samples dx by dz metres apart); `step_done` after each, false to stop.
template <class StepDone>
DrainageNetwork erode(std::vector<double>& h, const std::vector<double>& rate, int w, int ht, double dx,
                      double dz, double finest_cell_area, const Settings& s, int steps, StepDone step_done) {
  // A coarse level's cell holds several finest cells, so even a ridge cell drains its whole area, and
  // K A^m would cut its hillslopes faster than the full map does. Counting each cell's own area as one
  // finest cell keeps ridges as the full map sees them; large channels (A >> a cell) are unchanged.
  const double own_area_excess = dx * dz - finest_cell_area;
  DrainageNetwork net;
  std::vector<char> sea(h.size());
  for (int step = 0; step < steps; ++step) {
    for (std::size_t c = 0; c < h.size(); ++c) sea[c] = h[c] <= s.sea_level ? 1 : 0;
    std::vector<double> filled = fill_depressions(h, w, ht, &sea);
    if (s.deposit) h = filled;
    net = drainage_network(filled, w, ht, dx, dz, &sea);
    // Outlets first: each receiver's new height is known before its donors are solved.
    for (const std::int32_t cell : net.order) {
      const auto c = static_cast<std::size_t>(cell);
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r == c) continue;
      const double raised = h[c] + rate[c] * s.dt;
      const double f =
          s.k * s.dt * std::pow(net.area[c] - own_area_excess, s.m) / std::pow(net.distance[c], s.n);
      double x = raised;
      if (raised > h[r]) {
        if (s.n == 1.0) {
          x = (raised + f * h[r]) / (1.0 + f);
        } else {
          // x - raised + f (x - h_r)^n = 0 has one root in (h_r, raised]: Newton from above stays there.
          for (int iteration = 0; iteration < 50; ++iteration) {
            const double drop = x - h[r];
            const double g = x - raised + f * std::pow(drop, s.n);
            const double dg = 1.0 + s.n * f * std::pow(drop, s.n - 1.0);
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
    }
    diffuse(h, sea, w, ht, dx, dz, s.kh, s.dt);
    if (!step_done()) break;
  }
  return net;
}

// Every other sample: the coarse level's sample (i, j) is the fine level's (2i, 2j).
std::vector<double> subsample(const std::vector<double>& fine, int w, int ht, int cw, int cht) {
  std::vector<double> coarse(static_cast<std::size_t>(cw) * static_cast<std::size_t>(cht));
  for (int j = 0; j < cht; ++j)
    for (int i = 0; i < cw; ++i)
      coarse[static_cast<std::size_t>(j) * static_cast<std::size_t>(cw) + static_cast<std::size_t>(i)] =
          fine[static_cast<std::size_t>(std::min(2 * j, ht - 1)) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(std::min(2 * i, w - 1))];
  return coarse;
}

// Bilinear, the inverse placement of subsample: fine sample i lies at coarse coordinate i / 2.
std::vector<double> upsample(const std::vector<double>& coarse, int cw, int cht, int w, int ht) {
  std::vector<double> fine(static_cast<std::size_t>(w) * static_cast<std::size_t>(ht));
  auto at = [&](int i, int j) {
    return coarse[static_cast<std::size_t>(std::min(j, cht - 1)) * static_cast<std::size_t>(cw) +
                  static_cast<std::size_t>(std::min(i, cw - 1))];
  };
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      const int ci = i / 2, cj = j / 2;
      const double fx = (i % 2) * 0.5, fz = (j % 2) * 0.5;
      const double top = at(ci, cj) * (1.0 - fx) + at(ci + 1, cj) * fx;
      const double bottom = at(ci, cj + 1) * (1.0 - fx) + at(ci + 1, cj + 1) * fx;
      fine[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] =
          top * (1.0 - fz) + bottom * fz;
    }
  return fine;
}

void run(TerrainMaps& maps, const ParameterValues& v, const StageProgress& progress) {
  HeightField& field = maps.height;
  Settings s{};
  s.dt = v["time_step"];
  s.uplift = v["uplift"];
  s.k = v["erodibility"];
  s.m = v["area_exponent"];
  s.n = v["slope_exponent"];
  s.kh = v["diffusion"];
  s.sea_level = v["sea_level"];
  s.follow = v["uplift_from_terrain"] != 0.0;
  s.deposit = v["deposit_in_depressions"] != 0.0;
  const auto steps = static_cast<int>(v["steps"]);
  const auto finest_steps = static_cast<int>(v["finest_steps"]);
  // The level pyramid of the generated heights, finest first; coarser levels stop at 9 samples a side.
  struct Level {
    std::vector<double> h0;
    int w, ht;
    double dx, dz;
  };
  check_diffusion_substeps(s.kh, s.dt, maps.spacing_x, maps.spacing_z);
  std::vector<Level> levels{{std::vector<double>(field.values().begin(), field.values().end()), field.width(),
                             field.height(), maps.spacing_x, maps.spacing_z}};
  while (static_cast<int>(levels.size()) < static_cast<int>(v["levels"]) && levels.back().w >= 17 &&
         levels.back().ht >= 17) {
    const Level& fine = levels.back();
    const int cw = (fine.w + 1) / 2, cht = (fine.ht + 1) / 2;
    levels.push_back({subsample(fine.h0, fine.w, fine.ht, cw, cht), cw, cht, 2.0 * fine.dx, 2.0 * fine.dz});
  }
  const auto count = levels.size();
  const auto steps_of = [&](std::size_t level) { return level == 0 && count > 1 ? finest_steps : steps; };
  int total_steps = 0, done = 0;
  for (std::size_t l = 0; l < count; ++l) total_steps += steps_of(l);
  bool stopped = false;
  auto step_done = [&] {
    ++done;
    stopped = progress && !progress(static_cast<double>(done) / total_steps);
    return !stopped;
  };
  // Solve the coarsest level, then carry its result up: the upsampled erosion plus the detail the layer
  // stack has at the finer level and the coarser one cannot hold.
  std::vector<double> h = levels.back().h0;
  DrainageNetwork net;
  for (std::size_t l = count; l-- > 0;) {
    const Level& level = levels[l];
    if (l + 1 < count) {
      const Level& coarse = levels[l + 1];
      const std::vector<double> up = upsample(h, coarse.w, coarse.ht, level.w, level.ht);
      const std::vector<double> base = upsample(coarse.h0, coarse.w, coarse.ht, level.w, level.ht);
      h.resize(up.size());
      for (std::size_t c = 0; c < up.size(); ++c) h[c] = up[c] + (level.h0[c] - base[c]);
    }
    if (!stopped)
      net = erode(h, uplift_rates(level.h0, level.w, level.ht, s), level.w, level.ht, level.dx, level.dz,
                  maps.spacing_x * maps.spacing_z, s, steps_of(l), step_done);
  }
  // Net change against the start plus its uplift over the whole run: below it rock was removed, above
  // it sediment lies (filled depressions, diffused soil); material moved twice counts once.
  const Level& finest = levels.front();
  const std::vector<double> rate = uplift_rates(finest.h0, finest.w, finest.ht, s);
  HeightField area(finest.w, finest.ht), eroded_map(finest.w, finest.ht), sediment_map(finest.w, finest.ht);
  for (std::size_t c = 0; c < h.size(); ++c) {
    field.values()[c] = static_cast<float>(h[c]);
    const double change = h[c] - (finest.h0[c] + rate[c] * s.dt * done);
    area.values()[c] = net.area.size() == h.size() ? static_cast<float>(net.area[c])
                                                   : static_cast<float>(finest.dx * finest.dz);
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
