// Solid textures: the shader (materials.glsl) against the CPU reference, and what makes each material.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../gl/gl_test_environment.hpp"
#include "../support/temp_folder.hpp"
#include "image_compare.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/solid_texture.hpp"
#include "relief/render/mesh_renderer.hpp"

namespace fs = std::filesystem;

namespace relief {
namespace {

// The colours materials.glsl gives at `points`, through a compute shader over the real shader files.
std::vector<glm::vec4> gpu_colours(const noise::SolidTextureParams& params,
                                   const std::vector<glm::vec4>& points) {
  const TempFolder folder("relief-materials");
  for (const char* file : {"materials.glsl", "noise.glsl", "hash.glsl", "bindings.glsl"})
    fs::copy_file(fs::path(RELIEF_SOURCE_DIR) / "src/relief/shaders" / file, folder.path / file);
  std::ofstream(folder.path / "points.comp.glsl") << R"(#version 450 core
#define RELIEF_OCTAVES 1
#define RELIEF_BASIS 2
#include "noise.glsl"
#include "materials.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };
layout(std430, binding = 1) writeonly buffer Colours { vec4 colours[]; };
uniform uint u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  colours[i] = vec4(relief_solid_texture(points[i].xyz), 1.0);
}
)";
  const gl::ShaderLibrary library(folder.path);
  const gl::Program program(library, {{GL_COMPUTE_SHADER, "points.comp.glsl"}},
                            render::material_defines(params));
  render::set_material_uniforms(program, params);
  const auto count = static_cast<std::uint32_t>(points.size());
  program.set("u_count", count);
  gl::Buffer input{std::span<const glm::vec4>(points)};
  gl::Buffer output(points.size() * sizeof(glm::vec4), nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
  program.use();
  glDispatchCompute((count + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  return output.read<glm::vec4>(points.size());
}

std::vector<glm::vec4> seeded_points(std::uint32_t count, float extent) {
  std::vector<glm::vec4> points;
  for (std::uint32_t i = 0; i < count; ++i) {
    auto unit = [&](std::uint32_t k) { return hash_to_unit_float(hash_u32(i * 3u + k)); };
    points.emplace_back((unit(0) - 0.5f) * extent, (unit(1) - 0.5f) * extent, (unit(2) - 0.5f) * extent,
                        0.0f);
  }
  return points;
}

TEST_F(GlTest, SolidTexturesOnTheGpuEqualTheCpuReference) {
  const std::vector<glm::vec4> points = seeded_points(4000, 1.2f);
  for (noise::SolidTexture kind :
       {noise::SolidTexture::wood, noise::SolidTexture::marble, noise::SolidTexture::granite}) {
    SCOPED_TRACE(std::string(noise::to_string(kind)));
    const noise::SolidTextureParams params = noise::default_solid_texture(kind);
    const std::vector<glm::vec4> gpu = gpu_colours(params, points);
    float largest = 0.0f;
    int off = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const noise::Colour cpu = noise::solid_texture(params, points[i].x, points[i].y, points[i].z);
      for (int c = 0; c < 3; ++c) {
        const float d = std::abs(cpu[static_cast<std::size_t>(c)] - gpu[i][c]);
        largest = std::max(largest, d);
        off += d > 1.0f / 255.0f;
      }
    }
    RecordProperty(std::string(noise::to_string(kind)) + "_max_difference", std::to_string(largest));
    EXPECT_LT(largest, 0.02f);
    EXPECT_LT(off, 12) << "channels more than one grey level apart, of 12000";
  }
}

// Wood has rings: along a radius from the growth axis its darkness repeats with the ring spacing, which
// the autocorrelation finds as its first peak.
TEST(SolidTexture, WoodShowsRingsAtItsSpacing) {
  noise::SolidTextureParams wood = noise::default_solid_texture(noise::SolidTexture::wood);
  wood.ring_wobble = 0.0f;
  wood.grain = 0.0f;
  const int n = 2000;
  const float step = 0.0005f;  // 40 samples a ring of 2 cm
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] =
        noise::solid_texture(wood, 0.05f + step * static_cast<float>(i), 0.3f, 0.0f)[0];
  double mean = 0.0;
  for (double x : v) mean += x / n;
  auto correlation = [&](int lag) {
    double sum = 0.0;
    for (int i = 0; i + lag < n; ++i)
      sum += (v[static_cast<std::size_t>(i)] - mean) * (v[static_cast<std::size_t>(i + lag)] - mean);
    return sum;
  };
  int best = 0;
  double best_value = -1e30;
  for (int lag = 10; lag < 80; ++lag) {
    const double c = correlation(lag);
    if (c > best_value) {
      best_value = c;
      best = lag;
    }
  }
  EXPECT_NEAR(best * step, wood.ring_spacing, 0.0011);
  EXPECT_GT(best_value, 0.8 * correlation(0)) << "the rings are not regular";
  // With the wobble back, rings still dominate but are no longer perfect.
  wood.ring_wobble = 0.8f;
  double changed = 0.0;
  for (int i = 0; i < n; ++i)
    changed += std::abs(noise::solid_texture(wood, 0.05f + step * static_cast<float>(i), 0.3f, 0.0f)[0] -
                        v[static_cast<std::size_t>(i)]);
  EXPECT_GT(changed / n, 0.01);
}

// Each material differs from the others and from a plain colour, over the same patch of space.
TEST(SolidTexture, MaterialsDifferFromEachOtherAndFromPlainColour) {
  const noise::SolidTexture kinds[3] = {noise::SolidTexture::wood, noise::SolidTexture::marble,
                                        noise::SolidTexture::granite};
  std::vector<std::vector<float>> luminance(3);
  for (int k = 0; k < 3; ++k) {
    const noise::SolidTextureParams p = noise::default_solid_texture(kinds[k]);
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const noise::Colour c = noise::solid_texture(p, 0.01f * static_cast<float>(i) - 0.3f,
                                                     0.01f * static_cast<float>(j), 0.17f);
        luminance[static_cast<std::size_t>(k)].push_back(0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]);
      }
  }
  for (int k = 0; k < 3; ++k) {
    const std::vector<float>& l = luminance[static_cast<std::size_t>(k)];
    const float low = *std::min_element(l.begin(), l.end()), high = *std::max_element(l.begin(), l.end());
    EXPECT_GT(high - low, 0.15f) << noise::to_string(kinds[k]) << " is nearly a plain colour";
    for (int m = k + 1; m < 3; ++m) {
      double difference = 0.0;
      for (std::size_t i = 0; i < l.size(); ++i)
        difference += std::abs(l[i] - luminance[static_cast<std::size_t>(m)][i]);
      EXPECT_GT(difference / static_cast<double>(l.size()), 0.05)
          << noise::to_string(kinds[k]) << " vs " << noise::to_string(kinds[m]);
    }
  }
  EXPECT_THROW(noise::parse_solid_texture("cheese"), Error);
  noise::SolidTextureParams bad = noise::default_solid_texture(noise::SolidTexture::wood);
  bad.ring_spacing = 0.0f;
  EXPECT_THROW(noise::validate(bad), Error);
}

// The showcase render is deterministic and shows three different materials.
TEST_F(GlTest, MaterialShowcaseIsDeterministic) {
  const ImageRgba8 a = render::render_material_showcase(shaders(), {}, 240, 135, 1);
  const ImageRgba8 b = render::render_material_showcase(shaders(), {}, 240, 135, 1);
  EXPECT_EQ(compare_images(a, b).max, 0);
  // The three logs' middles (a third of the way up the picture's objects) are not the same colour.
  const std::uint8_t *wood = a.pixel(62, 60), *marble = a.pixel(120, 60), *granite = a.pixel(178, 60);
  EXPECT_GT(std::abs(int(wood[2]) - int(marble[2])), 20);
  EXPECT_GT(std::abs(int(marble[0]) - int(granite[0])) + std::abs(int(marble[2]) - int(granite[2])), 10);
}

}  // namespace
}  // namespace relief
