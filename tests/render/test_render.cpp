#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "../gl/gl_test_environment.hpp"
#include "golden.hpp"
#include "image_compare.hpp"
#include "relief/io/png.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/heightfield_ops.hpp"
#include "relief/terrain/stream_power.hpp"

using namespace relief;

namespace {

TerrainPreset small_preset() {
  TerrainPreset preset;
  preset.heightmap_size = 256;
  preset.grid_size = 256;
  return preset;
}

double luminance(const std::uint8_t* p) {
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Where the height-map sample (i, j) lands in an image rendered with `camera`; false if off screen.
bool project(const render::Camera& camera, float aspect, const glm::vec3& world, int width, int height,
             int& x, int& y) {
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
  if (clip.w <= 0.0f) return false;
  const float nx = clip.x / clip.w, ny = clip.y / clip.w;
  x = int((nx * 0.5f + 0.5f) * float(width));
  y = int((1.0f - (ny * 0.5f + 0.5f)) * float(height));  // image rows run top to bottom
  return x >= 0 && x < width && y >= 0 && y < height;
}

// A camera straight above the window centre: no sample hides another.
render::Camera top_down(const TerrainPreset& preset) {
  CameraSettings settings = preset.camera;
  settings.pitch_deg = 89.0f;
  settings.yaw_deg = 0.0f;
  settings.distance = 1.2f;
  settings.fov_deg = 45.0f;
  return render::orbit_camera(settings, preset.window);
}

}  // namespace

TEST_F(GlTest, RenderOfDefaultPresetIsNotBlank) {
  render::TerrainScene scene(shaders(), small_preset());
  const ImageRgba8 image = render::render_image(
      scene, render::orbit_camera(scene.preset().camera, scene.preset().window), 160, 90);
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 90);
  double low = 255, high = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      low = std::min(low, luminance(image.pixel(x, y)));
      high = std::max(high, luminance(image.pixel(x, y)));
    }
  EXPECT_GT(high - low, 60.0) << "the image is nearly uniform";
  EXPECT_EQ(image.pixel(80, 45)[3], 255);
}

TEST_F(GlTest, SunFacingSlopesAreBrighter) {
  TerrainPreset preset = small_preset();
  preset.shading.water = false;
  preset.shading.fog_density = 0.0f;
  preset.shading.rock_slope_deg = 90.0f;  // no slope-dependent colour: only the light differs
  preset.shading.sun_elevation_deg = 25.0f;
  preset.shading.shadows = false;  // the diffuse term alone: a shadowed east slope is dark from either side
  const int width = 256, height = 256;
  const render::Camera camera = top_down(preset);
  const float aspect = 1.0f;

  preset.shading.sun_azimuth_deg = 90.0f;  // from the east
  render::TerrainScene scene(shaders(), preset);
  const ImageRgba8 east = render::render_image(scene, camera, width, height, 1);
  preset.shading.sun_azimuth_deg = 270.0f;  // from the west
  scene.set_preset(preset);
  const ImageRgba8 west = render::render_image(scene, camera, width, height, 1);

  const HeightField heights =
      noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size);
  const float spacing = preset.window.extent / float(preset.heightmap_size - 1);
  int east_facing = 0, east_brighter = 0, west_facing = 0, west_brighter = 0;
  for (int j = 4; j < heights.height() - 4; j += 3) {
    for (int i = 4; i < heights.width() - 4; i += 3) {
      const glm::vec3 n = terrain::normal_at(heights, i, j, spacing);
      if (std::abs(n.x) < 0.35f) continue;  // only clearly east- or west-facing slopes
      const glm::vec3 world(
          noise::sample_coordinate(preset.window.origin_x, preset.window.extent, i, heights.width()),
          heights.at(i, j),
          noise::sample_coordinate(preset.window.origin_z, preset.window.extent, j, heights.height()));
      int x = 0, y = 0;
      if (!project(camera, aspect, world, width, height, x, y)) continue;
      const bool brighter_in_east_light = luminance(east.pixel(x, y)) > luminance(west.pixel(x, y));
      if (n.x > 0) {
        ++east_facing;
        east_brighter += brighter_in_east_light;
      } else {
        ++west_facing;
        west_brighter += !brighter_in_east_light;
      }
    }
  }
  ASSERT_GT(east_facing, 100);
  ASSERT_GT(west_facing, 100);
  EXPECT_GT(double(east_brighter) / east_facing, 0.9) << east_brighter << " of " << east_facing;
  EXPECT_GT(double(west_brighter) / west_facing, 0.9) << west_brighter << " of " << west_facing;
}

