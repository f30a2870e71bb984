// The tessellated terrain (--lod tess) on llvmpipe: its level rule in GLSL equals the CPU mirror, it
// leaves no holes, culling drops nothing visible, and it looks like the reference grid with far fewer
// triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../gl/gl_test_environment.hpp"
#include "../support/temp_folder.hpp"
#include "image_compare.hpp"
#include "relief/core/hash.hpp"
#include "relief/gl/objects.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/render/tessellation_lod.hpp"

using namespace relief;
namespace fs = std::filesystem;

namespace {
TerrainPreset tess_preset() {
  TerrainPreset preset;
  preset.heightmap_size = 512;
  preset.grid_size = 512;
  preset.lod.mode = LodMode::tess;
  preset.shading.water = false;  // its blending would hide holes
  return preset;
}

// Pixels the terrain left as cleared (alpha 0): with the sky off, holes in the surface.
int background_pixels(const ImageRgba8& image) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += image.pixel(x, y)[3] == 0;
  return count;
}

// A camera low over the terrain looking across it, so the ground fills the lower part of the picture
// at every distance and level.
render::Camera low_camera(const TerrainPreset& preset) {
  CameraSettings settings = preset.camera;
  settings.pitch_deg = 35.0f;
  settings.distance = 0.25f;
  settings.target_height = 150.0f;
  return render::orbit_camera(settings, preset.window);
}
}  // namespace

