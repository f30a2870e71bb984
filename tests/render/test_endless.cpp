// The endless terrain on llvmpipe: tiles that agree on their borders, a cache within its budget on a
// flight, no holes, and no jitter a million metres from the origin.
#include <gtest/gtest.h>

#include <cmath>

#include "../gl/gl_test_environment.hpp"
#include "image_compare.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/endless_terrain.hpp"

using namespace relief;

namespace {
noise::SampleGrid tile_grid(const render::TileLayout& layout, const render::TileKey& key, int samples) {
  const double size = layout.tile_size(key.level), spacing = size / (samples - 1);
  return {float(double(key.x) * size - spacing), float(double(key.z) * size - spacing), float(spacing),
          samples + 2};
}

render::EndlessTerrain::Frame frame_at(const glm::dvec3& eye, const glm::dvec3& target) {
  render::EndlessTerrain::Frame frame;
  frame.eye = eye;
  frame.camera = render::camera_looking_from(eye, target, 50.0f);
  return frame;
}
}  // namespace

// Neighbouring tiles, generated apart, share their border samples and the apron samples on either side
// of it bit for bit (so heights and central-difference normals agree), at several levels and far out.
TEST_F(GlTest, NeighbouringTilesShareTheirBordersExactly) {
  const render::TileLayout layout;
  const int samples = 129;
  noise::FbmParams params;
  params.seed = 3;
  render::HeightmapGenerator generator(shaders());
  for (int level : {0, 3, 6}) {
    for (std::int64_t x :
         {std::int64_t(-3), std::int64_t(1e6 / layout.tile_size(level))}) {  // near 0 and 1e6 m
      const render::TileKey a{level, x, 7}, east{level, x + 1, 7}, south{level, x, 8};
      generator.generate(params, tile_grid(layout, a, samples));
      const HeightField ha = generator.read_back();
      generator.generate(params, tile_grid(layout, east, samples));
      const HeightField he = generator.read_back();
      generator.generate(params, tile_grid(layout, south, samples));
      const HeightField hs = generator.read_back();
      // Texel t of a tile is sample t - 1; its border is texel `samples`, the neighbour's texel 1.
      for (int j = 0; j < samples + 2; ++j) {
        for (int k = -1; k <= 1; ++k) {
          ASSERT_EQ(ha.at(samples + k, j), he.at(1 + k, j))
              << "level " << level << " x " << x << " row " << j;
          ASSERT_EQ(ha.at(j, samples + k), hs.at(j, 1 + k))
              << "level " << level << " x " << x << " column " << j;
        }
      }
    }
  }
}

// A scripted flight of 300 frames over 60 km: the cache holds at most its capacity, each frame generates
// at most the budget, and the terrain is drawn every frame.
TEST_F(GlTest, EndlessTerrainStaysWithinItsBudgetOnAFlight) {
  render::EndlessSettings settings;
  settings.capacity = 600;
  settings.budget = 4;
  render::EndlessTerrain terrain(shaders(), settings);
  noise::FbmParams params;
  terrain.update(params, 0.0, 0.0, true);
  const std::size_t filled = terrain.resident_tiles();
  EXPECT_GT(filled, 100u);
  std::size_t generated = 0;
  for (int frame = 0; frame < 300; ++frame) {
    const double x = frame * 200.0, z = 2000.0 * std::sin(frame * 0.02);
    terrain.update(params, x, z);
    ASSERT_LE(terrain.generated_last_update(), settings.budget);
    ASSERT_LE(terrain.resident_tiles(), settings.capacity);
    ASSERT_GT(terrain.drawn_tiles(), 0u);
    generated += terrain.generated_last_update();
  }
  EXPECT_GT(generated, 100u);  // it kept generating as the camera moved
  EXPECT_EQ(terrain.memory_bytes(),
            settings.capacity * 131u * 131u * (4u + 8u + 2u));  // heights, horizons, light
  RecordProperty("memory_bytes", std::to_string(terrain.memory_bytes()));
}

