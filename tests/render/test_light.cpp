// Light from the terrain's horizons (horizon.comp.glsl, horizon.glsl): the GPU sweep equals the C++
// reference, a ridge casts a shadow as long as its height and the sun's elevation say, and ambient
// occlusion alone darkens valleys more than ridges.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/trigonometric.hpp>
#include <numbers>

#include "../gl/gl_test_environment.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/horizon_pass.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_renderer.hpp"
#include "relief/render/tile_array.hpp"
#include "relief/terrain/horizon.hpp"

using namespace relief;

namespace {
HeightField noise_map(int size) {
  noise::LayeredTerrain terrain;
  terrain.layers[0].noise.frequency = 1.0f / 400.0f;
  terrain.layers[0].noise.amplitude = 300.0f;
  terrain.layers[0].noise.octaves = 6.0f;
  return noise::generate_heightmap_cpu(terrain, {0.0, 0.0, 1000.0f}, size);
}

double luminance(const std::uint8_t* p) {
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// A camera (nearly) straight above (x, z) at `height`, north up.
render::Camera straight_down(float x, float z, float height, float fov) {
  render::Camera camera;
  camera.position = {x, height, z};
  camera.yaw_deg = 0.0f;
  camera.pitch_deg = 89.0f;  // 90 leaves the view's up vector undefined
  camera.fov_deg = fov;
  camera.near_plane = 10.0f;
  camera.far_plane = height * 2.0f;
  return camera;
}

// The image column where world point (x, 0, z) lands.
float column_of(const render::Camera& camera, float aspect, float x, float z, int width) {
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(x, 0.0f, z, 1.0f);
  return (clip.x / clip.w * 0.5f + 0.5f) * float(width);
}

ImageRgba8 draw(render::TerrainRenderer& renderer, const gl::Texture& map, const noise::WorldWindow& window,
                const ShadingSettings& shading, const render::Camera& camera, int width, int height) {
  render::OffscreenTarget target(width, height, 1);
  gl::FramebufferScope restore;
  target.bind();
  render::TerrainRenderer::Frame frame;
  frame.heightmap = &map;
  frame.window = window;
  frame.shading = shading;
  frame.camera = camera;
  frame.aspect = float(width) / float(height);
  renderer.draw(frame);
  return target.read_pixels();
}
}  // namespace

// The window's pass and the tiles' pass both give the C++ sweep's sines, to the RGBA8 rounding.
TEST_F(GlTest, HorizonPassEqualsTheCpuReference) {
  const HeightField heights = noise_map(131);
  const float spacing = 1000.0f / 130.0f;
  const auto expected = terrain::compute_horizons(heights, spacing);
  render::HeightmapGenerator generator(shaders());
  generator.upload(heights);
  gl::TextureDesc desc;
  desc.width = desc.height = 131;
  desc.layers = 4;
  const gl::Texture out(desc);
  render::HorizonPass pass(shaders());
  pass.run(generator.texture(), {spacing, 1}, out, 0);
  // A tile array layer holding the same map (apron excluded: the tile is the whole map here).
  render::TileArray tiles(shaders(), 129, 2);
  tiles.store(generator.texture(), 1);
  tiles.bind();
  pass.run_tile(1, {spacing, 1}, out, 2);
  int raised = 0;
  for (int layer : {0, 2}) {
    const auto gpu = render::read_horizons(out, layer);
    for (int k = 0; k < terrain::horizon_directions; ++k)
      for (int y = 0; y < 131; ++y)
        for (int x = 0; x < 131; ++x) {
          const float want = expected[std::size_t(k)].at(x, y);
          ASSERT_NEAR(gpu[std::size_t(k)].at(x, y), want, 0.6f / 255.0f)
              << "layer " << layer << " direction " << k << " at " << x << ", " << y;
          raised += want > 0.05f;
        }
  }
  EXPECT_GT(raised, 20000);
}

// A wall 200 m high along z, the sun due east at 20 degrees: the shadow on the plain west of it ends
// 200 / tan(20°) = 549.5 m from the wall's foot. Seen straight down (8 m a pixel), the shadow's edge,
// where the ground's brightness is halfway between shadow and sun, lies within 2 px of that.
TEST_F(GlTest, ARidgeCastsAShadowOfTheRightLength) {
  const int size = 257;
  const noise::WorldWindow window{0.0, 0.0, 2560.0f};  // 10 m between samples
  HeightField heights(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 140; x <= 160; ++x) heights.at(x, y) = 200.0f;
  render::HeightmapGenerator generator(shaders());
  generator.upload(heights);
  ShadingSettings shading;
  shading.water = false;
  shading.fog_density = 0.0f;
  shading.sun_azimuth_deg = 90.0f;
  shading.sun_elevation_deg = 20.0f;
  shading.ambient_occlusion = false;
  shading.materials = false;  // one ground colour: the edge measured is the shadow's, not the detail's
  const int width = 320, height = 320;
  const float span = 2560.0f;  // metres across the image
  const float fov = 30.0f;
  const float camera_height = span / 2.0f / std::tan(glm::radians(fov / 2.0f));
  const render::Camera camera = straight_down(1280.0f, 1280.0f, camera_height, fov);
  render::TerrainRenderer renderer(shaders(), size);
  const ImageRgba8 image = draw(renderer, generator.texture(), window, shading, camera, width, height);
  const int row = height / 2;
  auto lum = [&](float world_x) {
    return luminance(image.pixel(int(column_of(camera, 1.0f, world_x, 1280.0f, width)), row));
  };
  const double lit = lum(300.0f), dark = lum(1200.0f);
  ASSERT_GT(lit, dark + 20.0) << "no shadow west of the wall";
  const double half = (lit + dark) / 2.0;
  // Walking west from the wall's foot, the first pixel brighter than halfway.
  const int foot = int(column_of(camera, 1.0f, 1395.0f, 1280.0f, width));
  int edge = -1;
  for (int x = foot; x > 0; --x)
    if (luminance(image.pixel(x, row)) > half) {
      edge = x;
      break;
    }
  const float expected_x = 1400.0f - 200.0f / std::tan(glm::radians(20.0f));
  const float expected = column_of(camera, 1.0f, expected_x, 1280.0f, width);
  RecordProperty("shadow_edge_px", edge);
  RecordProperty("expected_edge_px", std::to_string(expected));
  EXPECT_NEAR(float(edge) + 0.5f, expected, 2.0f);
  // Without shadows the plain is lit right up to the wall.
  shading.shadows = false;
  const ImageRgba8 unshadowed = draw(renderer, generator.texture(), window, shading, camera, width, height);
  EXPECT_NEAR(luminance(unshadowed.pixel(int(column_of(camera, 1.0f, 1200.0f, 1280.0f, width)), row)), lit,
              2.0);
}

// Parallel ridges and valleys (a cosine across x), no shadows: ambient occlusion darkens the valley
// floors by more than the ridge crests, where nearly the whole sky is open. In both lights: the classic
// one with a large ambient share, and the atmosphere's with the sun just set, so the sky is all the
// light there is.
TEST_F(GlTest, AmbientOcclusionAloneDarkensValleysMoreThanRidges) {
  const int size = 257;
  const noise::WorldWindow window{0.0, 0.0, 2560.0f};
  HeightField heights(size, size);
  const float wavelength = 640.0f;  // four ridges across the window
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      heights.at(x, y) = 150.0f * std::cos(2.0f * std::numbers::pi_v<float> * float(x) * 10.0f / wavelength);
  render::HeightmapGenerator generator(shaders());
  generator.upload(heights);
  ShadingSettings shading;
  shading.water = false;
  shading.fog_density = 0.0f;
  shading.shadows = false;
  const float fov = 30.0f, camera_height = 1280.0f / std::tan(glm::radians(fov / 2.0f));
  const render::Camera camera = straight_down(1280.0f, 1280.0f, camera_height, fov);
  render::TerrainRenderer renderer(shaders(), size);
  for (const bool atmosphere : {false, true}) {
    shading.atmosphere = atmosphere;
    shading.sun_elevation_deg = atmosphere ? -2.0f : 80.0f;
    shading.exposure_ev = atmosphere ? 5.0f : 0.0f;  // twilight, brought up to mid-grey
    shading.ambient = atmosphere ? 0.22f : 0.6f;     // classic: the sky's share large, so its occlusion shows
    shading.ambient_occlusion = true;
    const ImageRgba8 occluded = draw(renderer, generator.texture(), window, shading, camera, 320, 320);
    shading.ambient_occlusion = false;
    const ImageRgba8 open = draw(renderer, generator.texture(), window, shading, camera, 320, 320);
    auto ratio = [&](float world_x) {
      const int x = int(column_of(camera, 1.0f, world_x, 1280.0f, 320));
      return luminance(occluded.pixel(x, 160)) / luminance(open.pixel(x, 160));
    };
    const double ridge = ratio(1280.0f), valley = ratio(1280.0f + wavelength / 2.0f);
    const std::string name = atmosphere ? "atmosphere" : "classic";
    RecordProperty(name + "_ridge_ratio", std::to_string(ridge));
    RecordProperty(name + "_valley_ratio", std::to_string(valley));
    EXPECT_LT(valley, ridge - 0.05) << name << ": ridge " << ridge << ", valley " << valley;
    EXPECT_GT(ridge, 0.95) << name;  // a crest sees almost all the sky
  }
}
