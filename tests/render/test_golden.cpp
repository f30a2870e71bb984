// Golden images of each drawing mode (golden.hpp): the window terrain tessellated, the endless terrain
// and the planet from orbit and from the ground. They were rendered before the three renderers became
// one (TiledSurface) and hold the pictures steady through changes that should not alter them.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "../gl/gl_test_environment.hpp"
#include "golden.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"

using namespace relief;

TEST_F(GlTest, WindowTessellatedMatchesGoldenImage) {
  TerrainPreset preset;
  preset.heightmap_size = 256;
  preset.lod.mode = LodMode::tess;
  preset.lod.patches = 16;
  render::TerrainScene scene(shaders(), preset);
  CameraSettings camera = preset.camera;
  camera.distance = 0.7f;
  expect_matches_golden(
      "window-tess-320x180",
      render::render_image(scene, render::orbit_camera(camera, preset.window), 320, 180, 1));
}

TEST_F(GlTest, EndlessTerrainMatchesGoldenImage) {
  render::EndlessTerrain terrain(shaders());
  noise::LayeredTerrain layered;
  layered.layers[0].noise.amplitude = 600.0f;
  const glm::dvec3 eye(130.0, 700.0, -40.0);
  terrain.update(layered, eye.x, eye.z, true);
  render::EndlessTerrain::Frame frame;
  frame.eye = eye;
  frame.camera = render::camera_looking_from(eye, eye + glm::dvec3(300.0, -250.0, -600.0), 50.0f);
  frame.shading.water = true;
  expect_matches_golden("endless-320x180", render::render_endless_image(terrain, frame, 320, 180, 1));
}

namespace {
noise::PlanetParams golden_planet() {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  return params;
}
}  // namespace

TEST_F(GlTest, PlanetFromOrbitMatchesGoldenImage) {
  const noise::PlanetParams params = golden_planet();
  render::PlanetTerrain planet(shaders(), params, {});
  render::PlanetTerrain::Frame frame;
  frame.eye = glm::dvec3(0.3, 0.9, 2.38) * params.radius;
  frame.camera = render::camera_looking_from(frame.eye, glm::dvec3(0.0), 50.0f);
  frame.shading.water = true;
  planet.update(frame.eye, true);
  expect_matches_golden("planet-orbit-320x180",
                        render::render_planet_terrain_image(planet, frame, 320, 180, 1));
}

TEST_F(GlTest, PlanetNearTheGroundMatchesGoldenImage) {
  const noise::PlanetParams params = golden_planet();
  render::PlanetTerrain planet(shaders(), params, {});
  const noise::PlanetEvaluator evaluator(params);
  const noise::Direction d = noise::direction_at(glm::radians(-30.5), glm::radians(98.5));
  const glm::dvec3 up(d.x, d.y, d.z);
  const glm::dvec3 east = glm::normalize(glm::dvec3(-up.z, 0.0, up.x));
  render::PlanetTerrain::Frame frame;
  frame.eye = up * (params.radius + double(evaluator.height(d)) + 600.0);
  frame.camera = render::camera_looking_from(frame.eye, frame.eye + east * 1000.0 - up * 150.0, 50.0f);
  planet.update(frame.eye, true);
  expect_matches_golden("planet-ground-320x180",
                        render::render_planet_terrain_image(planet, frame, 320, 180, 1));
}
