#include "generation_options.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <thread>

#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/noise/terrain_batch.hpp"
#include "relief/render/planet_terrain.hpp"

namespace relief::app {

void GenerationOptions::add_to(CLI::App& command) {
  command.add_option("--preset", preset_path, "Preset file (JSON); the built-in default when omitted")
      ->check(CLI::ExistingFile);
  command.add_option("--noise", noise, "Basis noise: perlin, value, simplex, worley");
  command.add_option("--fractal", fractal,
                     "How octaves combine: none, fbm, turbulence, ridged, hybrid, hetero, derivative, warp");
  command.add_option("--warp-strength", warp_strength, "Warp: displacement in lattice cells [0, 16]");
  command.add_option("--warp-levels", warp_levels, "Warp: 1 or 2 levels of displacement");
  command.add_option("--octaves", octaves, "Number of octaves [1, 16]; a fraction fades the last one in");
  command.add_option("--period", period,
                     "Tileable: lattice cells after which the first octave repeats (0 = not periodic)");
  command.add_option("--lacunarity", lacunarity, "Frequency ratio between octaves [1, 4]");
  command.add_option("--gain", gain, "Amplitude ratio between octaves [0, 1]");
  command.add_option("--frequency", frequency, "Lattice cells per metre at the first octave");
  command.add_option("--amplitude", amplitude, "Height of the first octave in metres");
  command.add_option("--seed", seed, "Seed [0, 4294967295]; 0 is Perlin's reference permutation");
  command.add_option("--worley-return", worley_return, "Worley noise: f1, f2 or f2-f1");
  command.add_option("--worley-distance", worley_distance, "Worley noise: euclidean, manhattan or chebyshev");
  command.add_option("--jitter", jitter, "Worley noise: feature point spread in its cell [0, 1]");
}

void GenerationOptions::override_first_layer(noise::LayeredTerrain& terrain) const {
  noise::FbmParams& fbm = terrain.layers.front().noise;
  if (noise) fbm.basis = noise::parse_basis(*noise);
  if (fractal) fbm.fractal = noise::parse_fractal(*fractal);
  if (octaves) fbm.octaves = *octaves;
  if (lacunarity) fbm.lacunarity = *lacunarity;
  if (gain) fbm.gain = *gain;
  if (frequency) fbm.frequency = *frequency;
  if (amplitude) fbm.amplitude = *amplitude;
  if (seed) fbm.seed = *seed;
  if (worley_return) fbm.cellular.result = noise::parse_cellular_return(*worley_return);
  if (worley_distance) fbm.cellular.distance = noise::parse_cellular_distance(*worley_distance);
  if (jitter) fbm.cellular.jitter = *jitter;
  if (warp_strength) fbm.warp_strength = *warp_strength;
  if (warp_levels) fbm.warp_levels = *warp_levels;
  if (period) fbm.period = *period;
  noise::validate(terrain);  // names the option's parameter ("octaves = 100 is outside [1, 16]")
}

TerrainPreset GenerationOptions::resolve() const {
  TerrainPreset preset = preset_path.empty() ? TerrainPreset{} : load_preset(preset_path);
  override_first_layer(preset.terrain);
  validate(preset);
  return preset;
}

noise::LayeredTerrain GenerationOptions::planet_terrain(const TerrainPreset& resolved) const {
  if (!preset_path.empty()) return resolved.terrain;
  noise::LayeredTerrain terrain = render::default_planet_terrain();
  override_first_layer(terrain);
  return terrain;
}

void PathOptions::add_to(CLI::App& command) {
  command
      .add_option("--path", path,
                  "Where the height map is generated: gpu, cpu (SIMD, bit for bit the C++ reference) or auto "
                  "(default): the CPU where the GPU is a software renderer such as llvmpipe, else the GPU")
      ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
}

PathOptions::Choice PathOptions::resolve() const {
  if (path == "gpu") return {GenerationPath::gpu, "--path gpu"};
  if (path == "cpu") return {GenerationPath::cpu, "--path cpu"};
  if (gl::hardware_gpu_listed()) return {GenerationPath::gpu, "auto: EGL lists a hardware GPU"};
  return {GenerationPath::cpu, "auto: EGL lists no hardware GPU, only a software renderer"};
}

PathOptions::Choice PathOptions::resolve(std::string_view renderer) const {
  if (path == "gpu") return {GenerationPath::gpu, "--path gpu"};
  if (path == "cpu") return {GenerationPath::cpu, "--path cpu"};
  if (gl::is_software_renderer(renderer))
    return {GenerationPath::cpu, "auto: the GL renderer '" + std::string(renderer) + "' is software"};
  return {GenerationPath::gpu, "auto: the GL renderer '" + std::string(renderer) + "' is a GPU"};
}

nlohmann::json describe(const PathOptions::Choice& choice, std::string_view renderer) {
  nlohmann::json generator = {{"path", choice.path == GenerationPath::cpu ? "cpu" : "gpu"},
                              {"chosen_by", choice.reason}};
  if (choice.path == GenerationPath::cpu) {
    generator["simd_target"] = noise::simd_target_name(noise::simd_target());
    generator["cpu_threads"] = std::thread::hardware_concurrency();
  }
  if (!renderer.empty()) generator["renderer"] = std::string(renderer);
  return generator;
}

void LodOptions::add_to(CLI::App& command) {
  command.add_option("--lod", mode,
                     "Level of detail: grid (every vertex, the reference) or tess (tessellated patches)");
  command.add_option("--target-edge-px", target_edge_px,
                     "tess: on-screen length of a tessellated edge [0.5, 256]");
  command.add_option("--patches", patches, "tess: patches per side of the window [1, 256]");
}

void LodOptions::apply(TerrainPreset& preset) const {
  if (mode) {
    try {
      preset.lod.mode = parse_lod_mode(*mode);
    } catch (const Error& error) {
      throw Error(std::string("--lod: ") + error.what());
    }
  }
  if (target_edge_px) preset.lod.target_edge_px = *target_edge_px;
  if (patches) preset.lod.patches = *patches;
  validate(preset);  // names the key ("lod.target_edge_px = 0 is outside ...")
}

namespace {
// Parses `text` as a decimal integer within [Integer's min, max] and rewrites it in canonical form: CLI11
// would read "010" as octal 8 and "0x10" as 16, which a seed written in decimal never means.
template <class Integer>
std::string check_whole_number(std::string& text) {
  Integer value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    return "'" + text + "' is not a whole number in [" + std::to_string(std::numeric_limits<Integer>::min()) +
           ", " + std::to_string(std::numeric_limits<Integer>::max()) + "]";
  }
  text = std::to_string(value);
  return {};
}

// CLI11 stores every real option in a float or a double under the one type name FLOAT; the double options
// here (radius, tree density) have ranges far inside float's, so float's range is the one to enforce: a
// larger value would turn into infinity in a float option and pass its range check.
std::string check_finite_number(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      std::abs(value) > double(FLT_MAX)) {
    return "'" + text + "' is not a finite number (magnitude at most " + format_number(FLT_MAX) + ")";
  }
  return {};
}

