#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "relief/io/preset.hpp"

namespace relief::app {

// The options every generating subcommand takes: a preset file and overrides of its fBm parameters.
struct GenerationOptions {
  std::string preset_path;
  std::optional<std::string> noise;
  std::optional<std::string> fractal;
  std::optional<float> octaves;
  std::optional<float> lacunarity;
  std::optional<float> gain;
  std::optional<float> frequency;
  std::optional<float> amplitude;
  std::optional<std::uint32_t> seed;
  std::optional<std::string> worley_return;
  std::optional<std::string> worley_distance;
  std::optional<float> jitter;
  std::optional<float> warp_strength;
  std::optional<int> warp_levels;
  std::optional<int> period;

  void add_to(CLI::App& command);
  // The preset (built-in default when none is named) with the overrides applied, validated.
  TerrainPreset resolve() const;
  // The terrain of a --planet world, for every command that makes one (render, view, heightmap): the
  // layers of `resolved` (what resolve() returned) when --preset names a file, else the built-in planet
  // terrain; the overrides change the first layer either way.
  noise::LayeredTerrain planet_terrain(const TerrainPreset& resolved) const;

 private:
  void override_first_layer(noise::LayeredTerrain& terrain) const;
};

// How the rendering commands (render, view) turn the terrain into triangles: overrides of the preset's
// "lod" settings.
struct LodOptions {
  std::optional<std::string> mode;
  std::optional<float> target_edge_px;
  std::optional<int> patches;

  void add_to(CLI::App& command);
  // Applies the overrides; throws relief::Error naming a bad value.
  void apply(TerrainPreset& preset) const;
};

// Where a command generates the layer stack's height map (--path): the GPU's fragment-shader pass or
// the CPU's SIMD path (bit for bit the C++ reference; the GPU agrees within 1e-4 of the amplitude). auto, the
// default, takes the CPU where the GPU is a software renderer (llvmpipe shades on the same cores, several
// times slower than the SIMD path) and the GPU otherwise. A preset's stages follow: GPU passes with the GPU,
// C++ references with the CPU.
enum class GenerationPath { gpu, cpu };

struct PathOptions {
  std::string path = "auto";

  void add_to(CLI::App& command);
  struct Choice {
    GenerationPath path;
    std::string reason;  // for the sidecar: "--path cpu", "auto: ..."
  };
  // For commands that need no GL on the CPU path: auto asks EGL whether it lists a hardware GPU.
  Choice resolve() const;
  // For commands that make a context anyway: auto reads its renderer.
  Choice resolve(std::string_view renderer) const;
};
// The sidecar's "generator" object: path, why, and the SIMD target or the renderer.
nlohmann::json describe(const PathOptions::Choice& choice, std::string_view renderer = {});

// Puts one check in front of every option that takes a value, on `app` and all its subcommands: an empty
// value is refused ("--size: empty value"), and a number must be written in decimal and fit its type
// ("--seed: '4294967296' is not a whole number in [0, 4294967295]", "--octaves: 'nan' is not a finite
// number"). Call it once every option was added.
void refuse_malformed_option_values(CLI::App& app);

// Parses "X,Z" (or another pair, named by `shape` in the error) into two finite floats; throws
// relief::Error naming the option and the text.
std::pair<float, float> parse_pair(const std::string& option, const std::string& text,
                                   std::string_view shape = "X,Z");
// The same at double precision (world positions far from the origin).
std::pair<double, double> parse_double_pair(const std::string& option, const std::string& text,
                                            std::string_view shape = "X,Z");

}  // namespace relief::app
