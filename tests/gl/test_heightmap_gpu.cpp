#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "gl_test_environment.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/planet.hpp"
#include "relief/render/gpu_sampler.hpp"
#include "relief/render/heightmap_generator.hpp"

using namespace relief;

namespace {
struct Case {
  std::uint32_t seed;
  int octaves;
};

// The GPU height map of `window` against the CPU reference, texel by texel.
struct MapComparison {
  double worst = 0.0;  // largest |gpu - cpu|, metres
  std::size_t worst_texel = 0;
  float worst_gpu = 0.0f, worst_cpu = 0.0f;
  double largest = 0.0;  // largest |cpu|, metres
};

MapComparison compare_gpu_with_cpu(const gl::ShaderLibrary& library, const noise::FbmParams& params,
                                   const noise::WorldWindow& window, int size) {
  render::HeightmapGenerator generator(library);
  generator.generate(params, window, size);
  const HeightField gpu = generator.read_back();
  const HeightField cpu = noise::generate_heightmap_cpu(params, window, size);
  EXPECT_EQ(gpu.width(), size);
  MapComparison result;
  for (std::size_t k = 0; k < cpu.size(); ++k) {
    const double error = std::abs(double(gpu.values()[k]) - double(cpu.values()[k]));
    result.largest = std::max(result.largest, std::abs(double(cpu.values()[k])));
    if (error > result.worst) {
      result.worst = error;
      result.worst_texel = k;
      result.worst_gpu = gpu.values()[k];
      result.worst_cpu = cpu.values()[k];
    }
  }
  return result;
}
}  // namespace

class HeightmapGpu : public GlTest, public ::testing::WithParamInterface<Case> {};

// Every texel of the GPU map equals the CPU reference within 1e-4 of the amplitude.
TEST_P(HeightmapGpu, EqualsCpuReference) {
  noise::FbmParams params;
  params.seed = GetParam().seed;
  params.octaves = GetParam().octaves;
  params.amplitude = 500.0f;
  params.offset = 20.0f;
  const noise::WorldWindow window{-1500.0f, 700.0f, 3000.0f};
  const MapComparison c = compare_gpu_with_cpu(shaders(), params, window, 256);
  RecordProperty("max_abs_error_m", std::to_string(c.worst));
  EXPECT_LE(c.worst / params.amplitude, 1e-4)
      << "worst texel " << c.worst_texel << ": gpu " << c.worst_gpu << " cpu " << c.worst_cpu;
}

INSTANTIATE_TEST_SUITE_P(SeedsAndOctaves, HeightmapGpu,
                         ::testing::Values(Case{0, 1}, Case{0, 8}, Case{1, 4}, Case{77, 8},
                                           Case{123456789, 12}, Case{0xffffffffu, 16}));

TEST_F(GlTest, HeightmapTextureIsR32FAndUnclamped) {
  noise::FbmParams params;
  params.amplitude = 800.0f;
  render::HeightmapGenerator generator(shaders());
  generator.generate(params, {}, 128);
  EXPECT_EQ(generator.texture().internal_format(), GLenum(GL_R32F));
  const HeightField heights = generator.read_back();
  float low = 1e9f, high = -1e9f;
  for (float h : heights.values()) {
    low = std::min(low, h);
    high = std::max(high, h);
  }
  EXPECT_LT(low, -1.0f);  // a [0, 1] format would have clamped these
  EXPECT_GT(high, 1.0f);
}

TEST_F(GlTest, GenerationRestoresViewportAndFramebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(3, 4, 50, 60);
  render::HeightmapGenerator generator(shaders());
  generator.generate({}, {}, 64);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 3);
  EXPECT_EQ(viewport[1], 4);
  EXPECT_EQ(viewport[2], 50);
  EXPECT_EQ(viewport[3], 60);
  GLint framebuffer = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  EXPECT_EQ(framebuffer, 0);
}

TEST_F(GlTest, GeneratorRefusesBadParameters) {
  render::HeightmapGenerator generator(shaders());
  noise::FbmParams params;
  params.octaves = 17;
  EXPECT_THROW(generator.generate(params, {}, 64), Error);
  EXPECT_THROW(generator.generate({}, {}, 1), Error);
}

