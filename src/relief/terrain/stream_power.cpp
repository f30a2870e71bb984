#include "relief/terrain/stream_power.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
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
     "stay where the layers put them; uniform uplift instead reaches the steady state whose river "
     "profiles have the concavity m / n."},
    {"erodibility", "Erodibility", ParameterType::real, 1e-9, 1e-2, 2e-5, "m^(1-2m)/yr",
     "K: how fast water cuts rock for a given drainage area and slope.", true},
    {"area_exponent", "Area exponent", ParameterType::real, 0.1, 2, 0.45, "",
     "m; together with n it sets the concavity of river profiles, theta = m / n (real rivers: about 0.45)."},
    {"slope_exponent", "Slope exponent", ParameterType::real, 0.5, 4, 1, "", "n in K A^m S^n."},
    {"diffusion", "Diffusion", ParameterType::real, 0, 10, 0.001, "m²/yr",
     "k_h: soil creep rounding ridges and hillslopes.", true},
    {"slope_limit", "Slope limit", ParameterType::real, 5, 90, 90, "deg",
     "Hillslopes steeper than this towards their river fail (landslides) and the material leaves with "
     "the water; 90 turns the limit off. 30-40 degrees keeps hillslopes at the angle of real mountain "
     "slopes while the rivers set their own gradients."},
    {"deposit_in_depressions", "Fill depressions", ParameterType::boolean, 0, 1, 1, "",
     "Fill closed depressions with sediment each step (lakes silt up); otherwise water crosses them and "
     "they stay."},
}};

constexpr std::array<std::string_view, 3> masks = {"drainage_area", "eroded_depth", "sediment"};

constexpr double max_diffusion_substeps = 1024;

std::size_t index_of(int i, int j, int w) {
  return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
}

