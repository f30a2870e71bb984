#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/io/png.hpp"
#include "relief/render/terrain_scene.hpp"

namespace relief::app {

namespace {
constexpr int max_image_size = 16384;  // OffscreenTarget's limit

struct RenderOptions {
  GenerationOptions generation;
  LodOptions lod;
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
};

int run_render(const RenderOptions& options) {
  const std::filesystem::path out(options.out);
  if (out.extension() != ".png") throw Error("--out '" + options.out + "' must end in .png");
  require_output_folder(out);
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

  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  render::TerrainScene scene(shaders, preset);
  const render::Camera camera = render::orbit_camera(preset.camera, preset.window);
  render::TerrainRenderer::View view;
  view.wireframe = options.wireframe;
  view.show_levels = options.show_levels;
  const ImageRgba8 image =
      render::render_image(scene, camera, options.width, options.height, options.samples, view);
  io::write_png_rgba8(out, image);
  std::printf("%s\n", out.string().c_str());
  return 0;
}
}  // namespace

void add_render_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render the terrain headless to a PNG file");
  options->generation.add_to(*command);
  command->add_option("--out", options->out, "Output PNG file")->required();
  options->lod.add_to(*command);
  command->add_option("--width", options->width, "Image width in pixels [1, 16384]");
  command->add_option("--height", options->height, "Image height in pixels [1, 16384]");
  command->add_option("--samples", options->samples, "Multisample count [1, 16]");
  command->add_option("--heightmap-size", options->heightmap_size, "Height map texels per side");
  command->add_option("--grid-size", options->grid_size, "Grid vertices per side [2, 4096]");
  command->add_option("--yaw", options->yaw, "Camera heading in degrees (0 looks north, 90 east)");
  command->add_option("--pitch", options->pitch, "Camera pitch in degrees, looking down [-89, 89]");
  command->add_option("--distance", options->distance, "Camera distance in units of the window extent");
  command->add_option("--fov", options->fov, "Vertical field of view in degrees [5, 150]");
  command->add_flag("--no-water", options->no_water, "Do not draw the water plane");
  command->add_flag("--wireframe", options->wireframe, "Draw the terrain's triangles as lines");
  command->add_flag("--show-levels", options->show_levels, "tess: colour the terrain by tessellation level");
  command->callback([&run, options] { run = [options] { return run_render(*options); }; });
}

}  // namespace relief::app
