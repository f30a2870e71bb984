#include "relief/terrain/hydraulic.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "relief/core/error.hpp"

namespace relief::terrain {

namespace {
constexpr std::array<ParameterSpec, 14> parameters = {{
    {"steps", "Steps", ParameterType::integer, 1, 100000, 1000, "",
     "Time steps to run; each lasts what the CFL condition allows, at most the max time step."},
    {"max_time_step", "Max time step", ParameterType::real, 1e-4, 10, 1, "s",
     "Upper bound of the step; fast water and fine grids shorten it.", true},
    {"friction", "Bed friction", ParameterType::real, 0, 1, 0.05, "",
     "Cf: the bed's drag on the water, Cf v² / d; water on a slope of S reaches sqrt(g S d / Cf)."},
    {"rain_rate", "Rain", ParameterType::real, 0, 0.1, 2e-3, "m/s",
     "Rain falling on every sample (exaggerated against real storms so few steps carve)."},
    {"rain_fraction_of_run", "Rain duration", ParameterType::real, 0, 1, 0.75, "",
     "Fraction of the steps, from the start, with rain; the rest lets the water drain."},
    {"evaporation", "Evaporation", ParameterType::real, 0, 1, 0.005, "1/s",
     "Ke: the fraction of the standing water evaporating per second."},
    {"sediment_capacity", "Sediment capacity", ParameterType::real, 0, 10, 0.1, "s",
     "Kc: metres of sediment water moving at 1 m/s down a vertical slope can carry; more carves deeper."},
    {"max_erosion_depth", "Capacity depth", ParameterType::real, 1e-3, 100, 0.5, "m",
     "d_max: water shallower than this carries proportionally less, so sheets of rain do not carve.", true},
    {"dissolving", "Dissolving", ParameterType::real, 0, 10, 0.5, "1/s",
     "Ks: how fast water below its capacity takes up the bed."},
    {"deposition", "Deposition", ParameterType::real, 0, 10, 0.5, "1/s",
     "Kd: how fast water above its capacity drops its load."},
    {"closed_boundary", "Closed edges", ParameterType::boolean, 0, 1, 0, "",
     "Make the map edge a wall; otherwise water and sediment reaching it leave the map."},
    {"source_rate", "Source", ParameterType::real, 0, 1e4, 0, "m³/s",
     "Water springing at one sample (0: none), like a river entering the map."},
    {"source_x", "Source x", ParameterType::real, 0, 1, 0.5, "",
     "Where the source is, across the map (0 to 1)."},
    {"source_z", "Source z", ParameterType::real, 0, 1, 0.5, "", "And along it (0 to 1)."},
}};

constexpr std::array<std::string_view, 4> masks = {"water_depth", "sediment", "eroded_depth", "wetness"};

using hydraulic::pipes;

float sum8(const std::array<float, pipes>& v) {
  return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
}

void run_stage(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress) {
  hydraulic::run(maps, values, progress);
}
}  // namespace

namespace hydraulic {

Settings settings(const TerrainMaps& maps, const ParameterValues& v) {
  Settings s;
  s.width = maps.height.width();
  s.height = maps.height.height();
  s.steps = static_cast<int>(v["steps"]);
  s.rain_steps = static_cast<int>(std::lround(v["rain_fraction_of_run"] * s.steps));
  const double dx = maps.spacing_x, dz = maps.spacing_z, diagonal = std::hypot(dx, dz);
  s.dx = static_cast<float>(dx);
  s.dz = static_cast<float>(dz);
  s.cell_area = static_cast<float>(dx * dz);
  s.inv_cell_area = static_cast<float>(1.0 / (dx * dz));
  const double area = dx * dz;
  double conductance_sum = 0.0;
  for (std::size_t k = 0; k < pipes; ++k) {
    const bool along_x = offset_z[k] == 0, along_z = offset_x[k] == 0;
    const double length = along_x ? dx : along_z ? dz : diagonal;
    const double width = along_x ? 2.0 / 3.0 * dz : along_z ? 2.0 / 3.0 * dx : 1.0 / 3.0 * area / diagonal;
    s.conductance[k] = static_cast<float>(double{gravity} * width / length);
    s.friction[k] = static_cast<float>(v["friction"] / width);
    conductance_sum += double{gravity} * width / length;
  }
  s.direction_x = static_cast<float>(dx / diagonal);
  s.direction_z = static_cast<float>(dz / diagonal);
  const double min_length = std::min(dx, dz);
  s.half_min_length = static_cast<float>(0.5 * min_length);
  s.min_signal = static_cast<float>(0.5 * min_length / v["max_time_step"]);
  // The fastest mode of the linearised pipe model oscillates at no more than omega = sqrt(2 d sum(g w / l)
  // / area); a wave at this speed crossing half a cell per step keeps omega dt <= 1, inside the bound
  // omega dt < 2 of the symplectic Euler scheme the flux and depth updates form.
  s.wave_coefficient = static_cast<float>(0.5 * min_length * std::sqrt(2.0 * conductance_sum / area));
  s.inv_two_dx = static_cast<float>(0.5 / dx);
  s.inv_two_dz = static_cast<float>(0.5 / dz);
  s.max_time_step = static_cast<float>(v["max_time_step"]);
  s.rain_rate = static_cast<float>(v["rain_rate"]);
  s.evaporation = static_cast<float>(v["evaporation"]);
  s.capacity = static_cast<float>(v["sediment_capacity"]);
  s.capacity_depth = static_cast<float>(v["max_erosion_depth"]);
  s.inv_capacity_depth = static_cast<float>(1.0 / v["max_erosion_depth"]);
  s.dissolving = static_cast<float>(v["dissolving"]);
  s.deposition = static_cast<float>(v["deposition"]);
  s.closed_boundary = v["closed_boundary"] != 0.0;
  if (v["source_rate"] > 0.0) {
    const auto i = static_cast<std::int32_t>(std::lround(v["source_x"] * (s.width - 1)));
    const auto j = static_cast<std::int32_t>(std::lround(v["source_z"] * (s.height - 1)));
    s.source_cell = j * s.width + i;
    s.source_rate = static_cast<float>(v["source_rate"] / (dx * dz));
  }
  return s;
}

std::vector<float> initial_water(const TerrainMaps& maps) {
  const auto found = maps.masks.find("water_depth");
  if (found == maps.masks.end() || found->second.width() != maps.height.width() ||
      found->second.height() != maps.height.height())
    return std::vector<float>(maps.height.size(), 0.0f);
  const HeightField& depth = found->second;
  for (int j = 0; j < depth.height(); ++j)
    for (int i = 0; i < depth.width(); ++i)
      if (!std::isfinite(depth.at(i, j)) || depth.at(i, j) < 0.0f)
        throw Error("water_depth at sample (" + std::to_string(i) + ", " + std::to_string(j) + ") is " +
                    format_shortest(depth.at(i, j)) + " m: the water a hydraulic stage starts with must be " +
                    "finite and at least 0");
  return std::vector<float>(depth.values().begin(), depth.values().end());
}

float time_step(const Settings& s, float max_signal) {
  return s.half_min_length / std::max(max_signal, s.min_signal);
}

namespace {
// Visits every cell, telling `pass` at compile time whether all eight neighbours are inside: interior
// cells skip the bounds checks (the float operations are the same either way).
template <class Pass>
void for_each_cell(int w, int h, Pass&& pass) {
  for (int j = 0; j < h; ++j) {
    const bool edge_row = j == 0 || j == h - 1;
    pass.template operator()<false>(0, j);
    for (int i = 1; i < w - 1; ++i) {
      if (edge_row)
        pass.template operator()<false>(i, j);
      else
        pass.template operator()<true>(i, j);
    }
    pass.template operator()<false>(w - 1, j);
  }
}
}  // namespace

Totals run(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress) {
  validate(maps);
  const Settings s = settings(maps, values);
  const int w = s.width, h = s.height;
  const auto count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::vector<float> initial(maps.height.values().begin(), maps.height.values().end());
  State state{initial, initial_water(maps), std::vector<float>(count, 0.0f), std::vector<float>(count, 0.0f)};
  std::vector<float> bed_next(count), ratio(count, 0.0f), depth_now(count);
  std::vector<float> flux(count * pipes, 0.0f);  // planar: pipe k of cell c at k * count + c
  std::array<float*, pipes> flux_of{};
  for (std::size_t k = 0; k < pipes; ++k) flux_of[k] = flux.data() + k * count;
  std::array<std::ptrdiff_t, pipes> step_to{};  // index offset to the neighbour through pipe k
  for (std::size_t k = 0; k < pipes; ++k) step_to[k] = std::ptrdiff_t{offset_z[k]} * w + offset_x[k];
  const auto index = [w](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
  };
  const auto inside = [w, h](int i, int j) { return i >= 0 && j >= 0 && i < w && j < h; };
  // The ground at (i, j) just beyond the edge: the nearest edge sample plus the step the initial terrain
  // makes there, reflected (rows and columns extend; a corner's diagonal extends the diagonal). The
  // initial step, not the current one: extrapolating the eroded edge would steepen the outflow as it cuts
  // and dig a canyon along the border.
  const auto beyond = [&](int i, int j) {
    const int ci = std::clamp(i, 0, w - 1), cj = std::clamp(j, 0, h - 1);
    const std::size_t edge = index(ci, cj);
    return state.bed[edge] + (initial[edge] - initial[index(2 * ci - i, 2 * cj - j)]);
  };
  const auto neighbour = [&](std::size_t c, std::size_t k) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + step_to[k]);
  };
  const double area = s.cell_area;
  const float one = 1.0f, zero = 0.0f;

