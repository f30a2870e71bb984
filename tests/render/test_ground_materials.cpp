// The ground's materials (ground.glsl, ground_albedo) evaluated on llvmpipe for chosen points: snow
// settles on flat high ground and not on steep faces, stays in hollows longer than on ridges; the
// pipeline's masks tint, darken and grey the ground; the detail fades as a pixel grows and repeats
// only over its period, whose remainder the frame block carries for eye-relative surfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numeric>
#include <span>
#include <vector>

#include "../gl/gl_test_environment.hpp"
#include "../support/temp_folder.hpp"
#include "relief/core/hash.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/program_variants.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/stage.hpp"

using namespace relief;
namespace fs = std::filesystem;

namespace {

struct Point {
  glm::vec3 position{0.0f};
  float height = 0.0f;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  float exposure = 0.0f;
  glm::vec4 masks{0.0f};
  float footprint = 0.05f;
};

// Albedos (display colours: the classic light, so the constants are as written) of `points` under the
// default preset's bands: sea 0, beach 12 m, rock line 260 m, snow line 400 m, rock slope 48 degrees.
std::vector<glm::vec3> albedos(const std::vector<Point>& points, bool materials = true) {
  const TempFolder folder("relief-ground");
  for (const auto& entry : fs::directory_iterator(fs::path(RELIEF_SOURCE_DIR) / "src/relief/shaders"))
    fs::copy_file(entry.path(), folder.path / entry.path().filename());
  std::ofstream(folder.path / "albedo.comp.glsl") << R"(#version 450 core
#include "lighting.glsl"
#include "ground.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };
layout(std430, binding = 1) writeonly buffer Albedos { vec4 albedos[]; };
uniform uint u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  GroundPoint g;
  g.position = points[4 * i].xyz;
  g.height = points[4 * i].w;
  g.normal = normalize(points[4 * i + 1].xyz);
  g.exposure = points[4 * i + 1].w;
  g.masks = points[4 * i + 2];
  g.footprint = points[4 * i + 3].x;
  g.up = vec3(0.0, 1.0, 0.0);
  albedos[i] = vec4(ground_albedo(g), 1.0);
}
)";
  const gl::ShaderLibrary library(folder.path);
  const gl::Program program(library, {{GL_COMPUTE_SHADER, "albedo.comp.glsl"}},
                            gl::shader_defines({{"RELIEF_MATERIALS", materials ? 1 : 0},
                                                {"RELIEF_ATMOSPHERE", 0},
                                                {"RELIEF_AIR_VOLUME", 0},
                                                {"RELIEF_SHADOWS", 0},
                                                {"RELIEF_AMBIENT_OCCLUSION", 0},
                                                {"RELIEF_WIREFRAME", 0}}));
  std::vector<float> packed;
  for (const Point& p : points) {
    for (float v : {p.position.x, p.position.y, p.position.z, p.height, p.normal.x, p.normal.y, p.normal.z,
                    p.exposure, p.masks.x, p.masks.y, p.masks.z, p.masks.w, p.footprint, 0.0f, 0.0f, 0.0f})
      packed.push_back(v);
  }
  gl::Buffer input{std::span<const float>(packed)};
  gl::Buffer output(points.size() * 4 * sizeof(float), nullptr);
  render::FrameDesc desc;  // the default shading's bands
  render::FrameBlock block;
  block.set(render::frame_uniforms(desc));
  const auto count = static_cast<std::uint32_t>(points.size());
  program.set("u_count", count);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
  program.use();
  glDispatchCompute((count + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const std::vector<float> values = output.read<float>(points.size() * 4);
  std::vector<glm::vec3> result;
  for (std::size_t i = 0; i < points.size(); ++i)
    result.emplace_back(values[4 * i], values[4 * i + 1], values[4 * i + 2]);
  return result;
}

float luminance(const glm::vec3& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

// `count` points scattered over 2 km at `height`, with `normal` and the rest of `like`.
std::vector<Point> scattered(int count, float height, const glm::vec3& normal, const Point& like = {}) {
  std::vector<Point> points;
  for (int i = 0; i < count; ++i) {
    Point p = like;
    const auto k = static_cast<std::uint32_t>(i);
    p.position = {hash_to_unit_float(hash_u32(3 * k)) * 2000.0f - 1000.0f, height,
                  hash_to_unit_float(hash_u32(3 * k + 1)) * 2000.0f - 1000.0f};
    p.height = height;
    p.normal = normal;
    points.push_back(p);
  }
  return points;
}

float mean_luminance(const std::vector<glm::vec3>& colours) {
  float sum = 0.0f;
  for (const glm::vec3& c : colours) sum += luminance(c);
  return sum / static_cast<float>(colours.size());
}

float luminance_spread(const std::vector<glm::vec3>& colours) {
  const float mean = mean_luminance(colours);
  float sum = 0.0f;
  for (const glm::vec3& c : colours) sum += (luminance(c) - mean) * (luminance(c) - mean);
  return std::sqrt(sum / static_cast<float>(colours.size()));
}

glm::vec3 tilted(float degrees) {
  return {std::sin(glm::radians(degrees)), std::cos(glm::radians(degrees)), 0.0f};
}

}  // namespace

TEST_F(GlTest, SnowSettlesOnFlatHighGroundAndNotOnSteepFaces) {
  const std::vector<glm::vec3> flat = albedos(scattered(256, 700.0f, tilted(5.0f)));
  const std::vector<glm::vec3> steep = albedos(scattered(256, 700.0f, tilted(65.0f)));
  float flat_darkest = 1.0f, steep_brightest = 0.0f;
  for (const glm::vec3& c : flat) flat_darkest = std::min(flat_darkest, luminance(c));
  for (const glm::vec3& c : steep) steep_brightest = std::max(steep_brightest, luminance(c));
  EXPECT_GT(flat_darkest, 0.8f);      // snow everywhere (its albedo is 0.95)
  EXPECT_LT(steep_brightest, 0.65f);  // rock everywhere
  // At the snow line on moderate slopes, hollows keep more of it than ridges.
  const float hollow =
      mean_luminance(albedos(scattered(256, 400.0f, tilted(25.0f), Point{.exposure = -0.4f})));
  const float ridge = mean_luminance(albedos(scattered(256, 400.0f, tilted(25.0f), Point{.exposure = 0.4f})));
  EXPECT_GT(hollow, ridge + 0.08f) << hollow << " " << ridge;
}

TEST_F(GlTest, ThePipelinesMasksTintDarkenAndGreyTheGround) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const std::vector<glm::vec3> plain = albedos(scattered(256, 100.0f, up));
  const std::vector<glm::vec3> wet =
      albedos(scattered(256, 100.0f, up, Point{.masks = {0.0f, 1.0f, 0.0f, 0.0f}}));
  const std::vector<glm::vec3> silted =
      albedos(scattered(256, 100.0f, up, Point{.masks = {3.0f, 0.0f, 0.0f, 0.0f}}));
  const std::vector<glm::vec3> scree =
      albedos(scattered(256, 100.0f, up, Point{.masks = {0.0f, 0.0f, 3.0f, 0.0f}}));
  EXPECT_NEAR(mean_luminance(wet) / mean_luminance(plain), 0.55f, 0.02f);
  // Grass is green; fresh silt is brown (red over green), scree grey (channels within 5 % of each other).
  auto mean_colour = [](const std::vector<glm::vec3>& colours) {
    return std::accumulate(colours.begin(), colours.end(), glm::vec3(0.0f)) /
           static_cast<float>(colours.size());
  };
  const glm::vec3 grass = mean_colour(plain), silt = mean_colour(silted), stones = mean_colour(scree);
  EXPECT_LT(grass.r / grass.g, 0.9f);
  EXPECT_GT(silt.r / silt.g, 1.05f);
  EXPECT_NEAR(stones.r / stones.g, 1.0f, 0.05f);
  EXPECT_NEAR(stones.b / stones.g, 1.0f, 0.05f);
}

