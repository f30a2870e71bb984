// The tiles of a TiledSurface (render/tiled_surface.hpp): each a layer of one R32F array holding
// tile_samples + 2 samples per side (a one-sample apron beyond each edge, for normals), drawn
// eye-relative: positions are metres from the eye, tile anchors are computed in double on the CPU.
// RELIEF_SURFACE picks the geometry: RELIEF_SURFACE_FLAT (the endless terrain: x, z in metres, heights
// absolute) or RELIEF_SURFACE_SPHERE (the planet: tiles on the faces of a spherified cube).
#include "frame_block.glsl"
layout(binding = RELIEF_UNIT_TILES) uniform sampler2DArray u_tiles;
layout(std430, binding = RELIEF_BUFFER_SURFACE_TILES) readonly buffer SurfaceTiles { SurfaceTile tiles[]; };
layout(std430, binding = RELIEF_BUFFER_TILE_RANGES) readonly buffer TileRanges { vec2 slot_range[]; };  // lowest, highest per layer

uniform int u_tile_samples;  // samples across a tile, apron excluded (2^k + 1)

// RELIEF_WATER 1: the sea lifts the drawn surface to sea level; the ground keeps its height for
// colouring.
float surface_height(float ground) {
#if RELIEF_WATER
  return max(ground, frame.sea_level);
#else
  return ground;
#endif
}

// Texture coordinate of tile point g in [0, 1]^2: sample 1 is the tile's low edge.
vec3 tile_uv(vec2 g, float layer) {
  float texels = float(u_tile_samples + 2);
  return vec3((g * float(u_tile_samples - 1) + 1.5) / texels, layer);
}

float tile_height(vec2 g, float layer) { return textureLod(u_tiles, tile_uv(g, layer), 0.0).r; }

// The height change per sample step along the tile's two axes at texture point `uv` (central
// differences of the neighbouring samples; the apron covers the edges): for normals.
vec2 tile_height_step(vec3 uv) {
  float texel = 1.0 / float(u_tile_samples + 2);
  return vec2(texture(u_tiles, uv + vec3(texel, 0.0, 0.0)).r - texture(u_tiles, uv - vec3(texel, 0.0, 0.0)).r,
              texture(u_tiles, uv + vec3(0.0, texel, 0.0)).r - texture(u_tiles, uv - vec3(0.0, texel, 0.0)).r) * 0.5;
}

// The exposure of ground.glsl's GroundPoint at texture point `uv`: the height over its four
// neighbours' mean (metres; divided by the spacing where it is used).
float tile_height_over_neighbours(vec3 uv) {
  float texel = 1.0 / float(u_tile_samples + 2);
  float around = texture(u_tiles, uv + vec3(texel, 0.0, 0.0)).r + texture(u_tiles, uv - vec3(texel, 0.0, 0.0)).r +
                 texture(u_tiles, uv + vec3(0.0, texel, 0.0)).r + texture(u_tiles, uv - vec3(0.0, texel, 0.0)).r;
  return texture(u_tiles, uv).r - 0.25 * around;
}

float tile_spacing(SurfaceTile tile) { return tile.origin_size_layer.z / float(u_tile_samples - 1); }

// A point of the surface.
struct SurfacePoint {
  vec3 relative;   // from the eye, metres
  vec3 up;         // the outward vertical (sphere: of the sphere, flat: +y)
  vec3 tangent_u;  // sphere: metres on the sphere per sample along the tile's u (and v), for normals
  vec3 tangent_v;
  float ground;    // height of the terrain (metres, before the height scale)
};

#if RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
#include "cube_sphere.glsl"
uniform float u_radius;  // metres

// Precision without doubles: the CPU computes, in double, each tile's anchor (its low corner on the
// sphere) relative to the eye. A vertex adds to it its offset from the anchor, R (d - d0) + h d, where
// d - d0 comes from relief_sphere_step (cube_sphere.glsl): the spherified cube's difference written so
// that it never subtracts two nearly equal numbers. The offset's error is then relative to the offset,
// not to the radius: a millimetre at most on the tiles near the eye, and the surface holds still at
// Earth radius.
// Tile point g in [0, 1]^2 (clamped: the skirt ring lies outside): `lift` lowers skirts; `with_tangents`
// false skips the two extra steps where only the position is wanted.
SurfacePoint surface_point(SurfaceTile tile, vec2 g, float lift, bool with_tangents) {
  SurfacePoint point;
  vec2 inside = clamp(g, 0.0, 1.0);
  int face = tile.face.x;
  vec3 right = relief_face_right[face], up_axis = relief_face_up[face];
  vec3 corner = relief_cube_point(face, tile.origin_size_layer.xy);
  vec2 offset = inside * tile.origin_size_layer.z;
  vec3 step = offset.x * right + offset.y * up_axis;
  vec3 change = relief_sphere_step(corner, step);
  point.up = relief_cube_to_sphere(corner) + change;
  point.ground = tile_height(inside, tile.origin_size_layer.w);
  float h = surface_height(point.ground) * frame.height_scale + lift;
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
#else
// Tile point g of a flat tile: x, z from the anchor, the height absolute less the eye's.
SurfacePoint surface_point(SurfaceTile tile, vec2 g, float lift, bool with_tangents) {
  SurfacePoint point;
  vec2 inside = clamp(g, 0.0, 1.0);
  point.ground = tile_height(inside, tile.origin_size_layer.w);
  float height = surface_height(point.ground) * frame.height_scale + lift;
  vec2 xz = tile.anchor_skirt.xz + inside * tile.origin_size_layer.z;
  point.relative = vec3(xz.x, height - frame.eye_height, xz.y);
  point.up = vec3(0.0, 1.0, 0.0);
  float spacing = tile_spacing(tile);
  point.tangent_u = vec3(spacing, 0.0, 0.0);
  point.tangent_v = vec3(0.0, 0.0, spacing);
  return point;
}
#endif
