// Shared by the stream-power passes (render/stream_power_gpu.cpp). Heights are double: the C++
// reference (terrain/stream_power.cpp) works in double, and its depression fill raises flats by 1e-9 of
// the height, below what a float can hold; in double every pass repeats the reference's arithmetic.
uniform ivec2 u_size;
uniform double u_sea_level;  // ground at or below it is base level, like the border

// terrain/drainage_network.cpp's neighbour order: equal slopes go to the first.
const ivec2 neighbour_offset[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                           ivec2(-1, 1), ivec2(1, -1), ivec2(-1, -1));
// Neighbour k of a cell sees the cell as its neighbour opposite[k].
const uint opposite[8] = uint[8](1u, 0u, 3u, 2u, 7u, 6u, 5u, 4u);
// The receiver direction of an outlet (the border, the sea): itself.
const uint outlet = 8u;

// A list of cells with the indirect dispatch that gives each entry one invocation (work groups of 64):
// the fill's lists of cells to visit, and the levels of the outlet-first order (ranges of `order`).
struct CellList {
  uint first;  // index of the first entry in its array (levels; 0 for the visit lists)
  uint count;
  uint groups;  // glDispatchComputeIndirect reads groups, one_y, one_z
  uint one_y;
  uint one_z;
  uint unused[3];
};

// Appending to a CellList a work group at a time: each invocation adds its entries to the group's
// count in shared memory, then one global atomic reserves the group's range and grows the dispatch by
// the work groups the new entries start (these sum to ceil(count / 64) in any order). A contended
// global atomic per entry costs more than the rest of a pass. Needs uniform control flow.
shared uint group_count;
shared uint group_base;
#define GROUP_APPEND_BEGIN()                 \
  if (gl_LocalInvocationIndex == 0u) group_count = 0u; \
  barrier()
// Reserves `n` entries for this invocation: they are group_base + local .. + n - 1 after the END.
#define GROUP_APPEND_RESERVE(n, local) local = atomicAdd(group_count, n)
#define GROUP_APPEND_END(list)                                                        \
  barrier();                                                                          \
  if (gl_LocalInvocationIndex == 0u && group_count > 0u) {                            \
    group_base = atomicAdd(list.count, group_count);                                  \
    uint started = (group_base + group_count + 63u) / 64u - (group_base + 63u) / 64u; \
    if (started > 0u) atomicAdd(list.groups, started);                                \
  }                                                                                   \
  barrier()

ivec2 cell_position(uint c) {
  return ivec2(int(c % uint(u_size.x)), int(c / uint(u_size.x)));
}
uint cell_index(ivec2 p) {
  return uint(p.y * u_size.x + p.x);
}
bool on_border(ivec2 p) {
  return p.x == 0 || p.y == 0 || p.x == u_size.x - 1 || p.y == u_size.y - 1;
}
// Base level: the border and the sea drain the map; they are neither filled, eroded nor diffused.
bool is_outlet(ivec2 p, double h) {
  return on_border(p) || h <= u_sea_level;
}
// The fill's rise above a level (fill_depressions): relative, at least 1e-9 m.
double rise_above(double h) {
  return max(1e-9LF, abs(h) * 1e-9LF);
}
double positive_infinity() {
  return packDouble2x32(uvec2(0u, 0x7ff00000u));
}
