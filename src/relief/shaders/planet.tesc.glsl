#version 450 core
// Tessellation levels of the planet's patches by the rule of tessellation.glsl. (No culling yet: the far
// side's patches are small on screen and get level 1.)
#include "planet_common.glsl"
#include "tessellation.glsl"
#include "patch_levels.glsl"
layout(vertices = 4) out;
in vec2 vs_uv[];
flat in int vs_face[];
out vec2 tc_uv[];
patch out int tc_face;

void main() {
  tc_uv[gl_InvocationID] = vs_uv[gl_InvocationID];
  if (gl_InvocationID != 0) return;
  tc_face = vs_face[0];
  float ground;  // out parameters planet_point fills; the levels need only the positions
  vec3 direction;
  vec3 c0 = planet_point(tc_face, vs_uv[0], ground, direction), c1 = planet_point(tc_face, vs_uv[1], ground, direction);
  vec3 c2 = planet_point(tc_face, vs_uv[2], ground, direction), c3 = planet_point(tc_face, vs_uv[3], ground, direction);
  relief_set_patch_levels(c0, c1, c2, c3, vec3(0.0));
}
