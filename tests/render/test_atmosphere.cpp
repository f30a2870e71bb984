// The physically based atmosphere (atmosphere.glsl): aerial perspective takes distant ground to the
// horizon sky's colour, the limb of a planet seen from orbit glows brighter than the disc's edge, a low
// sun reddens the light, and the tables are made again only when the air or the view changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "../gl/gl_test_environment.hpp"
#include "relief/render/atmosphere.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"

using namespace relief;

namespace {
double luminance(const std::uint8_t* p) {
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

double colour_distance(const std::uint8_t* a, const std::uint8_t* b) {
  return std::sqrt(std::pow(a[0] - b[0], 2.0) + std::pow(a[1] - b[1], 2.0) + std::pow(a[2] - b[2], 2.0));
}
}  // namespace

// Over the endless terrain made a plain of one colour, 150 m up, looking nearly level: ground rows
// nearer the horizon (farther away) come ever closer to the colour of the sky just above the horizon.
TEST_F(GlTest, DistantTerrainTendsToTheHorizonSkyColour) {
  render::EndlessTerrain terrain(shaders());
  noise::LayeredTerrain layered;
  layered.layers[0].noise.amplitude = 0.0f;  // a plain: only the distance changes the ground's colour
  const glm::dvec3 eye(0.0, 150.0, 0.0);
  terrain.update(layered, eye.x, eye.z, true);
  render::EndlessTerrain::Frame frame;
  frame.eye = eye;
  frame.camera = render::camera_looking_from(eye, eye + glm::dvec3(0.0, -20.0, -1000.0), 50.0f);
  frame.camera.far_plane = 250000.0f;  // the tiles reach the horizon (44 km away) and past it
  frame.shading.water = false;
  frame.shading.sun_azimuth_deg = 90.0f;  // from the side: neither into the sun nor away
  // Grass everywhere: far above the (undrawn) sea, no bands up to 100 km, no slope rock.
  frame.shading.sea_level = -10000.0f;
  frame.shading.beach_height = 0.0f;
  frame.shading.rock_height = frame.shading.snow_height = 1e5f;
  frame.shading.rock_slope_deg = 90.0f;
  frame.shading.materials = false;  // one grass colour: the materials' patches would be measured too
  const int width = 320, height = 180;
  const ImageRgba8 image = render::render_endless_image(terrain, frame, width, height, 1);
  // The horizon: the first row from the top that is ground (the sky above it is smooth; ground is not
  // brighter than the sky here, so find the row where the column's colour jumps).
  const int column = width / 2;
  int horizon = -1;
  for (int y = 1; y < height; ++y)
    if (colour_distance(image.pixel(column, y), image.pixel(column, y - 1)) > 6.0) {
      horizon = y;
      break;
    }
  ASSERT_GT(horizon, 5) << "no horizon found";
  ASSERT_LT(horizon, height - 40);
  const std::uint8_t* sky = image.pixel(column, horizon - 3);
  auto band_distance = [&](int first, int last) {
    double sum = 0.0;
    int n = 0;
    for (int y = first; y < last; ++y)
      for (int x = 0; x < width; x += 2, ++n) sum += colour_distance(image.pixel(x, y), sky);
    return sum / n;
  };
  const int halfway = (horizon + height) / 2;
  const double near = band_distance(height - 12, height), middle = band_distance(halfway - 4, halfway + 4),
               far = band_distance(horizon + 1, horizon + 4);
  RecordProperty("near", std::to_string(near));
  RecordProperty("middle", std::to_string(middle));
  RecordProperty("far", std::to_string(far));
  EXPECT_LT(far, middle) << near << " " << middle << " " << far;
  EXPECT_LT(middle, near);
  EXPECT_LT(far, 0.5 * near);
}

// From 2.56 radii the planet's disc has a known radius in pixels (test_planet.cpp). On the sunlit side
// the ring just outside it (the air seen edge-on: the limb) is brighter than the disc's edge just inside,
// and far outside is black space.
TEST_F(GlTest, FromOrbitTheLimbIsBrighterThanTheDiscsEdge) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain planet(shaders(), params, {});
  render::PlanetTerrain::Frame frame;
  frame.eye = glm::dvec3(0.0, 0.0, 2.56) * params.radius;
  frame.camera = render::camera_looking_from(frame.eye, glm::dvec3(0.0), 50.0f);
  frame.shading.sun_azimuth_deg = 90.0f;  // the sun to the right (+x), a little towards the eye
  frame.shading.sun_elevation_deg = 0.0f;
  planet.update(frame.eye, true);
  const int width = 320, height = 320;
  frame.aspect = 1.0f;
  const ImageRgba8 image = render::render_planet_terrain_image(planet, frame, width, height, 1);
  const double disk = std::tan(std::asin(1.0 / 2.56)) / std::tan(glm::radians(25.0)) * (height / 2.0);
  // Along rays from the centre towards the sunlit side (to the right), the brightest pixel of the limb
  // ring [1.0, 1.06] and the mean of the disc's edge ring [0.93, 0.97].
  double limb = 0.0, edge = 0.0, space = 0.0;
  int edge_n = 0;
  for (int a = -20; a <= 20; a += 4) {
    const double angle = glm::radians(double(a));
    double ray_limb = 0.0;
    for (double t = 0.90; t <= 1.5; t += 0.005) {
      const int x = int(width / 2.0 + std::cos(angle) * t * disk),
                y = int(height / 2.0 - std::sin(angle) * t * disk);
      if (x < 0 || x >= width || y < 0 || y >= height) continue;
      const double l = luminance(image.pixel(x, y));
      if (t >= 0.93 && t <= 0.97) {
        edge += l;
        ++edge_n;
      } else if (t >= 1.0 && t <= 1.06) {
        ray_limb = std::max(ray_limb, l);
      } else if (t >= 1.35) {
        space = std::max(space, l);
      }
    }
    limb += ray_limb / 11.0;
  }
  edge /= edge_n;
  RecordProperty("limb", std::to_string(limb));
  RecordProperty("edge", std::to_string(edge));
  EXPECT_GT(limb, edge + 5.0) << "limb " << limb << ", edge " << edge;
  EXPECT_LT(space, 3.0) << "space is not black";
}

