// Tessellation control shaders only: the levels of a quad patch from its corners by the rule of
// tessellation.glsl. Corners 0 (0, 0), 1 (1, 0), 2 (1, 1), 3 (0, 1) in (u, v); outer level k is the
// edge u = 0, v = 0, u = 1, v = 1 for k = 0, 1, 2, 3; the inner levels take the larger of the opposite
// edges. Returns the largest level (for the level overlay).
float relief_set_patch_levels(vec3 c0, vec3 c1, vec3 c2, vec3 c3, vec3 eye) {
  float e0 = relief_edge_level(c0, c3, eye);
  float e1 = relief_edge_level(c0, c1, eye);
  float e2 = relief_edge_level(c1, c2, eye);
  float e3 = relief_edge_level(c3, c2, eye);
  gl_TessLevelOuter[0] = e0;
  gl_TessLevelOuter[1] = e1;
  gl_TessLevelOuter[2] = e2;
  gl_TessLevelOuter[3] = e3;
  gl_TessLevelInner[0] = max(e1, e3);  // along u
  gl_TessLevelInner[1] = max(e0, e2);  // along v
  return max(max(e0, e1), max(e2, e3));
}

// Level 0 drops the patch.
void relief_drop_patch() {
  gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
  gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
}
