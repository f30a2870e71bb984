// The World interface (world.hpp): each of the three worlds, reached through it alone, draws what its own
// renderer draws for the same view, stands the camera on the same ground, keeps its last preset when
// handed a bad one, and reports its tiles.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "../gl/gl_test_environment.hpp"
#include "relief/core/error.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/render/world.hpp"

using namespace relief;

namespace {
TerrainPreset small_preset() {
  TerrainPreset preset;
  preset.heightmap_size = 129;
  preset.grid_size = 129;
  preset.shading.water = true;
  return preset;
}

render::WorldDesc desc_of(render::WorldKind kind, const TerrainPreset& preset) {
  render::WorldDesc desc;
  desc.kind = kind;
  desc.preset = preset;
  if (kind == render::WorldKind::planet) desc.planet_terrain = render::default_planet_terrain();
  return desc;
}

bool same_pixels(const ImageRgba8& a, const ImageRgba8& b) {
  return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}
}  // namespace

TEST_F(GlTest, TheWindowThroughTheWorldDrawsWhatTheSceneDraws) {
  const TerrainPreset preset = small_preset();
  const auto world = render::make_world(shaders(), desc_of(render::WorldKind::window, preset));
  EXPECT_EQ(world->kind(), render::WorldKind::window);
  ASSERT_NE(world->window_scene(), nullptr);
  render::TerrainScene scene(shaders(), preset);
  const render::WorldView view = world->default_view(preset);
  world->update(view, true);
  const ImageRgba8 through_world = render::render_world_image(*world, view, 160, 90, 1);
  const ImageRgba8 direct =
      render::render_image(scene, render::orbit_camera(preset.camera, preset.window), 160, 90, 1);
  EXPECT_TRUE(same_pixels(through_world, direct));
  EXPECT_FALSE(world->stats().tiled);
  EXPECT_GT(world->stats().triangles, 0u);  // a grid draw counts its triangles always
  // The camera stands on the scene's drawn surface.
  for (const glm::dvec2 point :
       {glm::dvec2(10.0, 20.0), glm::dvec2(700.0, -300.0), glm::dvec2(-5000.0, 0.0)}) {
    const std::optional<double> height = world->ground_below(glm::dvec3(point.x, 1e4, point.y));
    ASSERT_TRUE(height.has_value());
    EXPECT_EQ(*height, static_cast<double>(*scene.surface_height(point.x, point.y)));
  }
}

TEST_F(GlTest, TheEndlessTerrainThroughTheWorldDrawsWhatItsRendererDraws) {
  TerrainPreset preset = small_preset();
  preset.terrain.layers[0].noise.amplitude = 600.0f;
  const auto world = render::make_world(shaders(), desc_of(render::WorldKind::endless, preset));
  EXPECT_EQ(world->window_scene(), nullptr);
  EXPECT_TRUE(world->grows_trees());
  const glm::dvec3 eye(130.0, 700.0, -40.0);
  render::WorldView view = render::view_looking_from(eye, eye + glm::dvec3(300.0, -250.0, -600.0), 50.0f);
  world->update(view, true);
  render::EndlessTerrain terrain(shaders());
  terrain.update(preset.terrain, eye.x, eye.z, true);
  render::EndlessTerrain::Frame frame;
  frame.eye = eye;
  frame.camera = view.camera;
  frame.shading = preset.shading;
  frame.fog_distance = preset.window.extent;
  EXPECT_TRUE(same_pixels(render::render_world_image(*world, view, 160, 90, 1),
                          render::render_endless_image(terrain, frame, 160, 90, 1)));
  view.count_triangles = true;
  render::render_world_image(*world, view, 160, 90, 1);
  const render::WorldStats stats = world->stats();
  EXPECT_TRUE(stats.tiled);
  EXPECT_EQ(stats.drawn_tiles, terrain.drawn_tiles());
  EXPECT_EQ(stats.pending_tiles, 0u);
  EXPECT_GT(stats.triangles, 1000u);
  EXPECT_EQ(stats.memory_bytes, terrain.memory_bytes());
  // The ground is the noise itself, or the sea above it.
  const noise::TerrainEvaluator noise(preset.terrain);
  for (const glm::dvec2 point : {glm::dvec2(10.0, 20.0), glm::dvec2(70000.5, -3000.25)}) {
    const double expected = std::max(static_cast<double>(noise.at(point.x, point.y)), 0.0);
    EXPECT_EQ(*world->ground_below(glm::dvec3(point.x, 0.0, point.y)), expected);
  }
  // A terrain it cannot draw is refused and the last one stays.
  TerrainPreset bad = preset;
  bad.terrain.layers[0].noise.octaves = 1000.0f;
  EXPECT_THROW(world->set_preset(bad), Error);
  EXPECT_TRUE(world->preset().terrain == preset.terrain);
}

