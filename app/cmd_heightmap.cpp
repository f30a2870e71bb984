#include <cstdio>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/render/heightmap_generator.hpp"

namespace relief::app {

namespace {
struct HeightmapOptions {
  GenerationOptions generation;
  std::string out;
  std::optional<int> size;
  std::optional<std::string> origin;
  std::optional<float> extent;
};

int run_heightmap(const HeightmapOptions& options) {
  const std::filesystem::path out(options.out);
  const io::HeightmapFormat format = io::heightmap_format_for(out);  // refuses unknown extensions up front
  require_output_folder(out);
  TerrainPreset preset = options.generation.resolve();
  if (options.size) preset.heightmap_size = *options.size;
  if (options.origin)
    std::tie(preset.window.origin_x, preset.window.origin_z) = parse_pair("--origin", *options.origin);
  if (options.extent) preset.window.extent = *options.extent;
  noise::validate_heightmap_size(preset.heightmap_size);
  noise::validate(preset.window);
  validate(preset);

  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  render::HeightmapGenerator generator(shaders);
  generator.generate(preset.terrain, preset.window, preset.heightmap_size);
  const HeightField heights = generator.read_back();

  nlohmann::json parameters = to_json(preset);
  parameters.erase("camera");
  parameters.erase("shading");
  parameters.erase("grid_size");
  parameters["generator"] = {
      {"path", "gpu"}, {"renderer", context.info().renderer}, {"gl_version", context.info().version}};
  io::export_heightmap(out, heights, parameters);
  std::printf("%s (%s, %dx%d)\n%s.json\n", out.string().c_str(), std::string(io::to_string(format)).c_str(),
              heights.width(), heights.height(), out.string().c_str());
  return 0;
}
}  // namespace

void add_heightmap_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<HeightmapOptions>();
  CLI::App* command = app.add_subcommand("heightmap",
                                         "Generate the height map of a world window on the GPU and export it "
                                         "(.png 16-bit, .r16/.raw, .pfm, .tif)");
  options->generation.add_to(*command);
  command->add_option("--out", options->out, "Output file; the format follows the extension")->required();
  command->add_option("--size", options->size, "Samples per side [2, 16384]");
  command->add_option("--origin", options->origin, "World x,z of the first sample, metres");
  command->add_option("--extent", options->extent, "Metres from the first to the last sample");
  command->callback([&run, options] { run = [options] { return run_heightmap(*options); }; });
}

}  // namespace relief::app
