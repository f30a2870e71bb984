// The SIMD batch against the scalar reference, bit for bit, on every dispatch target this machine runs.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "relief/core/hash.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/terrain_batch.hpp"

namespace relief::noise {
namespace {

// Puts dispatch back to the best target when a test ends, whatever it forced.
struct TargetGuard {
  ~TargetGuard() { force_simd_target(0); }
};

struct Case {
  std::string name;
  LayeredTerrain terrain;
};

FbmParams base_params(Basis basis, Fractal fractal) {
  FbmParams p;
  p.basis = basis;
  p.fractal = fractal;
  p.octaves = 5.0f;
  p.frequency = 1.0f / 300.0f;
  p.amplitude = 200.0f;
  p.offset = 10.0f;
  p.seed = 7;
  return p;
}

std::vector<Case> cases() {
  std::vector<Case> result;
  const Basis bases[] = {Basis::perlin, Basis::value, Basis::simplex, Basis::worley};
  const Fractal fractals[] = {Fractal::fbm,    Fractal::turbulence, Fractal::ridged,     Fractal::hybrid,
                              Fractal::hetero, Fractal::warp,       Fractal::derivative, Fractal::none};
  for (Basis basis : bases) {
    for (Fractal fractal : fractals) {
      if (fractal == Fractal::derivative && basis == Basis::worley) continue;
      const std::string name = std::string(to_string(basis)) + "/" + std::string(to_string(fractal));
      result.push_back({name, base_params(basis, fractal)});
      FbmParams fractional = base_params(basis, fractal);
      fractional.octaves = 3.4f;
      fractional.seed = 0;  // Perlin's reference permutation
      fractional.lacunarity = 2.13f;
      fractional.gain = 0.47f;
      if (fractal == Fractal::warp) fractional.warp_levels = 2;
      result.push_back({name + "/fractional", fractional});
      if (basis != Basis::simplex) {
        FbmParams periodic = base_params(basis, fractal);
        periodic.period = 3;  // not a divisor of 256: corners wrap one by one
        periodic.lacunarity = 3.0f;
        periodic.octaves = 4.0f;
        result.push_back({name + "/period3", periodic});
      }
    }
  }
  for (CellularReturn r : {CellularReturn::f1, CellularReturn::f2, CellularReturn::f2_minus_f1}) {
    for (CellularDistance d :
         {CellularDistance::euclidean, CellularDistance::manhattan, CellularDistance::chebyshev}) {
      FbmParams p = base_params(Basis::worley, Fractal::fbm);
      p.cellular = {r, d, 0.7f};
      result.push_back({"worley/" + std::string(to_string(r)) + "/" + std::string(to_string(d)), p});
    }
  }
  // Shaping and blending: every option on, three layers, one blended through a mask noise.
  LayeredTerrain stack(base_params(Basis::perlin, Fractal::fbm));
  stack.layers[0].shape = {true, false, 1.7f, 25.0f, 0.6f, 1.3f, -4.0f, -50.0f, 260.0f};
  TerrainLayer ridges{base_params(Basis::simplex, Fractal::ridged), {}, LayerBlend::mask, {}, {}};
  ridges.shape.invert = true;
  ridges.shape.power = 0.6f;
  ridges.mask_noise = base_params(Basis::value, Fractal::fbm);
  ridges.mask_noise.amplitude = 0.8f;
  ridges.mask_noise.offset = 0.5f;
  ridges.mask_shape.clamp_high = 0.9f;
  stack.layers.push_back(ridges);
  TerrainLayer cells{base_params(Basis::worley, Fractal::fbm), {}, LayerBlend::max, {}, {}};
  cells.shape.terrace_step = 12.0f;
  cells.shape.terrace_sharpness = 0.0f;
  stack.layers.push_back(cells);
  result.push_back({"stack/shape-mask-max", stack});
  for (LayerBlend blend : {LayerBlend::add, LayerBlend::multiply, LayerBlend::min}) {
    LayeredTerrain two(base_params(Basis::perlin, Fractal::hybrid));
    TerrainLayer second{base_params(Basis::value, Fractal::turbulence), {}, blend, {}, {}};
    second.noise.amplitude = blend == LayerBlend::multiply ? 0.01f : 80.0f;
    two.layers.push_back(second);
    result.push_back({"stack/" + std::string(to_string(blend)), two});
  }
  return result;
}

// Row offsets as the height maps make them, around anchors near and far from the origin.
struct Window {
  double anchor_x, anchor_z;
  float first_x, spacing;
};
// The last spaces samples wider than the cells of fine octaves: lanes then fall in cells far apart.
constexpr Window windows[] = {{0.0, 0.0, -700.0f, 3.37f},
                              {0.0, 0.0, 0.0f, 0.5f},
                              {-3.0e6, 5.12e6, 13.0f, 7.9f},
                              {4096.0, -8192.0, -5000.0f, 97.0f}};

std::uint32_t bits(float v) {
  return std::bit_cast<std::uint32_t>(v);
}

// Widths that leave tails on every vector length (4, 8, 16 lanes).
constexpr std::size_t widths[] = {1, 3, 8, 17, 45};

void expect_rows_equal_reference(const Case& c) {
  const TerrainBatch batch(c.terrain);
  const TerrainEvaluator& reference = batch.evaluator();
  for (const Window& w : windows) {
    const TerrainEvaluator::Anchors anchors = reference.anchor(w.anchor_x, w.anchor_z);
    for (std::size_t width : widths) {
      std::vector<float> xs(width), out(width, -1.0f);
      for (std::size_t i = 0; i < width; ++i) xs[i] = w.first_x + static_cast<float>(i) * w.spacing;
      for (float z : {w.first_x, w.first_x + 91.3f * w.spacing}) {
        batch.row(anchors, xs.data(), z, width, out.data());
        for (std::size_t i = 0; i < width; ++i) {
          const float expected = reference.at(anchors, xs[i], z);
          ASSERT_EQ(bits(out[i]), bits(expected))
              << c.name << " at (" << xs[i] << ", " << z << ") from anchor " << w.anchor_x << ","
              << w.anchor_z << " width " << width << ": simd " << out[i] << ", reference " << expected;
        }
      }
    }
  }
}

void expect_points_equal_reference(const Case& c) {
  const TerrainBatch batch(c.terrain);
  const TerrainEvaluator& reference = batch.evaluator();
  for (const Window& w : windows) {
    const TerrainEvaluator::Anchors anchors = reference.anchor(w.anchor_x, w.anchor_z * 0.5, w.anchor_z);
    const std::size_t count = 37;
    std::vector<float> xs(count), ys(count), zs(count), out(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t h = hash_u32(static_cast<std::uint32_t>(i) * 3 + 11);
      xs[i] = w.first_x + hash_to_unit_float(h) * 900.0f;
      ys[i] = hash_to_unit_float(hash_u32(h)) * 600.0f - 300.0f;
      zs[i] = w.first_x + hash_to_unit_float(hash_u32(h + 1)) * 900.0f;
    }
    batch.points(anchors, xs.data(), ys.data(), zs.data(), count, out.data());
    for (std::size_t i = 0; i < count; ++i) {
      const float expected = reference.at(anchors, xs[i], ys[i], zs[i]);
      ASSERT_EQ(bits(out[i]), bits(expected)) << c.name << " at (" << xs[i] << ", " << ys[i] << ", " << zs[i]
                                              << "): simd " << out[i] << ", reference " << expected;
    }
  }
}

TEST(TerrainBatch, ThisMachineRunsSeveralTargets) {
  const std::vector<std::int64_t> targets = simd_targets();
  ASSERT_FALSE(targets.empty());
  std::string names;
  for (std::int64_t t : targets) names += simd_target_name(t) + " ";
  // x86-64 always has SSSE3-or-better and a one-lane fallback; a second target proves dispatch varies.
  // A build of the baseline alone (RELIEF_SIMD_ALL_TARGETS=OFF) has exactly one.
  if (simd_compiled_every_target()) {
    EXPECT_GE(targets.size(), 2U) << names;
  } else {
    EXPECT_EQ(targets.size(), 1U) << names;
  }
  EXPECT_EQ(simd_target(), targets.front()) << "dispatch picks the best target: " << names;
  const TargetGuard guard;
  force_simd_target(targets.back());
  EXPECT_EQ(simd_target(), targets.back());
}

TEST(TerrainBatch, RowsEqualTheReferenceBitForBitOnEveryTarget) {
  const TargetGuard guard;
  for (std::int64_t target : simd_targets()) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    ASSERT_EQ(simd_target(), target);
    for (const Case& c : cases()) expect_rows_equal_reference(c);
  }
}

TEST(TerrainBatch, PointsIn3DEqualTheReferenceBitForBitOnEveryTarget) {
  const TargetGuard guard;
  for (std::int64_t target : simd_targets()) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    for (const Case& c : cases()) expect_points_equal_reference(c);
  }
}

