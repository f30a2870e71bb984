// Tree placement: rules, spacing, density, ground contact, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "relief/core/error.hpp"
#include "relief/vegetation/placement.hpp"

namespace relief::vegetation {
namespace {

const noise::WorldWindow window{0.0f, 0.0f, 1000.0f};

// A slope rising east out of the sea, with ridges running east-west: altitude, slope and water vary.
double terrain(double x, double z) {
  return -50.0 + 0.5 * x + 40.0 * std::sin(z / 30.0);
}

HeightField heights_of(double (*f)(double, double)) {
  HeightField field(513, 513);
  for (int j = 0; j < 513; ++j)
    for (int i = 0; i < 513; ++i)
      field.at(i, j) = static_cast<float>(f(i * 1000.0 / 512.0, j * 1000.0 / 512.0));
  return field;
}

PlacementSettings two_species() {
  PlacementSettings settings;
  settings.spacing = 3.0;
  settings.species = {{"broadleaf", 0.0, 200.0, 30.0, 80.0, 1.0}, {"conifer", 150.0, 400.0, 40.0, 80.0, 1.0}};
  settings.moisture.amplitude = 0.0f;
  return settings;
}

TEST(Placement, TreesKeepTheirRulesTheirDistanceAndStandOnTheGround) {
  const HeightField heights = heights_of(terrain);
  const Ground ground(heights, window);
  const PlacementSettings settings = two_species();
  const std::vector<TreeInstance> trees = place_trees(ground, settings, 0.0, 0.0, 1000.0);
  ASSERT_GT(trees.size(), 1000u);
  int per_species[2] = {0, 0};
  for (const TreeInstance& tree : trees) {
    const SpeciesRule& rule = settings.species[static_cast<std::size_t>(tree.species)];
    ASSERT_GE(tree.y, settings.sea_level) << "a tree under water";
    ASSERT_GE(tree.y, rule.min_altitude);
    ASSERT_LE(tree.y, rule.max_altitude) << "a tree above its altitude limit";
    ASSERT_LE(ground.slope_deg(tree.x, tree.z), rule.max_slope_deg) << "a tree on a slope too steep";
    // The base on the terrain: the height map's value there, within what bilinear sampling of the
    // 1.95 m grid leaves of this terrain (spacing^2 / 8 * curvature 40 / 30^2: 2.1 cm).
    ASSERT_NEAR(tree.y, terrain(tree.x, tree.z), 0.022);
    ++per_species[tree.species];
  }
  EXPECT_GT(per_species[0], 100);
  EXPECT_GT(per_species[1], 100);
  // The slopes beyond the limits exist on this terrain: the rules really removed trees there.
  int steep = 0;
  for (double z = 0.0; z < 1000.0; z += 1.0) steep += ground.slope_deg(300.0, z) > 40.0;
  EXPECT_GT(steep, 100);
  // No two trees closer than the spacing.
  std::vector<TreeInstance> sorted = trees;
  std::sort(sorted.begin(), sorted.end(),
            [](const TreeInstance& a, const TreeInstance& b) { return a.x < b.x; });
  double closest = 1e9;
  for (std::size_t a = 0; a < sorted.size(); ++a)
    for (std::size_t b = a + 1; b < sorted.size() && sorted[b].x - sorted[a].x < settings.spacing; ++b)
      closest = std::min(closest, std::hypot(sorted[b].x - sorted[a].x, sorted[b].z - sorted[a].z));
  EXPECT_GE(closest, settings.spacing);
}

TEST(Placement, CountsFollowTheDensity) {
  const HeightField flat = heights_of([](double, double) { return 100.0; });
  const Ground ground(flat, window);
  PlacementSettings settings = two_species();
  settings.species = {{"any", -1e9, 1e9, 90.0, 50.0, 1.0}};
  settings.spacing = 2.0;
  const double count = static_cast<double>(place_trees(ground, settings, 0.0, 0.0, 1000.0).size());
  // 50 per hectare on 100 ha; the spacing rule drops a few per cent.
  EXPECT_GT(count, 0.90 * 5000.0);
  EXPECT_LT(count, 1.02 * 5000.0);
  settings.species[0].density = 100.0;
  const double doubled = static_cast<double>(place_trees(ground, settings, 0.0, 0.0, 1000.0).size());
  EXPECT_NEAR(doubled / count, 2.0, 0.15);
  // Moisture thins the forest where it is dry (its mean keeps about half).
  settings.moisture.amplitude = 0.8f;
  settings.moisture.frequency = 1.0f / 200.0f;
  const double moist = static_cast<double>(place_trees(ground, settings, 0.0, 0.0, 1000.0).size());
  EXPECT_LT(moist, 0.8 * doubled);
  EXPECT_GT(moist, 0.2 * doubled);
}

TEST(Placement, SquaresAgreeAtTheirBordersAndSeedsRepeat) {
  const HeightField heights = heights_of(terrain);
  const Ground ground(heights, window);
  const PlacementSettings settings = two_species();
  const std::vector<TreeInstance> whole = place_trees(ground, settings, 0.0, 0.0, 1000.0);
  std::vector<TreeInstance> quarters;
  for (double z : {0.0, 500.0})
    for (double x : {0.0, 500.0}) {
      const std::vector<TreeInstance> part = place_trees(ground, settings, x, z, 500.0);
      quarters.insert(quarters.end(), part.begin(), part.end());
    }
  auto key = [](const TreeInstance& t) { return std::pair(t.x, t.z); };
  auto by_place = [&](const TreeInstance& a, const TreeInstance& b) { return key(a) < key(b); };
  std::vector<TreeInstance> a = whole, b = quarters;
  std::sort(a.begin(), a.end(), by_place);
  std::sort(b.begin(), b.end(), by_place);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(key(a[k]), key(b[k]));
    EXPECT_EQ(a[k].species, b[k].species);
    EXPECT_EQ(a[k].scale, b[k].scale);
  }
  PlacementSettings other = settings;
  other.seed = 2;
  const std::vector<TreeInstance> again = place_trees(ground, settings, 0.0, 0.0, 1000.0);
  EXPECT_EQ(again.size(), whole.size());
  EXPECT_EQ(again.front().x, whole.front().x);
  EXPECT_NE(place_trees(ground, other, 0.0, 0.0, 1000.0).front().x, whole.front().x);
}

TEST(Placement, BadSettingsAreRefusedByName) {
  const HeightField flat = heights_of([](double, double) { return 0.0; });
  const Ground ground(flat, window);
  PlacementSettings settings = two_species();
  settings.spacing = 0.1;
  EXPECT_THROW(place_trees(ground, settings, 0, 0, 10), Error);
  settings = two_species();
  settings.species[1].density = -1.0;
  try {
    place_trees(ground, settings, 0, 0, 10);
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("species 'conifer': density -1"), std::string::npos)
        << error.what();
  }
  settings = two_species();
  settings.species.clear();
  EXPECT_THROW(place_trees(ground, settings, 0, 0, 10), Error);
}

}  // namespace
}  // namespace relief::vegetation
