#include "relief/noise/fbm.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/noise/perlin.hpp"

namespace relief::noise {

std::string_view to_string(Basis basis) {
  switch (basis) {
    case Basis::perlin:
      return "perlin";
    case Basis::value:
      return "value";
    case Basis::simplex:
      return "simplex";
    case Basis::worley:
      return "worley";
  }
  return "unknown";
}

Basis parse_basis(std::string_view name) {
  for (Basis basis : {Basis::perlin, Basis::value, Basis::simplex, Basis::worley}) {
    if (name == to_string(basis)) return basis;
  }
  throw Error("unknown noise '" + std::string(name) + "' (known: perlin, value, simplex, worley)");
}

namespace {
// Shortest readable form: 1e-07 rather than 0.000000, which would hide the real limit.
template <class T>
std::string format_value(T value) {
  std::ostringstream out;
  out << std::setprecision(7) << value;
  return out.str();
}

template <class T>
void check_range(const char* name, T value, T low, T high) {
  if (!std::isfinite(static_cast<double>(value)) || value < low || value > high) {
    throw Error(std::string(name) + " = " + format_value(value) + " is outside [" + format_value(low) + ", " +
                format_value(high) + "]");
  }
}
}  // namespace

void validate(const FbmParams& params) {
  using L = FbmLimits;
  check_range("octaves", params.octaves, L::min_octaves, L::max_octaves);
  check_range("lacunarity", params.lacunarity, L::min_lacunarity, L::max_lacunarity);
  check_range("gain", params.gain, L::min_gain, L::max_gain);
  check_range("frequency", params.frequency, L::min_frequency, L::max_frequency);
  check_range("amplitude", params.amplitude, -L::max_abs_amplitude, L::max_abs_amplitude);
  check_range("offset", params.offset, -L::max_abs_offset, L::max_abs_offset);
  check_range("jitter", params.cellular.jitter, 0.0f, 1.0f);
}

OctaveShift octave_shift(std::uint32_t seed, int octave) {
  if (octave == 0) return {0.0f, 0.0f, 0.0f};
  const std::uint32_t base = hash_combine(hash_u32(seed), static_cast<std::uint32_t>(octave));
  // 256 cells is the period of the permutation: any shift in [0, 256) is a distinct, exact float.
  return {hash_to_unit_float(hash_combine(base, 1)) * 256.0f,
          hash_to_unit_float(hash_combine(base, 2)) * 256.0f,
          hash_to_unit_float(hash_combine(base, 3)) * 256.0f};
}

Fbm::Fbm(const FbmParams& params)
    : params_(params), tables_(&noise_tables(params.seed)), key_(seed_key(params.seed)) {
  validate(params);
  for (int k = 0; k < params.octaves; ++k) shifts_[k] = octave_shift(params.seed, k);
}

float Fbm::basis(float x, float y) const {
  switch (params_.basis) {
    case Basis::value:
      return value2(key_, x, y);
    case Basis::simplex:
      return simplex2(key_, x, y);
    case Basis::worley:
      return cellular2(key_, params_.cellular, x, y);
    case Basis::perlin:
      break;
  }
  return perlin2(*tables_, x, y);
}

float Fbm::basis(float x, float y, float z) const {
  switch (params_.basis) {
    case Basis::value:
      return value3(key_, x, y, z);
    case Basis::simplex:
      return simplex3(key_, x, y, z);
    case Basis::worley:
      return cellular3(key_, params_.cellular, x, y, z);
    case Basis::perlin:
      break;
  }
  return perlin3(*tables_, x, y, z);
}

float Fbm::at(float x, float z) const {
  float px = x * params_.frequency;
  float pz = z * params_.frequency;
  float weight = 1.0f;
  float sum = 0.0f;
  for (int k = 0; k < params_.octaves; ++k) {
    sum += weight * basis(px + shifts_[k].x, pz + shifts_[k].y);
    px *= params_.lacunarity;
    pz *= params_.lacunarity;
    weight *= params_.gain;
  }
  return params_.offset + params_.amplitude * sum;
}

float Fbm::at(float x, float y, float z) const {
  float px = x * params_.frequency;
  float py = y * params_.frequency;
  float pz = z * params_.frequency;
  float weight = 1.0f;
  float sum = 0.0f;
  for (int k = 0; k < params_.octaves; ++k) {
    sum += weight * basis(px + shifts_[k].x, py + shifts_[k].y, pz + shifts_[k].z);
    px *= params_.lacunarity;
    py *= params_.lacunarity;
    pz *= params_.lacunarity;
    weight *= params_.gain;
  }
  return params_.offset + params_.amplitude * sum;
}

}  // namespace relief::noise
