#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/gl/debug.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/planet.hpp"
#include "relief/noise/terrain_batch.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/stream_power.hpp"
#include "relief/vegetation/lsystem.hpp"
#include "relief/vegetation/placement.hpp"
#include "relief/vegetation/tree_mesh.hpp"
#include "relief/vegetation/turtle.hpp"

namespace relief::app {

namespace {
struct BenchOptions {
  bool json = false;
  bool quick = false;
  std::string only;   // "", "heightmap" or "frame"
  int grid_size = 0;  // 0: the preset's
  std::string shader_dir;
  std::string species_dir = "species";
  std::string eroded_preset = "presets/alpine-eroded.json";
  std::string compare;           // a baseline file (an earlier --json run) to compare the figures with
  double max_regression = 1.25;  // --compare fails a figure worse than this ratio
  std::string write_baseline;    // where to write this run's report as a baseline
  std::string markdown;          // a saved --json report to print as Markdown (runs nothing)
  std::string commit;            // the commit measured; empty: `git describe` of the source checkout
};

using Clock = std::chrono::steady_clock;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// One measured number under a stable key, what baselines and --compare match on. Keys are
// part.what.size...unit ("heightmap.gpu.1024.8oct.ms"): the part first (the --only name), sizes in the
// key, so figures of a --quick run never match those of a full one.
struct Figure {
  std::string key;
  double value = 0.0;
  std::string unit;  // "ms" or "M/s"
  bool lower_is_better = true;
};

nlohmann::json to_json(const Figure& figure) {
  return {{"key", figure.key},
          {"value", figure.value},
          {"unit", figure.unit},
          {"lower_is_better", figure.lower_is_better}};
}

// A name as a key component: lower case, runs of anything but letters and digits as one '_'.
std::string key_word(std::string_view text) {
  std::string word;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!word.empty() && word.back() != '_') {
      word += '_';
    }
  }
  while (!word.empty() && word.back() == '_') word.pop_back();
  return word;
}

std::string pixels(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// The part a figure belongs to: its key up to the first '.'.
std::string part_of(const std::string& key) {
  return key.substr(0, key.find('.'));
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (!line.starts_with("model name")) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    std::string model = line.substr(colon + 1);
    model.erase(0, model.find_first_not_of(" \t"));
    return model;
  }
  return "unknown";
}

// The commit of the checkout this binary was built from, as `git describe` gives it now ("-dirty" with
// uncommitted changes); "unknown" outside a checkout or without git.
std::string source_commit() {
  const std::string command =
      "git -C '" + std::string(RELIEF_SOURCE_DIR) + "' describe --always --dirty --abbrev=12 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) text += buffer;
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text.empty() ? "unknown" : text;
}

// A saved report (`--json`, `--write-baseline`): its figures checked one by one, so that a damaged file
// is refused before any measuring, naming the file and the entry.
struct SavedReport {
  nlohmann::json report;
  std::vector<Figure> figures;
};

SavedReport read_saved_report(const std::string& path, const char* role) {
  const std::string what = std::string(role) + " '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + what);
  SavedReport saved;
  try {
    saved.report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& error) {
    throw Error(what + " is not JSON: " + error.what());
  }
  if (!saved.report.is_object() || !saved.report.contains("figures") || !saved.report["figures"].is_array())
    throw Error(what + " has no \"figures\" array (write one with relief bench --write-baseline)");
  std::set<std::string> keys;
  for (std::size_t i = 0; i < saved.report["figures"].size(); ++i) {
    const nlohmann::json& entry = saved.report["figures"][i];
    const std::string where = what + ", figure " + std::to_string(i + 1);
    if (!entry.is_object() || !entry.contains("key") || !entry["key"].is_string() ||
        entry["key"].get<std::string>().empty())
      throw Error(where + " has no \"key\" string");
    Figure figure;
    figure.key = entry["key"].get<std::string>();
    if (!keys.insert(figure.key).second) throw Error(where + ": key '" + figure.key + "' appears twice");
    if (!entry.contains("value") || !entry["value"].is_number())
      throw Error(where + " ('" + figure.key + "') has no numeric \"value\"");
    figure.value = entry["value"].get<double>();
    if (!std::isfinite(figure.value) || figure.value <= 0.0)
      throw Error(where + " ('" + figure.key + "'): value " + format_number(figure.value) +
                  " is not a positive number");
    if (!entry.contains("unit") || !entry["unit"].is_string())
      throw Error(where + " ('" + figure.key + "') has no \"unit\" string");
    figure.unit = entry["unit"].get<std::string>();
    if (!entry.contains("lower_is_better") || !entry["lower_is_better"].is_boolean())
      throw Error(where + " ('" + figure.key + "') has no \"lower_is_better\" true or false");
    figure.lower_is_better = entry["lower_is_better"].get<bool>();
    saved.figures.push_back(std::move(figure));
  }
  return saved;
}

// How much worse `now` is than `baseline`: now / baseline for times, baseline / now for rates; above 1
// is worse.
double cost_ratio(const Figure& baseline, double now) {
  return baseline.lower_is_better ? now / baseline.value : baseline.value / now;
}

std::string text_field(const nlohmann::json& report, const char* name) {
  return report.contains(name) && report[name].is_string() ? report[name].get<std::string>() : "unknown";
}

// The run's options as a command line, for headers: what reproduces the figures.
std::string command_line(const nlohmann::json& report) {
  std::string line = "relief bench";
  if (!report.contains("options") || !report["options"].is_object()) return line;
  const nlohmann::json& options = report["options"];
  if (options.value("quick", false)) line += " --quick";
  if (const std::string only = options.value("only", std::string()); !only.empty()) line += " --only " + only;
  if (const int grid = options.value("grid_size", 0); grid > 0)
    line += " --grid-size " + std::to_string(grid);
  return line;
}

// The figures of a saved report as Markdown: a header naming the run, one table per part.
std::string markdown_tables(const SavedReport& saved) {
  const nlohmann::json& report = saved.report;
  std::string text = "Measured " + text_field(report, "date") + ", commit `" + text_field(report, "commit") +
                     "`, " + text_field(report, "renderer") + " (" + text_field(report, "gl_version") +
                     "), CPU " + text_field(report, "cpu") + ", " +
                     (report.contains("cpu_threads") && report["cpu_threads"].is_number_integer()
                          ? std::to_string(report["cpu_threads"].get<int>())
                          : std::string("unknown")) +
                     " hardware threads; `" + command_line(report) + "`.\n";
  std::string part;
  for (const Figure& figure : saved.figures) {
    if (part_of(figure.key) != part) {
      part = part_of(figure.key);
      text += "\n| " + part + " | value | unit |\n|---|---:|---|\n";
    }
    char value[32];
    std::snprintf(value, sizeof value,
                  figure.value >= 100.0  ? "%.0f"
                  : figure.value >= 10.0 ? "%.1f"
                                         : "%.2f",
                  figure.value);
    text += "| `" + figure.key + "` | " + value + " | " + figure.unit +
            (figure.lower_is_better ? "" : " (higher is better)") + " |\n";
  }
  return text;
}

// The median time of `frames` calls of draw, each waited for on the GPU.
template <class Draw>
double median_frame_ms(int frames, Draw&& draw) {
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    draw();
    gl::finish();
    times.push_back(elapsed_ms(start));
  }
  return median(times);
}

struct Timing {
  double wall_ms;  // submit to glFinish, as an application waiting for the result sees it
  double gpu_ms;   // GL_TIME_ELAPSED of the pass alone
  int runs;
};

Timing time_gpu_heightmap(render::HeightmapGenerator& generator, const noise::FbmParams& params, int size,
                          int runs) {
  const noise::WorldWindow window;
  generator.generate(params, window, size);  // warm-up: allocation, shader compile on first use
  gl::finish();
  gl::GpuTimer timer;
  std::vector<double> wall, gpu;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    timer.begin();
    generator.generate(params, window, size);
    timer.end();
    gl::finish();
    wall.push_back(elapsed_ms(start));
    gpu.push_back(timer.wait_ms());
  }
  return {median(wall), median(gpu), runs};
}

