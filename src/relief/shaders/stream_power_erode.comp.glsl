#version 450 core
// The implicit stream-power solve (Braun & Willett 2013) for the cells of one level, whose receivers
// (the level before) are final: the reference's update, in the same double operations. SLOPE_EXPONENT
// picks the solver at compile time: 1 the closed form, 2 Newton with drop * drop, 0 Newton with pow;
// SLOPE_LIMIT 1 caps the drop to the receiver at the slope limit (threshold hillslopes).
layout(local_size_x = 64) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) buffer Heights { double heights[]; };
layout(std430, binding = 3) readonly buffer Rate { double rate[]; };           // uplift, m/yr
layout(std430, binding = 5) readonly buffer Receiver { uint receiver_direction[]; };
layout(std430, binding = 6) readonly buffer Area { uint area_cells[]; };
layout(std430, binding = 7) readonly buffer Order { uint order[]; };
layout(std430, binding = 8) readonly buffer Levels { CellList levels[]; };
// (cells dx dz - own area excess)^m by drainage area in cells, as the reference evaluates it
layout(std430, binding = 13) readonly buffer AreaPower { double area_power[]; };
uniform uint u_level;
uniform double u_time_step;
uniform double u_erodibility_time;  // K dt
uniform double u_distance_power[8];  // distance to neighbour k to the power n
uniform double u_slope_exponent;
#if SLOPE_LIMIT == 1
uniform double u_max_drop[8];  // tan(slope limit) times the distance to neighbour k
#endif

#if SLOPE_EXPONENT == 0
// x^y for x > 0 as exp(y log x), in double: GLSL has no double pow. Both within a few ulps, which the
// Newton iteration below does not amplify.
double log_positive(double x) {
  int e;
  double m = frexp(x, e);  // x = m 2^e, m in [0.5, 1)
  if (m < 0.70710678118654752LF) {
    m *= 2.0LF;
    e -= 1;
  }
  // log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| < 0.172: the odd series to s^25 is below an ulp.
  precise double s = (m - 1.0LF) / (m + 1.0LF);
  precise double s2 = s * s;
  precise double series = 1.0LF / 25.0LF;
  for (int k = 23; k >= 1; k -= 2) series = series * s2 + 1.0LF / double(k);
  precise double ln2_high = 0.693147180369123816490LF;   // 32 bits: e ln2_high is exact
  precise double ln2_low = 1.90821492927058770002e-10LF;
  return double(e) * ln2_high + (2.0LF * s * series + double(e) * ln2_low);
}
double exp_of(double y) {
  precise double k = floor(y * 1.44269504088896340736LF + 0.5LF);
  precise double ln2_high = 0.693147180369123816490LF;
  precise double ln2_low = 1.90821492927058770002e-10LF;
  precise double r = (y - k * ln2_high) - k * ln2_low;  // |r| <= 0.35
  precise double sum = 1.0LF;
  for (int t = 20; t >= 1; --t) sum = 1.0LF + sum * r / double(t);
  return ldexp(sum, int(k));
}
double power(double x, double y) {
  return exp_of(y * log_positive(x));
}
#endif

void main() {
  if (gl_GlobalInvocationID.x >= levels[u_level].count) return;
  uint c = order[levels[u_level].first + gl_GlobalInvocationID.x];
  uint direction = receiver_direction[c];
  uint r = cell_index(cell_position(c) + neighbour_offset[direction]);
  precise double lift = rate[c] * u_time_step;
  precise double raised = heights[c] + lift;
  precise double f = u_erodibility_time * area_power[area_cells[c]] / u_distance_power[direction];
  double base = heights[r];
  double x = raised;
  if (raised > base) {
#if SLOPE_EXPONENT == 1
    precise double solved = (raised + f * base) / (1.0LF + f);
    x = solved;
#else
    // x - raised + f (x - base)^n = 0 has one root in (base, raised]: Newton from above stays there.
    for (int iteration = 0; iteration < 50; ++iteration) {
      precise double drop = x - base;
#if SLOPE_EXPONENT == 2
      precise double drop_n = drop * drop;
      precise double drop_n1 = drop;
#else
      precise double drop_n = power(drop, u_slope_exponent);
      precise double drop_n1 = power(drop, u_slope_exponent - 1.0LF);
#endif
      precise double g = x - raised + f * drop_n;
      precise double dg = 1.0LF + u_slope_exponent * f * drop_n1;
      precise double next = x - g / dg;
      if (next <= base) next = 0.5LF * (x + base);  // n < 1 can overshoot: stay above the receiver
      if (abs(next - x) <= 1e-12LF * max(1.0LF, abs(x))) {
        x = next;
        break;
      }
      x = next;
    }
#endif
#if SLOPE_LIMIT == 1
    x = min(x, base + u_max_drop[direction]);
#endif
  }
  heights[c] = x;
}