// tessellation.glsl and render/tessellation_lod.cpp compute the same levels and the same culling.
TEST_F(GlTest, GlslTessellationRuleEqualsCpuMirror) {
  const TempFolder folder("relief-tess-rule");
  for (const char* name : {"tessellation.glsl", "frame_block.glsl", "bindings.glsl"})
    fs::copy_file(fs::path(RELIEF_SOURCE_DIR) / "src/relief/shaders" / name, folder.path / name);
  std::ofstream(folder.path / "rule.comp.glsl") << R"(#version 450 core
#include "tessellation.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Edges { vec4 edges[]; };  // a.xyz, b.x, b.yz, eye.xy, ...
layout(std430, binding = 1) writeonly buffer Levels { float levels[]; };
uniform vec4 u_planes[6];
uniform uint u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  vec4 p = edges[3 * i], q = edges[3 * i + 1], r = edges[3 * i + 2];
  vec3 a = p.xyz, b = vec3(p.w, q.xy), eye = vec3(q.zw, r.x);
  levels[2 * i] = relief_edge_level(a, b, eye);
  levels[2 * i + 1] = relief_box_visible(min(a, b), max(a, b), u_planes) ? 1.0 : 0.0;
}
)";
  const gl::ShaderLibrary library(folder.path);
  const gl::Program program(library, {{GL_COMPUTE_SHADER, "rule.comp.glsl"}});
  render::TessellationRule rule{612.5f, 5.0f, 64.0f};
  render::Camera camera;
  camera.position = {100.0f, 300.0f, 200.0f};
  camera.yaw_deg = 40.0f;
  camera.pitch_deg = 20.0f;
  const auto planes = render::frustum_planes(camera.projection(1.5f) * camera.view());
  std::vector<float> packed;
  std::vector<glm::vec3> points;
  const std::uint32_t count = 4000;
  for (std::uint32_t i = 0; i < 3 * count; ++i) {
    auto unit = [&](std::uint32_t k) { return hash_to_unit_float(hash_u32(i * 5u + k)); };
    points.emplace_back(unit(1) * 6000.0f - 3000.0f, unit(2) * 800.0f, unit(3) * 6000.0f - 3000.0f);
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::vec3 &a = points[3 * i], &b = points[3 * i + 1], &eye = points[3 * i + 2];
    for (float v : {a.x, a.y, a.z, b.x, b.y, b.z, eye.x, eye.y, eye.z, 0.0f, 0.0f, 0.0f}) packed.push_back(v);
  }
  gl::Buffer input{std::span<const float>(packed)};
  gl::Buffer output(count * 2 * sizeof(float), nullptr);
  rule.view_projection = camera.projection(1.5f) * camera.view();
  rule.viewport_px = {960.0f, 640.0f};
  render::gpu::FrameUniforms uniforms{};
  uniforms.view_projection = rule.view_projection;
  uniforms.viewport_px = rule.viewport_px;
  uniforms.pixels_per_radian = rule.pixels_per_radian;
  uniforms.target_edge_px = rule.target_edge_px;
  uniforms.max_level = rule.max_level;
  render::FrameBlock block;
  block.set(uniforms);
  program.set("u_count", count);
  for (int k = 0; k < 6; ++k) program.set("u_planes[" + std::to_string(k) + "]", planes[std::size_t(k)]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
  program.use();
  glDispatchCompute((count + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const std::vector<float> gpu = output.read<float>(count * 2);
  int visible = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::vec3 &a = points[3 * i], &b = points[3 * i + 1], &eye = points[3 * i + 2];
    EXPECT_NEAR(gpu[2 * i], render::tessellation_edge_level(a, b, eye, rule), 1e-4f * 64.0f) << i;
    const bool cpu_visible = render::box_visible(glm::min(a, b), glm::max(a, b), planes);
    EXPECT_EQ(gpu[2 * i + 1] == 1.0f, cpu_visible) << i;
    visible += cpu_visible;
  }
  EXPECT_GT(visible, 100);  // both outcomes occur
  EXPECT_LT(visible, int(count) - 100);
}

// A closed terrain shows no background through it: the shared edges of patches at different levels
// have the same vertices. Rendered with the sky off and no multisampling, so a hole is a pixel of alpha 0.
TEST_F(GlTest, TessellatedTerrainHasNoHoles) {
  TerrainPreset preset = tess_preset();
  render::TerrainScene scene(shaders(), preset);
  render::TerrainRenderer::View view;
  view.sky = false;
  CameraSettings settings = preset.camera;
  settings.pitch_deg = 89.0f;  // straight down: the window fills the picture, nothing but terrain
  settings.distance = 0.45f;
  settings.fov_deg = 60.0f;
  const render::Camera camera = render::orbit_camera(settings, preset.window);
  for (float target : {2.0f, 6.0f, 20.0f}) {
    preset.lod.target_edge_px = target;
    scene.set_preset(preset);
    const ImageRgba8 image = render::render_image(scene, camera, 400, 300, 1, view);
    EXPECT_EQ(scene.renderer().last_mode(), LodMode::tess);
    EXPECT_EQ(background_pixels(image), 0) << "target " << target << " px";
  }
  // The check can fail: the same camera lifted far enough sees past the window's edge.
  settings.distance = 2.0f;
  const ImageRgba8 wide =
      render::render_image(scene, render::orbit_camera(settings, preset.window), 400, 300, 1, view);
  EXPECT_GT(background_pixels(wide), 1000);
}

// Culling drops only patches outside the view: with and without it the picture is the same, and it
// saves work (fewer triangles) when part of the terrain is behind the camera.
TEST_F(GlTest, CullingKeepsEveryVisiblePatch) {
  render::TerrainScene scene(shaders(), tess_preset());
  const render::Camera camera = low_camera(scene.preset());
  render::TerrainRenderer::View culled, unculled;
  culled.count_triangles = unculled.count_triangles = true;
  unculled.cull = false;
  const ImageRgba8 a = render::render_image(scene, camera, 320, 180, 1, culled);
  const std::size_t culled_triangles = scene.renderer().last_triangle_count();
  const ImageRgba8 b = render::render_image(scene, camera, 320, 180, 1, unculled);
  const std::size_t all_triangles = scene.renderer().last_triangle_count();
  const ImageDifference difference = compare_images(a, b);
  EXPECT_EQ(difference.max, 0) << "mean " << difference.mean;
  EXPECT_LT(culled_triangles, all_triangles * 3 / 4);
  RecordProperty("culled_triangles", std::to_string(culled_triangles));
  RecordProperty("unculled_triangles", std::to_string(all_triangles));
}

// The tessellated terrain looks like the reference grid from the preset's camera, with at least 4x fewer
// triangles. A comparison of geometry, so in the classic light: the atmosphere's far ground behind the
// window contrasts more with the terrain's silhouette, where the two meshes differ by a pixel, than the
// classic sky the bound was set on.
TEST_F(GlTest, TessellationLooksLikeTheGridWithFewerTriangles) {
  TerrainPreset preset;
  preset.heightmap_size = 1024;
  preset.grid_size = 1024;
  preset.shading.atmosphere = false;
  render::TerrainScene scene(shaders(), preset);
  const render::Camera camera = render::orbit_camera(preset.camera, preset.window);
  render::TerrainRenderer::View view;
  view.count_triangles = true;
  const ImageRgba8 grid = render::render_image(scene, camera, 480, 270, 1, view);
  const std::size_t grid_triangles = scene.renderer().last_triangle_count();
  preset.lod.mode = LodMode::tess;
  scene.set_preset(preset);
  const ImageRgba8 tess = render::render_image(scene, camera, 480, 270, 1, view);
  const std::size_t tess_triangles = scene.renderer().last_triangle_count();
  const ImageDifference difference = compare_images(grid, tess);
  RecordProperty("grid_triangles", std::to_string(grid_triangles));
  RecordProperty("tess_triangles", std::to_string(tess_triangles));
  RecordProperty("mean_difference", std::to_string(difference.mean));
  EXPECT_EQ(grid_triangles, std::size_t(1023) * 1023 * 2);
  EXPECT_LE(tess_triangles * 4, grid_triangles);
  EXPECT_LT(difference.mean, 4.0) << "max " << difference.max;
}

namespace {
// The viewer's orbit camera (app/viewer/camera_controller.cpp) after `clicks` wheel clicks towards the
// target from the preset's framing, float for float.
render::Camera viewer_camera_after_clicks(const TerrainPreset& preset, int clicks) {
  const CameraSettings& settings = preset.camera;
  const noise::WorldWindow& window = preset.window;
  const glm::vec3 target(static_cast<float>(window.origin_x) + window.extent * 0.5f, settings.target_height,
                         static_cast<float>(window.origin_z) + window.extent * 0.5f);
  float distance = settings.distance * window.extent;
  for (int i = 0; i < clicks; ++i)
    distance = std::clamp(distance * std::pow(0.88f, 1.0f), 1.0f, window.extent * 20.0f);
  return render::camera_looking_at(target, distance, settings.yaw_deg, settings.pitch_deg, settings.fov_deg,
                                   window.extent);
}

// Pixels of the rectangle [x0, x1) x [y0, y1) (fractions of the image) that are blue: water or sky,
// where the ground is grey rock, green grass or sand.
double blue_fraction(const ImageRgba8& image, double x0, double x1, double y0, double y1) {
  int blue = 0, total = 0;
  for (int y = int(y0 * image.height); y < int(y1 * image.height); ++y) {
    for (int x = int(x0 * image.width); x < int(x1 * image.width); ++x) {
      const auto p = image.pixel(x, y);
      blue += int(p[2]) > int(p[0]) + 24;
      ++total;
    }
  }
  return total ? double(blue) / double(total) : 0.0;
}

// Fraction of pixels whose largest channel difference exceeds `threshold`.
double differing_fraction(const ImageRgba8& a, const ImageRgba8& b, int threshold) {
  int differing = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const auto p = a.pixel(x, y), q = b.pixel(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
      differing += d > threshold;
    }
  }
  return double(differing) / (double(a.width) * double(a.height));
}
}  // namespace

