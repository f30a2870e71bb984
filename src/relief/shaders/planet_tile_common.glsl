// The planet's level-of-detail tiles (render/planet_terrain.cpp): each a layer of an R32F array with
// tile_samples + 2 samples per side (a one-sample apron), placed in face coordinates. Positions are
// computed in double and only their offsets from the eye are handed on in float, so the surface holds
// still to a fraction of a millimetre at Earth radius.
#include "tile_common.glsl"

struct PlanetTile {
  dvec2 uv_origin;  // face coordinates of the tile's low corner
  double uv_size;
  double layer;
  int face;
  float skirt;  // metres
  float pad0, pad1;
};
layout(std430, binding = 7) readonly buffer PlanetTiles { PlanetTile planet_tiles[]; };

uniform dvec3 u_eye_d;    // metres from the planet's centre
uniform double u_radius_d;
uniform float u_planet_height_scale;
uniform float u_planet_sea_level;
uniform bool u_planet_water;

dvec3 cube_point_d(int face, dvec2 uv) {
  dvec3 n = dvec3(relief_face_normal[face]), r = dvec3(relief_face_right[face]), t = dvec3(relief_face_up[face]);
  return n + uv.x * r + uv.y * t;
}

dvec3 cube_to_sphere_d(dvec3 c) {
  double x2 = c.x * c.x, y2 = c.y * c.y, z2 = c.z * c.z;
  return dvec3(c.x * sqrt(1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0), c.y * sqrt(1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0),
               c.z * sqrt(1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0));
}

// Tile point g in [0, 1]^2 (clamped: the skirt ring lies outside): its position relative to the eye,
// its outward direction and its ground height; `lift` lowers skirts.
vec3 planet_tile_point(PlanetTile tile, vec2 g, float lift, out vec3 up, out float ground) {
  vec2 inside = clamp(g, 0.0, 1.0);
  dvec3 direction = cube_to_sphere_d(cube_point_d(tile.face, tile.uv_origin + dvec2(inside) * tile.uv_size));
  ground = tile_height(inside, float(tile.layer));
  float h = (u_planet_water ? max(ground, u_planet_sea_level) : ground) * u_planet_height_scale + lift;
  up = vec3(direction);
  return vec3(direction * (u_radius_d + double(h)) - u_eye_d);
}