TEST_F(GlTest, GpuSamplerEqualsCpuIn2dAnd3d) {
  noise::FbmParams params;
  params.seed = 5;
  params.amplitude = 300.0f;
  std::vector<render::SamplePoint> points;
  for (int i = 0; i < 500; ++i) {
    const float x = float(i) * 17.3f - 4000.0f, y = float(i % 37) * 29.1f, z = float(i % 53) * -41.7f;
    points.push_back({x, y, z, i % 2 == 0 ? 2 : 3});
  }
  render::GpuSampler sampler(shaders());
  const std::vector<float> gpu = sampler.evaluate(params, points);
  const noise::Fbm fbm(params);
  ASSERT_EQ(gpu.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const float cpu = p.dimensions == 2 ? fbm.at(p.x, p.y) : fbm.at(p.x, p.y, p.z);
    EXPECT_NEAR(gpu[i], cpu, 1e-4f * params.amplitude) << "point " << i;
  }
}

namespace {
struct BasisGpuCase {
  const char* name;
  noise::Basis basis;
  noise::CellularParams cellular;
};
}  // namespace

class EveryBasisOnGpu : public GlTest, public ::testing::WithParamInterface<BasisGpuCase> {};

// Each basis in the height-map shader and in the compute sampler (2D and 3D) equals the CPU reference
// within 1e-4 of the amplitude.
TEST_P(EveryBasisOnGpu, EqualsCpuReference) {
  noise::FbmParams params;
  params.basis = GetParam().basis;
  params.cellular = GetParam().cellular;
  params.seed = 31;
  params.octaves = 6;
  params.amplitude = 400.0f;
  const noise::WorldWindow window{-3000.0f, 1000.0f, 5000.0f};
  const MapComparison c = compare_gpu_with_cpu(shaders(), params, window, 128);
  EXPECT_LE(c.worst / params.amplitude, 1e-4) << "height map, worst " << c.worst << " m";

  std::vector<render::SamplePoint> points;
  for (int i = 0; i < 300; ++i)
    points.push_back(
        {float(i) * 23.1f - 3000.0f, float(i % 17) * 31.7f, float(i % 29) * -47.3f, i % 2 == 0 ? 2 : 3});
  render::GpuSampler sampler(shaders());
  const std::vector<float> values = sampler.evaluate(params, points);
  const noise::Fbm fbm(params);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const float expected = p.dimensions == 2 ? fbm.at(p.x, p.y) : fbm.at(p.x, p.y, p.z);
    EXPECT_NEAR(values[i], expected, 1e-4f * params.amplitude)
        << "point " << i << " (" << p.dimensions << "D)";
  }
}

INSTANTIATE_TEST_SUITE_P(Bases, EveryBasisOnGpu,
                         ::testing::Values(BasisGpuCase{"value", noise::Basis::value, {}},
                                           BasisGpuCase{"simplex", noise::Basis::simplex, {}},
                                           BasisGpuCase{"worley_f1", noise::Basis::worley, {}},
                                           BasisGpuCase{"worley_f2_manhattan",
                                                        noise::Basis::worley,
                                                        {noise::CellularReturn::f2,
                                                         noise::CellularDistance::manhattan, 0.9f}},
                                           BasisGpuCase{"worley_f2_minus_f1_chebyshev",
                                                        noise::Basis::worley,
                                                        {noise::CellularReturn::f2_minus_f1,
                                                         noise::CellularDistance::chebyshev, 1.0f}}),
                         [](const auto& test) { return std::string(test.param.name); });

class EveryFractalOnGpu : public GlTest, public ::testing::WithParamInterface<noise::Fractal> {};

