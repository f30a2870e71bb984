#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/planet.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "terrain_pipeline.hpp"

namespace relief::app {

namespace {
struct HeightmapOptions {
  GenerationOptions generation;
  std::string out;
  std::optional<int> size;
  std::optional<std::string> origin;
  std::optional<float> extent;
  bool planet = false;
  double radius = 6371000.0;
  std::optional<int> face;
  std::optional<std::string> height_range;
  std::string encoding = "linear";
  PipelineOptions pipeline;
  PathOptions path;
  bool masks = false;
};

// How the 16-bit codes encode heights (--height-range, --encoding), checked before any terrain is made.
io::HeightmapExportOptions export_options_for(const HeightmapOptions& options, io::HeightmapFormat format) {
  io::HeightmapExportOptions file_options;
  if (options.encoding == "unreal") file_options.encoding = io::Uint16Encoding::unreal;
  if (!io::is_16_bit(format)) {
    for (const auto& [given, option] :
         {std::pair{options.height_range.has_value(), "--height-range"},
          std::pair{file_options.encoding != io::Uint16Encoding::linear, "--encoding"}}) {
      if (given) {
        throw Error(std::string(option) + " applies to the 16-bit formats (.png, .r16, .raw); '" +
                    options.out + "' stores float32 metres exactly");
      }
    }
  }
  if (options.height_range) {
    const auto [min, max] = parse_pair("--height-range", *options.height_range, "MIN,MAX");
    if (!(min < max)) {
      throw Error("--height-range '" + *options.height_range + "': MIN " + format_number(min) +
                  " must be below MAX " + format_number(max));
    }
    file_options.fixed_range = io::HeightRange{min, max};
  }
  return file_options;
}

// For the sidecar, as {x, y, z}.
nlohmann::json to_json(const noise::Direction& d) {
  return nlohmann::json::array({d.x, d.y, d.z});
}

constexpr std::array<const char*, 6> face_names = {"+x", "-x", "+y", "-y", "+z", "-z"};
constexpr const char* planet_frame =
    "planet-centred: +y is the north pole (latitude 90), longitude 0 lies towards -z and longitude 90 "
    "(east) towards +x";

// Where the samples of a cube face lie on the planet, taken from noise::cube_point itself so that the
// sidecar cannot drift from the mapping the heights were made with.
nlohmann::json face_projection(noise::CubeFace face) {
  const noise::Direction corner = noise::cube_point(face, -1.0, -1.0);
  const noise::Direction next_column = noise::cube_point(face, 1.0, -1.0);
  const noise::Direction next_row = noise::cube_point(face, -1.0, 1.0);
  auto half_step = [&](const noise::Direction& to) {
    return noise::Direction{(to.x - corner.x) / 2.0, (to.y - corner.y) / 2.0, (to.z - corner.z) / 2.0};
  };
  return {
      {"kind", "cube_face"},
      {"face", static_cast<int>(face)},
      {"face_name", face_names[static_cast<std::size_t>(face)]},
      {"faces", "0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z"},
      {"frame", planet_frame},
      {"normal", to_json(noise::cube_point(face, 0.0, 0.0))},
      {"row_0_column_0_cube_point", to_json(corner)},
      {"row_0_column_0_direction", to_json(noise::cube_to_sphere(corner))},
      {"column_axis", to_json(half_step(next_column))},
      {"row_axis", to_json(half_step(next_row))},
      {"sample",
       "sample (i, j) (column i, row j) lies at the cube point c = normal + u column_axis + v row_axis with "
       "u = -1 + 2 i / (size - 1), v = -1 + 2 j / (size - 1), in the direction cube_to_sphere(c); its "
       "height is metres above the sphere of radius planet.radius_m"},
      {"cube_to_sphere",
       "spherified cube, not plain normalisation: x' = x sqrt(1 - y^2/2 - z^2/2 + y^2 z^2/3), "
       "y' = y sqrt(1 - z^2/2 - x^2/2 + z^2 x^2/3), z' = z sqrt(1 - x^2/2 - y^2/2 + x^2 y^2/3)"}};
}

// The planet's heights on the CPU reference: the whole sphere as an equirectangular map (2 x size by
// size) or one cube face (size x size).
int run_planet_heightmap(const HeightmapOptions& options, const TerrainPreset& preset,
                         io::HeightmapExportOptions file_options) {
  if (options.origin || options.extent)
    throw Error("--origin and --extent place a window; a --planet map covers the sphere");
  if (file_options.encoding == io::Uint16Encoding::unreal)
    throw Error("--encoding unreal lays out a flat landscape; a --planet map has no one sample spacing");
  noise::PlanetParams planet;
  planet.radius = options.radius;
  planet.terrain = options.generation.planet_terrain(preset);
  noise::validate(planet);
  const int size = options.size.value_or(preset.heightmap_size);
  if (options.face && (*options.face < 0 || *options.face > 5)) {
    throw Error("--face " + std::to_string(*options.face) + " is outside [0, 5] (+x, -x, +y, -y, +z, -z)");
  }
  const HeightField heights =
      options.face ? noise::planet_face(planet, static_cast<noise::CubeFace>(*options.face), size)
                   : noise::planet_equirectangular(planet, size);
  TerrainPreset described = preset;  // the sidecar names the layers the planet was made of
  described.terrain = planet.terrain;
  nlohmann::json parameters = to_json(described);
  for (const char* key : {"camera", "shading", "grid_size", "window", "heightmap_size", "lod"})
    parameters.erase(key);
  parameters["planet"] = {{"radius_m", planet.radius}};
  if (options.face) {
    parameters["projection"] = face_projection(static_cast<noise::CubeFace>(*options.face));
    file_options.row_0 = "the face's v = -1 edge (see parameters.projection)";
    file_options.column_0 = "the face's u = -1 edge";
  } else {
    parameters["projection"] = {
        {"kind", "equirectangular"},
        {"frame", planet_frame},
        {"texel_centres",
         "texel (i, j) (column i, row j) samples longitude -180 + 360 (i + 0.5) / width and latitude "
         "90 - 180 (j + 0.5) / height, in degrees"},
        {"direction", "(cos(latitude) sin(longitude), sin(latitude), -cos(latitude) cos(longitude))"},
        {"sample", "height in metres above the sphere of radius planet.radius_m in that direction"}};
    file_options.row_0 = "the northernmost texels (latitude 90 - 90 / height degrees)";
    file_options.column_0 = "longitude -180 + 180 / width degrees, just east of the 180th meridian";
  }
  parameters["generator"] = {{"path", "cpu"}};
  const std::filesystem::path out(options.out);
  io::export_heightmap(out, heights, parameters, file_options);
  std::printf("%s (%s, %dx%d)\n%s.json\n", out.string().c_str(),
              std::string(io::to_string(io::heightmap_format_for(out))).c_str(), heights.width(),
              heights.height(), out.string().c_str());
  return 0;
}

int run_heightmap(const HeightmapOptions& options) {
  const std::filesystem::path out(options.out);
  require_output_destinations(io::heightmap_files(out));
  const io::HeightmapFormat format = io::heightmap_format_for(out);  // refuses unknown extensions up front
  io::HeightmapExportOptions file_options = export_options_for(options, format);
  TerrainPreset preset = options.generation.resolve();
  if (options.masks) {
    if (preset.stages.empty() || options.pipeline.no_stages)
      throw Error(
          "--masks writes the masks the preset's stages make, and " +
          std::string(options.pipeline.no_stages ? "--no-stages skips them" : "this preset has no stages"));
    std::vector<std::filesystem::path> mask_files;
    for (const terrain::Stage& stage : preset.stages)
      for (std::string_view name : stage.kind->masks)
        for (const auto& file : io::heightmap_files(io::mask_file_path(out, std::string(name))))
          mask_files.push_back(file);
    require_output_destinations(mask_files);
  }
  if (options.planet) {
    if (!preset.stages.empty() && !options.pipeline.no_stages)
      throw Error(
          "the preset's stages erode a flat window and a --planet map has none: add --no-stages to "
          "export the planet's layers");
    if (options.path.path == "gpu")
      throw Error("--path gpu: a --planet map is made by the CPU reference alone; leave --path out");
    return run_planet_heightmap(options, preset, file_options);
  }
  if (options.face) throw Error("--face picks a cube face of a --planet map; add --planet");
  if (options.size) preset.heightmap_size = *options.size;
  if (options.origin)
    std::tie(preset.window.origin_x, preset.window.origin_z) = parse_double_pair("--origin", *options.origin);
  if (options.extent) preset.window.extent = *options.extent;
  noise::validate_heightmap_size(preset.heightmap_size);
  noise::validate(preset.window);
  validate(preset);
  file_options.sample_spacing_m = static_cast<double>(preset.window.extent) / (preset.heightmap_size - 1);

  // The CPU path needs no GL at all: no context, no shader compilation (most of a small map's time on
  // llvmpipe).
  PathOptions::Choice generation_path = options.path.resolve();
  std::optional<gl::HeadlessContext> context;
  std::optional<gl::ShaderLibrary> shaders;
  std::optional<render::StageRunnerGpu> stage_runner;
  HeightField layer_heights;
  if (generation_path.path == GenerationPath::gpu) context.emplace();
  if (context && options.path.path == "auto" && gl::is_software_renderer(context->info().renderer)) {
    // EGL listed a hardware device, but the context we got runs on a software renderer (a driver that
    // failed to load falls back to Mesa's surfaceless platform): auto's rule still applies.
    generation_path = options.path.resolve(context->info().renderer);
    context.reset();
  }
  if (generation_path.path == GenerationPath::gpu) {
    gl::require_image_size(gl::query_render_limits(), options.size ? "--size" : "heightmap_size",
                           preset.heightmap_size, gl::ImageAxis::width);
    shaders.emplace();
    render::HeightmapGenerator generator(*shaders);
    generator.generate(preset.terrain, preset.window, preset.heightmap_size);
    layer_heights = generator.read_back();
    // Its programs are compiled only where stages will run.
    if (!preset.stages.empty() && !options.pipeline.no_stages) stage_runner.emplace(*shaders);
  } else {
    layer_heights = noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size);
  }
  render::StageRunnerGpu* gpu_stages = stage_runner ? &*stage_runner : nullptr;
  const terrain::TerrainMaps maps =
      run_pipeline(preset, std::move(layer_heights), file_options.sample_spacing_m,
                   file_options.sample_spacing_m, options.pipeline, gpu_stages);
  const HeightField& heights = maps.height;

