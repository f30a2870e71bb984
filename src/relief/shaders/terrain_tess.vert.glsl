#version 450 core
// Tessellated terrain: one vertex per patch corner, in patch-grid units; the control shader sizes the
// patch, the evaluation shader places and lifts its vertices (terrain.tesc.glsl, terrain.tese.glsl).
layout(location = 0) in vec2 a_grid;  // corner (i, j) / patches, in [0, 1]
out vec2 vs_grid;

void main() { vs_grid = a_grid; }
