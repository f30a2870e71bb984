#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace relief::noise {

// Solid textures: colours defined at every point of 3D object space (Perlin 1985, Peachey 1985), so a
// mesh cut anywhere shows the inside of the material. The same functions run in the fragment shader
// (materials.glsl), operation for operation; the tests hold the two together.
enum class SolidTexture {
  wood,     // rings around the y axis (the growth axis), wobbled by noise, with fine grain along it
  marble,   // veins: thin dark lines where sin(x f + turbulence) crosses zero
  granite,  // crystals: Worley cells of two minerals speckled through a grey-pink ground
};
std::string_view to_string(SolidTexture kind);
SolidTexture parse_solid_texture(std::string_view name);  // throws relief::Error naming the value

using Colour = std::array<float, 3>;

struct SolidTextureParams {
  SolidTexture kind = SolidTexture::wood;
  Colour light{0.78f, 0.58f, 0.36f};
  Colour dark{0.45f, 0.27f, 0.13f};
  float scale = 1.0f;           // pattern size: positions are divided by it (metres)
  float ring_spacing = 0.02f;   // wood: metres between rings
  float ring_wobble = 0.8f;     // wood: ring displacement, in ring spacings
  float grain = 0.25f;          // wood: strength of the streaks along the axis
  float vein_frequency = 2.0f;  // marble: vein bands per metre
  float turbulence = 1.2f;      // marble: how far the veins wander (pi radians per unit turbulence)
  float crystal_size = 0.012f;  // granite: metres across a crystal
  std::uint32_t seed = 1;

  bool operator==(const SolidTextureParams&) const = default;
};
void validate(const SolidTextureParams& params);  // throws relief::Error naming the value

// The material's colour (linear RGB, 0-1) at object-space point (x, y, z), metres.
Colour solid_texture(const SolidTextureParams& params, float x, float y, float z);

// Default looks: oak-coloured wood, white Carrara marble, pink-grey granite.
SolidTextureParams default_solid_texture(SolidTexture kind);

}  // namespace relief::noise