TEST_P(EveryFractalOnGpu, EqualsCpuReference) {
  for (noise::Basis basis : {noise::Basis::perlin, noise::Basis::simplex}) {
    noise::FbmParams params;
    params.fractal = GetParam();
    params.basis = basis;
    params.seed = 12;
    params.amplitude = 300.0f;
    params.gain = 0.55f;
    params.warp_levels = basis == noise::Basis::perlin ? 2 : 1;  // both levels of the warp, one per basis
    const noise::WorldWindow window{500.0f, -2500.0f, 4000.0f};
    const MapComparison c = compare_gpu_with_cpu(shaders(), params, window, 128);
    // Relative to the amplitude, or to the field's own size for fractals whose values outgrow it.
    EXPECT_LE(c.worst / std::max(double(params.amplitude), c.largest), 1e-4)
        << noise::to_string(params.fractal) << " of " << noise::to_string(basis) << ": worst " << c.worst
        << " m";
  }
}

INSTANTIATE_TEST_SUITE_P(Fractals, EveryFractalOnGpu,
                         ::testing::Values(noise::Fractal::fbm, noise::Fractal::turbulence,
                                           noise::Fractal::ridged, noise::Fractal::hybrid,
                                           noise::Fractal::hetero, noise::Fractal::warp,
                                           noise::Fractal::derivative, noise::Fractal::none),
                         [](const auto& test) { return std::string(noise::to_string(test.param)); });

namespace {
// The height map (2D) and the compute sampler (2D and 3D points) against the CPU reference, within 1e-4
// of the amplitude or of the field's own size where that is larger.
void expect_gpu_equals_cpu(const gl::ShaderLibrary& library, const noise::FbmParams& params,
                           const std::string& label) {
  const noise::WorldWindow window{-1700.0f, 900.0f, 3500.0f};
  const MapComparison c = compare_gpu_with_cpu(library, params, window, 96);
  const double scale = std::max(double(std::abs(params.amplitude)), c.largest);
  EXPECT_LE(c.worst / scale, 1e-4) << label << ", height map: worst " << c.worst << " m (gpu " << c.worst_gpu
                                   << ", cpu " << c.worst_cpu << ")";
  std::vector<render::SamplePoint> points;
  for (int i = 0; i < 200; ++i)
    points.push_back({float(i) * 29.3f - 2900.0f, float(i % 19) * 37.1f - 300.0f, float(i % 31) * -43.9f,
                      i % 2 == 0 ? 2 : 3});
  render::GpuSampler sampler(library);
  const std::vector<float> values = sampler.evaluate(params, points);
  const noise::Fbm fbm(params);
  int failures = 0;
  for (std::size_t i = 0; i < points.size() && failures < 5; ++i) {
    const auto& p = points[i];
    const float expected = p.dimensions == 2 ? fbm.at(p.x, p.y) : fbm.at(p.x, p.y, p.z);
    const bool close = std::abs(values[i] - expected) <= 1e-4 * scale;
    failures += !close;
    EXPECT_TRUE(close) << label << ", point " << i << " (" << p.dimensions << "D): gpu " << values[i]
                       << " cpu " << expected;
  }
}
}  // namespace

TEST_F(GlTest, DerivativeFractalOfEveryGradientBasisEqualsCpu) {
  for (noise::Basis basis : {noise::Basis::perlin, noise::Basis::value, noise::Basis::simplex}) {
    noise::FbmParams params;
    params.basis = basis;
    params.fractal = noise::Fractal::derivative;
    params.seed = 9;
    params.octaves = 7;
    params.amplitude = 350.0f;
    expect_gpu_equals_cpu(shaders(), params, std::string(noise::to_string(basis)));
  }
}

TEST_F(GlTest, PeriodicNoiseEqualsCpu) {
  for (noise::Basis basis : {noise::Basis::perlin, noise::Basis::value, noise::Basis::worley}) {
    for (noise::Fractal fractal : {noise::Fractal::fbm, noise::Fractal::derivative, noise::Fractal::warp}) {
      if (basis == noise::Basis::worley && fractal == noise::Fractal::derivative) continue;  // refused
      noise::FbmParams params;
      params.basis = basis;
      params.fractal = fractal;
      params.seed = 21;
      params.octaves = 6;
      params.period = 3;  // not a divisor of the permutation's 256: wrapping is really exercised
      params.amplitude = 300.0f;
      params.frequency = 1.0f / 700.0f;
      expect_gpu_equals_cpu(
          shaders(), params,
          std::string(noise::to_string(basis)) + " " + std::string(noise::to_string(fractal)));
    }
  }
}