// The window terrain seen from above, shadows and occlusion off: with the sun 5° up the light is
// redder (more red for its blue) than with the sun 60° up, by a clear margin.
TEST_F(GlTest, ALowSunReddensTheLight) {
  TerrainPreset preset;
  preset.heightmap_size = 256;
  preset.shading.water = false;
  preset.shading.shadows = false;
  preset.shading.ambient_occlusion = false;
  preset.shading.fog_density = 0.0f;
  CameraSettings camera = preset.camera;
  camera.pitch_deg = 80.0f;
  camera.distance = 0.6f;
  auto red_over_blue = [&](float elevation) {
    preset.shading.sun_elevation_deg = elevation;
    render::TerrainScene scene(shaders(), preset);
    const ImageRgba8 image =
        render::render_image(scene, render::orbit_camera(camera, preset.window), 160, 90, 1);
    double red = 0.0, blue = 0.0;
    for (int y = 20; y < 70; ++y)
      for (int x = 40; x < 120; ++x) {
        red += image.pixel(x, y)[0];
        blue += image.pixel(x, y)[2];
      }
    return red / blue;
  };
  const double low = red_over_blue(5.0f), high = red_over_blue(60.0f);
  RecordProperty("low_sun_red_over_blue", std::to_string(low));
  RecordProperty("high_sun_red_over_blue", std::to_string(high));
  EXPECT_GT(low, high * 1.15) << "low " << low << ", high " << high;
}

// A still frame makes no tables; moving the sun makes the sky view again, not the transmittance;
// more haze makes both; the air volume follows the camera (and is left out where not asked for).
TEST_F(GlTest, AtmosphereTablesAreMadeOnlyWhenTheAirOrTheViewChange) {
  render::Atmosphere atmosphere(shaders());
  render::FrameBlock block;
  render::FrameDesc desc;
  desc.eye = glm::vec3(0.0f, 500.0f, 0.0f);
  block.set(render::frame_uniforms(desc));
  atmosphere.prepare(block.uniforms());
  atmosphere.prepare(block.uniforms());
  EXPECT_EQ(atmosphere.transmittance_builds(), 1);
  EXPECT_EQ(atmosphere.sky_view_builds(), 1);
  EXPECT_EQ(atmosphere.air_volume_builds(), 1);
  desc.eye.x = 900.0f;  // across flat ground: the same sky, the air volume again
  block.set(render::frame_uniforms(desc));
  atmosphere.prepare(block.uniforms());
  EXPECT_EQ(atmosphere.sky_view_builds(), 1);
  EXPECT_EQ(atmosphere.air_volume_builds(), 2);
  desc.eye.x = 1800.0f;
  block.set(render::frame_uniforms(desc));
  atmosphere.prepare(block.uniforms(), false);
  EXPECT_EQ(atmosphere.air_volume_builds(), 2);
  desc.shading.sun_elevation_deg = 10.0f;
  block.set(render::frame_uniforms(desc));
  atmosphere.prepare(block.uniforms());
  EXPECT_EQ(atmosphere.transmittance_builds(), 1);
  EXPECT_EQ(atmosphere.sky_view_builds(), 2);
  desc.shading.fog_density = 1.0f;
  block.set(render::frame_uniforms(desc));
  atmosphere.prepare(block.uniforms());
  EXPECT_EQ(atmosphere.transmittance_builds(), 2);
  EXPECT_EQ(atmosphere.sky_view_builds(), 3);
}
