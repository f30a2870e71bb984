#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "relief/terrain/stage.hpp"

namespace relief::terrain {

// Hydraulic erosion by the virtual-pipe model (Mei, Decaudin & Hu 2007) with eight pipes per cell,
// sediment moved in flux form (conserving mass exactly, unlike semi-Lagrangian advection), a capacity
// limited by water depth, and a time step from the CFL condition. Each step:
//   1. water arrives: rain (uniform, for the first part of the run) and an optional point source;
//   2. the outflow flux of each pipe is accelerated by gravity over the head difference through a
//      cross-section of the water's depth (a fixed one, as in the paper, lets films of rain race), slowed
//      by bed friction (Chezy, Cf v² / d, semi-implicit) and scaled so no cell loses more water than it
//      holds;
//   3. depth follows the net flux, velocity the flux through the cell; the capacity
//      C = Kc sin(tilt) |v| min(d, d_max) / d_max sets erosion Ks (C - s) or deposition Kd (s - C) per
//      second, a step taking at most the whole difference (so deposition never exceeds the load);
//      water evaporates (d *= 1 - Ke dt);
//   4. suspended sediment leaves along each pipe in proportion to the water that leaves through it.
// The next step's dt makes the fastest signal (water speed plus the pipes' wave speed) cross at most half
// a cell. Water and sediment leaving the map edge are lost, unless closed_boundary makes the edge a wall.
// At the end, sediment still in suspension settles where it is: the height map is bed plus load.
// A water_depth mask already in the maps (an earlier hydraulic stage's) is the water the run starts with.
// Masks: water_depth (m, at the end), sediment and eroded_depth (m above or below the start: the net
// change), wetness (the time-averaged water depth d over the run as d / (d + d_max): 0 where no water
// stood, 1/2 where it averaged the capacity depth, towards 1 in lakes and rivers; local, so one deep lake
// does not wash out the rest).
extern const StageKind hydraulic_stage;

// The state is float, as on the GPU: HydraulicErosionGpu runs the same float operations in the same order.
namespace hydraulic {

inline constexpr int pipes = 8;
// Pipe k leads to the neighbour (i + offset_x[k], j + offset_z[k]); pipe k ^ 1 points the other way.
// Sums over pipes go in pairs, ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)), which mirrors and quarter turns
// of the grid only permute within commutative additions: a mirrored input gives a mirrored output
// exactly, not merely within rounding.
inline constexpr std::array<int, pipes> offset_x = {1, -1, 0, 0, 1, -1, 1, -1};
inline constexpr std::array<int, pipes> offset_z = {0, 0, 1, -1, 1, -1, -1, 1};

inline constexpr float gravity = 9.81f;  // m/s²
// Velocity divides the flux by the water depth and bed friction by its square; below this depth both
// keep this divisor, so a film of rain emptying in one step does not count as fast water (it would shrink
// the CFL step without bound) and a dry cell divides by no zero.
inline constexpr float film_depth = 1e-3f;  // m

// Everything a step needs, from the maps and the parameters, as the float values both sides use.
struct Settings {
  int width = 0, height = 0;
  int steps = 0;
  int rain_steps = 0;  // steps with rain, from the start
  float cell_area = 0;
  float inv_cell_area = 0;
  // A pipe of width w and length l through water of depth d gains g w d / l m³/s of flux per second
  // per metre of head: `conductance` is g w / l. The widths weight the diagonal pipes as the isotropic
  // nine-point Laplacian does (axis 2/3, diagonal 1/6 on a square grid), so the water spreads as fast in
  // every direction and the linear waves run at sqrt(g d).
  std::array<float, pipes> conductance{};
  std::array<float, pipes> friction{};     // Cf / w: the pipe's bed friction per unit of flux
  float direction_x = 0, direction_z = 0;  // components of the diagonal pipes' unit vector
  float half_min_length = 0;               // half the shortest pipe, m
  float min_signal = 0;                    // half_min_length / max_time_step: the slowest signal, m/s
  float wave_coefficient = 0;              // the fastest wave at depth d runs at most this times sqrt(d)
  float inv_two_dx = 0, inv_two_dz = 0;    // central differences
  float dx = 0, dz = 0;
  float max_time_step = 0;
  float rain_rate = 0;           // m/s
  float evaporation = 0;         // 1/s
  float capacity = 0;            // Kc, s
  float inv_capacity_depth = 0;  // 1 / d_max
  float capacity_depth = 0;      // d_max, m
  float dissolving = 0;          // Ks, 1/s
  float deposition = 0;          // Kd, 1/s
  bool closed_boundary = false;
  std::int32_t source_cell = -1;  // -1: no source
  float source_rate = 0;          // m/s of depth at the source cell
};
Settings settings(const TerrainMaps& maps, const ParameterValues& values);

// dt from the fastest signal (water speed plus wave speed) of the step before.
float time_step(const Settings& s, float max_signal);

// The water the run starts with: the maps' water_depth mask if they have one of their size, else none.
// Throws relief::Error for a depth below 0 or not finite.
std::vector<float> initial_water(const TerrainMaps& maps);

// What a run did, summed in double: the water and sediment books.
struct Totals {
  int steps = 0;
  double initial_water = 0;              // m³ at the start
  double simulated_time = 0;             // s
  double rain = 0;                       // m³ fallen
  double source = 0;                     // m³ from the point source
  double evaporated = 0;                 // m³
  double water_outflow = 0;              // m³ over the map edge
  std::array<double, 4> edge_outflow{};  // of it over the edges x = 0, x = max, z = 0, z = max
  double sediment_outflow = 0;           // m³ of suspended sediment over the map edge
  double water = 0;                      // m³ standing at the end
  double suspended = 0;                  // m³ of sediment in suspension at the end, before it settles
  double bed = 0;                        // m³ of the bed above 0 at the end, before the load settles
  double max_speed = 0;                  // m/s, the largest of the whole run
  double min_time_step = 0, max_time_step_used = 0;  // s
};

// The C++ reference with its books; the stage's `run` is this without them.
Totals run(TerrainMaps& maps, const ParameterValues& values, const StageProgress& progress = {});

// The state both implementations end with; `finish` turns it into the height map and masks.
struct State {
  std::vector<float> bed, water, suspended;
  std::vector<float> wetness_sum;  // sum of depth times dt, m s
  double elapsed = 0.0;            // s, the sum of the steps' dt
};
void finish(TerrainMaps& maps, const std::vector<float>& initial_height, const State& state,
            const Settings& settings);

}  // namespace hydraulic
}  // namespace relief::terrain
