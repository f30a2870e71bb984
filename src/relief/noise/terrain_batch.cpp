// The SIMD twin of the scalar reference (TerrainEvaluator and the bases it calls), compiled once per
// Highway target. Each function below mirrors one reference function operation for operation: the
// same products, sums and selections in the same order, so every lane rounds as the reference does.
// Where the reference branches per point (simplex corners, std::min), the twin computes both sides and
// selects, taking care that the selection also keeps the sign of a zero (std::max is not maxps).

// Which targets are compiled is the build's choice (RELIEF_SIMD_ALL_TARGETS in CMakeLists.txt): by
// default every one this compiler can build, not only the best few, since the tests run each of them
// against the scalar reference.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "relief/noise/terrain_batch.cpp"
#include "relief/noise/terrain_batch.hpp"

#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "relief/noise/terrain_batch_plan.hpp"

HWY_BEFORE_NAMESPACE();
namespace relief::noise {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using VU = hn::Vec<DU>;
using MF = hn::Mask<DF>;

constexpr DF df;
constexpr DI di;
constexpr DU du;

HWY_INLINE VF splat(float v) {
  return hn::Set(df, v);
}
HWY_INLINE VI splat_int(int v) {
  return hn::Set(di, v);
}

// std::min, std::max and std::clamp as libstdc++ defines them: (b < a) ? b : a and (a < b) ? b : a.
HWY_INLINE VF ref_min(VF a, VF b) {
  return hn::IfThenElse(b < a, b, a);
}
HWY_INLINE VF ref_max(VF a, VF b) {
  return hn::IfThenElse(a < b, b, a);
}
HWY_INLINE VF ref_clamp(VF v, VF low, VF high) {
  return ref_min(ref_max(v, low), high);
}

HWY_INLINE VF fade(VF t) {
  return t * t * t * (t * (t * splat(6.0f) - splat(15.0f)) + splat(10.0f));
}
HWY_INLINE VF fade_derivative(VF t) {
  return splat(30.0f) * t * t * (t * (t - splat(2.0f)) + splat(1.0f));
}
HWY_INLINE VF lerp(VF t, VF a, VF b) {
  return a + t * (b - a);
}

HWY_INLINE VF to_float(VI v) {
  return hn::ConvertTo(df, v);
}
HWY_INLINE VI to_int(VF v) {
  return hn::ConvertTo(di, v);
}

// hash.hpp's hash_u32 and hash_combine on 32-bit lanes.
HWY_INLINE VU hash_u32(VU x) {
  x = hn::Xor(x, hn::ShiftRight<16>(x));
  x = x * hn::Set(du, 0x7feb352dU);
  x = hn::Xor(x, hn::ShiftRight<15>(x));
  x = x * hn::Set(du, 0x846ca68bU);
  return hn::Xor(x, hn::ShiftRight<16>(x));
}
HWY_INLINE VU hash_combine(VU seed, VU value) {
  const VU mixed = value + hn::Set(du, 0x9e3779b9U) + hn::ShiftLeft<6>(seed) + hn::ShiftRight<2>(seed);
  return hash_u32(hn::Xor(seed, mixed));
}
HWY_INLINE VU lattice_hash(std::uint32_t key, VI x, VI y) {
  const VU k = hn::Set(du, key);
  return hash_u32(hash_combine(hash_combine(k, hn::BitCast(du, x)), hn::BitCast(du, y)));
}
// lattice_hash(key, x, y) in two steps, so that corners sharing x share the first.
HWY_INLINE VU lattice_column(std::uint32_t key, VI x) {
  return hash_combine(hn::Set(du, key), hn::BitCast(du, x));
}
HWY_INLINE VU lattice_hash_in_column(VU column, VI y) {
  return hash_u32(hash_combine(column, hn::BitCast(du, y)));
}
HWY_INLINE VU lattice_hash(std::uint32_t key, VI x, VI y, VI z) {
  return hash_u32(hash_combine(lattice_hash(key, x, y), hn::BitCast(du, z)));
}
// hash_to_signed_float and hash_to_unit_float: h >> 8 < 2^24 converts exactly.
HWY_INLINE VF hash_to_signed_float(VU h) {
  return to_float(hn::BitCast(di, hn::ShiftRight<8>(h))) * splat(2.0f / 16777216.0f) - splat(1.0f);
}
HWY_INLINE VF hash_to_unit_float(VU h) {
  return to_float(hn::BitCast(di, hn::ShiftRight<8>(h))) * splat(1.0f / 16777216.0f);
}

// wrap_lattice: c modulo `period` in [0, period). The quotient is estimated in float and the remainder
// corrected until exact; every step keeps r congruent to c, so the result is the exact residue.
HWY_INLINE VI wrap(VI c, int period) {
  if (period == 0) return c;
  const VF inverse = splat(1.0f / static_cast<float>(period));
  const VI p = splat_int(period);
  VI r = c;
  for (int round = 0; round < 3; ++round) r = r - to_int(hn::Floor(to_float(r) * inverse)) * p;
  r = hn::IfThenElse(r < hn::Zero(di), r + p, r);
  r = hn::IfThenElse(r < p, r, r - p);
  return r;
}

HWY_INLINE VI gather(const std::int32_t* table, VI index) {
  return hn::GatherIndex(di, table, index);
}
HWY_INLINE VI cell_index(VI x, VI y) {
  const VI low = splat_int(255);
  return hn::Or(hn::ShiftLeft<8>(hn::And(y, low)), hn::And(x, low));
}

struct Point2 {
  VI cell_x, cell_y;
  VF x, y;
};
struct Point3 {
  VI cell_x, cell_y, cell_z;
  VF x, y, z;
};
struct Sample2 {
  VF value, dx, dy;
};
struct Sample3 {
  VF value, dx, dy, dz;
};

// fbm.cpp's split_offset / lattice_point.
HWY_INLINE void split_offset(int anchor_cell, float anchor_fraction, VF offset, VI& cell, VF& local) {
  const VF whole = hn::Floor(offset);
  cell = splat_int(anchor_cell) + to_int(whole);
  local = splat(anchor_fraction) + (offset - whole);
}
HWY_INLINE Point2 lattice_point(const OctaveAnchor& a, VF x, VF y) {
  Point2 p;
  split_offset(a.cell[0], a.fraction[0], x, p.cell_x, p.x);
  split_offset(a.cell[1], a.fraction[1], y, p.cell_y, p.y);
  return p;
}
HWY_INLINE Point3 lattice_point(const OctaveAnchor& a, VF x, VF y, VF z) {
  Point3 p;
  split_offset(a.cell[0], a.fraction[0], x, p.cell_x, p.x);
  split_offset(a.cell[1], a.fraction[1], y, p.cell_y, p.y);
  split_offset(a.cell[2], a.fraction[2], z, p.cell_z, p.z);
  return p;
}

// ---- Perlin (perlin.cpp) ----

// A code gx * 4 + gy (gradient_code_2d), sign-extended from byte `Byte` of a word, decoded to floats.
template <int Byte>
HWY_INLINE void decode_gradient(VI word, VF& gx, VF& gy) {
  const VI code = hn::ShiftRight<24>(hn::ShiftLeft<24 - 8 * Byte>(word));
  const VI x = hn::ShiftRight<2>(code + splat_int(1));
  gx = to_float(x);
  gy = to_float(code - hn::ShiftLeft<2>(x));
}

// The cell words of cells (X, Y). Neighbouring samples of a row mostly share one lattice row and a
// few cells (an octave's cells are usually larger than the sample spacing): then the words are one
// load of consecutive cells and a permutation of lanes, much cheaper than a gather (measured: the
// gather was a third of a Perlin octave on AVX-512).
HWY_INLINE VI cell_words(const BatchTables& tables, VI X, VI Y) {
  constexpr int stride = BatchTables::cell_row_stride;
  const std::int32_t* words = tables.cell_codes.data();
  const VI low = splat_int(255);
  if constexpr (hn::MaxLanes(df) > 1) {
    const int first_x = hn::GetLane(X), first_y = hn::GetLane(Y);
    const VI delta = X - splat_int(first_x);
    const auto within = hn::And(
        hn::RebindMask(di, hn::BitCast(du, delta) < hn::Set(du, static_cast<std::uint32_t>(hn::Lanes(df)))),
        Y == splat_int(first_y));
    if (hn::AllTrue(di, within)) {
      const VI run = hn::LoadU(di, words + (first_y & 255) * stride + (first_x & 255));
      return hn::TableLookupLanes(run, hn::IndicesFromVec(di, delta));
    }
  }
  return gather(words, hn::And(Y, low) * splat_int(stride) + hn::And(X, low));
}

template <bool WithDerivative>
HWY_INLINE Sample2 perlin2(const BatchTables& tables, const Point2& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy);
  const VF x = p.x - fx, y = p.y - fy;
  const VF u = fade(x), v = fade(y);
  VF gx00, gy00, gx10, gy10, gx01, gy01, gx11, gy11;
  if (period == 0) {
    const VI word = cell_words(tables, X, Y);
    decode_gradient<0>(word, gx00, gy00);
    decode_gradient<1>(word, gx10, gy10);
    decode_gradient<2>(word, gx01, gy01);
    decode_gradient<3>(word, gx11, gy11);
  } else {
    const VI one = splat_int(1);
    const VI X0 = wrap(X, period), X1 = wrap(X + one, period), Y0 = wrap(Y, period),
             Y1 = wrap(Y + one, period);
    const std::int32_t* codes = tables.corner_codes.data();
    decode_gradient<0>(gather(codes, cell_index(X0, Y0)), gx00, gy00);
    decode_gradient<0>(gather(codes, cell_index(X1, Y0)), gx10, gy10);
    decode_gradient<0>(gather(codes, cell_index(X0, Y1)), gx01, gy01);
    decode_gradient<0>(gather(codes, cell_index(X1, Y1)), gx11, gy11);
  }
  const VF x1 = x - splat(1.0f), y1 = y - splat(1.0f);
  const VF n00 = gx00 * x + gy00 * y, n10 = gx10 * x1 + gy10 * y;
  const VF n01 = gx01 * x + gy01 * y1, n11 = gx11 * x1 + gy11 * y1;
  const VF near = lerp(u, n00, n10), far = lerp(u, n01, n11);
  Sample2 s{lerp(v, near, far), hn::Zero(df), hn::Zero(df)};
  if constexpr (WithDerivative) {
    const VF dfu = fade_derivative(x), dfv = fade_derivative(y);
    s.dx = lerp(v, dfu * (n10 - n00) + lerp(u, gx00, gx10), dfu * (n11 - n01) + lerp(u, gx01, gx11));
    s.dy = dfv * (far - near) + lerp(v, lerp(u, gy00, gy10), lerp(u, gy01, gy11));
  }
  return s;
}