std::string check_value(std::string& text, std::string_view type) {
  if (text.empty()) return "empty value";
  if (type == "INT") return check_whole_number<int>(text);
  if (type == "UINT") return check_whole_number<std::uint32_t>(text);
  if (type == "FLOAT") return check_finite_number(text);
  return {};
}
}  // namespace

void refuse_malformed_option_values(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size_max() == 0) continue;  // a flag
    // The type name is followed by the descriptions of the option's validators ("TEXT:FILE").
    const std::string full_type = option->get_type_name();
    const std::string type = full_type.substr(0, full_type.find(':'));
    // transform() puts the check in front of the option's own validators, so that an empty --lod says
    // "empty value" rather than that '' is not among the choices.
    option->transform(CLI::Validator([type](std::string& text) { return check_value(text, type); }, ""));
  }
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    refuse_malformed_option_values(*command);
}

namespace {
template <class T>
std::pair<T, T> parse_number_pair(const std::string& option, const std::string& text,
                                  std::string_view shape) {
  const auto comma = text.find(',');
  auto parse = [&](std::string_view part) {
    T value = 0;
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size() || !std::isfinite(value)) {
      throw Error(option + " '" + text + "' is not two finite numbers " + std::string(shape));
    }
    return value;
  };
  if (comma == std::string::npos)
    throw Error(option + " '" + text + "' is not two finite numbers " + std::string(shape));
  return {parse(std::string_view(text).substr(0, comma)), parse(std::string_view(text).substr(comma + 1))};
}
}  // namespace

std::pair<float, float> parse_pair(const std::string& option, const std::string& text,
                                   std::string_view shape) {
  return parse_number_pair<float>(option, text, shape);
}

std::pair<double, double> parse_double_pair(const std::string& option, const std::string& text,
                                            std::string_view shape) {
  return parse_number_pair<double>(option, text, shape);
}

}  // namespace relief::app
