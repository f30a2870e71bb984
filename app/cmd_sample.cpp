#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/layered_terrain.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/gpu_sampler.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/vegetation/placement.hpp"
#include "terrain_pipeline.hpp"

namespace relief::app {

namespace {
struct SampleOptions {
  GenerationOptions generation;
  PipelineOptions pipeline;
  PathOptions path;
};

// All input is read and checked before anything is printed: a bad line fails the run with no output.
std::vector<render::SamplePoint> read_points(std::istream& in) {
  std::vector<render::SamplePoint> points;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto comment = line.find('#');
    std::string_view content(line.data(), comment == std::string::npos ? line.size() : comment);
    std::vector<double> values;  // double: far out, float cannot tell points 1 cm apart
    std::size_t position = 0;
    while (position < content.size()) {
      while (position < content.size() && (content[position] == ' ' || content[position] == '\t' ||
                                           content[position] == ',' || content[position] == '\r'))
        ++position;
      if (position >= content.size()) break;
      std::size_t end = position;
      while (end < content.size() && content[end] != ' ' && content[end] != '\t' && content[end] != ',' &&
             content[end] != '\r')
        ++end;
      const std::string_view token = content.substr(position, end - position);
      double value = 0.0;
      auto [stop, error] = std::from_chars(token.data(), token.data() + token.size(), value);
      if (error != std::errc() || stop != token.data() + token.size() || !std::isfinite(value)) {
        throw Error("input line " + std::to_string(number) + ": '" + std::string(token) +
                    "' is not a finite number");
      }
      values.push_back(value);
      position = end;
    }
    if (values.empty()) continue;  // blank or comment line
    if (values.size() != 2 && values.size() != 3) {
      throw Error("input line " + std::to_string(number) + ": expected 'x z' or 'x y z', got " +
                  std::to_string(values.size()) + " numbers");
    }
    render::SamplePoint point;
    point.x = values[0];
    point.y = values[1];
    point.z = values.size() == 3 ? values[2] : 0.0;
    point.dimensions = static_cast<int>(values.size());
    points.push_back(point);
  }
  return points;
}

// The preset's stages change the window's height map, so a point after them is read off the eroded map
// (bilinear between its samples): only inside the window, which is all the stages erode.
void check_inside_window(const std::vector<render::SamplePoint>& points, const noise::WorldWindow& window) {
  const double x0 = window.origin_x, z0 = window.origin_z, extent = static_cast<double>(window.extent);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const render::SamplePoint& p = points[k];
    if (p.dimensions != 2) continue;
    if (p.x < x0 || p.x > x0 + extent || p.y < z0 || p.y > z0 + extent)
      throw Error("point " + std::to_string(k + 1) + " (" + format_shortest(p.x) + ", " +
                  format_shortest(p.y) + ") lies outside the preset's window [" + format_shortest(x0) + ", " +
                  format_shortest(x0 + extent) + "] x [" + format_shortest(z0) + ", " +
                  format_shortest(z0 + extent) +
                  "], the only ground its stages erode; add --no-stages to sample the layer stack there");
  }
}

int run_sample(const SampleOptions& options) {
  TerrainPreset preset = options.generation.resolve();
  if (options.pipeline.no_stages) preset.stages.clear();
  const std::vector<render::SamplePoint> points = read_points(std::cin);
  const bool staged = !preset.stages.empty();
  if (staged) check_inside_window(points, preset.window);
  std::vector<float> values;
  std::optional<HeightField> eroded;
  const double spacing = static_cast<double>(preset.window.extent) / (preset.heightmap_size - 1);
  if (options.path.resolve().path == GenerationPath::gpu) {
    gl::HeadlessContext context;
    gl::ShaderLibrary shaders;
    render::GpuSampler sampler(shaders);
    values = sampler.evaluate(preset.terrain, points);
    if (staged) {
      render::HeightmapGenerator generator(shaders);
      generator.generate(preset.terrain, preset.window, preset.heightmap_size);
      render::StageRunnerGpu stage_runner(shaders);
      eroded = run_pipeline(preset, generator.read_back(), spacing, spacing, options.pipeline, &stage_runner)
                   .height;
    }
  } else {
    // Points are evaluated one by one on the C++ reference: each has its own anchor, and they are few.
    const noise::TerrainEvaluator fbm(preset.terrain);
    values.reserve(points.size());
    for (const render::SamplePoint& p : points) {
      values.push_back(p.dimensions == 2 ? fbm.at(p.x, p.y) : fbm.at(p.x, p.y, p.z));
    }
    if (staged)
      eroded =
          run_pipeline(preset,
                       noise::generate_heightmap_cpu(preset.terrain, preset.window, preset.heightmap_size),
                       spacing, spacing, options.pipeline)
              .height;
  }
  // 3D points sample the layers' 3D noise, which no stage changes.
  if (eroded) {
    const vegetation::Ground ground(*eroded, preset.window);
    for (std::size_t k = 0; k < points.size(); ++k)
      if (points[k].dimensions == 2) values[k] = static_cast<float>(ground.height(points[k].x, points[k].y));
  }
  // Nine significant digits identify a float exactly.
  std::string output;
  char buffer[32];
  for (float value : values) {
    std::snprintf(buffer, sizeof buffer, "%.9g\n", static_cast<double>(value));
    output += buffer;
  }
  std::fwrite(output.data(), 1, output.size(), stdout);
  return 0;
}
}  // namespace

void add_sample_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* command = app.add_subcommand("sample",
                                         "Print the generated height for each line 'x z' (or the 3D fBm "
                                         "value for 'x y z') read on standard input; with a preset's "
                                         "stages, the eroded height inside its window");
  options->generation.add_to(*command);
  options->pipeline.add_to(*command);
  options->path.add_to(*command);
  command->callback([&run, options] { run = [options] { return run_sample(*options); }; });
}

}  // namespace relief::app
