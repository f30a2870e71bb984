#version 450 core
// Meshes (trees, rocks, the material showcase), instanced: each instance a position, a uniform scale
// and a turn about the vertical axis, read from a storage buffer.
#include "lighting.glsl"
#include "horizon_shares.glsl"
#include "air_out.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
struct MeshInstance {
  vec4 position_scale;  // xyz relative to the eye (camera-relative rendering), w: scale
  // x: radians about +y; y, z: the terrain's horizons at the base, four 255ths packed in each;
  // w: the bits of which of the terrain's light to take (1: its shadow, 2: its occlusion; 0: none)
  vec4 turn;
};
layout(std430, binding = RELIEF_BUFFER_MESH_INSTANCES) readonly buffer Instances { MeshInstance instances[]; };
uniform mat4 u_view_projection;
uniform int u_first_instance;  // this draw's instances start here in the buffer
out vec3 v_relative;  // from the eye
out vec3 v_normal;
out vec3 v_object;    // object-space position, for solid (3D) textures
out vec2 v_uv;
flat out vec2 v_light;  // the shares of the sun's and of the sky's light at the base (1: open)

void main() {
  MeshInstance instance = instances[u_first_instance + gl_InstanceID];
  float c = cos(instance.turn.x), s = sin(instance.turn.x);
  mat3 turn = mat3(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c);
  v_object = a_position;
  v_relative = instance.position_scale.xyz + turn * (a_position * instance.position_scale.w);
  v_normal = turn * a_normal;
  v_uv = a_uv;
  v_light = vec2(1.0);
  uint take = floatBitsToUint(instance.turn.w);
  if (take != 0u) {
    vec4 a = unpackUnorm4x8(floatBitsToUint(instance.turn.y)), b = unpackUnorm4x8(floatBitsToUint(instance.turn.z));
    float horizons[8] = float[8](a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w);
    vec2 shares = horizon_shares(horizons, frame.sun_direction, frame.height_scale);
    if ((take & 1u) != 0u) v_light.x = shares.x;
    if ((take & 2u) != 0u) v_light.y = shares.y;
  }
  pass_air(v_relative);
  gl_Position = u_view_projection * vec4(v_relative, 1.0);
}
