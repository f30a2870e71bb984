#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"

namespace relief::vegetation {

// Where one species may grow and how thickly.
struct SpeciesRule {
  std::string species;                             // a grammar name, for the caller
  double min_altitude = -1e9, max_altitude = 1e9;  // metres
  double max_slope_deg = 35.0;
  double density = 100.0;  // trees per hectare where the ground suits it fully
  double weight = 1.0;     // share where several species may grow
};

struct PlacementSettings {
  std::vector<SpeciesRule> species;
  double spacing = 4.0;  // no two trees closer than this (metres)
  double sea_level = 0.0;
  bool water = true;  // no tree below sea level
  // Moisture: density times clamp(0.5 + moisture(x, z), 0, 1); amplitude 0 switches it off.
  noise::FbmParams moisture;
  std::uint32_t seed = 1;
  double min_scale = 0.8, max_scale = 1.2;  // tree sizes, uniform between
};

struct TreeInstance {
  double x = 0.0, y = 0.0, z = 0.0;  // y: the ground height at (x, z)
  float scale = 1.0f;
  float turn = 0.0f;  // radians about +y
  int species = 0;    // index into PlacementSettings::species
  // The terrain's horizons at the base, as sines in 255ths for the eight lattice directions
  // (terrain/horizon.hpp), when `shaded` (render::add_terrain_horizons): the instance then takes the
  // terrain's shadow and occlusion. Unshaded instances stand in the open.
  std::array<std::uint8_t, 8> horizons{};
  bool shaded = false;
};

// The ground the trees stand on: a height map over a world window (texel i at origin + extent i /
// (size - 1)), sampled bilinearly; slope from its central differences.
class Ground {
 public:
  Ground(const HeightField& heights, const noise::WorldWindow& window);
  double height(double x, double z) const;
  double slope_deg(double x, double z) const;
  const noise::WorldWindow& window() const { return window_; }

 private:
  const HeightField& heights_;
  noise::WorldWindow window_;
  double spacing_;
};

// Trees over the square [x0, x0 + size) x [z0, z0 + size) of the ground. A jittered grid of candidate
// points (cells of spacing / sqrt 2, one candidate each, placed and kept by hashes of the cell's world
// coordinates and the seed), each kept with the probability its species' density and the moisture ask
// for, then dropped if a kept candidate of higher priority stands within `spacing`. Every decision
// depends only on world coordinates: neighbouring squares agree at their border, and the same seed gives
// the same forest. Throws relief::Error for bad settings, naming them.
std::vector<TreeInstance> place_trees(const Ground& ground, const PlacementSettings& settings, double x0,
                                      double z0, double size);

void validate(const PlacementSettings& settings);

}  // namespace relief::vegetation
