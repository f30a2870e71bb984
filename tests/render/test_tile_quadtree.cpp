// The CPU side of the endless terrain's tiles: selection around the camera and the bounded cache.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "relief/render/tile_quadtree.hpp"

using namespace relief::render;

namespace {
// The area of the level-0 cells covered by a tile.
std::int64_t cells(const TileKey& key) {
  return std::int64_t(1) << (2 * key.level);
}
}  // namespace

// The leaves cover the root square exactly once: as many level-0 cells as the square holds, and no
// level-0 cell under two leaves (checked on a small layout, cell by cell).
TEST(TileQuadtree, LeavesPartitionTheRootSquare) {
  TileLayout layout;
  layout.levels = 5;
  layout.root_radius = 1;
  for (const auto& [x, z] : {std::pair{0.0, 0.0}, std::pair{1234.5, -987.25}, std::pair{-1e6, 3.3e6}}) {
    const std::vector<TileKey> leaves = select_tiles(layout, x, z);
    std::int64_t total = 0;
    std::set<std::pair<std::int64_t, std::int64_t>> covered;
    for (const TileKey& leaf : leaves) {
      total += cells(leaf);
      const std::int64_t side = std::int64_t(1) << leaf.level;
      for (std::int64_t i = 0; i < side; ++i)
        for (std::int64_t j = 0; j < side; ++j)
          EXPECT_TRUE(covered.insert({leaf.x * side + i, leaf.z * side + j}).second) << "overlap";
    }
    const std::int64_t root_side = 3 * (std::int64_t(1) << (layout.levels - 1));
    EXPECT_EQ(total, root_side * root_side);
  }
}

// Fine near the camera, coarse far away, a bounded count, nearest first.
TEST(TileQuadtree, DetailFollowsTheCamera) {
  const TileLayout layout;  // 256 m tiles, 10 levels
  const double x = 5000.3, z = -1234.7;
  const std::vector<TileKey> leaves = select_tiles(layout, x, z);
  ASSERT_FALSE(leaves.empty());
  EXPECT_EQ(leaves.front().level, 0);  // the camera's own tile is the finest
  const double size = layout.tile_size(0);
  EXPECT_EQ(leaves.front().x, std::int64_t(std::floor(x / size)));
  EXPECT_EQ(leaves.front().z, std::int64_t(std::floor(z / size)));
  // A leaf of level L lies in a split parent, within split * 2s of the camera (s its size), so inside
  // the square of half-side (2 split + 2) s around it: at most (2 (2 split + 2) + 1)^2 leaves per level.
  const auto ring = std::size_t(std::ceil(2.0 * (2.0 * layout.split_distance + 2.0) + 1.0));
  EXPECT_LE(leaves.size(), ring * ring * std::size_t(layout.levels));
  RecordProperty("leaves", std::to_string(leaves.size()));
  for (const TileKey& leaf : leaves) {
    // A leaf above level 0 is at least split_distance of its sizes away.
    if (leaf.level == 0) continue;
    const double s = layout.tile_size(leaf.level);
    const double dx = std::max({double(leaf.x) * s - x, 0.0, x - double(leaf.x + 1) * s});
    const double dz = std::max({double(leaf.z) * s - z, 0.0, z - double(leaf.z + 1) * s});
    EXPECT_GE(std::hypot(dx, dz), layout.split_distance * s);
  }
}

TEST(TileCache, GeneratesWithinTheBudgetCoarseFirstAndDrawsAncestorsMeanwhile) {
  const TileLayout layout;
  TileCache cache(2048);
  const std::vector<TileKey> leaves = select_tiles(layout, 100.0, 100.0);
  TileCache::Update first = cache.update(leaves, layout.levels - 1, 8);
  ASSERT_EQ(first.generate.size(), 8u);
  for (std::size_t i = 1; i < first.generate.size(); ++i)
    EXPECT_GE(first.generate[i - 1].first.level, first.generate[i].first.level);
  EXPECT_TRUE(first.draw.empty());  // nothing ready yet
  for (const auto& [key, slot] : first.generate) cache.mark_ready(key);
  const TileCache::Update second = cache.update(leaves, layout.levels - 1, 8);
  EXPECT_FALSE(second.draw.empty());  // the roots stand in for their missing descendants
  for (const TileKey& key : second.draw) EXPECT_TRUE(cache.ready(key));
  // Filled up over frames, every leaf is drawn as itself.
  for (int frame = 0; frame < 200; ++frame) {
    const TileCache::Update u = cache.update(leaves, layout.levels - 1, 8);
    for (const auto& [key, slot] : u.generate) cache.mark_ready(key);
  }
  const TileCache::Update full = cache.update(leaves, layout.levels - 1, 8);
  EXPECT_TRUE(full.generate.empty());
  EXPECT_EQ(full.draw.size(), leaves.size());
}

// A scripted flight of 1000 frames across 100 km: the cache never holds more than its capacity, never
// generates more than the budget in a frame, and slots are reused (least recently used first).
TEST(TileCache, StaysWithinItsBudgetOnALongFlight) {
  const TileLayout layout;
  const std::size_t capacity = 600, budget = 6;
  TileCache cache(capacity);
  std::set<std::size_t> slots_seen;
  std::size_t generated = 0, largest_draw = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    const double x = frame * 100.0, z = 3000.0 * std::sin(frame * 0.01);
    const TileCache::Update u = cache.update(select_tiles(layout, x, z), layout.levels - 1, budget);
    ASSERT_LE(u.generate.size(), budget);
    for (const auto& [key, slot] : u.generate) {
      ASSERT_LT(slot, capacity);
      slots_seen.insert(slot);
      cache.mark_ready(key);
    }
    generated += u.generate.size();
    largest_draw = std::max(largest_draw, u.draw.size());
    ASSERT_LE(cache.size(), capacity);
  }
  EXPECT_GT(generated, capacity);  // the flight needed more tiles than fit: eviction happened
  EXPECT_LE(slots_seen.size(), capacity);
  EXPECT_GT(largest_draw, 0u);
  RecordProperty("tiles_generated", std::to_string(generated));
}
