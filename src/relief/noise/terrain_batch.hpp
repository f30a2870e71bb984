#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "relief/noise/layered_terrain.hpp"

namespace relief::noise {

// The layer stack evaluated many samples at a time with SIMD (Google Highway, dispatched at run time
// to the best instruction set the CPU has: SSSE3, SSE4, AVX2, AVX-512). Every lane performs the
// scalar reference's float operations in the reference's order (TerrainEvaluator, fbm.cpp, basis.cpp,
// perlin.cpp), with no contraction into FMA (the build passes -ffp-contract=off), so its heights equal
// the reference's bit for bit on every target and seed; the tests hold that for every basis, fractal
// and option. Only std::pow (a layer's `power` shaping) is taken lane by lane from the C library.
class TerrainBatch {
 public:
  explicit TerrainBatch(const LayeredTerrain& terrain);  // throws relief::Error as TerrainEvaluator does
  ~TerrainBatch();
  TerrainBatch(const TerrainBatch&) = delete;
  TerrainBatch& operator=(const TerrainBatch&) = delete;

  // The anchors of every layer for one world anchor (TerrainEvaluator::anchor).
  const TerrainEvaluator& evaluator() const { return evaluator_; }

  // Heights of `count` ground samples at x offsets xs[0..count) and the z offset `z` (metres from the
  // anchors' world anchor), into out[0..count): the same floats as evaluator().at(anchors, xs[i], z).
  void row(const TerrainEvaluator::Anchors& anchors, const float* xs, float z, std::size_t count,
           float* out) const;
  // The 3D field at (xs[i], ys[i], zs[i]): the same floats as evaluator().at(anchors, x, y, z).
  void points(const TerrainEvaluator::Anchors& anchors, const float* xs, const float* ys, const float* zs,
              std::size_t count, float* out) const;

  struct Plan;

 private:
  TerrainEvaluator evaluator_;
  Plan* plan_;
};

// The SIMD targets this build compiled and this CPU runs, best first (Highway target bits), and the
// name of one ("AVX3", "AVX2", "SSE4", ...).
std::vector<std::int64_t> simd_targets();
std::string simd_target_name(std::int64_t target);
// Whether this build compiled every target the compiler can build (RELIEF_SIMD_ALL_TARGETS) or the
// baseline alone.
bool simd_compiled_every_target();
// The target the batch functions dispatch to now.
std::int64_t simd_target();
// Restricts dispatch to `target` (one of simd_targets()); 0 lifts the restriction. For tests and the
// bench: it changes which code every TerrainBatch in the process runs.
void force_simd_target(std::int64_t target);

}  // namespace relief::noise
