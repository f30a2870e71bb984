// Trees on the terrain: placed on the drawn ground, drawn at three levels of detail, deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../gl/gl_test_environment.hpp"
#include "image_compare.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/horizon.hpp"

namespace relief {
namespace {

std::vector<vegetation::LSystem> two_species() {
  return {vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/scots-pine.lsys"),
          vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/dead-tree.lsys")};
}

TEST_F(GlTest, TreesStandOnTheDrawnGroundAtThreeLevelsOfDetail) {
  TerrainPreset preset;
  preset.heightmap_size = 513;
  preset.grid_size = 513;
  render::TerrainScene scene(shaders(), preset);
  render::Forest forest(shaders(), two_species());
  const HeightField heights = scene.generator().read_back();
  const vegetation::Ground ground(heights, preset.window);
  vegetation::PlacementSettings rules;
  rules.spacing = 4.0;
  rules.moisture.amplitude = 0.0f;
  rules.species = {{"Scots pine", 1.0, 1e9, 40.0, 60.0, 2.0}, {"Dead tree", 1.0, 1e9, 40.0, 60.0, 1.0}};
  const std::vector<vegetation::TreeInstance> trees = vegetation::place_trees(
      ground, rules, preset.window.origin_x, preset.window.origin_z, preset.window.extent);
  ASSERT_GT(trees.size(), 1000u);
  // Every base on the height map the terrain is drawn from (bilinear between its samples).
  for (const vegetation::TreeInstance& tree : trees) ASSERT_EQ(tree.y, ground.height(tree.x, tree.z));
  forest.set_trees(trees);

  // Among them: 8 m above and 21 m from the tree nearest the window's centre, looking over it and on.
  const vegetation::TreeInstance& near = *std::min_element(
      trees.begin(), trees.end(),
      [](const auto& a, const auto& b) { return std::hypot(a.x, a.z) < std::hypot(b.x, b.z); });
  const glm::dvec3 eye(near.x + 15.0, near.y + 8.0, near.z + 15.0);
  const render::Camera camera =
      render::camera_looking_from(eye, {near.x - 300.0, near.y - 20.0, near.z - 300.0}, 50.0f);
  const ImageRgba8 bare = render::render_image(scene, camera, 320, 180, 1);
  const ImageRgba8 wooded = render::render_image(scene, camera, 320, 180, 1, {}, &forest);
  const ImageRgba8 again = render::render_image(scene, camera, 320, 180, 1, {}, &forest);
  EXPECT_GT(forest.drawn(0), 0u) << "no tree near enough for the full mesh";
  EXPECT_GT(forest.drawn(2), 10u) << "no billboards far off";
  int changed = 0;
  for (std::size_t k = 0; k < bare.pixels.size(); k += 4) changed += bare.pixels[k] != wooded.pixels[k];
  RecordProperty("pixels_with_trees", std::to_string(changed));
  EXPECT_GT(changed, 500) << "the trees do not show";
  EXPECT_EQ(compare_images(wooded, again).max, 0) << "two renders of the same forest differ";
}

// A 100 m wall at x = 40 m on a flat 64 m map: an instance 10 m west of it has its eastern horizon
// (direction 2, azimuth 90 degrees) at atan(100 / 10), nothing to the west; one east of it the reverse.
TEST(Forest, InstancesTakeTheTerrainsHorizonsAtTheirBase) {
  HeightField heights(65, 65);
  for (int j = 0; j < 65; ++j) heights.at(40, j) = 100.0f;
  const noise::WorldWindow window{0.0, 0.0, 64.0f};
  std::vector<vegetation::TreeInstance> instances(2);
  instances[0].x = 30.0;
  instances[0].z = 32.0;
  instances[1].x = 52.0;
  instances[1].z = 32.0;
  render::add_terrain_horizons(instances, heights, window);
  const auto expected = [](double distance) {
    return static_cast<int>(std::lround(100.0 / std::hypot(100.0, distance) * 255.0));
  };
  for (const auto& instance : instances) EXPECT_TRUE(instance.shaded);
  EXPECT_EQ(instances[0].horizons[2], expected(10.0));
  EXPECT_EQ(instances[0].horizons[6], 0);
  EXPECT_EQ(instances[1].horizons[6], expected(12.0));
  EXPECT_EQ(instances[1].horizons[2], 0);
}

// The same boulder, lit by a sun low in the east: in the open, and behind an eastern horizon above the
// sun (the terrain's shadow), and with that shadow switched off in the shading.
TEST_F(GlTest, BouldersInTheTerrainsShadowAreDarker) {
  render::Forest forest(
      shaders(), {vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/dead-tree.lsys")});
  vegetation::TreeInstance rock;
  rock.scale = 2.0f;
  rock.shaded = true;
  const glm::dvec3 eye(4.0, 1.5, 0.0);  // east of it, the sun behind the eye
  render::Camera camera = render::camera_looking_from(eye, glm::dvec3(0.0, 0.8, 0.0), 50.0f);
  camera.position = glm::vec3(0.0f);
  render::Forest::Frame frame;
  frame.eye = eye;
  frame.rotation_view_projection = camera.projection(1.0f) * camera.view();
  frame.shading.sun_azimuth_deg = 90.0f;
  frame.shading.sun_elevation_deg = 15.0f;
  frame.shading.atmosphere = false;
  frame.shading.ambient_occlusion = false;  // the sun's share alone
  auto rendered_luminance = [&](std::uint8_t eastern_horizon, bool shadows) {
    rock.horizons = {};
    rock.horizons[1] = rock.horizons[2] = rock.horizons[3] = eastern_horizon;
    forest.set_boulders({rock});
    frame.shading.shadows = shadows;
    render::OffscreenTarget target(96, 96, 1);
    gl::FramebufferScope restore;
    target.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    forest.draw(frame);
    const ImageRgba8 image = target.read_pixels();
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const auto* p = image.pixel(x, y);
        if (p[3] == 0) continue;
        sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        ++count;
      }
    EXPECT_GT(count, 200) << "the boulder does not show";
    return sum / std::max(count, 1);
  };
  const double open = rendered_luminance(0, true);
  const double shadowed =
      rendered_luminance(static_cast<std::uint8_t>(std::lround(std::sin(0.5) * 255.0)), true);
  const double shadows_off =
      rendered_luminance(static_cast<std::uint8_t>(std::lround(std::sin(0.5) * 255.0)), false);
  EXPECT_LT(shadowed, 0.75 * open) << open << " " << shadowed;
  EXPECT_NEAR(shadows_off, open, 0.02 * open) << "the shadow switch is ignored";
}

TEST_F(GlTest, BillboardPicturesAreTheTreeOnATransparentGround) {
  render::Forest forest(shaders(), two_species());
  for (std::size_t k = 0; k < forest.species_count(); ++k) {
    const render::Forest::Species& s = forest.species(k);
    const std::vector<std::uint8_t> rgba = [&] {
      std::vector<std::uint8_t> pixels(256 * 256 * 4);
      glGetTextureImage(s.impostor->id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(pixels.size()),
                        pixels.data());
      return pixels;
    }();
    auto alpha = [&](int x, int y) { return rgba[static_cast<std::size_t>((y * 256 + x) * 4 + 3)]; };
    EXPECT_EQ(alpha(2, 250), 0) << s.name << ": a top corner is not transparent";
    EXPECT_EQ(alpha(253, 250), 0) << s.name;
    // The trunk: opaque along the middle column near the bottom (row 0 is the bottom of the texture).
    int trunk = 0;
    for (int x = 120; x < 136; ++x) trunk += alpha(x, 3) > 0;
    EXPECT_GT(trunk, 0) << s.name << ": no trunk at the bottom centre";
  }
}

}  // namespace
}  // namespace relief

namespace relief {
namespace {

// A tree's species index means the same in the rules and in the forest: the default rules come one per
// species, in the forest's order, whatever order the names are known in.
TEST_F(GlTest, DefaultRulesFollowTheForestsSpeciesOrder) {
  const std::vector<vegetation::LSystem> species = {
      vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/dead-tree.lsys"),
      vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/oak.lsys"),
      vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/scots-pine.lsys")};
  render::Forest forest(shaders(), species);
  const render::ForestRules rules = render::forest_rules(forest, TerrainPreset{});
  ASSERT_EQ(rules.trees.species.size(), species.size());
  for (std::size_t k = 0; k < species.size(); ++k)
    EXPECT_EQ(rules.trees.species[k].species, forest.species(k).name);
  // The dead tree is the rare one: its density is far below the oak's.
  EXPECT_LT(rules.trees.species[0].density * 5.0, rules.trees.species[1].density);
}

}  // namespace
}  // namespace relief
