#include "relief/render/tile_quadtree.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"

namespace relief::render {

namespace {
// Floor division, so tile -1 holds the metres just below 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

double distance_to_tile(const TileLayout& layout, const TileKey& key, double x, double z) {
  const double size = layout.tile_size(key.level);
  const double x0 = static_cast<double>(key.x) * size, z0 = static_cast<double>(key.z) * size;
  const double dx = std::max({x0 - x, 0.0, x - (x0 + size)});
  const double dz = std::max({z0 - z, 0.0, z - (z0 + size)});
  return std::sqrt(dx * dx + dz * dz);
}
}  // namespace

TileKey TileKey::parent() const {
  return {level + 1, floor_div(x, 2), floor_div(z, 2), face};
}

std::size_t TileKeyHash::operator()(const TileKey& key) const {
  std::uint32_t h =
      hash_u32(static_cast<std::uint32_t>(key.level) | (static_cast<std::uint32_t>(key.face) << 8));
  for (std::int64_t v : {key.x, key.z}) {
    const auto u = static_cast<std::uint64_t>(v);
    h = hash_combine(hash_combine(h, static_cast<std::uint32_t>(u)), static_cast<std::uint32_t>(u >> 32));
  }
  return h;
}

double TileLayout::tile_size(int level) const {
  return std::ldexp(base_tile_size, level);
}

std::vector<TileKey> select_tiles(const TileLayout& layout, double camera_x, double camera_z) {
  if (layout.levels < 1 || layout.levels > 30 || !(layout.base_tile_size > 0.0) || layout.root_radius < 0) {
    throw Error("tile layout out of range: levels " + std::to_string(layout.levels) + ", base tile size " +
                std::to_string(layout.base_tile_size) + ", root radius " +
                std::to_string(layout.root_radius));
  }
  const int top = layout.levels - 1;
  const double root_size = layout.tile_size(top);
  const auto cx = static_cast<std::int64_t>(std::floor(camera_x / root_size));
  const auto cz = static_cast<std::int64_t>(std::floor(camera_z / root_size));
  std::vector<TileKey> leaves;
  std::function<void(const TileKey&)> visit = [&](const TileKey& key) {
    const bool split = key.level > 0 && distance_to_tile(layout, key, camera_x, camera_z) <
                                            layout.split_distance * layout.tile_size(key.level);
    if (!split) {
      leaves.push_back(key);
      return;
    }
    for (int k = 0; k < 4; ++k) visit({key.level - 1, key.x * 2 + (k & 1), key.z * 2 + (k >> 1)});
  };
  for (std::int64_t dz = -layout.root_radius; dz <= layout.root_radius; ++dz)
    for (std::int64_t dx = -layout.root_radius; dx <= layout.root_radius; ++dx)
      visit({top, cx + dx, cz + dz});
  std::stable_sort(leaves.begin(), leaves.end(), [&](const TileKey& a, const TileKey& b) {
    return distance_to_tile(layout, a, camera_x, camera_z) < distance_to_tile(layout, b, camera_x, camera_z);
  });
  return leaves;
}

TileCache::TileCache(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw Error("a tile cache needs at least one slot");
  for (std::size_t slot = capacity; slot-- > 0;) free_slots_.push_back(slot);
}

void TileCache::touch(const TileKey& key, Entry& entry) {
  entry.last_used = frame_;
  use_order_.erase(entry.position);
  entry.position = use_order_.insert(use_order_.end(), key);
}

TileCache::Update TileCache::update(const std::vector<TileKey>& wanted, int top_level, std::size_t budget) {
  ++frame_;
  // The leaves and every ancestor up to the top level: a missing fine tile is drawn from its nearest
  // ready ancestor meanwhile, so ancestors are kept and generated first (coarsest first below).
  std::vector<TileKey> needed;
  std::unordered_map<TileKey, bool, TileKeyHash> seen;
  for (const TileKey& leaf : wanted) {
    for (TileKey key = leaf; key.level <= top_level; key = key.parent()) {
      if (!seen.emplace(key, true).second) break;  // its ancestors are in already
      needed.push_back(key);
    }
  }
  std::stable_sort(needed.begin(), needed.end(),
                   [](const TileKey& a, const TileKey& b) { return a.level > b.level; });

  Update update;
  for (const TileKey& key : needed) {
    auto found = entries_.find(key);
    if (found != entries_.end()) {
      touch(key, found->second);
      continue;
    }
    if (update.generate.size() >= budget) continue;
    std::size_t slot = 0;
    if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.pop_back();
    } else {
      // The least recently used tile not wanted this frame gives up its slot.
      const TileKey victim = use_order_.front();
      Entry& entry = entries_.at(victim);
      if (entry.last_used == frame_) continue;  // everything cached is in use: the budget is too small
      slot = entry.slot;
      use_order_.pop_front();
      entries_.erase(victim);
    }
    Entry entry{slot, false, frame_, use_order_.insert(use_order_.end(), key)};
    entries_.emplace(key, entry);
    update.generate.emplace_back(key, slot);
  }
  // Each leaf drawn as itself when ready, else as its nearest ready ancestor; an ancestor drawn in place
  // of a leaf replaces its whole subtree (no ready descendant of it is drawn too, or the two would
  // overlap and fight in depth).
  std::unordered_map<TileKey, bool, TileKeyHash> chosen;
  for (const TileKey& leaf : wanted) {
    TileKey key = leaf;
    while (!ready(key) && key.level < top_level) key = key.parent();
    if (ready(key)) chosen.emplace(key, true);
  }
  for (const TileKey& leaf : wanted) {
    TileKey key = leaf;
    while (!ready(key) && key.level < top_level) key = key.parent();
    if (!ready(key)) continue;
    bool covered = false;
    for (TileKey above = key; above.level < top_level && !covered;) {
      above = above.parent();
      covered = chosen.count(above) > 0;
    }
    if (!covered && std::find(update.draw.begin(), update.draw.end(), key) == update.draw.end())
      update.draw.push_back(key);
  }
  return update;
}

void TileCache::mark_ready(const TileKey& key) {
  auto found = entries_.find(key);
  if (found == entries_.end()) throw Error("mark_ready: the tile is not in the cache");
  found->second.ready = true;
}

std::optional<std::size_t> TileCache::slot(const TileKey& key) const {
  auto found = entries_.find(key);
  if (found == entries_.end()) return std::nullopt;
  return found->second.slot;
}

bool TileCache::ready(const TileKey& key) const {
  auto found = entries_.find(key);
  return found != entries_.end() && found->second.ready;
}

// Patch corners in tile units: P x P patches over [0, 1]^2 and a ring of skirt patches one patch-width
// outside it (tile.tese.glsl folds them down the edge).
std::vector<float> tile_patch_corners(int patches) {
  std::vector<float> corners;
  const float step = 1.0f / static_cast<float>(patches);
  for (int j = -1; j <= patches; ++j) {
    for (int i = -1; i <= patches; ++i) {
      const bool inside = i >= 0 && j >= 0 && i < patches && j < patches;
      const bool ring = !inside && i >= -1 && j >= -1 && i <= patches && j <= patches;
      if (!inside && !ring) continue;
      const float u0 = static_cast<float>(i) * step, v0 = static_cast<float>(j) * step;
      const float u1 = i + 1 == patches ? 1.0f : static_cast<float>(i + 1) * step;
      const float v1 = j + 1 == patches ? 1.0f : static_cast<float>(j + 1) * step;
      for (float value : {u0, v0, u1, v0, u1, v1, u0, v1}) corners.push_back(value);
    }
  }
  return corners;
}
}  // namespace relief::render