// perlin.hpp's grad(): the 12 (+4) edge directions picked by hash & 15.
HWY_INLINE VF grad(VI hash, VF x, VF y, VF z) {
  const VI h = hn::And(hash, splat_int(15));
  const auto below8 = hn::RebindMask(df, h < splat_int(8));
  const auto below4 = hn::RebindMask(df, h < splat_int(4));
  const auto x_axis = hn::RebindMask(df, hn::Or(h == splat_int(12), h == splat_int(14)));
  const VF u = hn::IfThenElse(below8, x, y);
  const VF v = hn::IfThenElse(below4, y, hn::IfThenElse(x_axis, x, z));
  const auto u_negative = hn::RebindMask(df, hn::And(h, splat_int(1)) != hn::Zero(di));
  const auto v_negative = hn::RebindMask(df, hn::And(h, splat_int(2)) != hn::Zero(di));
  return hn::IfThenElse(u_negative, hn::Neg(u), u) + hn::IfThenElse(v_negative, hn::Neg(v), v);
}

template <bool WithDerivative>
HWY_INLINE Sample3 perlin3(const BatchTables& tables, const Point3& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y), fz = hn::Floor(p.z);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy), Z = p.cell_z + to_int(fz);
  const VF x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const VF u = fade(x), v = fade(y), w = fade(z);
  // hash3(x, y, z) = p(p(p(x & 255) + (y & 255)) + (z & 255)), taken corner by corner as
  // perlin3_derivative does (the reference algorithm's chained offsets give the same hashes).
  const VI one = splat_int(1), low = splat_int(255);
  const std::int32_t* perm = tables.perm.data();
  const VI xs[2] = {hn::And(wrap(X, period), low), hn::And(wrap(X + one, period), low)};
  const VI ys[2] = {hn::And(wrap(Y, period), low), hn::And(wrap(Y + one, period), low)};
  const VI zs[2] = {hn::And(wrap(Z, period), low), hn::And(wrap(Z + one, period), low)};
  const VF one_f = splat(1.0f);
  const VF ox[2] = {x, x - one_f}, oy[2] = {y, y - one_f}, oz[2] = {z, z - one_f};
  VF n[8];
  VI h[8];
  for (int dx = 0; dx < 2; ++dx) {
    const VI a = gather(perm, xs[dx]);
    for (int dy = 0; dy < 2; ++dy) {
      const VI b = gather(perm, a + ys[dy]);
      for (int dz = 0; dz < 2; ++dz) {
        const int c = dx + 2 * dy + 4 * dz;
        h[c] = gather(perm, b + zs[dz]);
        n[c] = grad(h[c], ox[dx], oy[dy], oz[dz]);
      }
    }
  }
  const VF x00 = lerp(u, n[0], n[1]), x10 = lerp(u, n[2], n[3]);
  const VF x01 = lerp(u, n[4], n[5]), x11 = lerp(u, n[6], n[7]);
  const VF near = lerp(v, x00, x10), far = lerp(v, x01, x11);
  Sample3 s{lerp(w, near, far), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
  if constexpr (WithDerivative) {
    const VF zero = hn::Zero(df);
    VF gx[8], gy[8], gz[8];
    for (int c = 0; c < 8; ++c) {
      gx[c] = grad(h[c], one_f, zero, zero);
      gy[c] = grad(h[c], zero, one_f, zero);
      gz[c] = grad(h[c], zero, zero, one_f);
    }
    auto blend = [&](const VF* g) {
      return lerp(w, lerp(v, lerp(u, g[0], g[1]), lerp(u, g[2], g[3])),
                  lerp(v, lerp(u, g[4], g[5]), lerp(u, g[6], g[7])));
    };
    s.dx =
        fade_derivative(x) * lerp(w, lerp(v, n[1] - n[0], n[3] - n[2]), lerp(v, n[5] - n[4], n[7] - n[6])) +
        blend(gx);
    s.dy = fade_derivative(y) * lerp(w, x10 - x00, x11 - x01) + blend(gy);
    s.dz = fade_derivative(z) * (far - near) + blend(gz);
  }
  return s;
}