TEST_F(GlTest, FractionalOctavesEqualCpu) {
  for (noise::Fractal fractal : {noise::Fractal::fbm, noise::Fractal::ridged, noise::Fractal::hybrid,
                                 noise::Fractal::hetero, noise::Fractal::derivative}) {
    noise::FbmParams params;
    params.fractal = fractal;
    params.octaves = 5.3f;
    params.seed = 3;
    params.amplitude = 200.0f;
    expect_gpu_equals_cpu(shaders(), params, std::string(noise::to_string(fractal)) + " at 5.3 octaves");
  }
}

// A terrain of six layers using every blend mode and every shaping operation, a mask among them, on the
// height-map passes and the compute sampler, against the CPU reference.
TEST_F(GlTest, LayeredTerrainEqualsCpu) {
  noise::LayeredTerrain terrain;
  terrain.layers[0].noise.amplitude = 300.0f;
  terrain.layers[0].shape.power = 1.6f;
  noise::TerrainLayer ridges;
  ridges.noise.fractal = noise::Fractal::ridged;
  ridges.noise.basis = noise::Basis::simplex;
  ridges.noise.amplitude = 250.0f;
  ridges.noise.seed = 4;
  ridges.shape.terrace_step = 45.0f;
  ridges.shape.terrace_sharpness = 0.7f;
  ridges.blend = noise::LayerBlend::mask;
  ridges.mask_noise.amplitude = 0.9f;
  ridges.mask_noise.offset = 0.4f;
  ridges.mask_noise.frequency = 1.0f / 2500.0f;
  ridges.mask_shape.power = 2.0f;
  noise::TerrainLayer detail;
  detail.noise.basis = noise::Basis::value;
  detail.noise.fractal = noise::Fractal::derivative;
  detail.noise.amplitude = 30.0f;
  detail.noise.frequency = 1.0f / 200.0f;
  detail.shape.absolute = true;
  detail.shape.invert = true;
  detail.blend = noise::LayerBlend::add;
  noise::TerrainLayer scale;
  scale.noise.fractal = noise::Fractal::none;
  scale.noise.amplitude = 0.2f;
  scale.noise.offset = 1.0f;
  scale.blend = noise::LayerBlend::multiply;
  noise::TerrainLayer cap;
  cap.noise.basis = noise::Basis::worley;
  cap.noise.amplitude = 100.0f;
  cap.noise.octaves = 2.5f;
  cap.shape.scale = 2.0f;
  cap.shape.offset = 300.0f;
  cap.shape.clamp_low = 200.0f;
  cap.shape.clamp_high = 900.0f;
  cap.blend = noise::LayerBlend::min;
  noise::TerrainLayer floor;  // max with a layer bounded on one side only
  floor.noise.basis = noise::Basis::simplex;
  floor.noise.amplitude = 80.0f;
  floor.noise.offset = 240.0f;
  floor.shape.clamp_high = 260.0f;
  floor.blend = noise::LayerBlend::max;
  terrain.layers = {terrain.layers[0], ridges, detail, scale, cap, floor};

  const noise::WorldWindow window{-2000.0f, -1000.0f, 4000.0f};
  render::HeightmapGenerator generator(shaders());
  generator.generate(terrain, window, 128);
  const HeightField gpu = generator.read_back();
  const HeightField cpu = noise::generate_heightmap_cpu(terrain, window, 128);
  double worst = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < cpu.size(); ++k) {
    worst = std::max(worst, std::abs(double(gpu.values()[k]) - cpu.values()[k]));
    largest = std::max(largest, std::abs(double(cpu.values()[k])));
  }
  RecordProperty("max_abs_error_m", std::to_string(worst));
  EXPECT_LE(worst / largest, 1e-4) << "worst " << worst << " m of " << largest;

  std::vector<render::SamplePoint> points;
  for (int i = 0; i < 200; ++i)
    points.push_back({float(i) * 19.7f - 1900.0f, float(i % 23) * 41.3f, 0.0f, 2});
  render::GpuSampler sampler(shaders());
  const std::vector<float> values = sampler.evaluate(terrain, points);
  const noise::TerrainEvaluator evaluator(terrain);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(values[i], evaluator.at(points[i].x, points[i].y), 1e-4 * largest) << i;
  }
  // Regenerating a plain terrain afterwards reuses the textures and gives the plain map again.
  generator.generate(terrain.layers[0].noise, window, 128);
  const HeightField plain = generator.read_back();
  EXPECT_EQ(plain.values()[77],
            noise::generate_heightmap_cpu(terrain.layers[0].noise, window, 128).values()[77]);
}