// Issue 14: the default preset in the viewer's default window (1280 x 720) after 12 wheel clicks from
// the start view (the eye about 840 m from the target), and closer: the near hill's patches tessellate
// into more than 65536 vertices, which Mesa's draw module (llvmpipe) numbered with 16 bits in one draw,
// so the near patches vanished into a wall of stretched triangles. Tess must look like the grid there,
// further in, grazing the slope and at the controller's minimum distance.
TEST_F(GlTest, TessellationMatchesTheGridCloseUp) {
  TerrainPreset preset;  // the viewer's built-in default
  render::TerrainScene scene(shaders(), preset);
  const HeightField heights = scene.generator().read_back();
  const noise::WorldWindow& window = preset.window;
  auto ground = [&](float x, float z) {  // the nearest sample's height
    auto index = [&](float t, int size) {
      return std::clamp(int(std::lround(t / window.extent * float(size - 1))), 0, size - 1);
    };
    const int i = index(x - float(window.origin_x), heights.width());
    const int j = index(z - float(window.origin_z), heights.height());
    return heights.values()[std::size_t(j) * std::size_t(heights.width()) + std::size_t(i)] *
           preset.shading.height_scale;
  };
  // A point on the hill's near slope, in the lower middle of the 12-click picture.
  const glm::vec3 slope(178.0f, ground(178.0f, 308.0f), 308.0f);
  const CameraSettings& start = preset.camera;
  const std::vector<std::pair<std::string, render::Camera>> cameras = {
      {"12 clicks", viewer_camera_after_clicks(preset, 12)},
      {"20 clicks", viewer_camera_after_clicks(preset, 20)},
      {"30 clicks", viewer_camera_after_clicks(preset, 30)},
      {"grazing", render::camera_looking_at(slope + glm::vec3(0.0f, 20.0f, 0.0f), 200.0f, start.yaw_deg, 4.0f,
                                            start.fov_deg, window.extent)},
      {"minimum distance", render::camera_looking_at(slope + glm::vec3(0.0f, 1.0f, 0.0f), 1.0f, start.yaw_deg,
                                                     20.0f, start.fov_deg, window.extent)}};
  for (const auto& [name, camera] : cameras) {
    preset.lod.mode = LodMode::grid;
    scene.set_preset(preset);
    const ImageRgba8 grid = render::render_image(scene, camera, 1280, 720, 1);
    preset.lod.mode = LodMode::tess;
    scene.set_preset(preset);
    const ImageRgba8 tess = render::render_image(scene, camera, 1280, 720, 1);
    ASSERT_EQ(scene.renderer().last_mode(), LodMode::tess);
    const double differing = differing_fraction(grid, tess, 48);
    EXPECT_LT(differing, 0.03) << name;
    RecordProperty("differing " + name, std::to_string(differing));
    if (name == "12 clicks") {
      // The lower middle is the hill's near slope, not the sea floor seen through the water.
      EXPECT_LT(blue_fraction(grid, 0.35, 0.65, 0.7, 0.95), 0.05);
      EXPECT_LT(blue_fraction(tess, 0.35, 0.65, 0.7, 0.95), 0.05) << "differing " << differing;
    }
  }
}
