#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <utility>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/noise/planet.hpp"

#ifdef RELIEF_HAS_VIEWER
#include "viewer/viewer.hpp"
#endif

namespace relief::app {

namespace {
struct ViewOptions {
  GenerationOptions generation;
  LodOptions lod;
  std::string shader_dir;
  int width = 1280;
  int height = 720;
  int samples = 4;
  int frames = 0;
  std::string screenshot;
  bool infinite = false;
  bool planet = false;
  double radius = 6371000.0;
  bool trees = false;
  std::string species_dir = "species";
  PathOptions path;
};

void require_folder(const std::string& option, const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw Error(option + " '" + path + "' does not exist");
  if (!std::filesystem::is_directory(path, error)) throw Error(option + " '" + path + "' is not a folder");
}

// Everything the options say is checked here, before a window is opened: a mistake is named even where
// no display can be reached, and never after the user waited for the window.
void validate(const ViewOptions& options, const TerrainPreset& preset) {
  if (options.planet && options.path.path == "cpu")
    throw Error("--path cpu: the --planet tiles are generated on the GPU; leave --path out");
  if (options.planet && options.infinite)
    throw Error("--planet and --infinite are two different worlds: pick one");
  constexpr int max_window_size = 16384;
  for (const auto& [name, value] :
       {std::pair{"--width", options.width}, std::pair{"--height", options.height}}) {
    if (value < 1 || value > max_window_size)
      throw Error(std::string(name) + " " + std::to_string(value) + " is outside [1, " +
                  std::to_string(max_window_size) + "]");
  }
  if (options.frames < 0) throw Error("--frames " + std::to_string(options.frames) + " is below 0");
  if (options.planet) {
    noise::PlanetParams planet;
    planet.radius = options.radius;
    planet.terrain = preset.terrain;
    noise::validate(planet);
  }
  if (!options.shader_dir.empty()) require_folder("--shader-dir", options.shader_dir);
  if (!options.screenshot.empty()) {
    if (options.frames == 0)
      throw Error("--screenshot saves the last frame of a run of --frames N frames: add --frames");
    require_output_destinations({options.screenshot});
    if (std::filesystem::path(options.screenshot).extension() != ".png")
      throw Error("--screenshot '" + options.screenshot + "' does not end in .png");
  }
}
}  // namespace

void add_view_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand("view", "Open the interactive viewer");
  options->generation.add_to(*command);
  options->lod.add_to(*command);
  options->path.add_to(*command);
  command->add_option("--shader-dir", options->shader_dir,
                      "Load shaders from this folder and reload them when they change (src/relief/shaders)");
  command->add_option("--width", options->width, "Window width");
  command->add_option("--height", options->height, "Window height");
  command
      ->add_option("--samples", options->samples,
                   "Multisampling [1, 16]; 1 is much faster on software renderers")
      ->check(CLI::Range(1, 16));
  command->add_flag("--infinite", options->infinite,
                    "Fly over the endless terrain (tiles around the camera)");
  command->add_flag("--planet", options->planet,
                    "Orbit the planet (without --preset a built-in planet terrain)");
  command->add_option("--radius", options->radius, "--planet: radius in metres [1, 1e8] (default 6371000)");
  command->add_flag("--trees", options->trees, "Grow trees and boulders on the terrain (the Trees section)");
  command->add_option("--species", options->species_dir,
                      "Folder of .lsys grammars for the trees (default species)");
  command->add_option(
      "--frames", options->frames,
      "Quit after this many frames (0: run until closed); counted once the preset's stages have "
      "finished eroding");
  command->add_option("--screenshot", options->screenshot, "Save a PNG of the last frame before quitting");
  command->callback([&run, options] {
    run = [options]() -> int {
      TerrainPreset preset = options->generation.resolve();
      options->lod.apply(preset);
      validate(*options, preset);
#ifdef RELIEF_HAS_VIEWER
      ViewerOptions viewer;
      viewer.preset = preset;
      viewer.preset_path = options->generation.preset_path;
      viewer.shader_dir = options->shader_dir;
      viewer.width = options->width;
      viewer.height = options->height;
      viewer.samples = options->samples;
      viewer.frames = options->frames;
      viewer.screenshot = options->screenshot;
      viewer.infinite = options->infinite;
      viewer.planet = options->planet;
      viewer.radius = options->radius;
      viewer.planet_terrain = options->generation.planet_terrain(viewer.preset);
      viewer.trees = options->trees;
      viewer.species_dir = options->species_dir;
      viewer.path = options->path;
      return run_viewer(viewer);
#else
      throw Error("this relief was built without the viewer (RELIEF_BUILD_VIEWER=OFF)");
#endif
    };
  });
}

}  // namespace relief::app
