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

// relief_cube_to_sphere(c + step) - relief_cube_to_sphere(c) without cancellation, so that R times it
// keeps the float precision of the step wherever c lies (the plain difference leaves steps of half a
// metre at Earth's radius). Per axis, s_x = x f with f^2 = 1 - y^2/2 - z^2/2 + y^2 z^2/3, so
// s_x' - s_x = dx f' + x (f'^2 - f^2) / (f' + f), and f'^2 - f^2 expands into products of the steps
// (y'^2 - y^2 = dy (2y + dy)). f^2 stays above 1/3 on the cube, so the quotient is safe.
vec3 relief_sphere_step(vec3 c, vec3 step) {
  vec3 next = c + step;
  vec3 square = c * c, next_square = next * next;
  vec3 square_step = step * (2.0 * c + step);  // next_square - square
  vec3 f = sqrt(vec3(1.0) - square.yzx / 2.0 - square.zxy / 2.0 + square.yzx * square.zxy / 3.0);
  vec3 f_next = sqrt(vec3(1.0) - next_square.yzx / 2.0 - next_square.zxy / 2.0 + next_square.yzx * next_square.zxy / 3.0);
  vec3 f_square_step = -square_step.yzx / 2.0 - square_step.zxy / 2.0 +
                       (square_step.yzx * next_square.zxy + square.yzx * square_step.zxy) / 3.0;
  return step * f_next + c * f_square_step / (f_next + f);
}