TEST_F(GlTest, ColourOrderByHeightHolds) {
  TerrainPreset preset = small_preset();
  preset.shading.water = false;
  preset.shading.fog_density = 0.0f;
  preset.shading.rock_slope_deg = 90.0f;
  preset.shading.sun_elevation_deg = 90.0f;  // every flat surface equally lit
  preset.terrain.layers[0].noise.amplitude = 700.0f;
  const int width = 256, height = 256;
  const render::Camera camera = top_down(preset);
  render::TerrainScene scene(shaders(), preset);
  const ImageRgba8 image = render::render_image(scene, camera, width, height, 1);
  const HeightField heights =
      noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size);
  const auto& s = preset.shading;

  // Mean colour of the samples in each band, away from band edges.
  struct Band {
    float low, high;
    double r = 0, g = 0, b = 0;
    int count = 0;
  };
  std::vector<Band> bands = {{s.sea_level + 1.0f, s.sea_level + s.beach_height * 0.5f},
                             {s.sea_level + s.beach_height * 2.0f, s.rock_height * 0.5f},
                             {s.rock_height * 1.2f, s.snow_height * 0.85f},
                             {s.snow_height * 1.15f, 1e9f}};
  for (int j = 0; j < heights.height(); j += 2) {
    for (int i = 0; i < heights.width(); i += 2) {
      const float h = heights.at(i, j);
      const glm::vec3 world(
          noise::sample_coordinate(preset.window.origin_x, preset.window.extent, i, heights.width()), h,
          noise::sample_coordinate(preset.window.origin_z, preset.window.extent, j, heights.height()));
      int x = 0, y = 0;
      if (!project(camera, 1.0f, world, width, height, x, y)) continue;
      for (Band& band : bands) {
        if (h >= band.low && h < band.high) {
          const std::uint8_t* p = image.pixel(x, y);
          band.r += p[0];
          band.g += p[1];
          band.b += p[2];
          ++band.count;
        }
      }
    }
  }
  for (Band& band : bands) {
    ASSERT_GT(band.count, 10) << "band [" << band.low << ", " << band.high << ") is nearly empty";
    band.r /= band.count;
    band.g /= band.count;
    band.b /= band.count;
  }
  const Band &sand = bands[0], &grass = bands[1], &rock = bands[2], &snow = bands[3];
  EXPECT_GT(sand.r, sand.b + 20) << "sand is yellow-brown";
  EXPECT_GT(grass.g, grass.r) << "grass is green";
  EXPECT_GT(grass.g, grass.b);
  EXPECT_LT(std::abs(rock.r - rock.b), 40) << "rock is grey";
  const auto brightness = [](const Band& band) { return band.r + band.g + band.b; };
  EXPECT_GT(brightness(snow), brightness(rock) + 60) << "snow is brightest";
  EXPECT_GT(brightness(rock), brightness(grass)) << "rock is lighter than grass";
}

TEST_F(GlTest, RegeneratesOnlyWhenGenerationChanges) {
  render::TerrainScene scene(shaders(), small_preset());
  EXPECT_EQ(scene.generation_count(), 1);
  TerrainPreset preset = scene.preset();
  preset.shading.sun_azimuth_deg += 10.0f;
  preset.camera.yaw_deg += 5.0f;
  scene.set_preset(preset);
  EXPECT_EQ(scene.generation_count(), 1);
  preset.terrain.layers[0].noise.seed += 1;
  scene.set_preset(preset);
  EXPECT_EQ(scene.generation_count(), 2);
}

// The mask view: the stages' drainage area over the ground changes the picture where the land is (a
// ramp of its log), and taking it away, or naming a mask the stages did not make, gives back the plain
// render bit for bit.
TEST_F(GlTest, MaskOverlayColoursTheGroundAndGoesAway) {
  TerrainPreset preset = small_preset();
  terrain::Stage fluvial(terrain::stream_power_stage);
  fluvial.values.set("steps", 5, "");
  preset.stages = {fluvial};
  render::TerrainScene scene(shaders(), preset);
  ASSERT_TRUE(scene.masks().count("drainage_area"));
  const render::Camera camera = render::orbit_camera(preset.camera, preset.window);
  const ImageRgba8 plain = render::render_image(scene, camera, 160, 90, 1);
  scene.show_mask("drainage_area");
  EXPECT_EQ(scene.shown_mask(), "drainage_area");
  const ImageRgba8 shown = render::render_image(scene, camera, 160, 90, 1);
  int changed = 0, bluer = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const std::uint8_t *a = plain.pixel(x, y), *b = shown.pixel(x, y);
      changed += std::abs(int(a[0]) - int(b[0])) + std::abs(int(a[1]) - int(b[1])) +
                     std::abs(int(a[2]) - int(b[2])) >
                 30;
      bluer += int(b[2]) - int(b[1]) > int(a[2]) - int(a[1]) + 20;  // hillslopes drain little: blue
    }
  EXPECT_GT(changed, plain.width * plain.height / 8);
  EXPECT_GT(bluer, plain.width * plain.height / 20);
  for (const char* none : {"", "no_such_mask"}) {
    scene.show_mask(none);
    const ImageRgba8 again = render::render_image(scene, camera, 160, 90, 1);
    EXPECT_EQ(again.pixels, plain.pixels) << "'" << none << "'";
  }
}

// The window scene in both level-of-detail modes against its golden image (golden.hpp).
TEST_F(GlTest, DefaultSceneMatchesGoldenImage) {
  render::TerrainScene scene(shaders(), small_preset());
  expect_matches_golden(
      "default-320x180",
      render::render_image(scene, render::orbit_camera(scene.preset().camera, scene.preset().window), 320,
                           180, 4));
}