  nlohmann::json parameters = to_json(preset);
  parameters.erase("camera");
  parameters.erase("shading");
  parameters.erase("grid_size");
  parameters["generator"] = describe(generation_path, context ? context->info().renderer : std::string());
  if (context) parameters["generator"]["gl_version"] = context->info().version;
  if (options.pipeline.no_stages) parameters["stages"] = nlohmann::json::array();
  parameters["stages_ran"] = describe_pipeline(preset, options.pipeline, gpu_stages);
  if (options.masks) {
    // Each mask is a height map of its own (its values in the mask's unit), named in the main sidecar.
    nlohmann::json mask_files = nlohmann::json::object();
    for (const auto& [name, mask] : maps.masks)
      mask_files[name] = io::mask_file_path(out, name).filename().string();
    parameters["masks"] = mask_files;
  }
  io::export_heightmap(out, heights, parameters, file_options);
  std::printf("%s (%s, %dx%d)\n%s.json\n", out.string().c_str(), std::string(io::to_string(format)).c_str(),
              heights.width(), heights.height(), out.string().c_str());
  if (options.masks) {
    io::HeightmapExportOptions mask_options;  // each mask over its own range: they are not heights
    for (const auto& [name, mask] : maps.masks) {
      const std::filesystem::path path = io::mask_file_path(out, name);
      io::export_heightmap(path, mask, {{"mask", name}, {"of", out.filename().string()}}, mask_options);
      std::printf("%s\n%s.json\n", path.string().c_str(), path.string().c_str());
    }
  }
  return 0;
}
}  // namespace