// ---- Value noise (basis.cpp) ----

HWY_INLINE Sample2 value2(std::uint32_t key, const Point2& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy);
  const VF tx = p.x - fx, ty = p.y - fy;
  const VF u = fade(tx), v = fade(ty);
  const VI one = splat_int(1);
  const VI X0 = wrap(X, period), X1 = wrap(X + one, period), Y0 = wrap(Y, period), Y1 = wrap(Y + one, period);
  const VU column0 = lattice_column(key, X0), column1 = lattice_column(key, X1);
  const VF v00 = hash_to_signed_float(lattice_hash_in_column(column0, Y0));
  const VF v10 = hash_to_signed_float(lattice_hash_in_column(column1, Y0));
  const VF v01 = hash_to_signed_float(lattice_hash_in_column(column0, Y1));
  const VF v11 = hash_to_signed_float(lattice_hash_in_column(column1, Y1));
  const VF near = lerp(u, v00, v10), far = lerp(u, v01, v11);
  return {lerp(v, near, far), fade_derivative(tx) * lerp(v, v10 - v00, v11 - v01),
          fade_derivative(ty) * (far - near)};
}

HWY_INLINE Sample3 value3(std::uint32_t key, const Point3& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y), fz = hn::Floor(p.z);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy), Z = p.cell_z + to_int(fz);
  const VF tx = p.x - fx, ty = p.y - fy, tz = p.z - fz;
  const VF u = fade(tx), v = fade(ty), w = fade(tz);
  const VI one = splat_int(1);
  const VI xs[2] = {wrap(X, period), wrap(X + one, period)};
  const VI ys[2] = {wrap(Y, period), wrap(Y + one, period)};
  const VI zs[2] = {wrap(Z, period), wrap(Z + one, period)};
  auto at = [&](int dx, int dy, int dz) {
    return hash_to_signed_float(lattice_hash(key, xs[dx], ys[dy], zs[dz]));
  };
  const VF c000 = at(0, 0, 0), c100 = at(1, 0, 0), c010 = at(0, 1, 0), c110 = at(1, 1, 0);
  const VF c001 = at(0, 0, 1), c101 = at(1, 0, 1), c011 = at(0, 1, 1), c111 = at(1, 1, 1);
  const VF x00 = lerp(u, c000, c100), x10 = lerp(u, c010, c110);
  const VF x01 = lerp(u, c001, c101), x11 = lerp(u, c011, c111);
  const VF near = lerp(v, x00, x10), far = lerp(v, x01, x11);
  const VF dx =
      fade_derivative(tx) * lerp(w, lerp(v, c100 - c000, c110 - c010), lerp(v, c101 - c001, c111 - c011));
  const VF dy = fade_derivative(ty) * lerp(w, x10 - x00, x11 - x01);
  return {lerp(w, near, far), dx, dy, fade_derivative(tz) * (far - near)};
}

// ---- Simplex (basis.cpp) ----

// The gradient tables of basis.cpp, read by hash; padded with zeros to 64 entries so that a vector
// of any width loads whole.
alignas(64) constexpr float simplex_gradient2_x[64] = {1, -1, 1, -1, 1, -1, 0, 0};
alignas(64) constexpr float simplex_gradient2_y[64] = {1, 1, -1, -1, 0, 0, 1, -1};
alignas(64) constexpr float gradient3_x[64] = {1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0};
alignas(64) constexpr float gradient3_y[64] = {1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1};
alignas(64) constexpr float gradient3_z[64] = {0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1};

// table[index] for index in [0, Entries): a permutation of lanes when the table fits one or two
// vectors (a gather costs several times as much), else a gather.
template <std::size_t Entries>
HWY_INLINE VF lookup(const float* table, VI index) {
  constexpr std::size_t lanes = hn::MaxLanes(df);
  if constexpr (lanes >= Entries) {
    return hn::TableLookupLanes(hn::Load(df, table), hn::IndicesFromVec(df, index));
  } else if constexpr (2 * lanes >= Entries && lanes >= 4) {
    const auto indices = hn::IndicesFromVec(df, hn::And(index, splat_int(static_cast<int>(lanes) - 1)));
    const VF low = hn::TableLookupLanes(hn::Load(df, table), indices);
    const VF high = hn::TableLookupLanes(hn::Load(df, table + lanes), indices);
    return hn::IfThenElse(
        hn::RebindMask(df, hn::And(index, splat_int(static_cast<int>(lanes))) != hn::Zero(di)), high, low);
  } else {
    return hn::GatherIndex(df, table, index);
  }
}

