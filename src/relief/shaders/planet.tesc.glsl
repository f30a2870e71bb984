#version 450 core
// Tessellation levels of the planet's patches by the rule of tessellation.glsl. (No culling yet: the far
// side's patches are small on screen and get level 1.)
#include "planet_common.glsl"
#include "tessellation.glsl"
layout(vertices = 4) out;
in vec2 vs_uv[];
flat in int vs_face[];
out vec2 tc_uv[];
patch out int tc_face;

void main() {
  tc_uv[gl_InvocationID] = vs_uv[gl_InvocationID];
  if (gl_InvocationID != 0) return;
  tc_face = vs_face[0];
  float g;
  vec3 d0, d1, d2, d3;
  vec3 c0 = planet_point(tc_face, vs_uv[0], g, d0), c1 = planet_point(tc_face, vs_uv[1], g, d1);
  vec3 c2 = planet_point(tc_face, vs_uv[2], g, d2), c3 = planet_point(tc_face, vs_uv[3], g, d3);
  vec3 eye = vec3(0.0);
  float e0 = relief_edge_level(c0, c3, eye), e1 = relief_edge_level(c0, c1, eye);
  float e2 = relief_edge_level(c1, c2, eye), e3 = relief_edge_level(c3, c2, eye);
  gl_TessLevelOuter[0] = e0;
  gl_TessLevelOuter[1] = e1;
  gl_TessLevelOuter[2] = e2;
  gl_TessLevelOuter[3] = e3;
  gl_TessLevelInner[0] = max(e1, e3);
  gl_TessLevelInner[1] = max(e0, e2);
}
