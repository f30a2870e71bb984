#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/error.hpp"
#include "relief/core/input_file.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/terrain/terrain_statistics.hpp"
#include "terrain_pipeline.hpp"

namespace relief::app {

namespace {
struct AnalyzeOptions {
  GenerationOptions generation;
  std::string file;
  std::optional<std::string> spacing;
  std::optional<int> size;
  std::optional<double> channel_area;
  std::optional<int> reach;
  std::optional<double> sea_level;
  PipelineOptions pipeline;
  bool json = false;
};

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

// "DX" (square cells) or "DX,DZ", each a finite distance above 0 m.
terrain::GridSpacing parse_spacing(const std::string& text) {
  auto parse = [&](std::string_view part, const char* name) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size() || !std::isfinite(value) || !(value > 0.0)) {
      throw Error("--spacing " + quoted(text) + ": " + name + " " + quoted(std::string(part)) +
                  " is not a finite distance above 0 m (expected DX or DX,DZ in metres)");
    }
    return value;
  };
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    const double both = parse(text, "DX");
    return {both, both};
  }
  const std::string_view all(text);
  return {parse(all.substr(0, comma), "DX"), parse(all.substr(comma + 1), "DZ")};
}

// The spacing export_heightmap recorded in a map's sidecar: a window's extent over its samples less one.
// Returns nothing when there is no sidecar or it does not say (a file from another tool).
std::optional<terrain::GridSpacing> sidecar_spacing(const std::filesystem::path& map, int width) {
  std::filesystem::path sidecar = map;
  sidecar += ".json";
  std::error_code ignored;
  if (!std::filesystem::exists(sidecar, ignored)) return std::nullopt;
  const nlohmann::json json =
      nlohmann::json::parse(read_input_text(sidecar, "height map sidecar"), nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    throw Error("height map sidecar " + quoted(sidecar.string()) + " is not a JSON object");
  }
  const nlohmann::json parameters = json.value("parameters", nlohmann::json::object());
  if (parameters.is_object() && parameters.contains("projection")) {
    throw Error(quoted(map.string()) + " is a --planet map (its sidecar " + quoted(sidecar.string()) +
                " gives a projection): its samples have no one spacing; give --spacing DX,DZ to analyse it "
                "as flat anyway");
  }
  if (!parameters.is_object() || !parameters.contains("window")) return std::nullopt;
  const nlohmann::json& window = parameters["window"];
  if (!window.is_object() || !window.contains("extent") || !window["extent"].is_number()) return std::nullopt;
  const double extent = window["extent"].get<double>();
  if (!std::isfinite(extent) || !(extent > 0.0) || width < 2) {
    throw Error("height map sidecar " + quoted(sidecar.string()) + ": parameters.window.extent " +
                format_shortest(extent) + " gives no sample spacing; give --spacing DX,DZ");
  }
  const double spacing = extent / (width - 1);
  return terrain::GridSpacing{spacing, spacing};
}

struct Source {
  HeightField heights;
  terrain::GridSpacing spacing;
  nlohmann::json description;
  std::string title;
  std::optional<double> sea_level;  // a generated preset's, where it draws water
};

Source load_file(const AnalyzeOptions& options) {
  const std::filesystem::path path(options.file);
  Source source;
  source.heights = io::read_heightmap(path);
  std::string origin;
  if (options.spacing) {
    source.spacing = parse_spacing(*options.spacing);
    origin = "--spacing";
  } else if (const auto recorded = sidecar_spacing(path, source.heights.width())) {
    source.spacing = *recorded;
    origin = "sidecar";
  } else {
    throw Error(quoted(options.file) + " has no sidecar " + quoted(options.file + ".json") +
                " that gives its sample spacing: give --spacing DX (square cells) or DX,DZ in metres");
  }
  source.description = {{"file", options.file}, {"spacing_from", origin}};
  source.title = options.file;
  return source;
}

// The preset's height map on the CPU reference: the same window and samples `relief heightmap` exports.
Source generate(const AnalyzeOptions& options) {
  TerrainPreset preset = options.generation.resolve();
  if (options.size) {
    if (*options.size < terrain::min_analysis_size || *options.size > noise::max_heightmap_size) {
      throw Error("--size " + std::to_string(*options.size) + " is outside [" +
                  std::to_string(terrain::min_analysis_size) + ", " +
                  std::to_string(noise::max_heightmap_size) + "] (the analysis needs at least " +
                  std::to_string(terrain::min_analysis_size) + "x" +
                  std::to_string(terrain::min_analysis_size) + " samples)");
    }
    preset.heightmap_size = *options.size;
  }
  noise::validate_heightmap_size(preset.heightmap_size);
  noise::validate(preset.window);
  Source source;
  const double spacing = static_cast<double>(preset.window.extent) / (preset.heightmap_size - 1);
  // The preset's stages (erosion) run on their C++ references, as the terrain it describes.
  source.heights =
      run_pipeline(preset,
                   noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size),
                   spacing, spacing, options.pipeline)
          .height;
  source.spacing = {spacing, spacing};
  if (const double sea = world_sea_level(preset); std::isfinite(sea)) source.sea_level = sea;
  source.description = {{"preset", options.generation.preset_path},
                        {"size", preset.heightmap_size},
                        {"extent_m", preset.window.extent},
                        {"generator", "cpu"},
                        {"stages", options.pipeline.no_stages ? 0 : preset.stages.size()}};
  source.title = options.generation.preset_path + " (" + std::to_string(preset.heightmap_size) + "x" +
                 std::to_string(preset.heightmap_size) + ", CPU reference)";
  return source;
}

