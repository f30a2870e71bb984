#version 450 core
// One pass of the depression fill over a list of 8 x 8 tiles: Planchon & Darboux (2001) iterated to the
// fixed point
//   W_c = max(h_c, min over the 8 neighbours n of W_n + rise(W_n)),
// which is unique (and where no two spill paths tie within the rise it is the reference's priority
// flood bit for bit). One invocation runs a tile: Gauss-Seidel sweeps in four alternating orders over
// its cells, with its one-cell halo held at `before`, until a sweep changes nothing (or a few sweeps
// have run); the pass writes `after`. Every schedule of such updates from above ends at the same fixed
// point, and this one is the same on every run. A tile that changed queues itself (so that the next
// pass writes its values into the other buffer: the buffers differ only in tiles the last pass changed)
// and the neighbour tiles its edge cells can now lower. Sequential sweeps in one invocation, not cells
// in parallel with barriers: llvmpipe pays about a microsecond for each barrier.
layout(local_size_x = 16) in;
#include "stream_power_common.glsl"
layout(std430, binding = 0) readonly buffer Heights { double heights[]; };
layout(std430, binding = 1) readonly buffer Before { double before[]; };
layout(std430, binding = 2) writeonly buffer After { double after[]; };
layout(std430, binding = 9) readonly buffer Visit { uint visit[]; };  // tiles to run this pass
layout(std430, binding = 10) writeonly buffer VisitNext { uint visit_next[]; };
layout(std430, binding = 11) buffer Queued { uint queued[]; };  // the last pass each tile was queued for
layout(std430, binding = 12) buffer Control { uint no_receiver; uint unused[7]; CellList visits[]; };
uniform uint u_pass;    // counts up over the whole run, so `queued` never needs clearing
uniform uint u_slot;    // this pass's list in `visits`; the next pass's is the one after
uniform ivec2 u_tiles;  // tiles per row and column

const int max_sweeps = 8;

bool inside(ivec2 q) {
  return q.x >= 0 && q.y >= 0 && q.x < u_size.x && q.y < u_size.y;
}

void queue_tile(ivec2 t) {
  if (t.x < 0 || t.y < 0 || t.x >= u_tiles.x || t.y >= u_tiles.y) return;
  uint tile = uint(t.y * u_tiles.x + t.x);
  if (atomicMax(queued[tile], u_pass + 1u) < u_pass + 1u) {
    uint at = atomicAdd(visits[u_slot + 1u].count, 1u);
    if ((at & 15u) == 0u) atomicAdd(visits[u_slot + 1u].groups, 1u);  // 16 tiles a work group
    visit_next[at] = tile;
  }
}

void main() {
  if (gl_GlobalInvocationID.x >= visits[u_slot].count) return;
  uint tile = visit[gl_GlobalInvocationID.x];
  ivec2 tile_xy = ivec2(int(tile % uint(u_tiles.x)), int(tile / uint(u_tiles.x)));
  ivec2 origin = tile_xy * 8;
  double level[100];  // W of the tile, (x + 1, y + 1), and its halo
  double ground[64];
  uvec2 fixed_cell = uvec2(0u);  // bit k of cell (k % 8, k / 8) over two words: outlets and off the map
  for (int k = 0; k < 100; ++k) {
    ivec2 q = origin + ivec2(k % 10, k / 10) - 1;
    level[k] = inside(q) ? before[cell_index(q)] : positive_infinity();
  }
  for (int k = 0; k < 64; ++k) {
    ivec2 p = origin + ivec2(k % 8, k / 8);
    ground[k] = inside(p) ? heights[cell_index(p)] : 0.0LF;
    if (!inside(p) || is_outlet(p, ground[k])) fixed_cell[k >> 5] |= 1u << uint(k & 31);
  }
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool changed = false;
    for (int step = 0; step < 64; ++step) {
      // Orders: rows down and across to the right, then up and to the left, then down and left, up
      // and right, so a path in any direction crosses the tile within a few sweeps.
      int x = step % 8, y = step / 8;
      if ((sweep & 1) == 1) y = 7 - y;
      if (((sweep + 1) & 2) == 2) x = 7 - x;
      int k = y * 8 + x;
      if ((fixed_cell[k >> 5] & (1u << uint(k & 31))) != 0u) continue;
      precise double lowest = positive_infinity();
      for (int n = 0; n < 8; ++n) {
        ivec2 q = ivec2(x, y) + 1 + neighbour_offset[n];
        double neighbour = level[q.y * 10 + q.x];
        precise double spill = neighbour + rise_above(neighbour);
        lowest = min(lowest, spill);
      }
      double value = max(ground[k], lowest);
      if (value != level[(y + 1) * 10 + x + 1]) {
        level[(y + 1) * 10 + x + 1] = value;
        changed = true;
      }
    }
    if (!changed) break;
  }
  bool tile_changed = false;
  uint lower_tiles = 0u;  // bit (dy + 1) * 3 + dx + 1: the neighbour tile (dx, dy) can be lowered
  for (int k = 0; k < 64; ++k) {
    ivec2 own = ivec2(k % 8, k / 8);
    ivec2 p = origin + own;
    if (!inside(p)) continue;
    uint c = cell_index(p);
    double value = level[(own.y + 1) * 10 + own.x + 1];
    after[c] = value;
    if (value == before[c]) continue;
    tile_changed = true;
    if (own.x != 0 && own.y != 0 && own.x != 7 && own.y != 7) continue;
    // A neighbour outside the tile changes only if this cell now offers it a spill below its level (and
    // its ground lets it go lower); one consistent with the old values stays consistent otherwise.
    precise double offer = value + rise_above(value);
    for (int n = 0; n < 8; ++n) {
      ivec2 q = own + neighbour_offset[n];
      if (q.x >= 0 && q.y >= 0 && q.x < 8 && q.y < 8) continue;
      ivec2 global_q = origin + q;
      if (!inside(global_q)) continue;
      double neighbour_ground = heights[cell_index(global_q)];
      if (is_outlet(global_q, neighbour_ground) || max(neighbour_ground, offer) >= level[(q.y + 1) * 10 + q.x + 1])
        continue;
      ivec2 direction = ivec2(q.x < 0 ? -1 : q.x >= 8 ? 1 : 0, q.y < 0 ? -1 : q.y >= 8 ? 1 : 0);
      lower_tiles |= 1u << uint((direction.y + 1) * 3 + direction.x + 1);
    }
  }
  if (!tile_changed) return;
  queue_tile(tile_xy);
  for (int k = 0; k < 9; ++k)
    if ((lower_tiles & (1u << uint(k))) != 0u) queue_tile(tile_xy + ivec2(k % 3 - 1, k / 3 - 1));
}
