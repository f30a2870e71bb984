#version 450 core
// Patch corners of one tile in tile units; the grid has a ring of skirt patches just outside [0, 1]
// (see tile.tese.glsl). One instance per drawn tile; the planet's tiles (planet_tile.*) use it too.
layout(location = 0) in vec2 a_grid;
out vec2 vs_grid;
flat out int vs_tile;

void main() {
  vs_grid = a_grid;
  vs_tile = gl_InstanceID;
}