nlohmann::json fit_json(const terrain::PowerLawFit& fit) {
  return {{"bins", fit.bins},
          {"r_squared", fit.r_squared},
          {"area_min_m2", fit.x_min},
          {"area_max_m2", fit.x_max}};
}

nlohmann::json to_json(const Source& source, const terrain::TerrainStatistics& s,
                       const terrain::TerrainStatisticsOptions& options) {
  nlohmann::json out = source.description;
  out["width"] = s.width;
  out["height"] = s.height;
  out["spacing_m"] = {{"dx", s.spacing.dx}, {"dz", s.spacing.dz}};
  out["options"] = {{"channel_area_m2", options.channel_area_m2},
                    {"reach_cells", options.reach_cells},
                    {"bins_per_decade", options.bins_per_decade},
                    {"min_cells_per_bin", options.min_cells_per_bin},
                    {"depression_tolerance_m", options.drainage.depression_tolerance_m},
                    {"sea_level_m", options.drainage.sea_level ? nlohmann::json(*options.drainage.sea_level)
                                                               : nlohmann::json()}};
  out["heights_m"] = {{"min", s.min_height}, {"max", s.max_height}, {"mean", s.mean_height}};
  out["concavity"] = s.concavity;
  out["steepness"] = s.steepness;
  out["slope_area_fit"] = fit_json(s.slope_area);
  out["hack_exponent"] = s.hack_exponent;
  out["hack_coefficient"] = s.hack_coefficient;
  out["hack_fit"] = fit_json(s.hack);
  out["hypsometric_integral"] = s.hypsometric_integral;
  out["spectral_slope"] = s.spectrum.beta;
  out["spectrum_fit"] = {{"min_wavelength_m", s.spectrum.min_wavelength_m},
                         {"max_wavelength_m", s.spectrum.max_wavelength_m},
                         {"bins", s.spectrum.bins}};
  out["depression_fraction"] = s.depression_fraction;
  out["drainage_density_per_m"] = s.drainage_density;
  out["channel_cells"] = s.channel_cells;
  return out;
}

std::string table(const Source& source, const terrain::TerrainStatistics& s,
                  const terrain::TerrainStatisticsOptions& options) {
  std::string out;
  char line[512];
  auto row = [&](const char* name, const std::string& value, const std::string& notes) {
    std::snprintf(line, sizeof line, "%-24s %12s  %s\n", name, value.c_str(), notes.c_str());
    out += line;
  };
  auto fixed = [](double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return std::string(text);
  };
  auto general = [](double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.4g", value);
    return std::string(text);
  };
  out += source.title + ": " + std::to_string(s.width) + "x" + std::to_string(s.height) +
         " samples, spacing " + format_number(s.spacing.dx) + " x " + format_number(s.spacing.dz) + " m\n";
  const std::string channels = "channels from " + format_number(options.channel_area_m2) + " m2";
  row("statistic", "value", "unit / notes");
  row("concavity theta", fixed(s.concavity, 3),
      "S = k_s A^-theta; " + std::to_string(s.slope_area.bins) + " bins, r2 " +
          fixed(s.slope_area.r_squared, 2) + ", " + channels + ", slopes over " +
          std::to_string(options.reach_cells) + (options.reach_cells == 1 ? " cell" : " cells"));
  row("steepness k_s", general(s.steepness), "m^" + fixed(2.0 * s.concavity, 3) + " (S in m/m, A in m2)");
  row("Hack exponent h", fixed(s.hack_exponent, 3),
      "L = C A^h, L the longest upstream flow path; " + std::to_string(s.hack.bins) + " bins, r2 " +
          fixed(s.hack.r_squared, 2));
  row("Hack coefficient C", general(s.hack_coefficient), "m^" + fixed(1.0 - 2.0 * s.hack_exponent, 3));
  row("hypsometric integral", fixed(s.hypsometric_integral, 3),
      "(mean - min) / (max - min); heights " + fixed(s.min_height, 1) + " to " + fixed(s.max_height, 1) +
          " m");
  row("spectral slope beta", fixed(s.spectrum.beta, 3),
      "P(k) ~ k^-beta, wavelengths " + fixed(s.spectrum.min_wavelength_m, 0) + " to " +
          fixed(s.spectrum.max_wavelength_m, 0) + " m");
  row("closed depressions", fixed(100.0 * s.depression_fraction, 2),
      std::string(options.drainage.sea_level ? "% of the land" : "% of the area") +
          " (raised by the fill > " + format_number(options.drainage.depression_tolerance_m) + " m)");
  row("drainage density", fixed(1000.0 * s.drainage_density, 3), "km/km2 (" + channels + ")");
  row("channel cells", std::to_string(s.channel_cells),
      "drainage area >= " + format_number(options.channel_area_m2) + " m2");
  return out;
}