// Looking down across the terrain with the sky off, every pixel is ground or sea: the skirts close the
// gaps where tiles of different levels meet. The same view with skirts would fail without the terrain.
TEST_F(GlTest, EndlessTerrainHasNoHoles) {
  render::EndlessTerrain terrain(shaders());
  noise::FbmParams params;
  for (const glm::dvec3& eye : {glm::dvec3(130.0, 700.0, -40.0), glm::dvec3(1e6 + 17.0, 900.0, 1e6 - 5.0)}) {
    terrain.update(params, eye.x, eye.z, true);
    render::EndlessTerrain::Frame frame = frame_at(eye, eye + glm::dvec3(300.0, -450.0, -600.0));
    frame.view.sky = false;
    const ImageRgba8 image = render::render_endless_image(terrain, frame, 320, 180, 1);
    EXPECT_EQ(count_undrawn(image), 0) << "eye at " << eye.x;
  }
}

// Every patch of the tiles near the eye at the top level: more than 65536 tessellated vertices per tile,
// which Mesa's draw module (llvmpipe) numbered with 16 bits in one draw and so dropped whole patches
// (holes through to the background) until the tile's patches were split into smaller draws.
TEST_F(GlTest, EndlessTerrainHasNoHolesAtTheTopLevel) {
  render::EndlessSettings settings;
  settings.target_edge_px = 0.5f;
  render::EndlessTerrain terrain(shaders(), settings);
  const glm::dvec3 eye(178.0, 300.0, 309.0);
  terrain.update(noise::FbmParams{}, eye.x, eye.z, true);
  render::EndlessTerrain::Frame frame = frame_at(eye, eye + glm::dvec3(300.0, -450.0, -600.0));
  frame.view.sky = false;
  const ImageRgba8 image = render::render_endless_image(terrain, frame, 640, 360, 1);
  EXPECT_EQ(count_undrawn(image), 0);
}

// A million metres out the picture does not jitter: moving the eye by a centimetre changes it by a
// fraction of a grey level, as it does at the origin (float world positions would snap by 6 cm there).
TEST_F(GlTest, EndlessTerrainDoesNotJitterFarFromTheOrigin) {
  render::EndlessTerrain terrain(shaders());
  noise::FbmParams params;
  for (double base : {0.0, 1e6}) {
    const glm::dvec3 eye(base + 31.0, 120.0, base - 12.0), target = eye + glm::dvec3(200.0, -60.0, -500.0);
    terrain.update(params, eye.x, eye.z, true);
    const ImageRgba8 a = render::render_endless_image(terrain, frame_at(eye, target), 320, 180, 1);
    const glm::dvec3 moved = eye + glm::dvec3(0.01, 0.0, 0.0);
    const ImageRgba8 b = render::render_endless_image(
        terrain, frame_at(moved, target + glm::dvec3(0.01, 0.0, 0.0)), 320, 180, 1);
    const ImageDifference difference = compare_images(a, b);
    RecordProperty(base == 0.0 ? "mean_difference_origin" : "mean_difference_1e6",
                   std::to_string(difference.mean));
    EXPECT_LT(difference.mean, 0.5) << "base " << base << ", max " << difference.max;
  }
}