void diffuse(std::vector<double>& h, const std::vector<char>& sea, int w, int ht, double dx, double dz,
             double k, const DiffusionSchedule& schedule) {
  if (schedule.substeps == 0) return;
  const double sub = schedule.sub_time;
  std::vector<double> next = h;
  for (int s = 0; s < schedule.substeps; ++s) {
    for (int j = 1; j < ht - 1; ++j) {
      for (int i = 1; i < w - 1; ++i) {
        const std::size_t c = index_of(i, j, w);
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

// The uplift rate of each cell: U, or U scaled by the generated height (0 at the lowest, U at the
// highest sample); none on the border and the sea, which are base level.
std::vector<double> uplift_rates(const std::vector<double>& h0, int w, int ht, const StreamPowerSettings& s) {
  const auto [low, high] = std::minmax_element(h0.begin(), h0.end());
  std::vector<double> rate(h0.size(), s.uplift);
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t c = index_of(i, j, w);
      if (i == 0 || j == 0 || i == w - 1 || j == ht - 1 || h0[c] <= s.sea_level)
        rate[c] = 0.0;
      else if (s.uplift_from_terrain && *high > *low)
        rate[c] = s.uplift * (h0[c] - *low) / (*high - *low);
    }
  return rate;
}

// The reference's solver of one level.
std::vector<double> erode(std::vector<double>& h, const StreamPowerLevel& level, const StreamPowerSettings& s,
                          const std::function<bool()>& step_done) {
  const int w = level.width, ht = level.height;
  const std::vector<double>& rate = *level.uplift_rate;
  const DiffusionSchedule schedule = diffusion_schedule(s.diffusion, s.time_step, level.dx, level.dz);
  const bool limited = std::isfinite(s.max_slope);
  DrainageNetwork net;
  std::vector<char> sea(h.size());
  for (int step = 0; step < level.steps; ++step) {
    for (std::size_t c = 0; c < h.size(); ++c) sea[c] = h[c] <= s.sea_level ? 1 : 0;
    std::vector<double> filled = fill_depressions(h, w, ht, &sea);
    if (s.deposit_in_depressions) h = filled;
    net = drainage_network(filled, w, ht, level.dx, level.dz, &sea);
    // Outlets first: each receiver's new height is known before its donors are solved.
    for (const std::int32_t cell : net.order) {
      const auto c = static_cast<std::size_t>(cell);
      const auto r = static_cast<std::size_t>(net.receiver[c]);
      if (r == c) continue;
      const double raised = h[c] + rate[c] * s.time_step;
      const double f = s.erodibility * s.time_step *
                       std::pow(net.area[c] - level.own_area_excess, s.area_exponent) /
                       std::pow(net.distance[c], s.slope_exponent);
      double x = raised;
      if (raised > h[r]) {
        if (s.slope_exponent == 1.0) {
          x = (raised + f * h[r]) / (1.0 + f);
        } else {
          // x - raised + f (x - h_r)^n = 0 has one root in (h_r, raised]: Newton from above stays there.
          const double n = s.slope_exponent;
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
        if (limited) x = std::min(x, h[r] + s.max_slope * net.distance[c]);
      }
      h[c] = x;
    }
    diffuse(h, sea, w, ht, level.dx, level.dz, s.diffusion, schedule);
    if (!step_done()) break;
  }
  return std::move(net.area);
}

// Every other sample: the coarse level's sample (i, j) is the fine level's (2i, 2j).
std::vector<double> subsample(const std::vector<double>& fine, int w, int ht, int cw, int cht) {
  std::vector<double> coarse(static_cast<std::size_t>(cw) * static_cast<std::size_t>(cht));
  for (int j = 0; j < cht; ++j)
    for (int i = 0; i < cw; ++i)
      coarse[index_of(i, j, cw)] = fine[index_of(std::min(2 * i, w - 1), std::min(2 * j, ht - 1), w)];
  return coarse;
}

// Bilinear, the inverse placement of subsample: fine sample i lies at coarse coordinate i / 2.
std::vector<double> upsample(const std::vector<double>& coarse, int cw, int cht, int w, int ht) {
  std::vector<double> fine(static_cast<std::size_t>(w) * static_cast<std::size_t>(ht));
  auto at = [&](int i, int j) { return coarse[index_of(std::min(i, cw - 1), std::min(j, cht - 1), cw)]; };
  for (int j = 0; j < ht; ++j)
    for (int i = 0; i < w; ++i) {
      const int ci = i / 2, cj = j / 2;
      const double fx = (i % 2) * 0.5, fz = (j % 2) * 0.5;
      const double top = at(ci, cj) * (1.0 - fx) + at(ci + 1, cj) * fx;
      const double bottom = at(ci, cj + 1) * (1.0 - fx) + at(ci + 1, cj + 1) * fx;
      fine[index_of(i, j, w)] = top * (1.0 - fz) + bottom * fz;
    }
  return fine;
}

void run(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress) {
  run_stream_power(maps, values, progress, erode);
}
}  // namespace

StreamPowerSettings stream_power_settings(const ParameterValues& v, double sea_level) {
  StreamPowerSettings s;
  s.time_step = v["time_step"];
  s.uplift = v["uplift"];
  s.erodibility = v["erodibility"];
  s.area_exponent = v["area_exponent"];
  s.slope_exponent = v["slope_exponent"];
  s.diffusion = v["diffusion"];
  const double limit = v["slope_limit"];
  s.max_slope =
      limit >= 90.0 ? std::numeric_limits<double>::infinity() : std::tan(limit * (std::numbers::pi / 180.0));
  s.sea_level = sea_level;
  s.uplift_from_terrain = v["uplift_from_terrain"] != 0.0;
  s.deposit_in_depressions = v["deposit_in_depressions"] != 0.0;
  s.steps = static_cast<int>(v["steps"]);
  s.levels = static_cast<int>(v["levels"]);
  s.finest_steps = static_cast<int>(v["finest_steps"]);
  return s;
}

DiffusionSchedule diffusion_schedule(double k, double dt, double dx, double dz) {
  if (k <= 0.0) return {};
  const double limit = 0.5 / (k * (2.0 / (dx * dx) + 2.0 / (dz * dz)));
  const double substeps = std::ceil(dt / limit);
  if (substeps > max_diffusion_substeps)
    throw Error("stream_power: diffusion " + format_shortest(k) + " m²/yr over time_step " +
                format_shortest(dt) + " yr on samples " + format_shortest(dx) + " x " + format_shortest(dz) +
                " m apart needs " + format_shortest(substeps) + " explicit substeps a step, more than " +
                format_shortest(max_diffusion_substeps) + ": lower time_step or diffusion");
  DiffusionSchedule schedule;
  schedule.substeps = static_cast<int>(substeps);
  schedule.sub_time = dt / schedule.substeps;
  return schedule;
}

void run_stream_power(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress,
                      const StreamPowerSolver& solver) {
  validate(maps);
  HeightField& field = maps.height;
  const StreamPowerSettings s = stream_power_settings(values, maps.sea_level);
  // The level pyramid of the generated heights, finest first; coarser levels stop at 9 samples a side.
  struct Level {
    std::vector<double> h0;
    int w, ht;
    double dx, dz;
  };
  diffusion_schedule(s.diffusion, s.time_step, maps.spacing_x, maps.spacing_z);  // refuses before any work
  std::vector<Level> levels{{std::vector<double>(field.values().begin(), field.values().end()), field.width(),
                             field.height(), maps.spacing_x, maps.spacing_z}};
  while (static_cast<int>(levels.size()) < s.levels && levels.back().w >= 17 && levels.back().ht >= 17) {
    const Level& fine = levels.back();
    const int cw = (fine.w + 1) / 2, cht = (fine.ht + 1) / 2;
    levels.push_back({subsample(fine.h0, fine.w, fine.ht, cw, cht), cw, cht, 2.0 * fine.dx, 2.0 * fine.dz});
  }
  const auto count = levels.size();
  const auto steps_of = [&](std::size_t level) { return level == 0 && count > 1 ? s.finest_steps : s.steps; };
  int total_steps = 0, done = 0;
  for (std::size_t l = 0; l < count; ++l) total_steps += steps_of(l);
  // Level l's heights carried up to level l - 1: the upsampled erosion plus the detail the layer stack
  // has at the finer level and the coarser one cannot hold.
  const auto carry_up = [&](const std::vector<double>& coarse_h, std::size_t l) {
    const Level& coarse = levels[l];
    const Level& fine = levels[l - 1];
    std::vector<double> up = upsample(coarse_h, coarse.w, coarse.ht, fine.w, fine.ht);
    const std::vector<double> base = upsample(coarse.h0, coarse.w, coarse.ht, fine.w, fine.ht);
    for (std::size_t c = 0; c < up.size(); ++c) up[c] += fine.h0[c] - base[c];
    return up;
  };
  std::vector<double> h = levels.back().h0;
  std::size_t current = count - 1;  // the level h belongs to
  bool stopped = false;
  const std::function<bool()> step_done = [&] {
    ++done;
    if (maps.watch)
      maps.watch([&] {
        std::vector<double> full = h;
        for (std::size_t l = current; l > 0; --l) full = carry_up(full, l);
        return grid_of<float>(levels.front().w, levels.front().ht, full);
      });
    stopped = progress && !progress(static_cast<double>(done) / total_steps);
    return !stopped;
  };
  // Solve the coarsest level, then carry its result up level by level.
  std::vector<double> area;  // of the finest level's last step, if it ran one
  const double finest_cell_area = maps.spacing_x * maps.spacing_z;
  for (std::size_t l = count; l-- > 0;) {
    const Level& level = levels[l];
    if (l + 1 < count) h = carry_up(h, l + 1);
    current = l;
    if (stopped) continue;
    const std::vector<double> rate = uplift_rates(level.h0, level.w, level.ht, s);
    const StreamPowerLevel description{
        level.w, level.ht, level.dx, level.dz, level.dx * level.dz - finest_cell_area, &rate, steps_of(l)};
    std::vector<double> level_area = solver(h, description, s, step_done);
    if (l == 0) area = std::move(level_area);
  }
  // The border is base level at its generated height; where that stands above the eroded land inside,
  // it would be a wall around the map: it comes down to its inner neighbour (the sea stays).
  const Level& top = levels.front();
  for (int j = 0; j < top.ht; ++j)
    for (int i = 0; i < top.w; ++i) {
      if (i != 0 && j != 0 && i != top.w - 1 && j != top.ht - 1) continue;
      const std::size_t c = index_of(i, j, top.w);
      if (h[c] <= s.sea_level) continue;
      const int inner_i = std::clamp(i, 1, top.w - 2), inner_j = std::clamp(j, 1, top.ht - 2);
      h[c] = std::min(h[c], h[index_of(inner_i, inner_j, top.w)]);
    }
  // Net change against the start plus its uplift over the whole run: below it rock was removed, above
  // it sediment lies (filled depressions, diffused soil); material moved twice counts once.
  const Level& finest = levels.front();
  const std::vector<double> rate = uplift_rates(finest.h0, finest.w, finest.ht, s);
  HeightField area_map(finest.w, finest.ht), eroded_map(finest.w, finest.ht),
      sediment_map(finest.w, finest.ht);
  for (std::size_t c = 0; c < h.size(); ++c) {
    field.values()[c] = static_cast<float>(h[c]);
    const double change = h[c] - (finest.h0[c] + rate[c] * s.time_step * done);
    area_map.values()[c] =
        area.size() == h.size() ? static_cast<float>(area[c]) : static_cast<float>(finest_cell_area);
    eroded_map.values()[c] = static_cast<float>(std::max(0.0, -change));
    sediment_map.values()[c] = static_cast<float>(std::max(0.0, change));
  }
  maps.masks["drainage_area"] = std::move(area_map);
  maps.masks["eroded_depth"] = std::move(eroded_map);
  maps.masks["sediment"] = std::move(sediment_map);
}

const StageKind stream_power_stage = {
    "stream_power",
    "Rivers carve valleys: stream-power fluvial erosion with uplift and hillslope diffusion.",
    parameters,
    masks,
    run,
};

}  // namespace relief::terrain