  Totals totals;
  for (float d : state.water) totals.initial_water += double{d} * area;
  totals.min_time_step = s.max_time_step;
  float max_signal = 0.0f;
  for (int step = 0; step < s.steps; ++step) {
    const float dt = time_step(s, max_signal);
    const float rain_dt = dt * (step < s.rain_steps ? s.rain_rate : zero);
    const float source_dt = dt * s.source_rate;
    for (std::size_t c = 0; c < count; ++c) depth_now[c] = state.water[c] + rain_dt;
    if (s.source_cell >= 0) {
      const auto c = static_cast<std::size_t>(s.source_cell);
      depth_now[c] = depth_now[c] + source_dt;
    }
    totals.rain += static_cast<double>(count) * double{rain_dt} * area;
    if (s.source_cell >= 0) totals.source += double{source_dt} * area;
    totals.min_time_step = std::min(totals.min_time_step, double{dt});
    totals.max_time_step_used = std::max(totals.max_time_step_used, double{dt});

    // Pass 1: each cell's outflow flux, from the heads to its neighbours.
    for_each_cell(w, h, [&]<bool interior>(int i, int j) {
      const std::size_t c = index(i, j);
      const float depth = depth_now[c];
      const float surface = state.bed[c] + depth;
      const float film = std::max(depth, film_depth) * std::max(depth, film_depth);
      std::array<float, pipes> f{};
      for (std::size_t k = 0; k < pipes; ++k) {
        float head = 0.0f;
        const int ni = i + offset_x[k], nj = j + offset_z[k];
        if (interior || inside(ni, nj)) {
          const std::size_t n = neighbour(c, k);
          head = surface - (state.bed[n] + depth_now[n]);
        } else if (s.closed_boundary) {
          continue;
        } else {
          head = surface - beyond(ni, nj);
        }
        const float previous = flux_of[k][c];
        const float pushed = std::max(zero, previous + dt * (s.conductance[k] * depth * head));
        f[k] = pushed / (one + dt * (s.friction[k] * previous / film));
      }
      const float total = sum8(f) * dt;
      const float limit = depth * s.cell_area;
      const float scale = total > limit ? limit / total : 1.0f;
      for (std::size_t k = 0; k < pipes; ++k) flux_of[k][c] = f[k] * scale;
    });

    // Pass 2: depth, velocity, erosion or deposition, evaporation; the sediment ratio for pass 3.
    const float keep = std::max(zero, one - s.evaporation * dt);
    const float take = std::min(one, s.dissolving * dt);
    const float drop = std::min(one, s.deposition * dt);
    float next_max_speed = 0.0f, next_max_signal = 0.0f;
    for_each_cell(w, h, [&]<bool interior>(int i, int j) {
      const std::size_t c = index(i, j);
      const float depth = depth_now[c];
      std::array<float, pipes> out{}, in{}, net{};
      for (std::size_t k = 0; k < pipes; ++k) {
        out[k] = flux_of[k][c];
        const int ni = i + offset_x[k], nj = j + offset_z[k];
        if (interior || inside(ni, nj)) {
          in[k] = flux_of[k ^ 1][neighbour(c, k)];
        } else {
          const double lost = double{out[k]} * double{dt};
          totals.water_outflow += lost;
          totals.edge_outflow[ni < 0 ? 0 : ni >= w ? 1 : nj < 0 ? 2 : 3] += lost;
        }
        net[k] = out[k] - in[k];
      }
      const float after = std::max(zero, depth + (sum8(in) - sum8(out)) * dt * s.inv_cell_area);
      const float mean = std::max(0.5f * (depth + after), film_depth);
      const float qx = 0.5f * ((net[0] - net[1]) + ((net[4] - net[7]) + (net[6] - net[5])) * s.direction_x);
      const float qz = 0.5f * ((net[2] - net[3]) + ((net[4] - net[6]) + (net[7] - net[5])) * s.direction_z);
      const float vx = qx / (s.dz * mean), vz = qz / (s.dx * mean);
      const float speed = std::sqrt(vx * vx + vz * vz);
      next_max_speed = std::max(next_max_speed, speed);
      next_max_signal = std::max(next_max_signal, speed + s.wave_coefficient * std::sqrt(depth));

      const float bed = state.bed[c];
      const auto ground = [&](int di, int dj) {
        const int ni = i + di, nj = j + dj;
        if (interior || inside(ni, nj)) return state.bed[index(ni, nj)];
        return beyond(ni, nj);
      };
      const float gx = (ground(1, 0) - ground(-1, 0)) * s.inv_two_dx;
      const float gz = (ground(0, 1) - ground(0, -1)) * s.inv_two_dz;
      const float g2 = gx * gx + gz * gz;
      const float sin_tilt = std::sqrt(g2 / (1.0f + g2));
      const float capacity =
          s.capacity * sin_tilt * speed * (std::min(after, s.capacity_depth) * s.inv_capacity_depth);
      const float load = state.suspended[c];
      const float change = load < capacity ? take * (capacity - load) : -(drop * (load - capacity));
      bed_next[c] = bed - change;
      const float carried = load + change;
      state.suspended[c] = carried;

      const float left = after * keep;
      totals.evaporated += (double{after} - double{left}) * area;
      state.water[c] = left;
      state.wetness_sum[c] = state.wetness_sum[c] + left * dt;
      ratio[c] = depth > zero ? (carried * dt) / (depth * s.cell_area) : zero;
    });
    state.bed.swap(bed_next);
    max_signal = next_max_signal;
    totals.max_speed = std::max(totals.max_speed, double{next_max_speed});

    // Pass 3: the load follows the water, pipe by pipe.
    for_each_cell(w, h, [&]<bool interior>(int i, int j) {
      const std::size_t c = index(i, j);
      std::array<float, pipes> out{}, in{};
      for (std::size_t k = 0; k < pipes; ++k) {
        out[k] = ratio[c] * flux_of[k][c];
        if (interior || inside(i + offset_x[k], j + offset_z[k])) {
          const std::size_t n = neighbour(c, k);
          in[k] = ratio[n] * flux_of[k ^ 1][n];
        } else {
          totals.sediment_outflow += double{out[k]} * area;
        }
      }
      state.suspended[c] = std::max(zero, (state.suspended[c] - sum8(out)) + sum8(in));
    });
    totals.simulated_time += double{dt};
    state.elapsed += double{dt};
    ++totals.steps;
    if (maps.watch) maps.watch([&] { return grid_of<float>(w, h, state.bed); });
    if (progress && !progress(static_cast<double>(step + 1) / s.steps)) break;
  }
  for (std::size_t c = 0; c < count; ++c) {
    totals.water += double{state.water[c]} * area;
    totals.suspended += double{state.suspended[c]} * area;
    totals.bed += double{state.bed[c]} * area;
  }
  finish(maps, initial, state, s);
  return totals;
}