// A render a million metres out equals the same terrain rendered with its origin moved there: the
// eye at 2^20 + (37, -55) over the plain terrain, and the eye at (37, -55) over the terrain whose (0, 0)
// shows the noise at (2^20, 2^20). Same tiles, same samples; only the rendering's coordinates differ, and
// camera-relative drawing makes them equal.
TEST_F(GlTest, FarFromTheOriginLooksLikeTheTerrainMovedToTheOrigin) {
  const double far = 1048576.0;  // 2^20 m, a whole number of the coarsest tiles
  noise::FbmParams params;
  params.seed = 11;
  const glm::dvec3 offset(37.0, 0.0, -55.0), look(300.0, -200.0, -700.0);
  render::EndlessTerrain plain(shaders());
  const glm::dvec3 far_eye = glm::dvec3(far, 280.0, far) + offset;
  plain.update(params, far_eye.x, far_eye.z, true);
  const ImageRgba8 a = render::render_endless_image(plain, frame_at(far_eye, far_eye + look), 320, 180, 1);
  render::EndlessSettings moved_settings;
  moved_settings.noise_origin_x = far;
  moved_settings.noise_origin_z = far;
  render::EndlessTerrain moved(shaders(), moved_settings);
  const glm::dvec3 near_eye = glm::dvec3(0.0, 280.0, 0.0) + offset;
  moved.update(params, near_eye.x, near_eye.z, true);
  const ImageRgba8 b = render::render_endless_image(moved, frame_at(near_eye, near_eye + look), 320, 180, 1);
  const ImageDifference difference = compare_images(a, b);
  RecordProperty("max_difference", std::to_string(difference.max));
  EXPECT_LE(difference.max, 2) << "mean " << difference.mean;
  EXPECT_LT(difference.mean, 0.05);
  // ... and it is a picture of terrain, not of nothing: the two halves of the image differ.
  EXPECT_GT(
      compare_images(a, render::render_endless_image(moved, frame_at(near_eye, near_eye - look), 320, 180, 1))
          .mean,
      5.0);
}

// `relief heightmap --origin X,Z --extent W --size N` of a tile's square gives the tile's own samples:
// with N - 1 a power of two the window formula's coordinates are exact too.
TEST_F(GlTest, HeightmapExportOfATileWindowEqualsTheTile) {
  const render::TileLayout layout;
  noise::FbmParams params;
  params.seed = 5;
  render::HeightmapGenerator generator(shaders());
  for (const render::TileKey key : {render::TileKey{0, 3906, -12}, render::TileKey{4, -2, 7}}) {
    const double size = layout.tile_size(key.level);
    generator.generate(params, tile_grid(layout, key, 129));
    const HeightField tile = generator.read_back();
    generator.generate(params, noise::WorldWindow{float(key.x * size), float(key.z * size), float(size)},
                       129);
    const HeightField exported = generator.read_back();
    for (int j = 0; j < 129; ++j)
      for (int i = 0; i < 129; ++i) ASSERT_EQ(exported.at(i, j), tile.at(i + 1, j + 1)) << i << "," << j;
  }
}

// With cpu_generation (--path cpu) every tile is the C++ reference's grid bit for bit (the SIMD path
// uploaded), and the same tile from the GPU pass agrees within the GPU's tolerance.
TEST_F(GlTest, EndlessTilesMadeOnTheCpuAreTheReferenceGrids) {
  noise::FbmParams params;
  params.seed = 11;
  const noise::LayeredTerrain terrain(params);
  render::EndlessSettings settings;
  settings.capacity = 64;
  settings.cpu_generation = true;
  settings.noise_origin_x = 2.0 * settings.layout.tile_size(settings.layout.levels - 1);
  render::EndlessTerrain cpu(shaders(), settings);
  cpu.update(terrain, 300.0, -200.0, true);
  ASSERT_GT(cpu.drawn().size(), 4u);
  settings.cpu_generation = false;
  render::EndlessTerrain gpu(shaders(), settings);
  gpu.update(terrain, 300.0, -200.0, true);
  int checked = 0;
  for (const render::TileKey& key : cpu.drawn()) {
    const double size = settings.layout.tile_size(key.level), spacing = size / (settings.tile_samples - 1);
    const noise::SampleGrid grid{double(key.x) * size - spacing + settings.noise_origin_x,
                                 double(key.z) * size - spacing + settings.noise_origin_z, float(spacing),
                                 settings.tile_samples + 2};
    const HeightField reference =
        noise::generate_heightmap_cpu(terrain, grid, {noise::CpuKernel::reference, 1});
    const HeightField on_cpu = cpu.read_tile(key), on_gpu = gpu.read_tile(key);
    ASSERT_EQ(on_cpu.size(), reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) {
      ASSERT_EQ(on_cpu.values()[k], reference.values()[k])
          << "tile " << key.level << "/" << key.x << "/" << key.z;
      ASSERT_NEAR(on_gpu.values()[k], reference.values()[k], 1e-4 * params.amplitude);
    }
    if (++checked == 6) break;
  }
}
