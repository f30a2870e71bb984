#version 450 core
// Patch corners of one tile in tile units; the grid has a ring of skirt patches just outside [0, 1]
// (see surface.tese.glsl). One instance per drawn tile.
layout(location = 0) in vec2 a_grid;
out vec2 vs_grid;
flat out int vs_tile;

void main() {
  vs_grid = a_grid;
  vs_tile = gl_InstanceID;
}