void add_heightmap_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<HeightmapOptions>();
  CLI::App* command = app.add_subcommand("heightmap",
                                         "Generate the height map of a world window (GPU or SIMD CPU path) "
                                         "and export it (.png 16-bit, .r16/.raw, .pfm, .tif, .exr)");
  options->generation.add_to(*command);
  options->path.add_to(*command);
  command->add_option("--out", options->out, "Output file; the format follows the extension")->required();
  command->add_option("--size", options->size, "Samples per side [2, 16384]");
  command->add_option("--origin", options->origin, "World x,z of the first sample, metres");
  command->add_option("--extent", options->extent, "Metres from the first to the last sample");
  command->add_option(
      "--height-range", options->height_range,
      "16-bit formats: heights MIN,MAX in metres onto codes 0..65535 instead of the map's own "
      "min..max, so that tiles agree; a height outside is refused");
  command
      ->add_option("--encoding", options->encoding,
                   "16-bit formats: linear (MIN..MAX onto 0..65535, default) or unreal (32768 = 0 m, the "
                   "Z scale in the sidecar)")
      ->check(CLI::IsMember({"linear", "unreal"}));
  command->add_flag("--planet", options->planet,
                    "Export the planet: an equirectangular map (2 x size by size) of the whole sphere, CPU "
                    "reference; without --preset the built-in planet terrain that render/view --planet draw");
  command->add_option("--radius", options->radius, "--planet: radius in metres [1, 1e8] (default 6371000)");
  command->add_option("--face", options->face,
                      "--planet: one cube face instead, 0-5 (+x, -x, +y, -y, +z, -z)");
  options->pipeline.add_to(*command);
  command->add_flag("--masks", options->masks,
                    "Also write the stages' masks (drainage_area, eroded_depth, ...) beside the map: "
                    "OUT's name with .MASK before the extension, each with its sidecar");
  command->callback([&run, options] { run = [options] { return run_heightmap(*options); }; });
}

}  // namespace relief::app