// A planet's cube face on the GPU (cube_sphere.glsl and 3D noise through the layer passes) equals the
namespace {
// The noises the precision tests run: every basis as fBm, Perlin's ridged, warp and derivative
// fractals, and (flat maps only: a planet has no period) periodic Perlin noise.
struct NamedNoise {
  std::string name;
  noise::FbmParams params;
};
std::vector<NamedNoise> precision_configurations(bool with_periodic) {
  std::vector<NamedNoise> all;
  for (noise::Basis basis :
       {noise::Basis::perlin, noise::Basis::value, noise::Basis::simplex, noise::Basis::worley}) {
    noise::FbmParams p;
    p.basis = basis;
    p.seed = 7;
    all.push_back({std::string(noise::to_string(basis)) + " fbm", p});
  }
  for (noise::Fractal fractal : {noise::Fractal::ridged, noise::Fractal::warp, noise::Fractal::derivative}) {
    noise::FbmParams p;
    p.fractal = fractal;
    p.seed = 7;
    all.push_back({"perlin " + std::string(noise::to_string(fractal)), p});
  }
  if (with_periodic) {
    noise::FbmParams periodic;
    periodic.period = 16;
    periodic.seed = 7;
    all.push_back({"perlin periodic", periodic});
  }
  return all;
}

// The largest second difference along row 0: float rounding of the height where samples are 1 cm apart.
double row_0_second_difference(const HeightField& map) {
  double worst = 0.0;
  for (int i = 2; i < map.width(); ++i)
    worst = std::max(
        worst, std::abs(double(map.at(i, 0)) - 2.0 * double(map.at(i - 1, 0)) + double(map.at(i - 2, 0))));
  return worst;
}
}  // namespace

// CPU reference noise::planet_face, and neighbouring faces share their edge samples.
TEST_F(GlTest, PlanetFaceEqualsCpuReference) {
  noise::PlanetParams planet;
  planet.radius = 60000.0;
  planet.terrain.layers[0].noise.basis = noise::Basis::simplex;
  planet.terrain.layers[0].noise.frequency = 1.0f / 15000.0f;
  planet.terrain.layers[0].noise.amplitude = 1500.0f;
  noise::TerrainLayer ridges;
  ridges.noise.fractal = noise::Fractal::ridged;
  ridges.noise.basis = noise::Basis::value;
  ridges.noise.frequency = 1.0f / 8000.0f;
  ridges.noise.amplitude = 300.0f;
  planet.terrain.layers.push_back(ridges);
  render::HeightmapGenerator generator(shaders());
  const int size = 65;
  HeightField faces[6];
  for (int face = 0; face < 6; ++face) {
    // A whole face is the tile from (-1, -1) with spacing 2 / (size - 1), as noise::planet_face samples it.
    generator.generate_planet_tile(planet.terrain, planet.radius, face, -1.0, -1.0, 2.0 / (size - 1), size);
    faces[face] = generator.read_back();
    const HeightField cpu = noise::planet_face(planet, static_cast<noise::CubeFace>(face), size);
    double worst = 0.0;
    for (std::size_t k = 0; k < cpu.size(); ++k)
      worst = std::max(worst, std::abs(double(faces[face].values()[k]) - cpu.values()[k]));
    EXPECT_LE(worst / 1800.0, 1e-4) << "face " << face << ": worst " << worst << " m";
  }
  // +x at u = 1 and -z at u = -1 are the same cube edge (see noise/planet.cpp). Each tile anchors its
  // noise at its own centre, so the two agree to float rounding of the offsets, not bit for bit.
  for (int j = 0; j < size; ++j) EXPECT_NEAR(faces[0].at(size - 1, j), faces[5].at(0, j), 1e-5 * 1800.0) << j;
}

