#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/layered_terrain.hpp"
#include "relief/noise/solid_texture.hpp"
#include "relief/terrain/stage.hpp"

namespace relief {

// How the terrain is lit and coloured. Heights are metres relative to sea level.
struct ShadingSettings {
  float sun_azimuth_deg = 135.0f;   // compass direction the sun shines from: 0 = north (-z), 90 = east (+x)
  float sun_elevation_deg = 30.0f;  // above the horizon
  float ambient = 0.22f;            // share of light that reaches every surface
  float height_scale = 1.0f;        // vertical exaggeration of the displayed terrain
  float sea_level = 0.0f;           // metres
  bool water = true;                // draw the water plane at sea level
  float beach_height = 12.0f;       // sand up to this height above sea level
  float rock_height = 260.0f;       // grass gives way to rock
  float snow_height = 400.0f;       // rock gives way to snow
  float rock_slope_deg = 48.0f;     // slopes steeper than this are rock at any height
  float fog_density = 0.35f;        // aerial perspective, relative to the window extent (0 = none)
  bool shadows = true;              // the sun's shadows from the terrain's horizons
  bool ambient_occlusion = true;    // sky light taken by the surrounding relief (valleys darker)
  bool atmosphere = true;           // physically based sky and aerial perspective, HDR tone mapped
  bool materials = true;            // ground materials with detail (ground.glsl); off: colour bands
  float exposure_ev = 0.0f;         // atmosphere: exposure before tone mapping, in stops

  bool operator==(const ShadingSettings&) const = default;
};

// The camera orbits the centre of the world window.
struct CameraSettings {
  float yaw_deg = -30.0f;   // 0 looks north (-z); positive turns east
  float pitch_deg = 32.0f;  // looking down
  float distance = 0.95f;   // from the target, in units of the window extent
  float target_height = 0.0f;
  float fov_deg = 50.0f;

  bool operator==(const CameraSettings&) const = default;
};

// How the terrain is turned into triangles: the regular grid of grid_size² vertices (the reference), or
// tessellated patches whose detail follows the camera (level of detail).
enum class LodMode { grid, tess };
std::string_view to_string(LodMode mode);
LodMode parse_lod_mode(std::string_view name);  // throws relief::Error naming the value

struct LodSettings {
  LodMode mode = LodMode::grid;
  float target_edge_px = 6.0f;  // tess: wanted on-screen length of a tessellated edge
  int patches = 32;             // tess: patches per side of the window

  bool operator==(const LodSettings&) const = default;
};

// The solid textures of the scene's meshes (noise/solid_texture.hpp): bark (a dark, fine-ringed wood) on
// tree trunks and branches, granite on boulders, wood, marble and granite in the materials showcase.
inline noise::SolidTextureParams default_bark() {
  noise::SolidTextureParams bark = noise::default_solid_texture(noise::SolidTexture::wood);
  bark.light = {0.34f, 0.27f, 0.21f};
  bark.dark = {0.16f, 0.12f, 0.09f};
  bark.ring_spacing = 0.006f;
  bark.grain = 0.6f;
  bark.seed = 4;
  return bark;
}

struct MaterialSettings {
  noise::SolidTextureParams bark = default_bark();
  noise::SolidTextureParams wood = noise::default_solid_texture(noise::SolidTexture::wood);
  noise::SolidTextureParams marble = noise::default_solid_texture(noise::SolidTexture::marble);
  noise::SolidTextureParams granite = noise::default_solid_texture(noise::SolidTexture::granite);
  bool operator==(const MaterialSettings&) const = default;
};

// Trees and boulders on the terrain (relief render --trees, the viewer's Trees section): the species'
// own rules come from the terrain's colour bands; these scale and space them.
struct TreeSettings {
  float density = 1.0f;   // factor on every species' density
  float spacing = 3.0f;   // metres between trees at least
  float boulders = 6.0f;  // per hectare
  std::uint32_t seed = 1;
  bool operator==(const TreeSettings&) const = default;
};

// Everything that defines a terrain and how it is shown: what presets store.
// Format version 2 stores the terrain as "layers"; version 1 files (one "fbm" object) load as the
// one-layer terrain, and "fbm" stays accepted as that shorthand. Version 3 adds "stages": what runs on
// the generated height field, in order (erosion); older files have none and load unchanged.
struct TerrainPreset {
  static constexpr int format_version = 3;
  std::string name = "default";
  std::string description;  // one line for galleries and the viewer
  noise::LayeredTerrain terrain;
  std::vector<terrain::Stage> stages;  // run in order on the layer stack's height field
  noise::WorldWindow window;
  int heightmap_size = 1024;  // texels per side of the generated height map
  int grid_size = 1024;       // vertices per side of the rendered grid
  ShadingSettings shading;
  CameraSettings camera;
  LodSettings lod;
  MaterialSettings materials;
  TreeSettings trees;

  bool operator==(const TerrainPreset&) const = default;
};

inline constexpr int min_grid_size = 2;
inline constexpr std::size_t max_stages = 32;
inline constexpr int max_grid_size = 4096;

// The world's sea for the terrain pipeline and its analysis: the preset's sea level where it draws
// water, else none (-infinity).
double world_sea_level(const TerrainPreset& preset);

// Every value checked against its range; throws relief::Error naming the key path, value and range.
void validate(const TerrainPreset& preset);

nlohmann::json to_json(const TerrainPreset& preset);
// Strict: unknown keys, wrong types, out-of-range values, NaN and infinity are refused with the key path,
// the value and the allowed range. Missing keys keep their defaults.
TerrainPreset preset_from_json(const nlohmann::json& json);
// The deepest nesting of arrays and objects a preset may have; the format itself needs 5 levels.
inline constexpr std::size_t max_preset_depth = 64;

// The text of a preset file. Malformed JSON is refused with its line and column, a key given twice with
// its path, a number beyond the range of a double (1e999) with its key, its range and its place, and
// nesting deeper than max_preset_depth with its depth, found while reading (nothing recurses over it).
TerrainPreset parse_preset(std::string_view text);
// As parse_preset, reading the file with read_input_text's checks (core/input_file.hpp: a regular file
// of at most max_text_input_bytes); every message starts with the path.
TerrainPreset load_preset(const std::filesystem::path& path);
void save_preset(const std::filesystem::path& path, const TerrainPreset& preset);

}  // namespace relief