int run_analyze(const AnalyzeOptions& options) {
  const bool from_file = !options.file.empty();
  if (!from_file && options.generation.preset_path.empty()) {
    throw Error("give a height-map FILE to analyse, or --preset PRESET to analyse its generated height map");
  }
  terrain::TerrainStatisticsOptions statistics;
  if (options.channel_area) {
    if (!(*options.channel_area > 0.0)) {
      throw Error("--channel-area " + format_shortest(*options.channel_area) + ": not an area above 0 m²");
    }
    statistics.channel_area_m2 = *options.channel_area;
  }
  if (options.reach) {
    if (*options.reach < 1 || *options.reach > 10000) {
      throw Error("--reach " + std::to_string(*options.reach) + " is outside [1, 10000] cells");
    }
    statistics.reach_cells = *options.reach;
  }
  // The spacing is checked before a possibly long read or generation.
  if (options.spacing) (void)parse_spacing(*options.spacing);
  const Source source = from_file ? load_file(options) : generate(options);
  // The sea: given, or the preset's where it draws water; none for a file unless given.
  if (options.sea_level) {
    if (!std::isfinite(*options.sea_level))
      throw Error("--sea-level " + format_shortest(*options.sea_level) + " is not a finite height");
    statistics.drainage.sea_level = *options.sea_level;
  } else if (source.sea_level) {
    statistics.drainage.sea_level = *source.sea_level;
  }
  const terrain::TerrainStatistics s = terrain::analyse_terrain(source.heights, source.spacing, statistics);
  const std::string text =
      options.json ? to_json(source, s, statistics).dump(2) + "\n" : table(source, s, statistics);
  std::fwrite(text.data(), 1, text.size(), stdout);
  return 0;
}
}  // namespace

void add_analyze_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* command = app.add_subcommand(
      "analyze",
      "Measure a height map's drainage and relief statistics (slope-area concavity, Hack's exponent, "
      "hypsometric integral, spectral slope, closed depressions, drainage density)");
  auto* file =
      command->add_option("FILE", options->file,
                          "Height map (.png, .r16, .raw, .pfm, .tif, .exr); the spacing comes from its "
                          "sidecar FILE.json, else from --spacing");
  // FILE or a generated map: the generation options describe the latter only.
  const std::vector<CLI::Option*> before = command->get_options();
  options->generation.add_to(*command);
  for (CLI::Option* option : command->get_options()) {
    if (std::find(before.begin(), before.end(), option) == before.end()) file->excludes(option);
  }
  auto* spacing = command->add_option("--spacing", options->spacing,
                                      "FILE: metres between samples, DX (square) or DX,DZ (west-east, "
                                      "north-south); overrides the sidecar");
  auto* size = command->add_option("--size", options->size,
                                   "--preset: samples per side of the generated map (default: the preset's "
                                   "heightmap_size)");
  spacing->needs(file);
  size->excludes(file);
  command->add_option("--channel-area", options->channel_area,
                      "Drainage area in m² from which a cell is a channel (default 1e5)");
  command->add_option("--reach", options->reach,
                      "Cells downstream over which a channel slope is averaged (default 10)");
  command->add_option("--sea-level", options->sea_level,
                      "Ground at or below this height (m) is sea: an outlet, left out of the depressions and "
                      "the hypsometric integral (--preset: the preset's sea level where it draws water)");
  auto* no_stages = command->add_flag("--no-stages", options->pipeline.no_stages,
                                      "--preset: the layer stack alone, without the preset's stages");
  auto* quiet =
      command->add_flag("--quiet", options->pipeline.quiet, "--preset: no progress while stages run");
  no_stages->excludes(file);
  quiet->excludes(file);
  command->add_flag("--json", options->json, "Print the statistics as JSON instead of a table");
  command->callback([&run, options] { run = [options] { return run_analyze(*options); }; });
}

}  // namespace relief::app