// The planet at Earth's radius on the GPU (issue 11): tiles of 65 samples about 1 cm apart equal the CPU
// reference (noise::planet_tile) within 1e-4 of the amplitude, no two neighbours on a sloped row are
// equal, and rows are no rougher than on a planet of 1000 m, whose points all lie within the origin's anchor
// square. Before, the shader formed the sphere point in float and a tile this fine held a handful of values.
TEST_F(GlTest, PlanetTilesOneCentimetreApartAreSmoothAtEarthRadius) {
  render::HeightmapGenerator generator(shaders());
  const auto row_second_difference = row_0_second_difference;
  for (const NamedNoise& named : precision_configurations(false)) {
    const noise::FbmParams& params = named.params;
    const std::string& name = named.name;
    noise::PlanetParams planet;
    planet.terrain.layers[0].noise = params;
    auto tile = [&](double radius, int face, double u0, double v0) {
      planet.radius = radius;
      const double spacing = 0.01 / radius;  // about 1 cm: the face step is 0.74 to 1.0 of it on the sphere
      generator.generate_planet_tile(planet.terrain, radius, face, u0, v0, spacing, 65);
      return std::pair{generator.read_back(),
                       noise::planet_tile(planet, static_cast<noise::CubeFace>(face), u0, v0, spacing, 65)};
    };
    double near_worst = 0.0;
    for (const auto& [face, u0, v0] :
         {std::tuple{0, 0.1, 0.2}, std::tuple{3, -0.7, 0.4}, std::tuple{4, 0.9, -0.9},
          std::tuple{2, 0.31, -0.52}, std::tuple{1, -0.2, 0.66}, std::tuple{5, 0.5, 0.5},
          std::tuple{0, -0.8, -0.1}, std::tuple{2, 0.0, 0.9}})
      near_worst = std::max(near_worst, row_second_difference(tile(1000.0, face, u0, v0).first));
    for (const auto& [face, u0, v0] :
         {std::tuple{2, 0.31, -0.52}, std::tuple{1, -0.99, 0.98}, std::tuple{5, 0.0004, 0.6}}) {
      std::optional<std::pair<HeightField, HeightField>> found;
      for (int m = 0; m < 10 && !found; ++m) {
        auto candidate = tile(6371000.0, face, u0 + 1e-6 * m, v0);
        const HeightField& gpu = candidate.first;
        const double sign = gpu.at(64, 0) > gpu.at(0, 0) ? 1.0 : -1.0;
        bool sloped = true;
        for (int i = 16; i < 65; i += 16)
          sloped = sloped && sign * (double(gpu.at(i, 0)) - double(gpu.at(i - 16, 0))) >= 0.002;
        if (sloped) found = std::move(candidate);
      }
      ASSERT_TRUE(found) << name << ": no sloped row on face " << face;
      const auto& [gpu, cpu] = *found;
      int equal = 0;
      double worst = 0.0;
      for (int i = 0; i < 65; ++i) {
        if (i > 0) equal += gpu.at(i, 0) == gpu.at(i - 1, 0);
        for (int j = 0; j < 65; ++j)
          worst = std::max(worst, std::abs(double(gpu.at(i, j)) - double(cpu.at(i, j))));
      }
      EXPECT_EQ(equal, 0) << name << " on face " << face;
      EXPECT_LE(row_second_difference(gpu), 1.5 * near_worst) << name << " on face " << face;
      EXPECT_LE(worst, 1e-4 * params.amplitude) << name << " on face " << face;
    }
  }
}

