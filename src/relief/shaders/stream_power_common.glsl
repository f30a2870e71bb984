// Shared by the stream-power passes (render/stream_power_gpu.cpp). Heights are double: the C++
// reference (terrain/stream_power.cpp) works in double, and its depression fill raises flats by 1e-9 of
// the height, below what a float can hold; in double every pass repeats the reference's arithmetic.
uniform ivec2 u_size;

// terrain/drainage_network.cpp's neighbour order: equal slopes go to the first.
const ivec2 neighbour_offset[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                           ivec2(-1, 1), ivec2(1, -1), ivec2(-1, -1));
// Neighbour k of a cell sees the cell as its neighbour opposite[k].
const uint opposite[8] = uint[8](1u, 0u, 3u, 2u, 7u, 6u, 5u, 4u);
// The receiver direction of an outlet (a border cell): itself.
const uint outlet = 8u;

// A list of cells with the indirect dispatch that gives each entry one invocation (work groups of 64):
// the fill's lists of cells to visit, and the levels of the outlet-first order (ranges of `order`).
// APPEND reserves an entry; the work group count grows with every 64th.
struct CellList {
  uint first;  // index of the first entry in its array (levels; 0 for the visit lists)
  uint count;
  uint groups;  // glDispatchComputeIndirect reads groups, one_y, one_z
  uint one_y;
  uint one_z;
  uint unused[3];
};
#define APPEND(list, at)                              \
  at = atomicAdd(list.count, 1u);                     \
  if ((at & 63u) == 0u) atomicAdd(list.groups, 1u)

ivec2 cell_position(uint c) {
  return ivec2(int(c % uint(u_size.x)), int(c / uint(u_size.x)));
}
uint cell_index(ivec2 p) {
  return uint(p.y * u_size.x + p.x);
}
bool on_border(ivec2 p) {
  return p.x == 0 || p.y == 0 || p.x == u_size.x - 1 || p.y == u_size.y - 1;
}
// The fill's rise above a level (fill_depressions): relative, at least 1e-9 m.
double rise_above(double h) {
  return max(1e-9LF, abs(h) * 1e-9LF);
}
double positive_infinity() {
  return packDouble2x32(uvec2(0u, 0x7ff00000u));
}
