#version 450 core
// The two triangles from (-1, -1, 0) to (1, 1, 0) that cover the viewport.
layout(location = 0) in vec3 a_position;
void main() { gl_Position = vec4(a_position, 1.0); }