void finish(TerrainMaps& maps, const std::vector<float>& initial_height, const State& state,
            const Settings& settings) {
  const int w = maps.height.width(), h = maps.height.height();
  HeightField water(w, h), sediment(w, h), eroded(w, h), wetness(w, h);
  const double scale = double{settings.capacity_depth} * state.elapsed;
  for (std::size_t c = 0; c < maps.height.size(); ++c) {
    const float settled = state.bed[c] + state.suspended[c];
    maps.height.values()[c] = settled;
    const double change = double{settled} - double{initial_height[c]};
    water.values()[c] = state.water[c];
    sediment.values()[c] = static_cast<float>(std::max(0.0, change));
    eroded.values()[c] = static_cast<float>(std::max(0.0, -change));
    const double wet = state.wetness_sum[c];
    wetness.values()[c] = wet > 0.0 ? static_cast<float>(wet / (wet + scale)) : 0.0f;
  }
  maps.masks["water_depth"] = std::move(water);
  maps.masks["sediment"] = std::move(sediment);
  maps.masks["eroded_depth"] = std::move(eroded);
  maps.masks["wetness"] = std::move(wetness);
}

}  // namespace hydraulic

const StageKind hydraulic_stage = {
    "hydraulic",
    "Rain runs off, carves gullies and drops its load: hydraulic erosion by the virtual-pipe model.",
    parameters,
    masks,
    run_stage,
};

}  // namespace relief::terrain