// add_simplex_corner: added only where r > 0 (a select, not a sum with zero, which would turn -0 to +0).
// `Sample` is Sample2 or Sample3, its components after the value in order.
template <bool WithDerivative, int Dimensions, class Sample>
HWY_INLINE void add_simplex_corner(Sample& sum, VF r, const VF* g, const VF* d) {
  const auto inside = r > hn::Zero(df);
  VF gd = g[0] * d[0] + g[1] * d[1];
  if constexpr (Dimensions == 3) gd = gd + g[2] * d[2];
  const VF r2 = r * r;
  const VF r4 = r2 * r2;
  sum.value = hn::IfThenElse(inside, sum.value + r4 * gd, sum.value);
  if constexpr (WithDerivative) {
    const VF k = splat(-8.0f) * r2 * r * gd;
    VF* slopes[3] = {&sum.dx, &sum.dy, nullptr};
    if constexpr (Dimensions == 3) slopes[2] = &sum.dz;
    for (int a = 0; a < Dimensions; ++a)
      *slopes[a] = hn::IfThenElse(inside, *slopes[a] + (r4 * g[a] + k * d[a]), *slopes[a]);
  }
}

HWY_INLINE VF select01(MF m) {
  return hn::IfThenElseZero(m, splat(1.0f));
}
HWY_INLINE VI select01_int(MF m) {
  return hn::IfThenElseZero(hn::RebindMask(di, m), splat_int(1));
}

// `p` is in the skewed lattice (simplex2_sum).
template <bool WithDerivative>
HWY_INLINE Sample2 simplex2(std::uint32_t key, const Point2& p) {
  const float unskew = simplex_unskew2;
  const VF fi = hn::Floor(p.x), fj = hn::Floor(p.y);
  const VI i = p.cell_x + to_int(fi), j = p.cell_y + to_int(fj);
  const VF sx = p.x - fi, sy = p.y - fj;
  const VF t = (sx + sy) * splat(unskew);
  const VF x0 = sx - t, y0 = sy - t;
  const MF first_x = x0 > y0;
  const VF i1 = select01(first_x), j1 = hn::IfThenElse(first_x, hn::Zero(df), splat(1.0f));
  const VF x1 = x0 - i1 + splat(unskew), y1 = y0 - j1 + splat(unskew);
  const VF x2 = x0 - splat(1.0f) + splat(2.0f * unskew), y2 = y0 - splat(1.0f) + splat(2.0f * unskew);
  Sample2 sum{hn::Zero(df), hn::Zero(df), hn::Zero(df)};
  auto corner = [&](VF cx, VF cy, VI ci, VI cj) {
    const VF r = splat(0.5f) - cx * cx - cy * cy;
    const VI index = hn::BitCast(di, hn::And(lattice_hash(key, ci, cj), hn::Set(du, 7U)));
    const VF g[2] = {lookup<8>(simplex_gradient2_x, index), lookup<8>(simplex_gradient2_y, index)};
    const VF d[2] = {cx, cy};
    add_simplex_corner<WithDerivative, 2>(sum, r, g, d);
  };
  const VI i1_int = select01_int(first_x);
  corner(x0, y0, i, j);
  corner(x1, y1, i + i1_int, j + (splat_int(1) - i1_int));
  corner(x2, y2, i + splat_int(1), j + splat_int(1));
  const VF scale = splat(70.0f);
  return {scale * sum.value, scale * sum.dx, scale * sum.dy};
}

