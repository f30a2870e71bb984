// The planet's level-of-detail tiles (render/planet_terrain.cpp): each a layer of an R32F array with
// tile_samples + 2 samples per side (a one-sample apron), placed in face coordinates.
//
// Precision without doubles: the CPU computes, in double, each tile's anchor (its low corner on the
// sphere) relative to the eye. A vertex adds to it its offset from the anchor, R (d - d0) + h d, where
// d - d0 comes from relief_sphere_step (cube_sphere.glsl): the spherified cube's difference written so that it never
// subtracts two nearly equal numbers. The offset's error is then relative to the offset, not to the
// radius: a millimetre at most on the tiles near the eye, and the surface holds still at Earth radius.
#include "tile_common.glsl"

struct PlanetTile {
  vec4 anchor_skirt;       // xyz: the tile's low corner on the sphere (radius R) minus the eye; w: skirt (m)
  vec4 origin_size_layer;  // face coordinates of the low corner, size in face coordinates, array layer
  ivec4 face;              // x: the cube face
};
layout(std430, binding = 7) readonly buffer PlanetTiles { PlanetTile planet_tiles[]; };

uniform float u_radius;  // metres
uniform float u_planet_height_scale;
uniform float u_planet_sea_level;  // where RELIEF_WATER is 1, the sea lifts the surface to it

struct PlanetPoint {
  vec3 relative;   // from the eye, metres
  vec3 up;         // the sphere's outward direction
  vec3 tangent_u;  // metres on the sphere per sample along the tile's u (and v): for normals
  vec3 tangent_v;
  float ground;    // height of the terrain (metres, before the height scale)
};

// Tile point g in [0, 1]^2 (clamped: the skirt ring lies outside): `lift` lowers skirts; `with_tangents`
// false skips the two extra steps where only the position is wanted.
PlanetPoint planet_tile_point(PlanetTile tile, vec2 g, float lift, bool with_tangents) {
  PlanetPoint point;
  vec2 inside = clamp(g, 0.0, 1.0);
  int face = tile.face.x;
  vec3 right = relief_face_right[face], up_axis = relief_face_up[face];
  vec3 corner = relief_cube_point(face, tile.origin_size_layer.xy);
  vec2 offset = inside * tile.origin_size_layer.z;
  vec3 step = offset.x * right + offset.y * up_axis;
  vec3 change = relief_sphere_step(corner, step);
  point.up = relief_cube_to_sphere(corner) + change;
  point.ground = tile_height(inside, tile.origin_size_layer.w);
  float h = surface_height(point.ground, u_planet_sea_level) * u_planet_height_scale + lift;
  point.relative = tile.anchor_skirt.xyz + u_radius * change + h * point.up;
  point.up = normalize(point.up);
  if (with_tangents) {
    float sample_step = tile.origin_size_layer.z / float(u_tile_samples - 1);
    vec3 here = corner + step;
    point.tangent_u = u_radius * relief_sphere_step(here, sample_step * right);
    point.tangent_v = u_radius * relief_sphere_step(here, sample_step * up_axis);
  }
  return point;
}
