#version 450 core
// Patch corners of the cube-sphere in face coordinates (u, v) in [-1, 1]; one instance per face.
layout(location = 0) in vec2 a_uv;
out vec2 vs_uv;
flat out int vs_face;
void main() {
  vs_uv = a_uv;
  vs_face = gl_InstanceID;
}