template <bool WithDerivative>
HWY_INLINE Sample3 simplex3(std::uint32_t key, const Point3& p) {
  const float unskew = simplex_unskew3;
  const VF fi = hn::Floor(p.x), fj = hn::Floor(p.y), fk = hn::Floor(p.z);
  const VI i = p.cell_x + to_int(fi), j = p.cell_y + to_int(fj), k = p.cell_z + to_int(fk);
  const VF sx = p.x - fi, sy = p.y - fj, sz = p.z - fk;
  const VF t = (sx + sy + sz) * splat(unskew);
  const VF x0 = sx - t, y0 = sy - t, z0 = sz - t;
  // The tetrahedron of simplex3_sum's branches, as masks: a = x0 >= y0, b = y0 >= z0, c = x0 >= z0.
  const MF a = x0 >= y0, b = y0 >= z0, c = x0 >= z0;
  const MF i1 = hn::And(a, hn::Or(b, c));
  const MF j1 = hn::AndNot(a, b);
  // k1 = a ? !b && !c : !b, k2 = a ? !b : !(b && c), rewritten without selects; all eight
  // combinations of a, b, c give the branches' values.
  const MF k1 = hn::Not(hn::Or(b, hn::And(a, c)));
  const MF i2 = hn::Or(a, hn::And(b, c));
  const MF j2 = hn::Or(hn::Not(a), b);
  const MF k2 = hn::Not(hn::And(b, hn::Or(a, c)));
  Sample3 sum{hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
  auto corner = [&](VF cx, VF cy, VF cz, VI ci, VI cj, VI ck) {
    const VF r = splat(0.5f) - cx * cx - cy * cy - cz * cz;
    const VI index = hn::BitCast(di, hn::And(lattice_hash(key, ci, cj, ck), hn::Set(du, 15U)));
    const VF g[3] = {lookup<16>(gradient3_x, index), lookup<16>(gradient3_y, index),
                     lookup<16>(gradient3_z, index)};
    const VF d[3] = {cx, cy, cz};
    add_simplex_corner<WithDerivative, 3>(sum, r, g, d);
  };
  auto offset = [&](VF value, VF step, float times) { return value - step + splat(times * unskew); };
  const VF one = splat(1.0f);
  corner(x0, y0, z0, i, j, k);
  corner(offset(x0, select01(i1), 1.0f), offset(y0, select01(j1), 1.0f), offset(z0, select01(k1), 1.0f),
         i + select01_int(i1), j + select01_int(j1), k + select01_int(k1));
  corner(offset(x0, select01(i2), 2.0f), offset(y0, select01(j2), 2.0f), offset(z0, select01(k2), 2.0f),
         i + select01_int(i2), j + select01_int(j2), k + select01_int(k2));
  const VI one_int = splat_int(1);
  corner(offset(x0, one, 3.0f), offset(y0, one, 3.0f), offset(z0, one, 3.0f), i + one_int, j + one_int,
         k + one_int);
  const VF scale = splat(76.0f);
  return {scale * sum.value, scale * sum.dx, scale * sum.dy, scale * sum.dz};
}

// ---- Worley (basis.cpp) ----

HWY_INLINE VF cell_distance(CellularDistance kind, VF dx, VF dy) {
  // The reference adds a third component of 0 (or takes its max); with distances >= +0 that changes
  // no bit, so the twin leaves it out.
  switch (kind) {
    case CellularDistance::manhattan:
      return hn::Abs(dx) + hn::Abs(dy);
    case CellularDistance::chebyshev:
      return ref_max(hn::Abs(dx), hn::Abs(dy));
    case CellularDistance::euclidean:
      break;
  }
  return dx * dx + dy * dy;
}
HWY_INLINE VF cell_distance(CellularDistance kind, VF dx, VF dy, VF dz) {
  switch (kind) {
    case CellularDistance::manhattan:
      return hn::Abs(dx) + hn::Abs(dy) + hn::Abs(dz);
    case CellularDistance::chebyshev:
      return ref_max(ref_max(hn::Abs(dx), hn::Abs(dy)), hn::Abs(dz));
    case CellularDistance::euclidean:
      break;
  }
  return dx * dx + dy * dy + dz * dz;
}
HWY_INLINE VF cellular_result(const CellularParams& params, VF f1, VF f2) {
  if (params.distance == CellularDistance::euclidean) {
    f1 = hn::Sqrt(f1);
    f2 = hn::Sqrt(f2);
  }
  switch (params.result) {
    case CellularReturn::f2:
      return f2;
    case CellularReturn::f2_minus_f1:
      return f2 - f1;
    case CellularReturn::f1:
      break;
  }
  return f1;
}
HWY_INLINE VF feature_offset(VU h, float jitter) {
  return splat(0.5f) + splat(jitter) * (hash_to_unit_float(h) - splat(0.5f));
}

HWY_INLINE VF cellular2(std::uint32_t key, const CellularParams& params, const Point2& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy);
  const VF px = p.x - fx, py = p.y - fy;
  VF f1 = splat(1e30f), f2 = splat(1e30f);
  VU columns[3];
  for (int dx = -1; dx <= 1; ++dx) columns[dx + 1] = lattice_column(key, wrap(X + splat_int(dx), period));
  for (int dy = -1; dy <= 1; ++dy) {
    const VI cy = wrap(Y + splat_int(dy), period);
    for (int dx = -1; dx <= 1; ++dx) {
      const VU h = lattice_hash_in_column(columns[dx + 1], cy);
      const VF ox = splat(static_cast<float>(dx)) + feature_offset(h, params.jitter) - px;
      const VF oy = splat(static_cast<float>(dy)) + feature_offset(hash_u32(h), params.jitter) - py;
      const VF d = cell_distance(params.distance, ox, oy);
      // Distances are >= +0 and never NaN for finite points: minps / maxps pick the same bits as
      // std::min / std::max there, in one operation instead of two.
      f2 = hn::Min(f2, hn::Max(f1, d));
      f1 = hn::Min(f1, d);
    }
  }
  return cellular_result(params, f1, f2);
}

HWY_INLINE VF cellular3(std::uint32_t key, const CellularParams& params, const Point3& p, int period) {
  const VF fx = hn::Floor(p.x), fy = hn::Floor(p.y), fz = hn::Floor(p.z);
  const VI X = p.cell_x + to_int(fx), Y = p.cell_y + to_int(fy), Z = p.cell_z + to_int(fz);
  const VF px = p.x - fx, py = p.y - fy, pz = p.z - fz;
  VF f1 = splat(1e30f), f2 = splat(1e30f);
  // lattice_hash(key, x, y, z) = hash_u32(hash_combine(lattice_hash(key, x, y), z)): the nine (x, y)
  // hashes first, shared by the three layers in z.
  VU columns[3];
  for (int dx = -1; dx <= 1; ++dx) columns[dx + 1] = lattice_column(key, wrap(X + splat_int(dx), period));
  VU planar[3][3];
  for (int dy = -1; dy <= 1; ++dy) {
    const VI cy = wrap(Y + splat_int(dy), period);
    for (int dx = -1; dx <= 1; ++dx) planar[dy + 1][dx + 1] = lattice_hash_in_column(columns[dx + 1], cy);
  }
  for (int dz = -1; dz <= 1; ++dz) {
    const VU cz = hn::BitCast(du, wrap(Z + splat_int(dz), period));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const VU h = hash_u32(hash_combine(planar[dy + 1][dx + 1], cz));
        const VU h2 = hash_u32(h);
        const VF ox = splat(static_cast<float>(dx)) + feature_offset(h, params.jitter) - px;
        const VF oy = splat(static_cast<float>(dy)) + feature_offset(h2, params.jitter) - py;
        const VF oz = splat(static_cast<float>(dz)) + feature_offset(hash_u32(h2), params.jitter) - pz;
        const VF d = cell_distance(params.distance, ox, oy, oz);
        f2 = hn::Min(f2, hn::Max(f1, d));
        f1 = hn::Min(f1, d);
      }
    }
  }
  return cellular_result(params, f1, f2);
}

// ---- One octave's basis (Fbm::basis / basis_derivative) ----

template <bool WithDerivative>
HWY_INLINE Sample2 basis2(const BatchFbm& f, int octave, const OctaveAnchor& a, VF x, VF y) {
  const int period = f.periods[octave];
  switch (f.basis) {
    case Basis::value:
      return value2(f.key, lattice_point(a, x, y), period);
    case Basis::simplex: {
      const VF s = (x + y) * splat(simplex_skew2);
      const Point2 skewed{splat_int(a.cell[0]), splat_int(a.cell[1]), splat(a.fraction[0]) + (x + s),
                          splat(a.fraction[1]) + (y + s)};
      return simplex2<WithDerivative>(f.key, skewed);
    }
    case Basis::worley:
      return {cellular2(f.key, f.cellular, lattice_point(a, x, y), period), hn::Zero(df), hn::Zero(df)};
    case Basis::perlin:
      break;
  }
  return perlin2<WithDerivative>(*f.tables, lattice_point(a, x, y), period);
}