TEST_F(GlTest, GroundDetailFadesAsAPixelGrowsAndRepeatsOnlyOverItsPeriod) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const float near = luminance_spread(albedos(scattered(400, 100.0f, up, Point{.footprint = 0.05f})));
  const float mid = luminance_spread(albedos(scattered(400, 100.0f, up, Point{.footprint = 40.0f})));
  const float far = luminance_spread(albedos(scattered(400, 100.0f, up, Point{.footprint = 5000.0f})));
  EXPECT_GT(near, 0.02f);
  EXPECT_GT(near, mid);   // the fine octaves faded
  EXPECT_LT(far, 1e-5f);  // wider than every octave: none left, one colour
  // The same point one period away has the same albedo; half a period away, not.
  std::vector<Point> points = scattered(64, 100.0f, up);
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    Point moved = points[i];
    moved.position += glm::vec3(RELIEF_GROUND_DETAIL_PERIOD, 0.0f, -RELIEF_GROUND_DETAIL_PERIOD);
    points.push_back(moved);
  }
  for (std::size_t i = 0; i < n; ++i) {
    Point moved = points[i];
    moved.position += glm::vec3(0.5f * RELIEF_GROUND_DETAIL_PERIOD, 0.0f, 0.0f);
    points.push_back(moved);
  }
  const std::vector<glm::vec3> colours = albedos(points);
  int differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_LT(glm::length(colours[i] - colours[n + i]), 1e-4f) << i;
    differing += glm::length(colours[i] - colours[2 * n + i]) > 1e-3f;
  }
  EXPECT_GT(differing, static_cast<int>(n) / 2);
  // Materials off: the bands alone, the same colour wherever the height and slope are the same.
  EXPECT_LT(luminance_spread(albedos(scattered(400, 100.0f, up), false)), 1e-5f);
}

