// Binding slots and the shaders' std430 records, declared once for GLSL and C++: C++ includes this file
// through relief/render/gpu_layout.hpp (which static_asserts the sizes), GLSL as an included file. Only
// what both languages read alike goes here: macros, and structs of vec4/ivec4/mat4 members.
#ifndef RELIEF_BINDINGS_GLSL
#define RELIEF_BINDINGS_GLSL

// Texture units.
#define RELIEF_UNIT_PERMUTATION 1   // noise.glsl: the permutation table
#define RELIEF_UNIT_HEIGHTMAP 2     // the window's height map (terrain_common.glsl)
#define RELIEF_UNIT_TILES 4         // a tiled surface's R32F array of tiles (surface_common.glsl)
#define RELIEF_UNIT_MASK_OVERLAY 5  // the viewer's mask view over the window terrain
#define RELIEF_UNIT_HORIZONS 6      // horizons, two RGBA8 layers per map or tile (surface_light.comp.glsl)
#define RELIEF_UNIT_LIGHT 7         // the light map made from them, RG8 (horizon.glsl)
#define RELIEF_UNIT_TRANSMITTANCE 8  // atmosphere.glsl: transmittance to the top of the air, by (r, mu)
#define RELIEF_UNIT_SKY_VIEW 9       // atmosphere.glsl: the sky's radiance around the eye, this frame
#define RELIEF_UNIT_SKY_AMBIENT 10   // atmosphere.glsl: the sky's irradiance on level ground, 1 x 1
#define RELIEF_UNIT_BACKGROUND_VIEW 11  // atmosphere.glsl: the sky view with the far ground under it
#define RELIEF_UNIT_AIR_TRANSMITTANCE 12  // lighting.glsl: the air volume of this frame, transmittance
#define RELIEF_UNIT_AIR_IN_SCATTERED 13   // and the light scattered in
#define RELIEF_UNIT_GROUND_MASKS 14       // the window's material masks (ground.glsl)
#define RELIEF_UNIT_TREE_SHADOWS 15       // the trees' shadow map (tree_shadows.glsl)

// Shader storage buffers.
#define RELIEF_BUFFER_PATCH_RANGES 3    // the window's lowest and highest height per patch
#define RELIEF_BUFFER_SURFACE_TILES 5   // the drawn tiles of a tiled surface, SurfaceTile each
#define RELIEF_BUFFER_TILE_RANGES 6     // lowest and highest sample per tile slot
#define RELIEF_BUFFER_CELL_GRADIENTS 7  // noise.glsl: the cell gradients' two-bit fields
#define RELIEF_BUFFER_MESH_INSTANCES 8  // mesh.vert.glsl: one record per drawn mesh instance
#define RELIEF_BUFFER_HORIZON_HULL 9    // horizon.comp.glsl: scratch, the hull of each line swept

// Uniform blocks.
#define RELIEF_BLOCK_FRAME 0  // FrameUniforms (frame_block.glsl)

// The surface kinds a tiled surface is compiled for (RELIEF_SURFACE).
#define RELIEF_SURFACE_FLAT 0
#define RELIEF_SURFACE_SPHERE 1

// One drawn tile of a tiled surface, as its shaders read it. Positions are relative to the eye,
// computed in double on the CPU, so nothing jitters far from the origin.
struct SurfaceTile {
  // xyz: the tile's low corner relative to the eye (flat: y is 0, heights are absolute); w: skirt depth
  // in metres, hung from the tile's edges to close the gaps to coarser neighbours
  vec4 anchor_skirt;
  // flat: unused, unused, size in metres, array layer; sphere: the low corner's face coordinates, the
  // size in face coordinates, array layer
  vec4 origin_size_layer;
  ivec4 face;  // x: the cube face (sphere)
};


// The period of the ground's detail noise in metres (ground.glsl): every octave's wavelength divides it,
// and eye-relative surfaces get the eye modulo it (FrameUniforms::detail_origin).
#define RELIEF_GROUND_DETAIL_PERIOD 8192.0

#endif