TEST(TerrainBatch, HeightmapsEqualTheReferenceAndDoNotDependOnTheThreadCount) {
  LayeredTerrain terrain(base_params(Basis::perlin, Fractal::fbm));
  terrain.layers.push_back({base_params(Basis::simplex, Fractal::ridged), {}, LayerBlend::add, {}, {}});
  const WorldWindow window{-1234.5, 98765.0, 3000.0f};
  const int size = 131;  // odd: every row ends in a partial vector
  const HeightField reference = generate_heightmap_cpu(terrain, window, size, {CpuKernel::reference, 1});
  for (int threads : {1, 2, 3, 7}) {
    HeightExtremes extremes;
    const HeightField simd =
        generate_heightmap_cpu(terrain, window, size, {CpuKernel::simd, threads, &extremes});
    float low = reference.values()[0], high = low;
    for (std::size_t k = 0; k < reference.size(); ++k) {
      ASSERT_EQ(bits(simd.values()[k]), bits(reference.values()[k]))
          << "sample " << k << ", " << threads << " threads";
      low = std::min(low, reference.values()[k]);
      high = std::max(high, reference.values()[k]);
    }
    EXPECT_EQ(extremes.min, low);
    EXPECT_EQ(extremes.max, high);
    EXPECT_LT(extremes.min, extremes.max);
  }
  const HeightField grid_reference =
      generate_heightmap_cpu(terrain, SampleGrid{-4096.0, 2048.0, 2.0f, 67}, {CpuKernel::reference, 2});
  const HeightField grid_simd = generate_heightmap_cpu(terrain, SampleGrid{-4096.0, 2048.0, 2.0f, 67});
  for (std::size_t k = 0; k < grid_reference.size(); ++k)
    ASSERT_EQ(bits(grid_simd.values()[k]), bits(grid_reference.values()[k])) << "grid sample " << k;
}

}  // namespace
}  // namespace relief::noise
