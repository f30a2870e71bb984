#version 450 core
// Hydraulic erosion, pass 1: each cell's outflow flux through its eight pipes, accelerated by the head
// to each neighbour, slowed by bed friction, scaled so the cell loses no more water than it holds.
#include "hydraulic_common.glsl"

float pipe_flux(int k, ivec2 p, uint c, uint count, float dt, float depth, float surface, float film,
                float rain_dt, float source_dt) {
  ivec2 n = p + OFFSET[k];
  precise float head;
  if (inside(n)) {
    uint nc = cell(n);
    head = surface - (bed[nc] + arrived(nc, rain_dt, source_dt));
  } else {
#ifdef RELIEF_CLOSED_BOUNDARY
    return 0.0;
#else
    head = surface - beyond(n);  // dry ground
#endif
  }
  precise float previous = flux[uint(k) * count + c];
  precise float pushed = max(0.0, previous + dt * (u_conductance[k] * depth * head));
  precise float damped = pushed / (1.0 + dt * (u_friction[k] * previous / film));
  return damped;
}

float scale_flux(float f, float scale) {
  precise float scaled = f * scale;
  return scaled;
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (!inside(p)) return;
  uint c = cell(p);
  uint count = cell_count();
  precise float dt = time_step();
  if (c == 0u) {
    signal_bits[1 - u_parity] = 0u;  // pass 2 fills it; this pass and the step before read the other
    time_steps[u_step] = dt;
  }
  precise float rain_dt = dt * u_rain;
  precise float source_dt = dt * u_source_rate;
  precise float depth = arrived(c, rain_dt, source_dt);
  precise float surface = bed[c] + depth;
  precise float film = max(depth, FILM_DEPTH) * max(depth, FILM_DEPTH);
  precise float f[8];
#define RELIEF_PIPE(k) f[k] = pipe_flux(k, p, c, count, dt, depth, surface, film, rain_dt, source_dt);
  RELIEF_EACH_PIPE(RELIEF_PIPE)
#undef RELIEF_PIPE
  precise float total = RELIEF_SUM8(f) * dt;
  precise float limit = depth * u_cell_area;
  precise float scale = total > limit ? limit / total : 1.0;
#define RELIEF_PIPE(k) flux[uint(k) * count + c] = scale_flux(f[k], scale);
  RELIEF_EACH_PIPE(RELIEF_PIPE)
#undef RELIEF_PIPE
}
