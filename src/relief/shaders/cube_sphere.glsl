// The cube-sphere of noise/planet.cpp: face axes and the spherified-cube mapping, in the same order of
// operations, so a point on an edge shared by two faces maps to the same direction from both.
const vec3 relief_face_normal[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1));
const vec3 relief_face_right[6] = vec3[6](vec3(0, 0, -1), vec3(0, 0, 1), vec3(1, 0, 0), vec3(1, 0, 0), vec3(1, 0, 0), vec3(-1, 0, 0));
const vec3 relief_face_up[6] = vec3[6](vec3(0, 1, 0), vec3(0, 1, 0), vec3(0, 0, -1), vec3(0, 0, 1), vec3(0, 1, 0), vec3(0, 1, 0));

vec3 relief_cube_point(int face, vec2 uv) {
  vec3 n = relief_face_normal[face], r = relief_face_right[face], t = relief_face_up[face];
  return vec3(n.x + uv.x * r.x + uv.y * t.x, n.y + uv.x * r.y + uv.y * t.y, n.z + uv.x * r.z + uv.y * t.z);
}

vec3 relief_cube_to_sphere(vec3 c) {
  float x2 = c.x * c.x, y2 = c.y * c.y, z2 = c.z * c.z;
  return vec3(c.x * sqrt(1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0), c.y * sqrt(1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0),
              c.z * sqrt(1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0));
}
