#version 450 core
// Tessellated terrain: one vertex per patch corner, in patch-grid units; the control shader sizes the
// patch, the evaluation shader places and lifts its vertices (terrain.tesc.glsl, terrain.tese.glsl).
layout(location = 0) in vec2 a_grid;  // corner (i, j) / patches, in [0, 1]
out vec2 vs_grid;
// The patch's index for its height range: the renderer splits the patches into several draws (Mesa's
// 16-bit limit, render/tessellation_lod.hpp): gl_PrimitiveID starts again at 0 in each, gl_VertexID
// includes the draw's first vertex.
flat out int vs_patch;

void main() {
  vs_grid = a_grid;
  vs_patch = gl_VertexID >> 2;
}