double time_cpu_heightmap(const noise::FbmParams& params, int size, int runs,
                          const noise::CpuGeneration& how = {}) {
  std::vector<double> wall;
  (void)noise::generate_heightmap_cpu(params, {}, std::min(size, 256), how);  // warm-up: tables, threads
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    const HeightField heights = noise::generate_heightmap_cpu(params, {}, size, how);
    wall.push_back(elapsed_ms(start));
    if (heights.empty()) break;
  }
  return median(wall);
}

// Basis evaluations per texel: one per octave, plus the warp field's (two per level and warp octave).
double basis_evaluations(const noise::FbmParams& params) {
  const int count = noise::octave_count(params);
  double evaluations = count;
  if (params.fractal == noise::Fractal::warp)
    evaluations += 2.0 * params.warp_levels * std::min(params.warp_octaves, count);
  return evaluations;
}

// Published figures this run does not measure, printed apart from the measured tables under that label
// with their source: FastNoiseLite 1.1 (one thread, 2D, million evaluations per second), from the
// project's field notes (shared/reference/field-notes.md, "Performance anchors": read on one of these
// 2-core build machines, 2026), and FastNoise2's README (Intel 7820X at 4.9 GHz).
struct PublishedFigure {
  const char* name;
  double value;
  const char* source;
};
constexpr PublishedFigure published_noise_rates[] = {
    {"FastNoiseLite 2D Perlin, 1 thread", 172.0, "field notes: read on a 2-core build machine"},
    {"FastNoiseLite 2D OpenSimplex2, 1 thread", 114.0, "field notes: read on a 2-core build machine"},
    {"FastNoiseLite 2D Cellular, 1 thread", 60.0, "field notes: read on a 2-core build machine"},
    {"FastNoiseLite 2D Perlin, 1 thread", 92.8, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
    {"FastNoiseLite 2D Simplex, 1 thread", 71.3, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
    {"FastNoiseLite 2D Cellular, 1 thread", 39.2, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
    {"FastNoise2 2D Perlin (AVX2), 1 thread", 624.0, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
    {"FastNoise2 2D Simplex (AVX2), 1 thread", 466.0, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
    {"FastNoise2 2D Cellular (AVX2), 1 thread", 194.0, "FastNoise2 README, Intel 7820X at 4.9 GHz"},
};

// Peers' times for the workload of heightmap.cpu.1024.8oct (8-octave Perlin fBm over 1024², wall ms),
// measured outside this program side by side on one of these machines and recorded in the field notes
// (shared/reference/field-notes.md, 2026-12-15). Not measured by this run: the bench prints Relief's
// ratio to each.
struct PublishedTime {
  const char* key;
  const char* name;
  int threads;
  double ms;
};
constexpr PublishedTime published_perlin_1024_8oct_ms[] = {
    {"fastnoise2", "FastNoise2 1.1.1 (AVX-512)", 1, 6.8},
    {"fastnoise2", "FastNoise2 1.1.1 (AVX-512)", 2, 4.4},
    {"fastnoiselite", "FastNoiseLite", 1, 73.9},
    {"fastnoiselite", "FastNoiseLite", 2, 41.0}};
constexpr const char* published_perlin_source =
    "field notes: measured side by side on these machines, 2026-12-15";

Timing time_frames(render::TerrainScene& scene, int width, int height, int samples, int frames) {
  render::OffscreenTarget target(width, height, samples);
  const render::Camera camera = render::orbit_camera(scene.preset().camera, scene.preset().window);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  gl::FramebufferScope restore;
  target.bind();
  scene.draw(camera, aspect);
  gl::finish();
  gl::GpuTimer timer;
  std::vector<double> wall, gpu;
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    timer.begin();
    scene.draw(camera, aspect);
    timer.end();
    gl::finish();
    wall.push_back(elapsed_ms(start));
    gpu.push_back(timer.wait_ms());
  }
  return {median(wall), median(gpu), frames};
}

// Triangles the terrain draw of one frame of the scene's own camera produces (a query, after timing).
std::size_t count_triangles(render::TerrainScene& scene, int width, int height) {
  render::OffscreenTarget target(width, height, 1);
  const render::Camera camera = render::orbit_camera(scene.preset().camera, scene.preset().window);
  gl::FramebufferScope restore;
  target.bind();
  render::TerrainRenderer::View view;
  view.count_triangles = true;
  scene.draw(camera, static_cast<float>(width) / static_cast<float>(height), view);
  return scene.renderer().last_triangle_count();
}

struct Baseline {
  std::string path;
  SavedReport saved;
};

// The options of the run a baseline holds, which a comparison repeats: its figures are only comparable
// with a run of the same parts and sizes. What the command line asks for must agree with them.
void adopt_baseline_options(BenchOptions& options, const Baseline& baseline) {
  const nlohmann::json& report = baseline.saved.report;
  bool quick = false;
  std::string only;
  int grid_size = 0;
  if (report.contains("options")) {
    const nlohmann::json& saved = report["options"];
    if (!saved.is_object() || (saved.contains("quick") && !saved["quick"].is_boolean()) ||
        (saved.contains("only") && !saved["only"].is_string()) ||
        (saved.contains("grid_size") && !saved["grid_size"].is_number_integer()))
      throw Error("baseline '" + baseline.path + "' has a malformed \"options\" object");
    quick = saved.value("quick", false);
    only = saved.value("only", std::string());
    grid_size = saved.value("grid_size", 0);
  }
  if (options.quick && !quick)
    throw Error("--quick: baseline '" + baseline.path +
                "' was measured without --quick (compare like with like)");
  options.quick = quick;
  if (options.grid_size != 0 && options.grid_size != grid_size)
    throw Error("--grid-size " + std::to_string(options.grid_size) + ": baseline '" + baseline.path +
                "' was measured with --grid-size " + std::to_string(grid_size) + " (0: the preset's)");
  options.grid_size = grid_size;
  if (!options.only.empty() && !only.empty() && options.only != only)
    throw Error("--only " + options.only + ": baseline '" + baseline.path + "' holds only the " + only +
                " part");
  if (options.only.empty()) options.only = only;
}

// Prints each figure of the baseline beside this run's and their ratio; returns the keys of the figures
// worse than options.max_regression. Figures on one side only are listed, not failed: parts and names
// change between versions.
std::vector<std::string> compare_figures(const BenchOptions& options, const Baseline& baseline,
                                         const std::vector<Figure>& figures, nlohmann::json& report) {
  const nlohmann::json& saved = baseline.saved.report;
  auto log = [&](const char* format, auto... values) {
    if (!options.json) std::printf(format, values...);
  };
  log("\nCompared with %s (commit %s, %s, %s): ratio = how many times worse now (now / baseline for times, "
      "baseline / now for rates); a figure fails past %sx\n",
      baseline.path.c_str(), text_field(saved, "commit").c_str(), text_field(saved, "date").c_str(),
      text_field(saved, "renderer").c_str(), format_number(options.max_regression).c_str());
  log("%-52s %12s %12s %6s %8s\n", "figure", "baseline", "now", "unit", "ratio");
  nlohmann::json comparison = {{"baseline", baseline.path},
                               {"baseline_commit", text_field(saved, "commit")},
                               {"baseline_date", text_field(saved, "date")},
                               {"max_regression", options.max_regression},
                               {"figures", nlohmann::json::array()},
                               {"regressed", nlohmann::json::array()},
                               {"missing_now", nlohmann::json::array()},
                               {"missing_from_baseline", nlohmann::json::array()},
                               {"not_comparable", nlohmann::json::array()}};
  std::map<std::string, const Figure*> now_by_key;
  for (const Figure& figure : figures) now_by_key[figure.key] = &figure;
  std::set<std::string> in_baseline;
  std::vector<std::string> regressed;
  for (const Figure& before : baseline.saved.figures) {
    if (!options.only.empty() && part_of(before.key) != options.only) continue;
    in_baseline.insert(before.key);
    const auto found = now_by_key.find(before.key);
    if (found == now_by_key.end()) {
      comparison["missing_now"].push_back(before.key);
      continue;
    }
    const Figure& now = *found->second;
    if (now.unit != before.unit || now.lower_is_better != before.lower_is_better) {
      comparison["not_comparable"].push_back(before.key);
      continue;
    }
    const double ratio = cost_ratio(before, now.value);
    const bool worse = ratio > options.max_regression;
    if (worse) {
      regressed.push_back(before.key + " " + format_number(ratio) + "x worse (baseline " +
                          format_number(before.value) + " " + before.unit + ", now " +
                          format_number(now.value) + " " + now.unit + ")");
      comparison["regressed"].push_back(before.key);
    }
    comparison["figures"].push_back({{"key", before.key},
                                     {"baseline", before.value},
                                     {"now", now.value},
                                     {"unit", now.unit},
                                     {"ratio", ratio}});
    log("%-52s %12.3f %12.3f %6s %8.2f%s\n", before.key.c_str(), before.value, now.value, now.unit.c_str(),
        ratio, worse ? "  REGRESSED" : "");
  }
  for (const Figure& figure : figures)
    if (!in_baseline.contains(figure.key)) comparison["missing_from_baseline"].push_back(figure.key);
  for (const char* list : {"missing_now", "missing_from_baseline", "not_comparable"}) {
    if (comparison[list].empty()) continue;
    std::string keys;
    for (const nlohmann::json& key : comparison[list])
      keys += (keys.empty() ? "" : ", ") + key.get<std::string>();
    log("%s (not compared): %s\n", list, keys.c_str());
  }
  report["comparison"] = std::move(comparison);
  return regressed;
}

// The end of every run: the figures into the report, the comparison, the baseline written, the JSON
// printed; a regression past the stated ratio is an error naming the figures.
int finish_bench(const BenchOptions& options, nlohmann::json report, const std::vector<Figure>& figures,
                 const std::optional<Baseline>& baseline) {
  report["figures"] = nlohmann::json::array();
  for (const Figure& figure : figures) report["figures"].push_back(to_json(figure));
  if (!options.write_baseline.empty()) {
    const std::string text = report.dump(2) + "\n";
    write_file_atomically(options.write_baseline, [&](std::ostream& out) { out << text; });
  }
  std::vector<std::string> regressed;
  if (baseline) regressed = compare_figures(options, *baseline, figures, report);
  if (options.json) std::printf("%s\n", report.dump(2).c_str());
  std::fflush(stdout);
  if (!regressed.empty()) {
    std::string list;
    for (const std::string& entry : regressed) list += (list.empty() ? "" : "; ") + entry;
    throw Error(std::to_string(regressed.size()) + " figure(s) worse than " +
                format_number(options.max_regression) + "x baseline '" + baseline->path + "': " + list);
  }
  return 0;
}

int run_bench(const BenchOptions& given) {
  if (!given.markdown.empty()) {
    std::printf("%s", markdown_tables(read_saved_report(given.markdown, "report")).c_str());
    return 0;
  }
  BenchOptions options = given;
  // Everything the command line can get wrong is checked before any measuring.
  if (!(options.max_regression >= 1.0 && options.max_regression <= 1000.0))
    throw Error("--max-regression " + format_number(options.max_regression) + " is outside [1, 1000]");
  std::optional<Baseline> baseline;
  if (!options.compare.empty()) {
    baseline = Baseline{options.compare, read_saved_report(options.compare, "baseline")};
    adopt_baseline_options(options, *baseline);
  }
  if (!options.write_baseline.empty()) require_output_destinations({options.write_baseline});
  // Checked before any GPU work; a negative size used to be ignored silently like 0.
  if (options.grid_size != 0 && (options.grid_size < min_grid_size || options.grid_size > max_grid_size)) {
    throw Error("--grid-size " + std::to_string(options.grid_size) + " is outside [" +
                std::to_string(min_grid_size) + ", " + std::to_string(max_grid_size) + "] (0: the preset's)");
  }
  gl::HeadlessContext context;
  const gl::ShaderLibrary shaders =
      options.shader_dir.empty() ? gl::ShaderLibrary() : gl::ShaderLibrary(options.shader_dir);
  nlohmann::json report;
  report["date"] = utc_now();
  report["commit"] = options.commit.empty() ? source_commit() : options.commit;
  report["cpu"] = cpu_model();
  report["options"] = {{"quick", options.quick}, {"only", options.only}, {"grid_size", options.grid_size}};
  report["renderer"] = context.info().renderer;
  report["gl_version"] = context.info().version;
  report["platform"] = context.info().platform;
  report["cpu_threads"] = std::thread::hardware_concurrency();
  const std::vector<int> sizes = options.quick ? std::vector<int>{256} : std::vector<int>{1024, 2048, 4096};
  const std::vector<int> octave_counts = {1, 8};
  auto log = [&](const char* format, auto... values) {
    if (!options.json) std::printf(format, values...);
  };
  log("Relief bench on %s (%s, %s), %s, %u threads, commit %s\n", context.info().renderer.c_str(),
      context.info().version.c_str(), context.info().platform.c_str(),
      report["cpu"].get<std::string>().c_str(), std::thread::hardware_concurrency(),
      report["commit"].get<std::string>().c_str());
  std::vector<Figure> figures;
  auto time_figure = [&figures](std::string key, double ms) {
    figures.push_back({std::move(key), ms, "ms", true});
  };
  log("%-26s %6s %8s %12s %12s %12s\n", "case", "size", "octaves", "median ms", "GPU ms", "Msamples/s");

  const bool heightmaps = options.only.empty() || options.only == "heightmap";
  const bool frames = options.only.empty() || options.only == "frame";
  render::HeightmapGenerator generator(shaders);
  for (int size : heightmaps ? sizes : std::vector<int>{}) {
    for (int octaves : octave_counts) {
      noise::FbmParams params;
      params.octaves = static_cast<float>(octaves);
      const int runs = size >= 4096 ? 5 : 9;
      const Timing t = time_gpu_heightmap(generator, params, size, runs);
      const double samples = double(size) * double(size);
      report["heightmap_gpu"].push_back({{"size", size},
                                         {"octaves", octaves},
                                         {"median_ms", t.wall_ms},
                                         {"gpu_ms", t.gpu_ms},
                                         {"runs", t.runs},
                                         {"msamples_per_s", samples / (t.wall_ms * 1e3)}});
      time_figure("heightmap.gpu." + std::to_string(size) + "." + std::to_string(octaves) + "oct.ms",
                  t.wall_ms);
      log("%-26s %6d %8d %12.2f %12.2f %12.1f\n", "height map, GPU", size, octaves, t.wall_ms, t.gpu_ms,
          samples / (t.wall_ms * 1e3));
    }
  }
  const std::string simd = noise::simd_target_name(noise::simd_target());
  report["cpu_simd_target"] = simd;
  const std::string simd_label = "height map, CPU " + simd;
  for (int size : heightmaps ? sizes : std::vector<int>{}) {
    for (int octaves : octave_counts) {
      noise::FbmParams params;
      params.octaves = static_cast<float>(octaves);
      const int runs = size >= 4096 ? 3 : 9;
      const double ms = time_cpu_heightmap(params, size, runs);
      const double samples = double(size) * double(size);
      report["heightmap_cpu"].push_back({{"size", size},
                                         {"octaves", octaves},
                                         {"median_ms", ms},
                                         {"runs", runs},
                                         {"simd_target", simd},
                                         {"threads", std::thread::hardware_concurrency()},
                                         {"msamples_per_s", samples / (ms * 1e3)}});
      time_figure("heightmap.cpu." + std::to_string(size) + "." + std::to_string(octaves) + "oct.ms", ms);
      log("%-26s %6d %8d %12.2f %12s %12.1f\n", simd_label.c_str(), size, octaves, ms, "-",
          samples / (ms * 1e3));
    }
  }
  // One thread, and the scalar reference the SIMD path equals bit for bit, at the first size: the
  // workload the peers' published times are for.
  if (heightmaps) {
    const int size = sizes.front();
    noise::FbmParams params;
    params.octaves = 8.0f;
    const double samples = double(size) * double(size);
    const double one_thread = time_cpu_heightmap(params, size, 9, {noise::CpuKernel::simd, 1});
    const double reference = time_cpu_heightmap(params, size, 3, {noise::CpuKernel::reference});
    const double all_threads = time_cpu_heightmap(params, size, 9);
    const std::string key = std::to_string(size) + ".8oct";
    time_figure("heightmap.cpu.1thread." + key + ".ms", one_thread);
    time_figure("heightmap.cpu_reference." + key + ".ms", reference);
    log("%-26s %6d %8d %12.2f %12s %12.1f\n", (simd_label + ", 1 thread").c_str(), size, 8, one_thread, "-",
        samples / (one_thread * 1e3));
    log("%-26s %6d %8d %12.2f %12s %12.1f\n", "height map, CPU scalar ref.", size, 8, reference, "-",
        samples / (reference * 1e3));
    report["heightmap_cpu_detail"] = {{"size", size},
                                      {"octaves", 8},
                                      {"simd_one_thread_ms", one_thread},
                                      {"simd_all_threads_ms", all_threads},
                                      {"scalar_reference_ms", reference}};
    if (size == 1024) {
      log("\nPeers on the same workload, published (%s), not measured by this run:\n",
          published_perlin_source);
      for (const PublishedTime& peer : published_perlin_1024_8oct_ms) {
        const double ours = peer.threads == 1 ? one_thread : all_threads;
        const double ratio = peer.ms / ours;  // > 1: Relief is faster
        figures.push_back(
            {"ratio.cpu_vs_" + std::string(peer.key) + "." + std::to_string(peer.threads) + "thread." + key,
             ratio, "x", false});
        report["published_not_measured_times"].push_back({{"name", peer.name},
                                                          {"threads", peer.threads},
                                                          {"ms", peer.ms},
                                                          {"source", published_perlin_source},
                                                          {"relief_ms", ours},
                                                          {"peer_ms_over_relief_ms", ratio}});
        log("  %-30s %d thread%s %7.1f ms   Relief CPU %7.2f ms   ratio %.2f\n", peer.name, peer.threads,
            peer.threads == 1 ? " " : "s", peer.ms, ours, ratio);
      }
      log("%s", "\n");
    }
  }

  // Every basis (as fBm) and every fractal (of Perlin noise) at 8 octaves, and each basis alone (one
  // octave), on both paths: GPU at 1024² (256² quick), CPU at 512² (128² quick). Rates are given per
  // texel and per basis evaluation (texels x octaves, plus the warp field's), the unit of the published
  // noise-library figures printed after them (not measured here).
  const bool bases = options.only.empty() || options.only == "basis";
  const int gpu_size = options.quick ? 256 : 1024, cpu_size = options.quick ? 128 : 512;
  struct Kind {
    noise::Basis basis;
    noise::Fractal fractal;
    int octaves;
  };
  std::vector<Kind> kinds;
  if (bases) {
    for (int octaves : {1, 8}) {
      for (noise::Basis basis :
           {noise::Basis::perlin, noise::Basis::value, noise::Basis::simplex, noise::Basis::worley})
        kinds.push_back({basis, octaves == 1 ? noise::Fractal::none : noise::Fractal::fbm, octaves});
    }
    for (noise::Fractal fractal : {noise::Fractal::turbulence, noise::Fractal::ridged, noise::Fractal::hybrid,
                                   noise::Fractal::hetero, noise::Fractal::derivative, noise::Fractal::warp})
      kinds.push_back({noise::Basis::perlin, fractal, 8});
    log("\n%-24s %8s %11s %11s %11s %11s\n", "basis rates (M/s)", "octaves", "GPU texel", "GPU eval",
        "CPU texel", "CPU eval");
  }
  for (const Kind& kind : kinds) {
    noise::FbmParams params;
    params.basis = kind.basis;
    params.fractal = kind.fractal;
    params.octaves = static_cast<float>(kind.octaves);
    const Timing gpu = time_gpu_heightmap(generator, params, gpu_size, 5);
    const double cpu_ms = time_cpu_heightmap(params, cpu_size, 3);
    const double evaluations = basis_evaluations(params);
    const double gpu_rate = double(gpu_size) * gpu_size / (gpu.wall_ms * 1e3);
    const double cpu_rate = double(cpu_size) * cpu_size / (cpu_ms * 1e3);
    const std::string name = kind.fractal == noise::Fractal::none
                                 ? std::string(noise::to_string(kind.basis)) + " alone"
                                 : std::string(noise::to_string(kind.fractal)) + " of " +
                                       std::string(noise::to_string(kind.basis));
    nlohmann::json row = {{"basis", std::string(noise::to_string(kind.basis))},
                          {"fractal", std::string(noise::to_string(kind.fractal))},
                          {"octaves", kind.octaves},
                          {"evaluations_per_texel", evaluations},
                          {"gpu_size", gpu_size},
                          {"gpu_median_ms", gpu.wall_ms},
                          {"gpu_mtexels_per_s", gpu_rate},
                          {"gpu_mevaluations_per_s", gpu_rate * evaluations},
                          {"cpu_size", cpu_size},
                          {"cpu_threads", std::thread::hardware_concurrency()},
                          {"cpu_median_ms", cpu_ms},
                          {"cpu_mtexels_per_s", cpu_rate},
                          {"cpu_mevaluations_per_s", cpu_rate * evaluations}};
    report["basis"].push_back(row);
    const std::string kind_key = key_word(name) + "." + std::to_string(kind.octaves) + "oct.";
    figures.push_back({"basis.gpu." + kind_key + std::to_string(gpu_size) + ".mevals", gpu_rate * evaluations,
                       "M/s", false});
    figures.push_back({"basis.cpu." + kind_key + std::to_string(cpu_size) + ".mevals", cpu_rate * evaluations,
                       "M/s", false});
    log("%-24s %8d %11.1f %11.1f %11.1f %11.1f\n", name.c_str(), kind.octaves, gpu_rate,
        gpu_rate * evaluations, cpu_rate, cpu_rate * evaluations);
  }
  if (bases) {
    log("\n%s\n", "Published figures, not measured by this run (million 2D evaluations per second):");
    for (const PublishedFigure& figure : published_noise_rates) {
      report["published_not_measured"].push_back(
          {{"name", figure.name}, {"mevaluations_per_s", figure.value}, {"source", figure.source}});
      log("  %-40s %7.1f  (%s)\n", figure.name, figure.value, figure.source);
    }
  }

  if (options.only.empty() || options.only == "flight") {
    // The endless terrain: tile generation, then a scripted flight where every frame updates the tiles
    // (at most the budget generated) and draws, timed from the update to glFinish.
    render::EndlessSettings settings;
    render::EndlessTerrain endless(shaders, settings);
    const noise::LayeredTerrain terrain = TerrainPreset{}.terrain;
    auto start = Clock::now();
    endless.update(terrain, 0.0, 0.0, true);
    gl::finish();
    const double fill_ms = elapsed_ms(start);
    const std::size_t filled = endless.generated_last_update();
    const int width = options.quick ? 320 : 1280, height = options.quick ? 180 : 720;
    const int flight_frames = options.quick ? 30 : 300;
    render::OffscreenTarget target(width, height, 1);
    gl::FramebufferScope restore;
    target.bind();
    std::vector<double> times;
    std::size_t generated = 0;
    {  // warm-up: llvmpipe compiles a program's code at its first draw
      render::EndlessTerrain::Frame frame;
      frame.camera = render::camera_looking_from({0.0, 650.0, 0.0}, {0.6, 649.7, -1.0}, 50.0f);
      endless.draw(frame);
      gl::finish();
    }
    for (int f = 0; f < flight_frames; ++f) {
      const glm::dvec3 eye(f * 40.0, 650.0, -f * 25.0);
      render::EndlessTerrain::Frame frame;
      frame.eye = eye;
      frame.camera = render::camera_looking_from(eye, eye + glm::dvec3(0.6, -0.3, -1.0), 50.0f);
      frame.aspect = static_cast<float>(width) / static_cast<float>(height);
      start = Clock::now();
      endless.update(terrain, eye.x, eye.z);
      endless.draw(frame);
      gl::finish();
      times.push_back(elapsed_ms(start));
      generated += endless.generated_last_update();
    }
    const double worst = *std::max_element(times.begin(), times.end());
    const double middle = median(times);
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    const double p95 = sorted[sorted.size() * 95 / 100];
    const auto slow = std::count_if(times.begin(), times.end(), [&](double t) { return t > 2.0 * middle; });
    report["flight"] = {{"width", width},
                        {"height", height},
                        {"frames", flight_frames},
                        {"fill_tiles", filled},
                        {"fill_ms", fill_ms},
                        {"ms_per_tile", fill_ms / static_cast<double>(std::max<std::size_t>(filled, 1))},
                        {"tiles_generated_in_flight", generated},
                        {"median_ms", middle},
                        {"worst_ms", worst},
                        {"worst_over_median", worst / middle},
                        {"p95_ms", p95},
                        {"frames_over_twice_median", slow},
                        {"tile_memory_bytes", endless.memory_bytes()},
                        {"budget_tiles_per_frame", settings.budget}};
    const std::string flight_key = "flight." + pixels(width, height) + ".";
    time_figure(flight_key + "fill.per_tile.ms",
                fill_ms / static_cast<double>(std::max<std::size_t>(filled, 1)));
    time_figure(flight_key + "frame.median.ms", middle);
    time_figure(flight_key + "frame.p95.ms", p95);
    time_figure(flight_key + "frame.worst.ms", worst);
    log("\n%-26s %zu tiles in %.1f ms (%.2f ms per %d² tile), memory %.1f MiB\n", "endless: first fill",
        filled, fill_ms, fill_ms / static_cast<double>(std::max<std::size_t>(filled, 1)),
        settings.tile_samples + 2, static_cast<double>(endless.memory_bytes()) / (1024.0 * 1024.0));
    log("%-26s %dx%d, %d frames, %zu tiles generated: median %.2f ms, p95 %.2f ms, worst %.2f ms (%.2fx), %d "
        "frames over 2x the median\n",
        "endless: flight", width, height, flight_frames, generated, middle, p95, worst, worst / middle,
        static_cast<int>(slow));
    // The same first fill with the tiles made on the CPU's SIMD path and uploaded (--path cpu).
    render::EndlessSettings cpu_settings = settings;
    cpu_settings.cpu_generation = true;
    render::EndlessTerrain cpu_endless(shaders, cpu_settings);
    start = Clock::now();
    cpu_endless.update(terrain, 0.0, 0.0, true);
    gl::finish();
    const double cpu_fill_ms = elapsed_ms(start);
    const std::size_t cpu_filled = std::max<std::size_t>(cpu_endless.generated_last_update(), 1);
    report["flight"]["cpu_fill_ms"] = cpu_fill_ms;
    report["flight"]["cpu_ms_per_tile"] = cpu_fill_ms / static_cast<double>(cpu_filled);
    time_figure(flight_key + "fill.per_tile.cpu.ms", cpu_fill_ms / static_cast<double>(cpu_filled));
    log("%-26s %zu tiles in %.1f ms (%.2f ms per tile), tiles made on the CPU (%s) and uploaded\n",
        "endless: first fill, CPU", cpu_filled, cpu_fill_ms, cpu_fill_ms / static_cast<double>(cpu_filled),
        simd.c_str());
  }

  if (options.only.empty() || options.only == "viewer") {
    // The viewer's frames while work runs behind them: the scene as the viewer has it (live: maps made
    // in the background, stages eroding on a worker), drawn frame after frame from the preset's camera,
    // while a 4097² map is generated on each path and while the eroded preset erodes. A frame is
    // update() and draw() waited for; the viewer's aim is every frame under twice the idle median.
    const int width = options.quick ? 320 : 1280, height = options.quick ? 180 : 720;
    const int large = options.quick ? 1025 : 4097;
    render::OffscreenTarget target(width, height, 1);
    gl::FramebufferScope restore;
    target.bind();
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    struct WorkCase {
      const char* name;
      bool cpu;
      bool erosion;
      bool same_size;  // the map already has the new size (a seed change): nothing is allocated
    };
    for (const WorkCase& work :
         {WorkCase{"generate.cpu.new_size", true, false, false},
          WorkCase{"generate.cpu.same_size", true, false, true},
          WorkCase{"generate.gpu.new_size", false, false, false},
          WorkCase{"generate.gpu.same_size", false, false, true}, WorkCase{"erode", true, true, false}}) {
      TerrainPreset start = work.erosion ? load_preset(options.eroded_preset) : TerrainPreset{};
      if (work.erosion) {
        start.heightmap_size = std::min(start.heightmap_size, options.quick ? 257 : 1025);
        start.grid_size = std::min(start.grid_size, 1024);
      }
      TerrainPreset idle_preset = start;
      if (work.erosion) idle_preset.stages.clear();
      render::TerrainScene scene(shaders, idle_preset, {}, true, work.cpu);
      const render::Camera camera = render::orbit_camera(start.camera, start.window);
      auto frame = [&] {
        const auto begin = Clock::now();
        scene.update();
        scene.draw(camera, aspect);
        gl::finish();
        return elapsed_ms(begin);
      };
      auto busy_with = [&](const TerrainPreset& busy, bool erosion) {
        scene.set_preset(busy);
        std::vector<double> times;
        const int cap = options.quick ? 400 : 4000;
        do {
          times.push_back(frame());
        } while ((scene.generation_status().running || (erosion && scene.stage_worker()->status().running)) &&
                 static_cast<int>(times.size()) < cap);
        times.push_back(frame());  // the frame after: the finished result drawn
        return times;
      };
      TerrainPreset busy = start;
      if (!work.erosion) {
        busy.heightmap_size = large;
        busy.terrain.layers[0].noise.seed += 1;
        if (work.same_size) {
          // The new size twice: the map drawn and the one being made (double buffered) get their memory.
          for (int warm = 0; warm < 2; ++warm) {
            busy_with(busy, false);
            busy.terrain.layers[0].noise.seed += 1;
          }
        }
      }
      for (int f = 0; f < 3; ++f) frame();  // warm-up: llvmpipe compiles a program at its first draw
      std::vector<double> idle;
      for (int f = 0; f < (options.quick ? 8 : 20); ++f) idle.push_back(frame());
      const double idle_median = median(idle);
      scene.band_budget_ms = std::max(8.0, 0.5 * idle_median);  // as the viewer sets it
      const auto begin = Clock::now();
      const std::vector<double> times = busy_with(busy, work.erosion);
      const double total_ms = elapsed_ms(begin);
      const double worst = *std::max_element(times.begin(), times.end());
      const auto slow =
          std::count_if(times.begin(), times.end(), [&](double t) { return t > 2.0 * idle_median; });
      const std::string key = std::string("viewer.") + work.name + "." + pixels(width, height) + ".";
      report["viewer"].push_back({{"work", work.name},
                                  {"width", width},
                                  {"height", height},
                                  {"map_size", busy.heightmap_size},
                                  {"idle_median_ms", idle_median},
                                  {"busy_median_ms", median(times)},
                                  {"busy_worst_ms", worst},
                                  {"worst_over_idle_median", worst / idle_median},
                                  {"frames", times.size()},
                                  {"frames_over_twice_idle_median", slow},
                                  {"work_ms", total_ms},
                                  {"frame_ms", times}});
      time_figure(key + "worst.ms", worst);
      log("%-26s %dx%d, %-22s %d²: %3zu frames in %5.0f ms, idle median %.1f ms, busy median %.1f ms, worst "
          "%.1f ms (%.2fx the idle median), %d frames over 2x\n",
          "viewer: frames while busy", width, height, work.name, busy.heightmap_size, times.size(), total_ms,
          idle_median, median(times), worst, worst / idle_median, static_cast<int>(slow));
    }
  }

  if (options.only.empty() || options.only == "planet") {
    // The planet from orbit (2.56 radii): filling its tiles, then frames.
    noise::PlanetParams params;
    params.terrain = render::default_planet_terrain();
    const int width = options.quick ? 320 : 1280, height = options.quick ? 180 : 720;
    render::OffscreenTarget target(width, height, 1);
    gl::FramebufferScope restore;
    target.bind();
    render::PlanetTerrain tiles(shaders, params, {});
    render::PlanetTerrain::Frame orbit_frame;
    orbit_frame.eye = glm::dvec3(0.3, 0.9, 2.38) * params.radius;
    orbit_frame.camera = render::camera_looking_from(orbit_frame.eye, glm::dvec3(0.0), 50.0f);
    orbit_frame.aspect = static_cast<float>(width) / static_cast<float>(height);
    {  // warm-up: programs compile at their first use
      render::PlanetTerrain warm(shaders, params, {});
      warm.update(glm::dvec3(0.0, 0.0, 40.0 * params.radius), true);
      warm.draw(orbit_frame);
      gl::finish();
    }
    auto start = Clock::now();
    tiles.update(orbit_frame.eye, true);
    gl::finish();
    const double orbit_fill_ms = elapsed_ms(start);
    const std::size_t orbit_tiles = tiles.drawn_tiles();
    const int timed_frames = options.quick ? 3 : 15;
    const double orbit_ms = median_frame_ms(timed_frames, [&] { tiles.draw(orbit_frame); });
    orbit_frame.count_triangles = true;
    tiles.draw(orbit_frame);
    report["planet"] = {
        {"width", width},
        {"height", height},
        {"orbit_tiles", orbit_tiles},
        {"orbit_fill_ms", orbit_fill_ms},
        {"ms_per_tile", orbit_fill_ms / static_cast<double>(std::max<std::size_t>(orbit_tiles, 1))},
        {"orbit_median_ms", orbit_ms},
        {"orbit_triangles", tiles.last_triangle_count()}};
    log("\n%-26s from orbit %dx%d: %zu tiles filled in %.0f ms (%.2f ms a tile); frame %.2f ms, %zu "
        "triangles\n",
        "planet", width, height, orbit_tiles, orbit_fill_ms,
        orbit_fill_ms / static_cast<double>(std::max<std::size_t>(orbit_tiles, 1)), orbit_ms,
        tiles.last_triangle_count());

    // The tiled planet 2 m above the ground of a land point (what `relief render --planet` draws there).
    const noise::PlanetEvaluator ground(params);
    const noise::Direction d = noise::direction_at(glm::radians(-30.5), glm::radians(98.5));
    const glm::dvec3 up(d.x, d.y, d.z), east = glm::normalize(glm::dvec3(-up.z, 0.0, up.x));
    render::PlanetTerrain::Frame near_frame;
    near_frame.eye = up * (params.radius + double(ground.height(d)) + 2.0);
    near_frame.camera =
        render::camera_looking_from(near_frame.eye, near_frame.eye + east * 1000.0 - up * 80.0, 50.0f);
    near_frame.aspect = static_cast<float>(width) / static_cast<float>(height);
    start = Clock::now();
    tiles.update(near_frame.eye, true);
    gl::finish();
    const double fill_ms = elapsed_ms(start);
    tiles.draw(near_frame);
    gl::finish();
    const double near_ms = median_frame_ms(timed_frames, [&] { tiles.draw(near_frame); });
    near_frame.count_triangles = true;
    tiles.draw(near_frame);
    report["planet"]["ground_triangles"] = tiles.last_triangle_count();
    near_frame.cull = false;
    tiles.draw(near_frame);
    report["planet"]["ground_triangles_unculled"] = tiles.last_triangle_count();
    // The same view over the flat endless terrain: 2 m above its ground, looking 1 km ahead and 80 m down.
    double flat_ms = 0.0;
    {
      render::EndlessTerrain endless(shaders, {});
      const noise::LayeredTerrain flat_terrain = TerrainPreset{}.terrain;
      const noise::TerrainEvaluator flat_ground(flat_terrain);
      const double x = 1500.0, z = -700.0;
      const glm::dvec3 eye(x, std::max(double(flat_ground.at(float(x), float(z))), 0.0) + 2.0, z);
      endless.update(flat_terrain, eye.x, eye.z, true);
      render::EndlessTerrain::Frame flat_frame;
      flat_frame.eye = eye;
      flat_frame.camera = render::camera_looking_from(eye, eye + glm::dvec3(1000.0, -80.0, 0.0), 50.0f);
      flat_frame.aspect = near_frame.aspect;
      endless.draw(flat_frame);
      gl::finish();
      flat_ms = median_frame_ms(timed_frames, [&] { endless.draw(flat_frame); });
      flat_frame.view.count_triangles = true;
      endless.draw(flat_frame);
      report["planet"]["flat_ground_median_ms"] = flat_ms;
      report["planet"]["flat_ground_triangles"] = endless.last_triangle_count();
    }
    report["planet"]["ground_over_flat"] = near_ms / flat_ms;
    report["planet"]["ground_fill_ms"] = fill_ms;
    report["planet"]["ground_tiles"] = tiles.drawn_tiles();
    report["planet"]["ground_median_ms"] = near_ms;
    const std::string planet_key = "planet." + pixels(width, height) + ".";
    time_figure(planet_key + "orbit.fill.ms", orbit_fill_ms);
    time_figure(planet_key + "orbit.frame.ms", orbit_ms);
    time_figure(planet_key + "ground.fill.ms", fill_ms);
    time_figure(planet_key + "ground.frame.ms", near_ms);
    time_figure(planet_key + "flat_ground.frame.ms", flat_ms);
    log("%-26s 2 m above the ground: %zu tiles filled in %.0f ms, frame %.2f ms, %zu triangles (%zu "
        "unculled)\n",
        "planet", tiles.drawn_tiles(), fill_ms, near_ms,
        static_cast<std::size_t>(report["planet"]["ground_triangles"]),
        static_cast<std::size_t>(report["planet"]["ground_triangles_unculled"]));
    log("%-26s the flat endless terrain, same view 2 m above its ground: frame %.2f ms, %zu triangles: "
        "planet/flat %.2fx\n",
        "planet", flat_ms, static_cast<std::size_t>(report["planet"]["flat_ground_triangles"]),
        near_ms / flat_ms);
  }

  // The trees need the species grammars: run from the repository root or give --species. The full bench
  // says so and goes on without them; --only trees fails.
  const bool species_found = std::filesystem::is_directory(options.species_dir);
  if (options.only.empty() && !species_found) {
    report["trees"]["skipped"] = "no species folder '" + options.species_dir + "' (give --species)";
    log("\n%-26s skipped: no species folder '%s' (give --species)\n", "trees", options.species_dir.c_str());
  }
  if ((options.only.empty() && species_found) || options.only == "trees") {
    // L-systems: derivation and meshing per species; then frames of the default scene with 10,000 and
    // 100,000 trees, from the preset's camera (most trees far off: billboards) and from inside the forest.
    const std::vector<vegetation::LSystem> species = vegetation::load_species(options.species_dir);
    for (const vegetation::LSystem& system : species) {
      const auto start = Clock::now();
      const std::vector<vegetation::Module> modules =
          vegetation::derive(system, system.iterations, system.seed);
      const double derive_ms = elapsed_ms(start);
      const auto mesh_start = Clock::now();
      const vegetation::TreeLods lods =
          vegetation::build_tree_lods(vegetation::interpret(modules, system.turtle), system.turtle);
      const double mesh_ms = elapsed_ms(mesh_start);
      report["trees"]["species"].push_back(
          {{"name", system.name},
           {"modules", modules.size()},
           {"derive_ms", derive_ms},
           {"mesh_ms", mesh_ms},
           {"triangles", lods.full.bark.triangles() + lods.full.leaves.triangles()},
           {"simplified_triangles", lods.simplified.bark.triangles() + lods.simplified.leaves.triangles()}});
      time_figure("trees." + key_word(system.name) + ".derive.ms", derive_ms);
      time_figure("trees." + key_word(system.name) + ".mesh.ms", mesh_ms);
      log("%-26s %-12s %7zu modules: derived in %.1f ms, meshes (3 LODs) in %.1f ms, %zu / %zu triangles\n",
          "tree", system.name.c_str(), modules.size(), derive_ms, mesh_ms,
          lods.full.bark.triangles() + lods.full.leaves.triangles(),
          lods.simplified.bark.triangles() + lods.simplified.leaves.triangles());
    }
    TerrainPreset forest_preset;
    render::TerrainScene scene(shaders, forest_preset);
    render::Forest forest(shaders, species);
    const HeightField heights = scene.generator().read_back();
    const vegetation::Ground ground(heights, forest_preset.window);
    const int width = options.quick ? 320 : 1280, height = options.quick ? 180 : 720;
    const render::Camera far_camera = render::orbit_camera(forest_preset.camera, forest_preset.window);
    // Inside the forest: 40 m above the ground at the window's centre, looking across it.
    const double ground_height =
        std::max(ground.height(0.0, 0.0), static_cast<double>(forest_preset.shading.sea_level));
    const render::Camera near_camera = render::camera_looking_from(
        {0.0, ground_height + 40.0, 0.0}, {600.0, ground_height - 20.0, -800.0}, 50.0f);
    for (std::size_t count : {std::size_t{10000}, std::size_t{100000}}) {
      vegetation::PlacementSettings rules;
      rules.sea_level = static_cast<double>(forest_preset.shading.sea_level);
      rules.spacing = 2.0;
      rules.moisture.amplitude = 0.0f;
      const double hectares =
          static_cast<double>(forest_preset.window.extent * forest_preset.window.extent) / 1e4;
      for (std::size_t k = 0; k < species.size(); ++k)
        rules.species.push_back(
            {species[k].name, -1e9, 1e9, 90.0, 2.5 * static_cast<double>(count) / hectares, 1.0});
      std::vector<vegetation::TreeInstance> trees =
          vegetation::place_trees(ground, rules, static_cast<double>(forest_preset.window.origin_x),
                                  static_cast<double>(forest_preset.window.origin_z),
                                  static_cast<double>(forest_preset.window.extent));
      if (trees.size() > count) trees.resize(count);
      forest.set_trees(trees);
      for (const auto& [view_name, view_camera] :
           {std::pair{"preset camera", far_camera}, std::pair{"in the forest", near_camera}}) {
        // Named copies: clang 14 cannot capture structured bindings in the lambdas below.
        const char* const view = view_name;
        const render::Camera camera = view_camera;
        render::render_image(scene, camera, width, height, 1, {}, &forest);  // warm-up
        const double with_trees = median_frame_ms(options.quick ? 3 : 7, [&] {
          render::render_image(scene, camera, width, height, 1, {}, &forest);
        });
        const double without = median_frame_ms(
            options.quick ? 3 : 7, [&] { render::render_image(scene, camera, width, height, 1); });
        report["trees"]["frames"].push_back({{"trees", trees.size()},
                                             {"view", view},
                                             {"width", width},
                                             {"height", height},
                                             {"frame_ms", with_trees},
                                             {"terrain_only_ms", without},
                                             {"full", forest.drawn(0)},
                                             {"simplified", forest.drawn(1)},
                                             {"billboards", forest.drawn(2)},
                                             {"tree_triangles", forest.last_triangles()}});
        log("%-26s %6zu trees, %-13s %dx%d: %.1f ms (terrain alone %.1f ms); drawn %zu full, %zu simplified, "
            "%zu "
            "billboards, %zu tree triangles\n",
            "forest", trees.size(), view, width, height, with_trees, without, forest.drawn(0),
            forest.drawn(1), forest.drawn(2), forest.last_triangles());
        const std::string trees_key = "trees." + std::to_string(trees.size()) + "_trees." + key_word(view) +
                                      "." + pixels(width, height) + ".";
        time_figure(trees_key + "frame.ms", with_trees);
        time_figure(trees_key + "terrain_only.ms", without);
      }
    }
  }

  // Erosion: per-step ms of every stage at three sizes, on the GPU where the stage has a pass and on its
  // C++ reference, on the default terrain; then the time to a whole eroded map of the default preset.
  if (options.only.empty() || options.only == "erosion") {
    render::StageRunnerGpu gpu_stages(shaders);
    const std::vector<int> erosion_sizes =
        options.quick ? std::vector<int>{129} : std::vector<int>{513, 1025, 2049};
    log("\n%-26s %6s %8s %12s %12s\n", "erosion step", "size", "steps", "GPU ms", "CPU ms");
    for (const terrain::StageKind* kind : terrain::stage_kinds()) {
      for (int size : erosion_sizes) {
        TerrainPreset input;
        const double spacing = static_cast<double>(input.window.extent) / (size - 1);
        generator.generate(input.terrain, input.window, size);
        const HeightField start = generator.read_back();
        // Few steps where a step is slow: the figure is a per-step mean over them.
        int steps = size >= 2049 ? 3 : size >= 1025 ? 6 : 20;
        if (kind == &terrain::stream_power_stage) steps = size >= 2049 ? 2 : size >= 1025 ? 3 : 6;
        terrain::Stage stage(*kind);
        stage.values.set("steps", steps, "");
        auto per_step = [&](bool on_gpu) {
          terrain::TerrainMaps maps{start, spacing, spacing, {}, world_sea_level(input)};
          const auto begin = std::chrono::steady_clock::now();
          if (on_gpu) {
            gpu_stages.run(maps, std::span(&stage, 1));
          } else {
            terrain::run_stages(maps, std::span(&stage, 1));
          }
          return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count() /
                 steps;
        };
        const std::string key = "erosion." + std::string(kind->name) + "." + std::to_string(size) + ".";
        double gpu_ms = -1.0;
        if (gpu_stages.has_gpu_pass(*kind)) {
          (void)per_step(true);  // compiles the programs
          gpu_ms = per_step(true);
          time_figure(key + "gpu.step.ms", gpu_ms);
        }
        const double cpu_ms = per_step(false);
        time_figure(key + "cpu.step.ms", cpu_ms);
        report["erosion"].push_back(
            {{"stage", std::string(kind->name)},
             {"size", size},
             {"steps", steps},
             {"gpu_ms_per_step", gpu_ms >= 0.0 ? nlohmann::json(gpu_ms) : nlohmann::json()},
             {"cpu_ms_per_step", cpu_ms}});
        if (gpu_ms >= 0.0)
          log("%-26s %6d %8d %12.2f %12.2f\n", kind->name.data(), size, steps, gpu_ms, cpu_ms);
        else
          log("%-26s %6d %8d %12s %12.2f\n", kind->name.data(), size, steps, "-", cpu_ms);
      }
    }
    // A whole eroded map: a shipped eroded preset (129² quick), generated and eroded through the GPU
    // passes and through the C++ references, as `relief heightmap` and `relief analyze --preset` make it.
    if (!std::filesystem::is_regular_file(options.eroded_preset)) {
      report["erosion_preset"] = {
          {"skipped", "no preset '" + options.eroded_preset + "' (give --eroded-preset)"}};
      log("%-26s skipped: no preset '%s' (give --eroded-preset)\n", "eroded preset",
          options.eroded_preset.c_str());
    } else {
      TerrainPreset eroded = load_preset(options.eroded_preset);
      if (options.quick) eroded.heightmap_size = 129;
      const double spacing = static_cast<double>(eroded.window.extent) / (eroded.heightmap_size - 1);
      const auto gpu_begin = std::chrono::steady_clock::now();
      generator.generate(eroded.terrain, eroded.window, eroded.heightmap_size);
      terrain::TerrainMaps on_gpu{generator.read_back(), spacing, spacing, {}, world_sea_level(eroded)};
      gpu_stages.run(on_gpu, eroded.stages);
      const double gpu_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - gpu_begin).count();
      const auto cpu_begin = std::chrono::steady_clock::now();
      terrain::TerrainMaps on_cpu{
          noise::generate_heightmap_cpu(eroded.terrain, eroded.window, eroded.heightmap_size),
          spacing,
          spacing,
          {},
          world_sea_level(eroded)};
      terrain::run_stages(on_cpu, eroded.stages);
      const double cpu_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_begin).count();
      const std::string key = "erosion.preset." + std::to_string(eroded.heightmap_size) + ".";
      time_figure(key + "gpu.ms", gpu_ms);
      time_figure(key + "cpu.ms", cpu_ms);
      report["erosion_preset"] = {{"preset", options.eroded_preset},
                                  {"size", eroded.heightmap_size},
                                  {"gpu_ms", gpu_ms},
                                  {"cpu_ms", cpu_ms}};
      log("%-26s %6d %8s %12.0f %12.0f   (%s, generation included)\n", "eroded preset", eroded.heightmap_size,
          "-", gpu_ms, cpu_ms, options.eroded_preset.c_str());
    }
  }

  TerrainPreset preset;
  if (options.quick) {
    preset.heightmap_size = 256;
    preset.grid_size = 256;
  }
  if (options.grid_size > 0) preset.grid_size = options.grid_size;
  if (frames) {
    render::TerrainScene scene(shaders, preset);
    const int width = options.quick ? 320 : 1280, height = options.quick ? 180 : 720;
    // The same camera in both modes: the grid of grid_size² vertices, then tessellated patches.
    struct FrameCase {
      LodMode mode;
      int samples;
    };
    for (const FrameCase& c : {FrameCase{LodMode::grid, 1}, FrameCase{LodMode::grid, 4},
                               FrameCase{LodMode::tess, 1}, FrameCase{LodMode::tess, 4}}) {
      TerrainPreset mode_preset = preset;
      mode_preset.lod.mode = c.mode;
      scene.set_preset(mode_preset);
      const Timing t = time_frames(scene, width, height, c.samples, options.quick ? 3 : 15);
      const std::size_t triangles = count_triangles(scene, width, height);
      const std::string mode(to_string(scene.renderer().last_mode()));
      report["frame"].push_back({{"width", width},
                                 {"height", height},
                                 {"msaa", c.samples},
                                 {"lod", mode},
                                 {"grid_size", preset.grid_size},
                                 {"patches", preset.lod.patches},
                                 {"target_edge_px", preset.lod.target_edge_px},
                                 {"triangles", triangles},
                                 {"median_ms", t.wall_ms},
                                 {"gpu_ms", t.gpu_ms},
                                 {"frames", t.runs}});
      // The requested mode names the figure: a fallback to the grid is a regression of the tess figure.
      const std::string requested(to_string(c.mode));
      time_figure("frame." + pixels(width, height) + "." +
                      (c.mode == LodMode::grid ? "grid" + std::to_string(preset.grid_size) : requested) +
                      ".msaa" + std::to_string(c.samples) + ".ms",
                  t.wall_ms);
      log("%-26s %dx%d lod %s msaa %d: %.2f ms (GPU %.2f ms), %zu triangles\n", "frame, default scene", width,
          height, mode.c_str(), c.samples, t.wall_ms, t.gpu_ms, triangles);
    }
    // What each effect costs: the tessellated frame with one effect off at a time, and with all four off
    // (the classic look). The difference to the full frame is the effect's cost.
    struct EffectCase {
      const char* name;  // the figure's word for what is off
      bool shadows, ambient_occlusion, atmosphere, materials;
    };
    for (const EffectCase& e : {EffectCase{"no_shadows", false, true, true, true},
                                EffectCase{"no_ambient_occlusion", true, false, true, true},
                                EffectCase{"no_atmosphere", true, true, false, true},
                                EffectCase{"no_materials", true, true, true, false},
                                EffectCase{"no_light_effects", false, false, false, false}}) {
      TerrainPreset effect_preset = preset;
      effect_preset.lod.mode = LodMode::tess;
      effect_preset.shading.shadows = e.shadows;
      effect_preset.shading.ambient_occlusion = e.ambient_occlusion;
      effect_preset.shading.atmosphere = e.atmosphere;
      effect_preset.shading.materials = e.materials;
      scene.set_preset(effect_preset);
      const Timing t = time_frames(scene, width, height, 1, options.quick ? 3 : 15);
      report["frame_effects"].push_back({{"width", width},
                                         {"height", height},
                                         {"off", e.name},
                                         {"shadows", e.shadows},
                                         {"ambient_occlusion", e.ambient_occlusion},
                                         {"atmosphere", e.atmosphere},
                                         {"materials", e.materials},
                                         {"median_ms", t.wall_ms},
                                         {"frames", t.runs}});
      time_figure("frame." + pixels(width, height) + ".tess.msaa1." + e.name + ".ms", t.wall_ms);
      log("%-26s %dx%d lod tess msaa 1, %s: %.2f ms\n", "frame, default scene", width, height, e.name,
          t.wall_ms);
    }
  }
  return finish_bench(options, std::move(report), figures, baseline);
}
}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command =
      app.add_subcommand("bench", "Measure height-map generation (GPU and CPU) and frame time");
  command->add_flag("--json", options->json, "Print the results as JSON");
  command->add_flag("--quick", options->quick, "Small sizes only (a smoke run, not for publishing)");
  command
      ->add_option("--only", options->only,
                   "Run one part: heightmap, basis, erosion, frame, flight, planet, trees or viewer")
      ->check(
          CLI::IsMember({"heightmap", "basis", "erosion", "frame", "flight", "planet", "trees", "viewer"}));
  command->add_option("--species", options->species_dir, "trees: folder of .lsys grammars (default species)");
  command->add_option("--eroded-preset", options->eroded_preset,
                      "erosion: the eroded preset timed whole (default presets/alpine-eroded.json)");
  command->add_option("--grid-size", options->grid_size, "Grid vertices per side for the frame benchmark");
  command->add_option("--shader-dir", options->shader_dir,
                      "Load shaders from this folder instead of the embedded ones");
  CLI::Option* compare = command->add_option(
      "--compare", options->compare,
      "Compare each figure with this baseline (a --json or --write-baseline file), running "
      "the parts it holds; exit 1 naming the figures worse than --max-regression");
  command
      ->add_option("--max-regression", options->max_regression,
                   "--compare: the ratio past which a figure fails, in [1, 1000] (default 1.25)")
      ->needs(compare);
  command->add_option("--write-baseline", options->write_baseline,
                      "Write this run's report (JSON) to a file");
  command->add_option("--commit", options->commit,
                      "The commit to record (default: git describe of the source checkout)");
  command
      ->add_option(
          "--markdown", options->markdown,
          "Print the figures of a saved report as Markdown tables (runs nothing; scripts/bench-docs.sh)")
      ->excludes(compare);
  command->callback([&run, options] { run = [options] { return run_bench(*options); }; });
}

}  // namespace relief::app