template <bool WithDerivative>
HWY_INLINE Sample3 basis3(const BatchFbm& f, int octave, const OctaveAnchor& a, VF x, VF y, VF z) {
  const int period = f.periods[octave];
  switch (f.basis) {
    case Basis::value:
      return value3(f.key, lattice_point(a, x, y, z), period);
    case Basis::simplex: {
      const VF s = (x + y + z) * splat(simplex_skew3);
      const Point3 skewed{splat_int(a.cell[0]),           splat_int(a.cell[1]),
                          splat_int(a.cell[2]),           splat(a.fraction[0]) + (x + s),
                          splat(a.fraction[1]) + (y + s), splat(a.fraction[2]) + (z + s)};
      return simplex3<WithDerivative>(f.key, skewed);
    }
    case Basis::worley:
      return {cellular3(f.key, f.cellular, lattice_point(a, x, y, z), period), hn::Zero(df), hn::Zero(df),
              hn::Zero(df)};
    case Basis::perlin:
      break;
  }
  return perlin3<WithDerivative>(*f.tables, lattice_point(a, x, y, z), period);
}

// ---- The octave sums (fbm.cpp) ----

// combine_octaves: `noise(k)` is octave k's basis, called once per k in increasing order.
template <class Noise>
HWY_INLINE VF combine_octaves(const BatchFbm& f, Noise noise) {
  const int count = f.count;
  auto fade_in = [&](int k) { return splat(k == count - 1 ? f.last_weight : 1.0f); };
  float weight = 1.0f;
  VF sum = hn::Zero(df);
  switch (f.fractal) {
    case Fractal::derivative:
    case Fractal::warp:
    case Fractal::none:
    case Fractal::fbm:
      for (int k = 0; k < count; ++k, weight *= f.gain) sum = sum + splat(weight) * noise(k) * fade_in(k);
      break;
    case Fractal::turbulence:
      for (int k = 0; k < count; ++k, weight *= f.gain)
        sum = sum + splat(weight) * hn::Abs(noise(k)) * fade_in(k);
      break;
    case Fractal::ridged: {
      VF previous = splat(1.0f);
      for (int k = 0; k < count; ++k, weight *= f.gain) {
        VF signal = splat(f.ridge_offset) - hn::Abs(noise(k));
        signal = signal * signal;
        if (k > 0) signal = signal * ref_clamp(previous * splat(f.ridge_gain), hn::Zero(df), splat(1.0f));
        sum = sum + splat(weight) * signal * fade_in(k);
        previous = signal;
      }
      break;
    }
    case Fractal::hybrid: {
      VF running = splat(1.0f);
      for (int k = 0; k < count; ++k, weight *= f.gain) {
        const VF signal = (noise(k) + splat(f.ridge_offset)) * splat(weight);
        if (k == 0) {
          sum = signal;
          running = signal;
        } else {
          running = ref_min(running, splat(1.0f));
          sum = sum + running * signal * fade_in(k);
          running = running * signal;
        }
      }
      break;
    }
    case Fractal::hetero: {
      for (int k = 0; k < count; ++k, weight *= f.gain) {
        if (k == 0) {
          sum = splat(f.ridge_offset) + noise(0);
        } else {
          sum = sum + (noise(k) + splat(f.ridge_offset)) * splat(weight) * sum * fade_in(k);
        }
      }
      break;
    }
  }
  return splat(f.offset) + splat(f.amplitude) * sum;
}

constexpr float warp_a[3] = {5.2f, 1.3f, 2.9f};
constexpr float warp_b[3] = {1.7f, 9.2f, 4.1f};
constexpr float warp_c[3] = {8.3f, 2.8f, 6.5f};

HWY_INLINE VF octave_sum(const BatchFbm& f, const NoiseAnchor& anchor, VF px, VF pz) {
  float weight = 1.0f;
  VF sum = hn::Zero(df);
  const VF lacunarity = splat(f.lacunarity);
  for (int k = 0; k < std::min(f.warp_octaves, f.count); ++k) {
    sum = sum + splat(weight) * basis2<false>(f, k, anchor.octave[k], px, pz).value;
    px = px * lacunarity;
    pz = pz * lacunarity;
    weight *= f.gain;
  }
  return sum;
}
HWY_INLINE VF octave_sum(const BatchFbm& f, const NoiseAnchor& anchor, VF px, VF py, VF pz) {
  float weight = 1.0f;
  VF sum = hn::Zero(df);
  const VF lacunarity = splat(f.lacunarity);
  for (int k = 0; k < std::min(f.warp_octaves, f.count); ++k) {
    sum = sum + splat(weight) * basis3<false>(f, k, anchor.octave[k], px, py, pz).value;
    px = px * lacunarity;
    py = py * lacunarity;
    pz = pz * lacunarity;
    weight *= f.gain;
  }
  return sum;
}

HWY_INLINE VF fbm2(const BatchFbm& f, const NoiseAnchor& anchor, VF dx, VF dz) {
  VF px = dx * splat(f.frequency), pz = dz * splat(f.frequency);
  const VF lacunarity = splat(f.lacunarity);
  if (f.fractal == Fractal::warp) {
    const VF s = splat(f.warp_strength);
    const VF qx = octave_sum(f, anchor, px, pz),
             qz = octave_sum(f, anchor, px + splat(warp_a[0]), pz + splat(warp_a[1]));
    VF wx = px + s * qx, wz = pz + s * qz;
    if (f.warp_levels == 2) {
      const VF rx = octave_sum(f, anchor, wx + splat(warp_b[0]), wz + splat(warp_b[1]));
      const VF rz = octave_sum(f, anchor, wx + splat(warp_c[0]), wz + splat(warp_c[1]));
      wx = px + s * rx;
      wz = pz + s * rz;
    }
    px = wx;
    pz = wz;
  }
  if (f.fractal == Fractal::derivative) {
    float weight = 1.0f;
    VF sum = hn::Zero(df), slope_x = hn::Zero(df), slope_z = hn::Zero(df);
    for (int k = 0; k < f.count; ++k, weight *= f.gain) {
      const Sample2 n = basis2<true>(f, k, anchor.octave[k], px, pz);
      slope_x = slope_x + n.dx;
      slope_z = slope_z + n.dy;
      const float fade_in = k == f.count - 1 ? f.last_weight : 1.0f;
      sum = sum + splat(weight) * n.value / (splat(1.0f) + (slope_x * slope_x + slope_z * slope_z)) *
                      splat(fade_in);
      px = px * lacunarity;
      pz = pz * lacunarity;
    }
    return splat(f.offset) + splat(f.amplitude) * sum;
  }
  return combine_octaves(f, [&](int k) {
    const VF n = basis2<false>(f, k, anchor.octave[k], px, pz).value;
    px = px * lacunarity;
    pz = pz * lacunarity;
    return n;
  });
}

