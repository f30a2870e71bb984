#version 450 core
// Meshes (trees, rocks, the material showcase), instanced: each instance a position, a uniform scale
// and a turn about the vertical axis, read from a storage buffer.
#include "lighting.glsl"
#include "air_out.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
struct MeshInstance {
  vec4 position_scale;  // xyz relative to the eye (camera-relative rendering), w: scale
  vec4 turn;            // x: radians about +y
};
layout(std430, binding = RELIEF_BUFFER_MESH_INSTANCES) readonly buffer Instances { MeshInstance instances[]; };
uniform mat4 u_view_projection;
uniform int u_first_instance;  // this draw's instances start here in the buffer
out vec3 v_relative;  // from the eye
out vec3 v_normal;
out vec3 v_object;    // object-space position, for solid (3D) textures
out vec2 v_uv;

void main() {
  MeshInstance instance = instances[u_first_instance + gl_InstanceID];
  float c = cos(instance.turn.x), s = sin(instance.turn.x);
  mat3 turn = mat3(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c);
  v_object = a_position;
  v_relative = instance.position_scale.xyz + turn * (a_position * instance.position_scale.w);
  v_normal = turn * a_normal;
  v_uv = a_uv;
  pass_air(v_relative);
  gl_Position = u_view_projection * vec4(v_relative, 1.0);
}
