#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "relief/core/grid.hpp"
#include "relief/noise/layered_terrain.hpp"

namespace relief::noise {

// A procedural planet (issue 5, in progress): heights are a layered terrain evaluated in 3D at the point
// of the sphere of `radius` metres in each direction, so the surface has no seams and no poles.
struct PlanetParams {
  double radius = 6371000.0;  // metres (Earth's mean radius)
  LayeredTerrain terrain;     // evaluated at direction * radius, in metres

  bool operator==(const PlanetParams&) const = default;
};
void validate(const PlanetParams& planet);

// A direction in double precision (no GLM here: noise stays free of the math library's types).
struct Direction {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The six faces of the cube-sphere: +x, -x, +y, -y, +z, -z. Face point (u, v) in [-1, 1]^2 is the cube
// point normal + u * right + v * up (every component of a face's axes is 0 or +-1, so the points of a
// shared edge come out identical from both faces).
enum class CubeFace : int { pos_x = 0, neg_x, pos_y, neg_y, pos_z, neg_z };
Direction cube_point(CubeFace face, double u, double v);

// The cube point moved onto the unit sphere by the "spherified cube" mapping
// x' = x sqrt(1 - y^2/2 - z^2/2 + y^2 z^2 / 3) (and likewise for y, z): symmetric in the components, so
// a point shared by two faces maps to one direction bit for bit, and cells stay within a factor of 1.35
// in area over a face (measured on a 64² grid; plain normalisation gives 5.2, crowding the corners).
Direction cube_to_sphere(const Direction& cube_point);

// Latitude (radians, +pi/2 at +y, the north pole) and longitude (radians, 0 towards -z, pi/2 towards +x)
// of a direction, and back.
Direction direction_at(double latitude, double longitude);

// The CPU reference of the planet's height (metres above the sphere) in a direction (unit length).
// The point direction * radius is formed in double and anchored on the 1024 m grid (fbm.hpp), so at
// Earth's radius points 1 cm apart are as distinct as they are near the origin.
class PlanetEvaluator {
 public:
  explicit PlanetEvaluator(const PlanetParams& planet);
  float height(const Direction& direction) const;

  // For many directions in a row: the octave anchors of the last anchor cell, reused while consecutive
  // points lie in the same cell (they change at most every 1024 m along a row).
  struct AnchorCache {
    double x = 0.0, y = 0.0, z = 0.0;
    std::optional<TerrainEvaluator::Anchors> anchors;
  };
  float height(const Direction& direction, AnchorCache& cache) const;

 private:
  PlanetParams planet_;
  TerrainEvaluator terrain_;
};

// The whole planet as an equirectangular (2:1) map: width = 2 * rows, texel (i, j) at longitude
// -pi + 2 pi (i + 0.5) / width and latitude pi / 2 - pi (j + 0.5) / rows (row 0 the northernmost).
HeightField planet_equirectangular(const PlanetParams& planet, int rows);
// Bilinear lookup in such a map at any latitude/longitude (radians): wraps around in longitude, holds
// the first and last rows' values towards the poles. How a reader of an exported map should sample it.
float sample_equirectangular(const HeightField& map, double latitude, double longitude);
// One cube face as size x size samples, sample (i, j) at u = -1 + 2 i / (size - 1), v likewise: the
// faces' edge samples coincide with their neighbours'.
HeightField planet_face(const PlanetParams& planet, CubeFace face, int size);
// Part of a face: sample (i, j) at u = u0 + i * spacing, v = v0 + j * spacing, as the GPU planet tiles
// (render::HeightmapGenerator::generate_planet_tile) place theirs.
HeightField planet_tile(const PlanetParams& planet, CubeFace face, double u0, double v0, double spacing,
                        int size);

}  // namespace relief::noise
