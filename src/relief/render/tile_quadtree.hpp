#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <optional>
#include <unordered_map>
#include <vector>

namespace relief::render {

// The tiles of an endless terrain (issue 4, in progress): the world plane is cut into square tiles of
// size base_tile_size * 2^level metres, tile (x, z) of a level covering [x, x + 1) x [z, z + 1) of its
// size. Every tile is generated on the GPU as a height map of its own window, in world coordinates, so
// neighbours agree on their shared border exactly. This header holds the CPU side, without GL: which
// tiles a camera needs, and which of them the cache keeps.
struct TileKey {
  int level = 0;
  std::int64_t x = 0, z = 0;
  int face = 0;  // the planet's cube face (0 for the flat terrain); parents keep it

  bool operator==(const TileKey&) const = default;
  TileKey parent() const;
};

struct TileKeyHash {
  std::size_t operator()(const TileKey& key) const;
};

struct TileLayout {
  double base_tile_size = 256.0;  // metres of a level-0 tile
  int levels = 10;                // level 0 .. levels - 1; the coarsest tiles are base * 2^(levels - 1)
  int root_radius = 1;            // coarsest tiles on each side of the camera's
  double split_distance = 1.5;    // a tile splits while the camera is closer than this many of its sizes

  double tile_size(int level) const;
};

// The leaves of the quadtree around the camera: root tiles of the coarsest level in a square of
// (2 root_radius + 1)^2, each split into four while the camera (x, z in metres, double precision) is
// within split_distance tile sizes of it and it is above level 0. The leaves cover the root square
// exactly once, fine near the camera and coarse far away; nearest first.
std::vector<TileKey> select_tiles(const TileLayout& layout, double camera_x, double camera_z);

// A fixed number of tile slots (the memory budget: slots x samples^2 x 4 bytes on the GPU) with
// least-recently-used eviction. Each frame the renderer asks for the tiles it wants; the cache says
// which are ready and hands out at most `budget` slots for missing ones, coarse levels first (they are
// the fallback while finer tiles wait), never evicting a tile wanted in the same frame.
class TileCache {
 public:
  explicit TileCache(std::size_t capacity);

  struct Update {
    std::vector<std::pair<TileKey, std::size_t>> generate;  // tile and the slot to generate it into
    std::vector<TileKey> draw;  // for each wanted tile: itself if ready, else its nearest ready ancestor
  };
  // `wanted`: the leaves to draw (select_tiles). Their ancestors up to `top_level` are wanted too, as
  // fallbacks. A leaf with no ready ancestor yet is left out of `draw`.
  Update update(const std::vector<TileKey>& wanted, int top_level, std::size_t budget);
  // A generated tile becomes ready (call after its slot was filled).
  void mark_ready(const TileKey& key);

  std::optional<std::size_t> slot(const TileKey& key) const;
  bool ready(const TileKey& key) const;
  std::size_t size() const { return entries_.size(); }
  std::size_t capacity() const { return capacity_; }

 private:
  struct Entry {
    std::size_t slot;
    bool ready = false;
    std::uint64_t last_used = 0;
    std::list<TileKey>::iterator position;  // in use_order_
  };
  void touch(const TileKey& key, Entry& entry);

  std::size_t capacity_;
  std::uint64_t frame_ = 0;
  std::unordered_map<TileKey, Entry, TileKeyHash> entries_;
  std::list<TileKey> use_order_;  // least recently used first
  std::vector<std::size_t> free_slots_;
};

// Patch corners (4 per patch, GL_PATCHES order) of a tile in tile units: patches x patches over
// [0, 1]^2 and a ring of skirt patches one patch-width outside, which the evaluation shaders fold down
// the tile's edge.
std::vector<float> tile_patch_corners(int patches);

}  // namespace relief::render