TEST(FrameUniforms, DetailOriginIsTheEyeModuloTheDetailPeriod) {
  render::FrameDesc desc;
  desc.world_eye = glm::dvec3(1.0e6 + 5.25, 3.5, -2.0e6 - 7.75);
  const glm::vec3 origin = render::frame_uniforms(desc).detail_origin;
  const double period = RELIEF_GROUND_DETAIL_PERIOD;
  EXPECT_FLOAT_EQ(origin.x, static_cast<float>(std::fmod(1.0e6 + 5.25, period)));
  EXPECT_FLOAT_EQ(origin.y, 3.5f);
  EXPECT_FLOAT_EQ(origin.z, static_cast<float>(period - std::fmod(2.0e6 + 7.75, period)));
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_GE(origin[axis], 0.0f);
    EXPECT_LT(origin[axis], static_cast<float>(period));
  }
}

// The hydraulic stage's water depth draws rivers and lakes over the window's ground (the sea is off,
// so the water is the stage's): seen straight down, clearly blue pixels where the materials read the
// masks, over 0.5 % of the view more than with the colour bands (whose blue is haze alone).
TEST_F(GlTest, TheHydraulicStagesWaterShowsAsRiversAndLakes) {
  TerrainPreset preset;
  preset.heightmap_size = 129;
  preset.grid_size = 129;
  preset.shading.water = false;
  preset.shading.atmosphere = false;
  preset.shading.fog_density = 0.0f;
  terrain::Stage rain(terrain::find_stage_kind("hydraulic"));
  rain.values.set("steps", 200.0, "test");
  preset.stages.push_back(rain);
  CameraSettings camera = preset.camera;
  camera.pitch_deg = 89.0f;
  camera.distance = 0.9f;
  auto water_pixels = [&](bool materials) {
    preset.shading.materials = materials;
    render::TerrainScene scene(shaders(), preset);
    const ImageRgba8 image =
        render::render_image(scene, render::orbit_camera(camera, preset.window), 160, 160, 1);
    int count = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const auto* p = image.pixel(x, y);
        count += p[2] > p[0] + 25 && p[2] > p[1];
      }
    return count;
  };
  const int with_materials = water_pixels(true), with_bands = water_pixels(false);
  EXPECT_GT(with_materials, with_bands + 160 * 160 / 200) << with_materials << " " << with_bands;
}