// A whole face at Earth's radius: the GPU tile anchored at the face's centre (offsets up to 9,000 km in
// float) still equals the CPU reference within 1e-4 of the amplitude.
TEST_F(GlTest, WholePlanetFaceAtEarthRadiusEqualsCpuReference) {
  noise::PlanetParams planet;
  planet.terrain.layers[0].noise.frequency = 1.0f / 400000.0f;
  planet.terrain.layers[0].noise.amplitude = 4000.0f;
  render::HeightmapGenerator generator(shaders());
  for (int face = 0; face < 6; ++face) {
    generator.generate_planet_tile(planet.terrain, planet.radius, face, -1.0, -1.0, 2.0 / 128.0, 129);
    const HeightField gpu = generator.read_back();
    const HeightField cpu = noise::planet_face(planet, static_cast<noise::CubeFace>(face), 129);
    double worst = 0.0;
    for (std::size_t k = 0; k < cpu.size(); ++k)
      worst = std::max(worst, std::abs(double(gpu.values()[k]) - cpu.values()[k]));
    EXPECT_LE(worst, 1e-4 * 4000.0) << "face " << face;
  }
}

// Precision far from the origin (issue 11): rows of samples 1 cm apart at 1e7 m (and -1e7, and 1e6 on a
// diagonal) change at every sample on the GPU too, are no rougher than near the origin (within 1.5x:
// both are the float rounding of the height at 1 cm, see tests/noise/test_precision.cpp), and equal the
// CPU reference within 1e-4 of the amplitude, for every basis and for ridged, warp, derivative and
// periodic noise.
TEST_F(GlTest, RowsOneCentimetreApartAreSmoothFarFromTheOriginOnGpu) {
  const std::vector<NamedNoise> configurations = precision_configurations(true);
  render::HeightmapGenerator generator(shaders());
  const auto second_difference = row_0_second_difference;
  for (const NamedNoise& c : configurations) {
    double near_worst = 0.0;
    for (const auto& [x, z] : {std::pair{37.3, 11.9}, std::pair{-210.5, 96.25}, std::pair{512.0, -700.1},
                               std::pair{1.7, 3.3}, std::pair{700.3, 650.2}}) {
      generator.generate(c.params, noise::WorldWindow{x, z, 0.64f}, 65);
      const HeightField near = generator.read_back();
      HeightField diagonal(65, 1);
      for (int i = 0; i < 65; ++i) diagonal.at(i, 0) = near.at(i, i);
      near_worst = std::max({near_worst, second_difference(near), second_difference(diagonal)});
    }
    for (const auto& [far_x, far_z] :
         {std::pair{1e7 - 100.0, 1e7 - 100.0}, std::pair{-1e7, -1e7}, std::pair{1e6 + 0.3, 1e6 + 0.3}}) {
      // The first window 3.1 m apart whose row 0 is sloped on the GPU (every 16th sample 2 mm or more
      // beyond the one before: no extremum where neighbours may round equal); in float none was.
      std::optional<HeightField> found;
      double x = far_x, z = far_z;
      for (int m = 0; m < 10 && !found; ++m) {
        x = far_x + 3.1 * m;
        z = far_z;
        generator.generate(c.params, noise::WorldWindow{x, z, 0.64f}, 65);
        HeightField candidate = generator.read_back();
        const double sign = candidate.at(64, 0) > candidate.at(0, 0) ? 1.0 : -1.0;
        bool sloped = true;
        for (int i = 16; i < 65; i += 16)
          sloped = sloped && sign * (double(candidate.at(i, 0)) - double(candidate.at(i - 16, 0))) >= 0.002;
        if (sloped) found = std::move(candidate);
      }
      ASSERT_TRUE(found) << c.name << ": no sloped row near " << far_x << "," << far_z;
      const noise::WorldWindow window{x, z, 0.64f};
      const HeightField& gpu = *found;
      const HeightField cpu = noise::generate_heightmap_cpu(c.params, window, 65);
      int equal = 0;
      double worst = 0.0;
      for (int i = 0; i < 65; ++i) {
        if (i > 0) equal += gpu.at(i, 0) == gpu.at(i - 1, 0);
        for (int j = 0; j < 65; ++j)
          worst = std::max(worst, std::abs(double(gpu.at(i, j)) - double(cpu.at(i, j))));
      }
      EXPECT_EQ(equal, 0) << c.name << " at " << x << "," << z;
      EXPECT_LE(second_difference(gpu), 1.5 * near_worst) << c.name << " at " << x << "," << z;
      EXPECT_LE(worst, 1e-4 * c.params.amplitude) << c.name << " at " << x << "," << z;
    }
  }
}