// The CPU path of a scene (--path cpu): the drawn map is the C++ reference's map, bit for bit, through
// the stages' C++ references; and it draws the same picture as the GPU path within the GPU's tolerance.
TEST_F(GlTest, SceneOnTheCpuPathDrawsTheReferenceMap) {
  TerrainPreset preset = small_preset();
  preset.stages = {terrain::Stage(terrain::find_stage_kind("thermal"))};
  render::TerrainScene cpu_scene(shaders(), preset, {}, false, true);
  EXPECT_TRUE(cpu_scene.cpu_generation());
  const HeightField drawn = cpu_scene.generator().read_back();
  const double spacing = static_cast<double>(preset.window.extent) / (preset.heightmap_size - 1);
  terrain::TerrainMaps maps{
      noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size,
                                    {noise::CpuKernel::reference, 1}),
      spacing,
      spacing,
      {},
      world_sea_level(preset)};
  const HeightField layer_stack = maps.height;
  terrain::run_stages(maps, preset.stages);
  ASSERT_EQ(drawn.size(), maps.height.size());
  int eroded = 0;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    ASSERT_EQ(drawn.values()[k], maps.height.values()[k]) << k;
    eroded += drawn.values()[k] != layer_stack.values()[k];
  }
  EXPECT_GT(eroded, 100) << "the stages ran";
  EXPECT_FALSE(cpu_scene.masks().empty());
  EXPECT_GE(cpu_scene.last_generation_ms(), 0.0);

  render::TerrainScene gpu_scene(shaders(), preset);
  EXPECT_FALSE(gpu_scene.cpu_generation());
  const render::Camera camera = render::orbit_camera(preset.camera, preset.window);
  const ImageRgba8 on_cpu = render::render_image(cpu_scene, camera, 160, 90);
  const ImageRgba8 on_gpu = render::render_image(gpu_scene, camera, 160, 90);
  const ImageDifference difference = compare_images(on_cpu, on_gpu);
  EXPECT_LE(difference.max, 8) << "pixels differ by more than the GPU's height tolerance explains";
}

// The viewer's live scene makes a new map in the background (a thread on the CPU path, bands of rows
// across frames on the GPU path) while the old one is drawn, then takes it whole: the same map as the
// scene made at once, the drawn heights on the CPU equal to the texture, cancel going back to the map
// drawn, and a preset changed mid-way restarting the work.
TEST_F(GlTest, LiveRegenerationTakesTheWholeMapOnBothPaths) {
  auto same = [](const HeightField& a, const HeightField& b) {
    return a.width() == b.width() && a.height() == b.height() && a.size() == b.size() &&
           std::equal(a.values().begin(), a.values().end(), b.values().begin(), [](float x, float y) {
             return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y);
           });
  };
  for (const bool cpu : {true, false}) {
    SCOPED_TRACE(cpu ? "cpu path" : "gpu path");
    TerrainPreset preset = small_preset();
    render::TerrainScene live(shaders(), preset, {}, true, cpu);
    live.band_budget_ms = 0.01;  // bands of a row or two: many frames
    TerrainPreset changed = preset;
    changed.terrain.layers[0].noise.seed += 3;
    changed.heightmap_size = 129;
    const HeightField before = live.drawn_heights();
    live.set_preset(changed);
    EXPECT_TRUE(live.generation_status().running);
    // A change mid-way: the work restarts for the newest preset.
    live.update();
    changed.terrain.layers[0].noise.seed += 1;
    live.set_preset(changed);
    int frames = 0;
    bool drawn_stayed = true;
    while (live.generation_status().running && frames < 100000) {
      const bool changed_map = live.update();
      if (live.generation_status().running) drawn_stayed &= same(live.drawn_heights(), before);
      ++frames;
      if (changed_map) break;
      if (cpu) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(drawn_stayed) << "the old map stays drawn until the new one is whole";
    EXPECT_FALSE(live.generation_status().running);
    if (!cpu) {
      EXPECT_GT(frames, 10) << "the GPU map came in bands";
    }
    render::TerrainScene at_once(shaders(), changed, {}, false, cpu);
    const HeightField expected = at_once.generator().read_back();
    const HeightField texture = live.generator().read_back();
    ASSERT_EQ(texture.width(), 129);
    ASSERT_EQ(live.drawn_heights().width(), 129);
    EXPECT_TRUE(same(texture, expected)) << "the map taken differs from one made at once";
    EXPECT_TRUE(same(live.drawn_heights(), texture));
    // Cancel: back to the preset of the map drawn.
    TerrainPreset third = changed;
    third.terrain.layers[0].noise.seed += 7;
    third.shading.sun_elevation_deg = 12.0f;
    live.set_preset(third);
    live.cancel_generation();
    EXPECT_FALSE(live.generation_status().running);
    EXPECT_TRUE(live.preset().terrain == changed.terrain);
    EXPECT_EQ(live.preset().shading.sun_elevation_deg, 12.0f) << "settings that need no map stay";
    EXPECT_TRUE(same(live.generator().read_back(), expected));
  }
}
