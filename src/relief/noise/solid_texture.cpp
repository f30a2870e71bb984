#include "relief/noise/solid_texture.hpp"

#include <cmath>
#include <string>

#include "relief/core/error.hpp"
#include "relief/noise/basis.hpp"

namespace relief::noise {

std::string_view to_string(SolidTexture kind) {
  switch (kind) {
    case SolidTexture::wood:
      return "wood";
    case SolidTexture::marble:
      return "marble";
    case SolidTexture::granite:
      return "granite";
  }
  return "unknown";
}

SolidTexture parse_solid_texture(std::string_view name) {
  for (SolidTexture kind : {SolidTexture::wood, SolidTexture::marble, SolidTexture::granite})
    if (name == to_string(kind)) return kind;
  throw Error("unknown material '" + std::string(name) + "' (known: wood, marble, granite)");
}

void validate(const SolidTextureParams& p) {
  auto check = [](const char* name, float value, float low, float high) {
    if (!(value >= low && value <= high))
      throw Error(std::string(name) + " = " + format_number(value) + " is outside [" + format_number(low) +
                  ", " + format_number(high) + "]");
  };
  check("scale", p.scale, 1e-4f, 1e4f);
  check("ring_spacing", p.ring_spacing, 1e-4f, 10.0f);
  check("ring_wobble", p.ring_wobble, 0.0f, 20.0f);
  check("grain", p.grain, 0.0f, 1.0f);
  check("vein_frequency", p.vein_frequency, 1e-3f, 1e3f);
  check("turbulence", p.turbulence, 0.0f, 20.0f);
  check("crystal_size", p.crystal_size, 1e-4f, 10.0f);
  for (const Colour* colour : {&p.light, &p.dark})
    for (float c : *colour) check("colour component", c, 0.0f, 1.0f);
}

namespace {
// The operations below are mirrored in materials.glsl; keep the two in step.
float smooth(float edge0, float edge1, float x) {
  const float t = std::fmin(std::fmax((x - edge0) / (edge1 - edge0), 0.0f), 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float fraction(float x) {
  return x - std::floor(x);
}

// |simplex| summed over octaves of doubling frequency and halving weight, each octave shifted.
float turbulence3(std::uint32_t key, float x, float y, float z, int octaves) {
  float sum = 0.0f, weight = 1.0f, frequency = 1.0f;
  for (int k = 0; k < octaves; ++k) {
    const float shift = 17.0f * static_cast<float>(k);
    sum += weight *
           std::fabs(simplex3(key, x * frequency + shift, y * frequency + shift, z * frequency - shift));
    weight *= 0.5f;
    frequency *= 2.0f;
  }
  return sum;
}

Colour mix(const Colour& a, const Colour& b, float t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}
}  // namespace

Colour solid_texture(const SolidTextureParams& p, float x, float y, float z) {
  const std::uint32_t key = seed_key(p.seed);
  x /= p.scale;
  y /= p.scale;
  z /= p.scale;
  switch (p.kind) {
    case SolidTexture::wood: {
      const float wobble = simplex3(key, x * 3.0f, y * 0.6f, z * 3.0f) +
                           0.5f * simplex3(key, x * 7.0f + 31.0f, y * 1.3f, z * 7.0f);
      const float r = std::sqrt(x * x + z * z) + p.ring_wobble * p.ring_spacing * wobble;
      const float t = fraction(r / p.ring_spacing);
      // Light early wood widening through the year, a dark band of late wood at its end.
      const float ring = smooth(0.55f, 0.85f, t) * (1.0f - smooth(0.9f, 1.0f, t));
      const float streaks = simplex3(key, x * 90.0f + 5.0f, y * 4.0f, z * 90.0f - 5.0f);
      const float v = std::fmin(std::fmax(0.15f + 0.7f * ring + p.grain * 0.5f * streaks, 0.0f), 1.0f);
      return mix(p.light, p.dark, v);
    }
    case SolidTexture::marble: {
      const float f = p.vein_frequency * 0.75f;
      const float turbulence = turbulence3(key, x * f, y * f, z * f, 4);
      const float phase =
          (x + 0.35f * y) * p.vein_frequency * 3.14159265f + p.turbulence * 3.14159265f * turbulence;
      const float s = std::sin(phase);
      // Dark where the sine crosses zero: veins; a soft grey cloud in the white between them.
      const float vein = 1.0f - smooth(0.0f, 0.3f, std::fabs(s));
      const float cloud = 0.25f * smooth(0.3f, 1.1f, turbulence);
      return mix(p.light, p.dark, std::fmin(vein * 0.85f + cloud, 1.0f));
    }
    case SolidTexture::granite: {
      CellularParams cells;
      const float c = cellular3(key, cells, x / p.crystal_size, y / p.crystal_size, z / p.crystal_size);
      const float mineral = simplex3(key, x / (p.crystal_size * 2.5f) + 11.0f, y / (p.crystal_size * 2.5f),
                                     z / (p.crystal_size * 2.5f) - 11.0f);
      // Black mica in the crystals' cores where the mineral noise is high, the light ground elsewhere,
      // speckled by the distance to the crystal centre.
      const float mica = smooth(0.35f, 0.55f, mineral) * (1.0f - smooth(0.25f, 0.45f, c));
      const float speckle = 0.25f * c;
      return mix(p.light, p.dark, std::fmin(mica + speckle, 1.0f));
    }
  }
  return p.light;
}

SolidTextureParams default_solid_texture(SolidTexture kind) {
  SolidTextureParams p;
  p.kind = kind;
  if (kind == SolidTexture::marble) {
    p.light = {0.92f, 0.91f, 0.88f};
    p.dark = {0.30f, 0.31f, 0.34f};
    p.seed = 2;
  } else if (kind == SolidTexture::granite) {
    p.light = {0.80f, 0.70f, 0.66f};
    p.dark = {0.12f, 0.11f, 0.11f};
    p.seed = 3;
  }
  return p;
}

}  // namespace relief::noise
