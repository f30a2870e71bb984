#version 450 core
layout(location = 0) in vec2 a_grid;
out vec2 vs_grid;
flat out int vs_tile;
void main() {
  vs_grid = a_grid;
  vs_tile = gl_InstanceID;
}
