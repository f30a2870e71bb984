#include "relief/vegetation/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"

namespace relief::vegetation {

Ground::Ground(const HeightField& heights, const noise::WorldWindow& window)
    : heights_(heights),
      window_(window),
      spacing_(static_cast<double>(window.extent) / (heights.width() - 1)) {}

double Ground::height(double x, double z) const {
  const double fx = std::clamp((x - static_cast<double>(window_.origin_x)) / spacing_, 0.0,
                               static_cast<double>(heights_.width() - 1));
  const double fz = std::clamp((z - static_cast<double>(window_.origin_z)) / spacing_, 0.0,
                               static_cast<double>(heights_.height() - 1));
  const int i = std::min(static_cast<int>(fx), heights_.width() - 2),
            j = std::min(static_cast<int>(fz), heights_.height() - 2);
  const double tx = fx - i, tz = fz - j;
  auto at = [&](int a, int b) { return static_cast<double>(heights_.at(a, b)); };
  return (at(i, j) * (1.0 - tx) + at(i + 1, j) * tx) * (1.0 - tz) +
         (at(i, j + 1) * (1.0 - tx) + at(i + 1, j + 1) * tx) * tz;
}

double Ground::slope_deg(double x, double z) const {
  const double dx = (height(x + spacing_, z) - height(x - spacing_, z)) / (2.0 * spacing_);
  const double dz = (height(x, z + spacing_) - height(x, z - spacing_)) / (2.0 * spacing_);
  return std::atan(std::sqrt(dx * dx + dz * dz)) * 180.0 / std::numbers::pi;
}

void validate(const PlacementSettings& settings) {
  if (settings.species.empty()) throw Error("tree placement needs at least one species");
  if (!(settings.spacing >= 0.5 && settings.spacing <= 1000.0))
    throw Error("tree spacing " + format_number(settings.spacing) + " m is outside [0.5, 1000]");
  if (!(settings.min_scale > 0.0 && settings.min_scale <= settings.max_scale && settings.max_scale <= 10.0))
    throw Error("tree scales " + format_number(settings.min_scale) + " - " +
                format_number(settings.max_scale) + " must satisfy 0 < min <= max <= 10");
  for (const SpeciesRule& rule : settings.species) {
    const std::string who = "species '" + rule.species + "': ";
    if (!(rule.density >= 0.0 && rule.density <= 10000.0))
      throw Error(who + "density " + format_number(rule.density) + " per hectare is outside [0, 10000]");
    if (!(rule.max_slope_deg >= 0.0 && rule.max_slope_deg <= 90.0))
      throw Error(who + "max slope " + format_number(rule.max_slope_deg) + " is outside [0, 90] degrees");
    if (!(rule.min_altitude <= rule.max_altitude))
      throw Error(who + "altitude band " + format_number(rule.min_altitude) + " - " +
                  format_number(rule.max_altitude) + " is empty");
    if (!(rule.weight > 0.0)) throw Error(who + "weight " + format_number(rule.weight) + " must be positive");
  }
  noise::validate(settings.moisture);
}

namespace {

std::uint32_t cell_hash(std::uint32_t seed, std::int64_t i, std::int64_t j, std::uint32_t salt) {
  std::uint32_t h = hash_combine(hash_u32(seed ^ salt), static_cast<std::uint32_t>(i));
  h = hash_combine(h, static_cast<std::uint32_t>(i >> 32));
  h = hash_combine(h, static_cast<std::uint32_t>(j));
  return hash_combine(h, static_cast<std::uint32_t>(j >> 32));
}

struct Candidate {
  double x, z, priority;
  int species;
  bool kept;
};
}  // namespace

std::vector<TreeInstance> place_trees(const Ground& ground, const PlacementSettings& settings, double x0,
                                      double z0, double size) {
  validate(settings);
  const double cell = settings.spacing / std::numbers::sqrt2;
  const double cell_area_ha = cell * cell / 10000.0;
  const noise::Fbm moisture(settings.moisture);
  const bool use_moisture = settings.moisture.amplitude != 0.0f;
  // One candidate of cell (i, j), or none: position, priority, species and whether density keeps it.
  auto candidate = [&](std::int64_t i, std::int64_t j) {
    Candidate c{};
    c.x = (static_cast<double>(i) + hash_to_unit_double(cell_hash(settings.seed, i, j, 0x9e3779b9u))) * cell;
    c.z = (static_cast<double>(j) + hash_to_unit_double(cell_hash(settings.seed, i, j, 0x85ebca6bu))) * cell;
    c.priority = hash_to_unit_double(cell_hash(settings.seed, i, j, 0xc2b2ae35u));
    c.kept = false;
    const double h = ground.height(c.x, c.z);
    if (settings.water && h < settings.sea_level) return c;
    const double slope = ground.slope_deg(c.x, c.z);
    // The species that may grow here, chosen by weight.
    double total = 0.0;
    for (const SpeciesRule& rule : settings.species)
      if (h >= rule.min_altitude && h <= rule.max_altitude && slope <= rule.max_slope_deg)
        total += rule.weight;
    if (total <= 0.0) return c;
    double pick = hash_to_unit_double(cell_hash(settings.seed, i, j, 0x27d4eb2fu)) * total;
    for (std::size_t k = 0; k < settings.species.size(); ++k) {
      const SpeciesRule& rule = settings.species[k];
      if (!(h >= rule.min_altitude && h <= rule.max_altitude && slope <= rule.max_slope_deg)) continue;
      c.species = static_cast<int>(k);
      if (pick < rule.weight) break;
      pick -= rule.weight;
    }
    double wetness = 1.0;
    if (use_moisture)
      wetness = std::clamp(
          0.5 + static_cast<double>(moisture.at(static_cast<float>(c.x), static_cast<float>(c.z))), 0.0, 1.0);
    const double keep =
        settings.species[static_cast<std::size_t>(c.species)].density * cell_area_ha * wetness;
    c.kept = hash_to_unit_double(cell_hash(settings.seed, i, j, 0x165667b1u)) < keep;
    return c;
  };
  const auto i0 = static_cast<std::int64_t>(std::floor(x0 / cell)),
             i1 = static_cast<std::int64_t>(std::floor((x0 + size) / cell));
  const auto j0 = static_cast<std::int64_t>(std::floor(z0 / cell)),
             j1 = static_cast<std::int64_t>(std::floor((z0 + size) / cell));
  // Candidates of the square and a two-cell border (neighbours within `spacing` lie at most 2 cells away).
  const std::int64_t columns = i1 - i0 + 5, rows = j1 - j0 + 5;
  std::vector<Candidate> grid(static_cast<std::size_t>(columns * rows));
  for (std::int64_t j = 0; j < rows; ++j)
    for (std::int64_t i = 0; i < columns; ++i)
      grid[static_cast<std::size_t>(j * columns + i)] = candidate(i0 - 2 + i, j0 - 2 + j);
  std::vector<TreeInstance> trees;
  const double spacing2 = settings.spacing * settings.spacing;
  for (std::int64_t j = 2; j < rows - 2; ++j)
    for (std::int64_t i = 2; i < columns - 2; ++i) {
      const Candidate& c = grid[static_cast<std::size_t>(j * columns + i)];
      if (!c.kept || c.x < x0 || c.x >= x0 + size || c.z < z0 || c.z >= z0 + size) continue;
      bool beaten = false;
      for (std::int64_t dj = -2; dj <= 2 && !beaten; ++dj)
        for (std::int64_t di = -2; di <= 2 && !beaten; ++di) {
          if (di == 0 && dj == 0) continue;
          const Candidate& o = grid[static_cast<std::size_t>((j + dj) * columns + i + di)];
          if (!o.kept) continue;
          const double d2 = (o.x - c.x) * (o.x - c.x) + (o.z - c.z) * (o.z - c.z);
          beaten = d2 < spacing2 &&
                   (o.priority > c.priority || (o.priority == c.priority && (dj < 0 || (dj == 0 && di < 0))));
        }
      if (beaten) continue;
      TreeInstance tree;
      tree.x = c.x;
      tree.z = c.z;
      tree.y = ground.height(c.x, c.z);
      tree.species = c.species;
      const std::int64_t gi = i0 - 2 + i, gj = j0 - 2 + j;
      tree.scale = static_cast<float>(settings.min_scale +
                                      (settings.max_scale - settings.min_scale) *
                                          hash_to_unit_double(cell_hash(settings.seed, gi, gj, 0xd3a2646cu)));
      tree.turn = static_cast<float>(2.0 * std::numbers::pi *
                                     hash_to_unit_double(cell_hash(settings.seed, gi, gj, 0xfd7046c5u)));
      trees.push_back(tree);
    }
  return trees;
}

}  // namespace relief::vegetation
