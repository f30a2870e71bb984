#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <glm/trigonometric.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/io/png.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/planet_camera.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/render/world.hpp"
#include "terrain_pipeline.hpp"

namespace relief::app {

namespace {
constexpr int max_image_size = 16384;  // OffscreenTarget's limit

struct RenderOptions {
  GenerationOptions generation;
  LodOptions lod;
  PipelineOptions pipeline;
  PathOptions path;
  std::string out;
  int width = 1280;
  int height = 720;
  int samples = 4;
  std::optional<int> heightmap_size;
  std::optional<int> grid_size;
  std::optional<float> yaw, pitch, distance, fov;
  bool no_water = false;
  bool wireframe = false;
  bool show_levels = false;
  bool infinite = false;
  bool trees = false;
  std::string scene;  // "materials": the solid-texture showcase instead of a terrain
  double tree_density = 1.0;
  std::string species_dir = "species";
  bool planet = false;
  double radius = 6371000.0;
  std::string camera_pos, look_at;
  std::string geo;  // --planet: LAT,LON,ALTITUDE
};

// Called once the context is made, before any terrain is: the image against the driver's limits, named
// by its options.
void require_image_fits(const RenderOptions& options) {
  render::require_target_fits(options.width, options.height, options.samples,
                              {"--width", "--height", "--samples"});
}

// "X,Y,Z" as three finite doubles; throws relief::Error naming the option and the text.
glm::dvec3 parse_triple(const std::string& option, const std::string& text) {
  glm::dvec3 value(0.0);
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t end = k < 2 ? text.find(',', start) : text.size();
    const std::string part = end == std::string::npos ? std::string() : text.substr(start, end - start);
    char* stop = nullptr;
    const double number = part.empty() ? 0.0 : std::strtod(part.c_str(), &stop);
    if (part.empty() || stop != part.c_str() + part.size() || !std::isfinite(number) ||
        std::abs(number) > 1e7) {
      throw Error(option + " '" + text + "' is not three numbers X,Y,Z within [-1e7, 1e7]");
    }
    value[k] = number;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return value;
}

int run_render(const RenderOptions& options) {
  const std::filesystem::path out(options.out);
  require_output_destinations({out});
  if (out.extension() != ".png") throw Error("--out '" + options.out + "' must end in .png");
  TerrainPreset preset = options.generation.resolve();
  options.lod.apply(preset);
  if (options.heightmap_size) preset.heightmap_size = *options.heightmap_size;
  if (options.grid_size) preset.grid_size = *options.grid_size;
  if (options.yaw) preset.camera.yaw_deg = *options.yaw;
  if (options.pitch) preset.camera.pitch_deg = *options.pitch;
  if (options.distance) preset.camera.distance = *options.distance;
  if (options.fov) preset.camera.fov_deg = *options.fov;
  if (options.no_water) preset.shading.water = false;
  validate(preset);
  if (options.samples < 1 || options.samples > 16) {
    throw Error("--samples " + std::to_string(options.samples) + " is outside [1, 16]");
  }
  // The offscreen target refuses these too, but only after the context and the height map were made, and
  // its message cannot name the option.
  for (const auto& [name, value] :
       {std::pair{"--width", options.width}, std::pair{"--height", options.height}}) {
    if (value < 1 || value > max_image_size) {
      throw Error(std::string(name) + " " + std::to_string(value) + " is outside [1, " +
                  std::to_string(max_image_size) + "]");
    }
  }

  if (options.planet && options.infinite)
    throw Error("--planet and --infinite are two different worlds: pick one");
  if (!options.scene.empty()) {
    if (options.planet || options.infinite || options.trees)
      throw Error(
          "--scene materials renders the materials alone: leave out --planet, --infinite and --trees");
    gl::HeadlessContext context;
    require_image_fits(options);
    gl::ShaderLibrary shaders;
    io::write_png_rgba8(out, render::render_material_showcase(shaders, preset.materials, options.width,
                                                              options.height, options.samples));
    std::printf("%s\n", out.string().c_str());
    return 0;
  }
  if (options.trees && options.planet) throw Error("--trees grow on the flat terrain; not yet with --planet");
  if ((options.planet || options.infinite) && !preset.stages.empty() && !options.pipeline.no_stages)
    std::fprintf(stderr,
                 "relief: note: the preset's stages erode the window's height map; %s tiles are the layer "
                 "stack alone (--no-stages says so and silences this)\n",
                 options.planet ? "--planet" : "--infinite");
  if (options.planet && options.path.path == "cpu")
    throw Error("--path cpu: the --planet tiles are generated on the GPU; leave --path out");
  if (!options.planet && !options.geo.empty())
    throw Error("--geo places the camera on the planet: add --planet");
  if (!options.geo.empty() && (!options.camera_pos.empty() || !options.look_at.empty()))
    throw Error(
        "--geo places the camera by latitude, longitude and altitude: leave out --camera-pos and --look-at");
  if (!options.planet && !options.infinite && options.camera_pos.empty() != options.look_at.empty())
    throw Error("--camera-pos and --look-at go together over the preset's window: give both");
  if (!(options.tree_density >= 0.0 && options.tree_density <= 20.0))
    throw Error("--tree-density " + format_number(options.tree_density) + " is outside [0, 20]");
  std::optional<glm::dvec3> geo;
  if (!options.geo.empty()) {
    geo = parse_triple("--geo", options.geo);
    if (std::abs(geo->x) > 90.0)
      throw Error("--geo latitude " + format_number(geo->x) + " is outside [-90, 90]");
    if (std::abs(geo->y) > 180.0)
      throw Error("--geo longitude " + format_number(geo->y) + " is outside [-180, 180]");
    if (!(geo->z >= 0.5)) throw Error("--geo altitude " + format_number(geo->z) + " m is below 0.5 m");
    const float pitch = options.pitch.value_or(10.0f);
    if (pitch < -20.0f || pitch > 90.0f)
      throw Error("--pitch " + format_number(pitch) + " is outside [-20, 90] with --geo");
  }
  const std::optional<glm::dvec3> eye =
      options.camera_pos.empty()
          ? std::nullopt
          : std::optional<glm::dvec3>(parse_triple("--camera-pos", options.camera_pos));
  if (options.planet && eye && glm::length(*eye) <= options.radius)
    throw Error("--camera-pos is inside the planet (radius " + format_number(options.radius) + " m)");
  const std::vector<vegetation::LSystem> species =
      options.trees ? vegetation::load_species(options.species_dir) : std::vector<vegetation::LSystem>{};

  gl::HeadlessContext context;
  require_image_fits(options);
  render::WorldDesc desc;
  desc.kind = options.planet     ? render::WorldKind::planet
              : options.infinite ? render::WorldKind::endless
                                 : render::WorldKind::window;
  if (desc.kind == render::WorldKind::window)
    gl::require_image_size(gl::query_render_limits(),
                           options.heightmap_size ? "--heightmap-size" : "heightmap_size",
                           preset.heightmap_size, gl::ImageAxis::width);
  desc.preset = preset;
  desc.cpu_generation = options.path.resolve(context.info().renderer).path == GenerationPath::cpu;
  desc.stage_progress = stage_progress_for(preset, options.pipeline);
  desc.planet_radius = options.radius;
  // Without --preset the planet wears a terrain of its scale (continents and ranges thousands of km
  // across); the preset's layers are made for a window of a few km.
  if (options.planet) desc.planet_terrain = options.generation.planet_terrain(preset);
  gl::ShaderLibrary shaders;
  const std::unique_ptr<render::World> world = render::make_world(shaders, desc);

  // Over the endless terrain and the planet either of --camera-pos and --look-at may be left out.
  render::WorldView view = world->default_view(preset, eye);
  if (!options.look_at.empty())
    view = render::view_looking_from(view.eye, parse_triple("--look-at", options.look_at),
                                     preset.camera.fov_deg);
  if (geo) {
    render::PlanetCamera camera(options.radius, [&](const glm::dvec3& direction) {
      return world->ground_below(direction).value_or(0.0);
    });
    camera.place(glm::radians(geo->x), glm::radians(geo->y), geo->z,
                 glm::radians(90.0 - double(options.pitch.value_or(10.0f))));
    camera.turn(glm::radians(double(options.yaw.value_or(0.0f))), 0.0);
    view = render::planet_view(camera, preset.camera.fov_deg);
  }
  view.wireframe = options.wireframe;
  view.show_levels = options.show_levels;
  world->update(view, true);
  std::unique_ptr<render::Forest> forest;
  if (options.trees) {
    forest = std::make_unique<render::Forest>(shaders, species, preset.materials);
    world->plant(*forest, render::forest_rules(*forest, preset, static_cast<float>(options.tree_density)),
                 true, true);
    std::fprintf(stderr, "%zu trees of %zu species, %zu boulders\n", forest->trees().size(), species.size(),
                 forest->boulders().size());
    view.forest = forest.get();
  }
  io::write_png_rgba8(
      out, render::render_world_image(*world, view, options.width, options.height, options.samples));
  std::printf("%s\n", out.string().c_str());
  return 0;
}
}  // namespace

void add_render_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render the terrain headless to a PNG file");
  options->generation.add_to(*command);
  options->pipeline.add_to(*command);
  options->path.add_to(*command);
  command->add_option("--out", options->out, "Output PNG file")->required();
  options->lod.add_to(*command);
  command->add_option("--width", options->width, "Image width in pixels [1, 16384]");
  command->add_option("--height", options->height, "Image height in pixels [1, 16384]");
  command->add_option("--samples", options->samples,
                      "Multisample count [1, 16], at most the driver's GL_MAX_SAMPLES (4 on llvmpipe)");
  command->add_option("--heightmap-size", options->heightmap_size, "Height map texels per side");
  command->add_option("--grid-size", options->grid_size, "Grid vertices per side [2, 4096]");
  command->add_option("--yaw", options->yaw, "Camera heading in degrees (0 looks north, 90 east)");
  command->add_option("--pitch", options->pitch, "Camera pitch in degrees, looking down [-89, 89]");
  command->add_option("--distance", options->distance, "Camera distance in units of the window extent");
  command->add_option("--fov", options->fov, "Vertical field of view in degrees [5, 150]");
  command->add_flag("--no-water", options->no_water, "Do not draw the water plane");
  command->add_flag("--wireframe", options->wireframe, "Draw the terrain's triangles as lines");
  command->add_flag("--infinite", options->infinite,
                    "Render the endless terrain (tiles around the camera) instead of the preset's window");
  command->add_flag("--planet", options->planet,
                    "Render the planet from space (the preset's layers in 3D; without "
                    "--preset a built-in planet terrain)");
  command->add_option("--radius", options->radius, "--planet: radius in metres [1, 1e8] (default 6371000)");
  command->add_option("--camera-pos", options->camera_pos,
                      "Eye position X,Y,Z in metres (with --look-at; --infinite, --planet or the window)");
  command->add_option("--look-at", options->look_at,
                      "--infinite, --planet: the point X,Y,Z the camera looks at");
  command->add_option("--geo", options->geo,
                      "--planet: the camera over LAT,LON (degrees) at ALTITUDE metres above the ground; "
                      "--yaw is then the heading (0 north) and --pitch the angle below the horizon "
                      "[-20, 90], default 10");
  command->add_flag("--show-levels", options->show_levels, "tess: colour the terrain by tessellation level");
  command
      ->add_option(
          "--scene", options->scene,
          "Render a showcase instead of a terrain: materials (wood, marble, granite on simple meshes)")
      ->check(CLI::IsMember({"materials"}));
  command->add_flag("--trees", options->trees,
                    "Grow the species of --species on the terrain (altitude, slope and moisture rules)");
  command->add_option("--tree-density", options->tree_density, "--trees: density factor [0, 20] (default 1)");
  command->add_option("--species", options->species_dir,
                      "--trees: folder of .lsys grammars (default species)");
  command->callback([&run, options] { run = [options] { return run_render(*options); }; });
}

}  // namespace relief::app
