#version 450 core
// The transmittance table of atmosphere.glsl: for each (r, mu) of Bruneton & Neyret's mapping, the
// optical depth to the top of the air integrated in 40 steps, as exp(-depth).
#define RELIEF_ATMOSPHERE_TABLES_ONLY 1
#include "atmosphere.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = 0) writeonly uniform image2D u_table;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= transmittance_size.x || texel.y >= transmittance_size.y) return;
  vec2 texels = vec2(transmittance_size);
  float x_mu = float(texel.x) / (texels.x - 1.0);  // texel centres hold the ends: transmittance_uv
  float x_r = float(texel.y) / (texels.y - 1.0);
  float rb = frame.bottom_radius, rt = frame.top_radius;
  float H = sqrt(rt * rt - rb * rb);
  float rho = H * x_r;
  float r = sqrt(rho * rho + rb * rb);
  float d_min = rt - r, d_max = rho + H;
  float d = d_min + x_mu * (d_max - d_min);
  float mu = d == 0.0 ? 1.0 : clamp((H * H - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
  const int steps = 40;
  float step_length = distance_to_sphere(r, mu, rt, true) / float(steps);
  vec3 depth = vec3(0.0);
  for (int i = 0; i < steps; ++i) {
    float t = (float(i) + 0.5) * step_length;
    float radius = sqrt(t * t + 2.0 * r * mu * t + r * r);
    depth += medium_at(radius - rb).extinction * step_length;
  }
  imageStore(u_table, texel, vec4(exp(-depth), 1.0));
}