HWY_INLINE VF fbm3(const BatchFbm& f, const NoiseAnchor& anchor, VF dx, VF dy, VF dz) {
  VF px = dx * splat(f.frequency), py = dy * splat(f.frequency), pz = dz * splat(f.frequency);
  const VF lacunarity = splat(f.lacunarity);
  auto shifted = [](VF v, float by) { return v + splat(by); };
  if (f.fractal == Fractal::warp) {
    const VF s = splat(f.warp_strength);
    const VF qx = octave_sum(f, anchor, px, py, pz);
    const VF qy =
        octave_sum(f, anchor, shifted(px, warp_a[0]), shifted(py, warp_a[1]), shifted(pz, warp_a[2]));
    const VF qz =
        octave_sum(f, anchor, shifted(px, warp_b[0]), shifted(py, warp_b[1]), shifted(pz, warp_b[2]));
    VF wx = px + s * qx, wy = py + s * qy, wz = pz + s * qz;
    if (f.warp_levels == 2) {
      const VF rx =
          octave_sum(f, anchor, shifted(wx, warp_c[0]), shifted(wy, warp_c[1]), shifted(wz, warp_c[2]));
      const VF ry =
          octave_sum(f, anchor, shifted(wx, warp_a[2]), shifted(wy, warp_b[0]), shifted(wz, warp_c[1]));
      const VF rz =
          octave_sum(f, anchor, shifted(wx, warp_b[1]), shifted(wy, warp_c[0]), shifted(wz, warp_a[0]));
      wx = px + s * rx;
      wy = py + s * ry;
      wz = pz + s * rz;
    }
    px = wx;
    py = wy;
    pz = wz;
  }
  if (f.fractal == Fractal::derivative) {
    float weight = 1.0f;
    VF sum = hn::Zero(df), slope_x = hn::Zero(df), slope_y = hn::Zero(df), slope_z = hn::Zero(df);
    for (int k = 0; k < f.count; ++k, weight *= f.gain) {
      const Sample3 n = basis3<true>(f, k, anchor.octave[k], px, py, pz);
      slope_x = slope_x + n.dx;
      slope_y = slope_y + n.dy;
      slope_z = slope_z + n.dz;
      const float fade_in = k == f.count - 1 ? f.last_weight : 1.0f;
      sum = sum + splat(weight) * n.value /
                      (splat(1.0f) + (slope_x * slope_x + slope_y * slope_y + slope_z * slope_z)) *
                      splat(fade_in);
      px = px * lacunarity;
      py = py * lacunarity;
      pz = pz * lacunarity;
    }
    return splat(f.offset) + splat(f.amplitude) * sum;
  }
  return combine_octaves(f, [&](int k) {
    const VF n = basis3<false>(f, k, anchor.octave[k], px, py, pz).value;
    px = px * lacunarity;
    py = py * lacunarity;
    pz = pz * lacunarity;
    return n;
  });
}

// ---- Layers (layered_terrain.cpp) ----

HWY_INLINE VF apply_shape(const LayerShape& shape, float amplitude, VF value) {
  VF v = value;
  if (shape.absolute) v = hn::Abs(v);
  if (shape.invert) v = hn::Neg(v);
  const float reference = std::abs(amplitude);
  if (shape.power != 1.0f && reference > 0.0f) {
    // std::pow lane by lane: no SIMD power rounds as the C library's does.
    alignas(64) float lanes[64];
    hn::Store(v, df, lanes);
    for (std::size_t i = 0; i < hn::Lanes(df); ++i) {
      const float curved = reference * std::pow(std::abs(lanes[i]) / reference, shape.power);
      lanes[i] = lanes[i] < 0.0f ? -curved : curved;
    }
    v = hn::Load(df, lanes);
  }
  if (shape.terrace_step > 0.0f) {
    const VF t = v / splat(shape.terrace_step);
    const VF k = hn::Floor(t);
    const float s = shape.terrace_sharpness;
    const VF f = ref_clamp((t - k - splat(s)) / splat(1.0f - s), hn::Zero(df), splat(1.0f));
    v = splat(shape.terrace_step) * (k + f * f * (splat(3.0f) - splat(2.0f) * f));
  }
  v = v * splat(shape.scale) + splat(shape.offset);
  constexpr float unbounded = std::numeric_limits<float>::max();
  return ref_clamp(v, splat(shape.clamp_low.value_or(-unbounded)),
                   splat(shape.clamp_high.value_or(unbounded)));
}

HWY_INLINE VF blend_layer(LayerBlend blend, VF below, VF layer, VF mask) {
  switch (blend) {
    case LayerBlend::multiply:
      return below * layer;
    case LayerBlend::max:
      return ref_max(below, layer);
    case LayerBlend::min:
      return ref_min(below, layer);
    case LayerBlend::mask:
      return below + ref_clamp(mask, hn::Zero(df), splat(1.0f)) * (layer - below);
    case LayerBlend::add:
      break;
  }
  return below + layer;
}

template <class Noise>
HWY_INLINE VF layer_stack(const TerrainBatch::Plan& plan, Noise noise) {
  VF height = hn::Zero(df);
  for (std::size_t i = 0; i < plan.layers.size(); ++i) {
    const BatchLayer& layer = plan.layers[i];
    const VF value = apply_shape(layer.shape, layer.noise.amplitude, noise(layer.noise, i, false));
    if (i == 0) {
      height = value;
      continue;
    }
    const VF mask = layer.has_mask
                        ? apply_shape(layer.mask_shape, layer.mask.amplitude, noise(layer.mask, i, true))
                        : hn::Zero(df);
    height = blend_layer(layer.blend, height, value, mask);
  }
  return height;
}

// Runs `kernel(first)` over [0, count) a vector at a time; the last, partial vector reads copies of the
// last input (so no lane sees garbage) and writes only its `count - first` results.
template <class Kernel>
HWY_INLINE void for_each_vector(std::size_t count, float* out, Kernel kernel) {
  const std::size_t lanes = hn::Lanes(df);
  std::size_t first = 0;
  for (; first + lanes <= count; first += lanes) hn::StoreU(kernel(first, lanes), df, out + first);
  if (first < count) {
    alignas(64) float tail[64];
    hn::Store(kernel(first, count - first), df, tail);
    std::memcpy(out + first, tail, (count - first) * sizeof(float));
  }
}