TEST_F(GlTest, ThePlanetThroughTheWorldDrawsWhatItsRendererDraws) {
  const TerrainPreset preset = small_preset();
  const auto world = render::make_world(shaders(), desc_of(render::WorldKind::planet, preset));
  EXPECT_FALSE(world->grows_trees());
  EXPECT_TRUE(world->preset().terrain == render::default_planet_terrain());  // its own, not the preset's
  const render::WorldView view = world->default_view(preset);
  world->update(view, true);
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain planet(shaders(), params, {});
  planet.update(view.eye, true);
  render::PlanetTerrain::Frame frame;
  frame.eye = view.eye;
  frame.camera = view.camera;
  frame.shading = preset.shading;
  EXPECT_TRUE(same_pixels(render::render_world_image(*world, view, 160, 90, 1),
                          render::render_planet_terrain_image(planet, frame, 160, 90, 1)));
  EXPECT_TRUE(world->stats().tiled);
  EXPECT_EQ(world->stats().drawn_tiles, planet.drawn_tiles());
  const glm::dvec3 direction = glm::normalize(glm::dvec3(0.3, 0.5, -0.8));
  EXPECT_EQ(*world->ground_below(direction * 7e6), planet.surface_height(direction, preset.shading));
  TerrainPreset bad = world->preset();
  bad.terrain.layers[0].noise.octaves = 1000.0f;
  EXPECT_THROW(world->set_preset(bad), Error);
  EXPECT_TRUE(world->preset().terrain == render::default_planet_terrain());
}

TEST_F(GlTest, AWorldOfABadPlanetRadiusIsRefused) {
  render::WorldDesc desc = desc_of(render::WorldKind::planet, small_preset());
  desc.planet_radius = -1.0;
  EXPECT_THROW(render::make_world(shaders(), desc), Error);
}

// Trees and boulders cast shadows on the ground (Forest::render_shadows, tree_shadows.glsl): a 6 m
// boulder north of the eye under a sun 30 degrees up in the east darkens the ground west of it (the
// left of the view), nothing east of it, against the same view with the shading's shadows off.
TEST_F(GlTest, ABoulderCastsItsShadowOnTheGroundAwayFromTheSun) {
  TerrainPreset preset = small_preset();
  preset.terrain.layers[0].noise.amplitude = 1.0f;  // all but flat
  preset.shading.water = false;
  preset.shading.sun_azimuth_deg = 90.0f;
  preset.shading.sun_elevation_deg = 30.0f;
  const auto world = render::make_world(shaders(), desc_of(render::WorldKind::endless, preset));
  render::Forest forest(
      shaders(), {vegetation::load_lsystem(std::string(RELIEF_SOURCE_DIR) + "/species/dead-tree.lsys")});
  vegetation::TreeInstance rock;
  rock.z = -20.0;
  rock.y = *world->ground_below(glm::dvec3(rock.x, 0.0, rock.z));
  rock.scale = 6.0f;
  forest.set_boulders({rock});
  render::WorldView view =
      render::view_looking_from(glm::dvec3(0.0, rock.y + 25.0, 10.0), glm::dvec3(0.0, rock.y, -20.0), 60.0f);
  view.forest = &forest;
  world->update(view, true);
  const ImageRgba8 shadowed = render::render_world_image(*world, view, 160, 120, 1);
  preset.shading.shadows = false;
  world->set_preset(preset);
  const ImageRgba8 unshadowed = render::render_world_image(*world, view, 160, 120, 1);
  int darker_left = 0, darker_right = 0;
  for (int y = 0; y < shadowed.height; ++y)
    for (int x = 0; x < shadowed.width; ++x) {
      const auto* a = shadowed.pixel(x, y);
      const auto* b = unshadowed.pixel(x, y);
      const int lit = b[0] + b[1] + b[2], dark = a[0] + a[1] + a[2];
      if (dark < lit * 8 / 10) (x < shadowed.width / 2 ? darker_left : darker_right) += 1;
    }
  EXPECT_GT(darker_left, 150) << darker_left << " " << darker_right;
  EXPECT_LT(darker_right, darker_left / 10) << darker_left << " " << darker_right;
}
