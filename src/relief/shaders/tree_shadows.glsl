// The shadows trees and boulders cast on the ground: a depth map of those near the eye seen from the sun
// (Forest::render_shadows), compared with a point's depth there by a linear shadow sampler (2 x 2 texels
// blended: a soft edge for one fetch, which on llvmpipe matters: four taps cost 50 ms a frame).
// RELIEF_TREE_SHADOWS 1 with a forest drawn and shadows on; otherwise nothing is read.
#include "bindings.glsl"
#if RELIEF_TREE_SHADOWS
layout(binding = RELIEF_UNIT_TREE_SHADOWS) uniform sampler2DShadow u_tree_shadows;
uniform mat4 u_tree_shadow_matrix;  // eye-relative position -> the map's [0, 1]^3

// The share of the sun a point `relative` to the eye gets past the trees: 1 outside the map.
float tree_shadow(vec3 relative) {
  vec4 p = u_tree_shadow_matrix * vec4(relative, 1.0);
  if (any(lessThan(p.xyz, vec3(0.0))) || any(greaterThan(p.xyz, vec3(1.0)))) return 1.0;
  return texture(u_tree_shadows, p.xyz);  // the sampler compares 2 x 2 texels and blends them
}
#else
float tree_shadow(vec3 relative) { return 1.0; }
#endif