HWY_INLINE VF load_partial(const float* values, std::size_t valid) {
  if (valid >= hn::Lanes(df)) return hn::LoadU(df, values);
  alignas(64) float lanes[64];
  for (std::size_t i = 0; i < hn::Lanes(df); ++i) lanes[i] = values[i < valid ? i : valid - 1];
  return hn::Load(df, lanes);
}

}  // namespace

void EvaluateRow(const TerrainBatch::Plan& plan, const TerrainEvaluator::Anchors& anchors, const float* xs,
                 float z, std::size_t count, float* out) {
  const VF zv = splat(z);
  for_each_vector(count, out, [&](std::size_t first, std::size_t valid) {
    const VF x = load_partial(xs + first, valid);
    return layer_stack(plan, [&](const BatchFbm& f, std::size_t layer, bool mask) {
      return fbm2(f, mask ? anchors.mask[layer] : anchors.noise[layer], x, zv);
    });
  });
}

void EvaluatePoints(const TerrainBatch::Plan& plan, const TerrainEvaluator::Anchors& anchors, const float* xs,
                    const float* ys, const float* zs, std::size_t count, float* out) {
  for_each_vector(count, out, [&](std::size_t first, std::size_t valid) {
    const VF x = load_partial(xs + first, valid), y = load_partial(ys + first, valid),
             z = load_partial(zs + first, valid);
    return layer_stack(plan, [&](const BatchFbm& f, std::size_t layer, bool mask) {
      return fbm3(f, mask ? anchors.mask[layer] : anchors.noise[layer], x, y, z);
    });
  });
}

std::int64_t TargetOfThisCode() {
  return HWY_TARGET;
}

}  // namespace HWY_NAMESPACE
}  // namespace relief::noise
HWY_AFTER_NAMESPACE();

#if HWY_ONCE

#include "relief/core/seed_cache.hpp"
#include "relief/noise/perlin.hpp"

namespace relief::noise {

HWY_EXPORT(EvaluateRow);
HWY_EXPORT(EvaluatePoints);
HWY_EXPORT(TargetOfThisCode);

namespace {
BatchTables make_batch_tables(std::uint32_t seed) {
  const NoiseTables& tables = noise_tables(seed);
  BatchTables batch;
  batch.perm.assign(tables.perm.begin(), tables.perm.end());
  const std::vector<std::int8_t> codes = cell_gradient_codes(tables);
  batch.cell_codes.resize(256 * static_cast<std::size_t>(BatchTables::cell_row_stride));
  batch.corner_codes.resize(256 * 256);
  for (std::size_t cell = 0; cell < 256 * 256; ++cell) {
    std::uint32_t word = 0;
    for (std::size_t corner = 0; corner < 4; ++corner)
      word |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(codes[cell * 4 + corner])) << (8 * corner);
    const std::size_t x = cell % 256, y = cell / 256;
    const auto stride = static_cast<std::size_t>(BatchTables::cell_row_stride);
    for (std::size_t column = x; column < stride; column += 256)
      batch.cell_codes[y * stride + column] = static_cast<std::int32_t>(word);
    batch.corner_codes[cell] = codes[cell * 4];  // corner (x, y) of cell (x, y)
  }
  return batch;
}

const BatchTables& batch_tables(std::uint32_t seed) {
  return per_seed<BatchTables>(seed, make_batch_tables);
}

BatchFbm batch_fbm(const FbmParams& params) {
  BatchFbm f;
  f.basis = params.basis;
  f.fractal = params.fractal;
  f.count = octave_count(params);
  f.last_weight = last_octave_weight(params);
  f.lacunarity = params.lacunarity;
  f.gain = params.gain;
  f.frequency = params.frequency;
  f.amplitude = params.amplitude;
  f.offset = params.offset;
  f.ridge_offset = params.ridge_offset;
  f.ridge_gain = params.ridge_gain;
  f.warp_strength = params.warp_strength;
  f.warp_levels = params.warp_levels;
  f.warp_octaves = params.warp_octaves;
  f.cellular = params.cellular;
  f.key = seed_key(params.seed);
  for (int k = 0; k < f.count; ++k) f.periods[k] = octave_period(params, k);
  f.tables = &batch_tables(params.seed);
  return f;
}
}  // namespace

TerrainBatch::TerrainBatch(const LayeredTerrain& terrain) : evaluator_(terrain), plan_(new Plan) {
  for (const TerrainLayer& layer : terrain.layers) {
    BatchLayer batch;
    batch.noise = batch_fbm(layer.noise);
    batch.has_mask = layer.blend == LayerBlend::mask;
    if (batch.has_mask) batch.mask = batch_fbm(layer.mask_noise);
    batch.shape = layer.shape;
    batch.mask_shape = layer.mask_shape;
    batch.blend = layer.blend;
    plan_->layers.push_back(batch);
  }
}

TerrainBatch::~TerrainBatch() {
  delete plan_;
}

void TerrainBatch::row(const TerrainEvaluator::Anchors& anchors, const float* xs, float z, std::size_t count,
                       float* out) const {
  if (count == 0) return;
  HWY_DYNAMIC_DISPATCH(EvaluateRow)(*plan_, anchors, xs, z, count, out);
}

void TerrainBatch::points(const TerrainEvaluator::Anchors& anchors, const float* xs, const float* ys,
                          const float* zs, std::size_t count, float* out) const {
  if (count == 0) return;
  HWY_DYNAMIC_DISPATCH(EvaluatePoints)(*plan_, anchors, xs, ys, zs, count, out);
}

std::vector<std::int64_t> simd_targets() {
  std::vector<std::int64_t> targets;
  const auto available = static_cast<std::uint64_t>(hwy::SupportedTargets() & HWY_TARGETS);
  for (int bit = 0; bit < 64; ++bit)  // lower bits are the better targets
    if ((available >> bit & 1U) != 0) targets.push_back(static_cast<std::int64_t>(std::uint64_t{1} << bit));
  return targets;
}

bool simd_compiled_every_target() {
#if defined(HWY_COMPILE_ALL_ATTAINABLE)
  return true;
#else
  return false;
#endif
}

std::string simd_target_name(std::int64_t target) {
  return hwy::TargetName(target);
}

std::int64_t simd_target() {
  return HWY_DYNAMIC_DISPATCH(TargetOfThisCode)();
}

void force_simd_target(std::int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
}

}  // namespace relief::noise

#endif  // HWY_ONCE
