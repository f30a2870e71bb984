#version 450 core
// Hydraulic erosion, pass 2: depth from the net flux, velocity from the flux through the cell, erosion or
// deposition towards the capacity, evaporation; the sediment ratio pass 3 moves the load with, and the
// fastest signal of the step for the next one's dt.
#include "hydraulic_common.glsl"

float ground(ivec2 p) { return inside(p) ? bed[cell(p)] : beyond(p); }

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (!inside(p)) return;
  uint c = cell(p);
  uint count = cell_count();
  precise float dt = time_step();
  precise float rain_dt = dt * u_rain;
  precise float source_dt = dt * u_source_rate;
  precise float depth = arrived(c, rain_dt, source_dt);
  precise float out_[8], in_[8], net[8];
#define RELIEF_PIPE(k)                                                           \
  out_[k] = flux[uint(k) * count + c];                                           \
  in_[k] = inside(p + OFFSET[k]) ? flux[uint(k ^ 1) * count + cell(p + OFFSET[k])] : 0.0; \
  net[k] = out_[k] - in_[k];
  RELIEF_EACH_PIPE(RELIEF_PIPE)
#undef RELIEF_PIPE
  precise float in_sum = RELIEF_SUM8(in_);
  precise float out_sum = RELIEF_SUM8(out_);
  precise float after = max(0.0, depth + (in_sum - out_sum) * dt * u_inv_cell_area);
  precise float mean = max(0.5 * (depth + after), FILM_DEPTH);
  precise float qx = 0.5 * ((net[0] - net[1]) + ((net[4] - net[7]) + (net[6] - net[5])) * u_direction_x);
  precise float qz = 0.5 * ((net[2] - net[3]) + ((net[4] - net[6]) + (net[7] - net[5])) * u_direction_z);
  precise float vx = qx / (u_dz * mean);
  precise float vz = qz / (u_dx * mean);
  precise float speed = sqrt(vx * vx + vz * vz);
  precise float signal = speed + u_wave_coefficient * sqrt(depth);

  float b = bed[c];
  precise float gx = (ground(p + ivec2(1, 0)) - ground(p - ivec2(1, 0))) * u_inv_two_dx;
  precise float gz = (ground(p + ivec2(0, 1)) - ground(p - ivec2(0, 1))) * u_inv_two_dz;
  precise float g2 = gx * gx + gz * gz;
  precise float sin_tilt = sqrt(g2 / (1.0 + g2));
  precise float capacity =
      u_capacity * sin_tilt * speed * (min(after, u_capacity_depth) * u_inv_capacity_depth);
  float load = suspended[c];
  precise float take = min(1.0, u_dissolving * dt);
  precise float drop = min(1.0, u_deposition * dt);
  precise float change = load < capacity ? take * (capacity - load) : -(drop * (load - capacity));
  precise float lowered = b - change;
  bed_next[c] = lowered;
  precise float carried = load + change;
  suspended[c] = carried;

  precise float keep = max(0.0, 1.0 - u_evaporation * dt);
  precise float left = after * keep;
  water[c] = left;
  precise float wet = wetness_sum[c] + left * dt;
  wetness_sum[c] = wet;
  precise float r = depth > 0.0 ? (carried * dt) / (depth * u_cell_area) : 0.0;
  ratio[c] = r;
  // The plain read only spares atomics once the maximum has grown (a stale value costs one more):
  // the result is the maximum in any order. A barrier and shared-memory reduction would cost more on
  // llvmpipe, which runs barriers as coroutine switches.
  uint bits = floatBitsToUint(signal);
  if (bits > signal_bits[1 - u_parity]) atomicMax(signal_bits[1 - u_parity], bits);
}
