// Shared by the three passes of hydraulic erosion (render/hydraulic_gpu.cpp). Every float operation
// repeats terrain/hydraulic.cpp one for one; `precise` keeps the compiler from fusing multiply-adds or
// reassociating, so GPU and CPU runs agree to the bit where the hardware rounds as IEEE says.

layout(local_size_x = 64, local_size_y = 1) in;

layout(std430, binding = 0) buffer Bed { float bed[]; };  // read by every pass
layout(std430, binding = 1) buffer BedNext { float bed_next[]; };  // written by the water pass
layout(std430, binding = 2) buffer Water { float water[]; };
layout(std430, binding = 3) buffer Suspended { float suspended[]; };
layout(std430, binding = 4) buffer Flux { float flux[]; };  // planar: pipe k of cell c at k * count + c
layout(std430, binding = 5) buffer Ratio { float ratio[]; };  // sediment per m³/s of outflow
layout(std430, binding = 6) buffer Wetness { float wetness_sum[]; };
// The fastest signal of a step as uint bits (non-negative floats order as their bits do, so atomicMax
// gives the same maximum in any thread order), two slots taking turns; and each step's dt.
layout(std430, binding = 7) buffer Control {
  uint signal_bits[2];
  float time_steps[];
};
layout(std430, binding = 8) readonly buffer InitialBed { float initial_bed[]; };  // for the edge

uniform ivec2 u_size;
uniform int u_step;
uniform int u_parity;  // the slot holding the previous step's signal
uniform float u_rain;  // m/s this step
uniform float u_source_rate;
uniform int u_source_cell;
uniform float u_cell_area, u_inv_cell_area;
uniform float u_conductance[8];
uniform float u_friction[8];
uniform float u_direction_x, u_direction_z;
uniform float u_half_min_length, u_min_signal, u_wave_coefficient;
uniform float u_inv_two_dx, u_inv_two_dz, u_dx, u_dz;
uniform float u_evaporation, u_capacity, u_capacity_depth, u_inv_capacity_depth, u_dissolving, u_deposition;

const float FILM_DEPTH = 1e-3;  // hydraulic::film_depth
const ivec2 OFFSET[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                 ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1));

// Spelled out rather than looped, so every pipe index is a constant and the arrays stay in registers
// (llvmpipe keeps a dynamically indexed array in memory).
#define RELIEF_EACH_PIPE(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7)
#define RELIEF_SUM8(v) (((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7])))

uint cell_count() { return uint(u_size.x) * uint(u_size.y); }
uint cell(ivec2 p) { return uint(p.y) * uint(u_size.x) + uint(p.x); }
bool inside(ivec2 p) { return p.x >= 0 && p.y >= 0 && p.x < u_size.x && p.y < u_size.y; }

// The ground at p just beyond the edge: the nearest edge sample plus the step the initial terrain makes
// there, reflected (rows and columns extend; a corner's diagonal extends the diagonal). The initial step:
// extrapolating the eroded edge would steepen the outflow as it cuts and dig a canyon along the border.
float beyond(ivec2 p) {
  ivec2 edge = clamp(p, ivec2(0), u_size - 1);
  precise float extended = bed[cell(edge)] + (initial_bed[cell(edge)] - initial_bed[cell(2 * edge - p)]);
  return extended;
}

float time_step() {
  precise float dt = u_half_min_length / max(uintBitsToFloat(signal_bits[u_parity]), u_min_signal);
  return dt;
}

// The water a cell holds once this step's rain and source arrived.
float arrived(uint c, float rain_dt, float source_dt) {
  precise float d = water[c] + rain_dt;
  if (int(c) == u_source_cell) d = d + source_dt;
  return d;
}
