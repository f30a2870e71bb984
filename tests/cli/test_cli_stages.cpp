// End-to-end tests of the `relief` command: the preset's stages (erosion) in `heightmap`, with masks,
// progress and the refusals around them.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/cli_fixture.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/terrain/stage.hpp"

namespace {
using namespace relief_cli_test;

// The default terrain with a short stream-power stage, as a file the test owns.
std::string write_eroded_preset(const fs::path& folder) {
  relief::TerrainPreset preset;
  preset.name = "eroded";
  relief::terrain::Stage stage(relief::terrain::find_stage_kind("stream_power"));
  stage.values.set("steps", 6, "");
  relief::terrain::Stage scree(relief::terrain::find_stage_kind("thermal"));
  scree.values.set("steps", 20, "");
  preset.stages = {stage, scree};
  const fs::path path = folder / "eroded.json";
  relief::save_preset(path, preset);
  return path.string();
}
}  // namespace

// The exported map is the layer stack's map run through the stages (--path gpu: both on the GPU, within
// 1e-4 m of the library's C++ references; --path cpu: those references exactly), the masks lie beside
// it and the sidecar names them and where each stage ran.
TEST_F(Cli, HeightmapRunsThePresetStagesAndWritesTheirMasks) {
  const std::string preset = write_eroded_preset(work());
  const Result plain =
      relief({"heightmap", "--preset", preset, "--size", "65", "--no-stages", "--out", in_work("plain.pfm")});
  ASSERT_EQ(plain.exit_code, 0) << plain;
  const Result eroded = relief({"heightmap", "--preset", preset, "--size", "65", "--masks", "--path", "gpu",
                                "--out", in_work("e.pfm")});
  ASSERT_EQ(eroded.exit_code, 0) << eroded;
  EXPECT_NE(eroded.err.find("stages (stream_power, thermal): 100%"), std::string::npos) << eroded;

  const relief::TerrainPreset loaded = relief::load_preset(preset);
  relief::terrain::TerrainMaps maps{relief::io::read_heightmap(in_work("plain.pfm")),
                                    4096.0 / 64,
                                    4096.0 / 64,
                                    {},
                                    relief::world_sea_level(loaded)};
  relief::terrain::run_stages(maps, loaded.stages);
  const relief::HeightField written = relief::io::read_heightmap(in_work("e.pfm"));
  ASSERT_EQ(written.size(), maps.height.size());
  int differ_from_plain = 0;
  const relief::HeightField before = relief::io::read_heightmap(in_work("plain.pfm"));
  for (std::size_t k = 0; k < written.size(); ++k) {
    ASSERT_NEAR(written.values()[k], maps.height.values()[k], 1e-4) << k;
    differ_from_plain += written.values()[k] != before.values()[k];
  }
  EXPECT_GT(differ_from_plain, 1000);
  const nlohmann::json sidecar = nlohmann::json::parse(read_text(in_work("e.pfm") + ".json"));
  EXPECT_EQ(sidecar.at("parameters").at("stages_ran"),
            nlohmann::json::parse(
                R"([{"kind": "stream_power", "path": "gpu"}, {"kind": "thermal", "path": "gpu"}])"));
  for (const char* mask : {"drainage_area", "eroded_depth", "sediment", "talus"}) {
    const std::string file = std::string("e.") + mask + ".pfm";
    EXPECT_EQ(sidecar.at("parameters").at("masks").at(mask), file) << sidecar.dump();
    const relief::HeightField values = relief::io::read_heightmap(in_work(file));
    const relief::HeightField& expected = maps.masks.at(mask);
    for (std::size_t k = 0; k < values.size(); ++k)
      ASSERT_EQ(values.values()[k], expected.values()[k]) << mask;
  }
  // The CPU path: the layer stack's map and the stages' references, exactly.
  const Result cpu =
      relief({"heightmap", "--preset", preset, "--size", "65", "--path", "cpu", "--out", in_work("c.pfm")});
  ASSERT_EQ(cpu.exit_code, 0) << cpu;
  relief::terrain::TerrainMaps cpu_maps{
      relief::noise::generate_heightmap_cpu(loaded.terrain, loaded.window, 65,
                                            {relief::noise::CpuKernel::reference}),
      4096.0 / 64,
      4096.0 / 64,
      {},
      relief::world_sea_level(loaded)};
  relief::terrain::run_stages(cpu_maps, loaded.stages);
  const relief::HeightField cpu_written = relief::io::read_heightmap(in_work("c.pfm"));
  for (std::size_t k = 0; k < cpu_written.size(); ++k)
    ASSERT_EQ(cpu_written.values()[k], cpu_maps.height.values()[k]) << k;
  EXPECT_EQ(nlohmann::json::parse(read_text(in_work("c.pfm") + ".json")).at("parameters").at("stages_ran"),
            nlohmann::json::parse(
                R"([{"kind": "stream_power", "path": "cpu"}, {"kind": "thermal", "path": "cpu"}])"));
  // --quiet: no progress.
  const Result quiet =
      relief({"heightmap", "--preset", preset, "--size", "33", "--quiet", "--out", in_work("q.pfm")});
  ASSERT_EQ(quiet.exit_code, 0) << quiet;
  EXPECT_EQ(quiet.err, "") << quiet;
}

TEST_F(Cli, MasksWithoutStagesAndStagesOnAPlanetAreRefused) {
  const std::string preset = write_eroded_preset(work());
  expect_refused(relief({"heightmap", "--size", "33", "--masks", "--out", in_work("m.pfm")}),
                 {"--masks writes the masks the preset's stages make", "no stages"}, {"eroded.json"});
  expect_refused(relief({"heightmap", "--preset", preset, "--size", "33", "--masks", "--no-stages", "--out",
                         in_work("m.pfm")}),
                 {"--no-stages skips them"}, {"eroded.json"});
  expect_refused(
      relief({"heightmap", "--preset", preset, "--planet", "--size", "33", "--out", in_work("p.pfm")}),
      {"a --planet map has none: add --no-stages"}, {"eroded.json"});
  // A mask's destination is checked before any work, like the map's own.
  expect_refused(
      relief({"heightmap", "--preset", preset, "--size", "33", "--masks", "--out", in_work("missing/m.pfm")}),
      {"missing"}, {"eroded.json"});
}

// `relief stages` prints every stage kind and every parameter from the same descriptions the preset
// reader uses, with its exact range and default; --markdown as tables.
TEST_F(Cli, StagesListsEveryKindAndParameterFromItsDescription) {
  const Result plain = relief({"stages"});
  ASSERT_EQ(plain.exit_code, 0) << plain;
  const Result markdown = relief({"stages", "--markdown"});
  ASSERT_EQ(markdown.exit_code, 0) << markdown;
  for (const relief::terrain::StageKind* kind : relief::terrain::stage_kinds()) {
    EXPECT_NE(plain.out.find(std::string(kind->name) + ": "), std::string::npos) << kind->name;
    EXPECT_NE(markdown.out.find("### `" + std::string(kind->name) + "`"), std::string::npos) << kind->name;
    for (const relief::ParameterSpec& spec : kind->parameters) {
      EXPECT_NE(plain.out.find("  " + std::string(spec.key) + " "), std::string::npos) << spec.key;
      EXPECT_NE(markdown.out.find("| `" + std::string(spec.key) + "` | "), std::string::npos) << spec.key;
      EXPECT_NE(markdown.out.find(relief::describe_range(spec)), std::string::npos) << spec.key;
    }
  }
}

// `relief sample` runs the preset's stages: a point inside the window reads the eroded map (bilinear
// between its samples), the same on the CPU reference as run_stages gives; --no-stages reads the layer
// stack; 3D points sample the layers' 3D noise, which no stage changes; a point outside the window,
// which the stages never eroded, is refused naming it, with nothing printed.
TEST_F(Cli, SampleReadsTheErodedMapInsideTheWindow) {
  relief::TerrainPreset preset = relief::load_preset(write_eroded_preset(work()));
  preset.heightmap_size = 65;
  const std::string path = in_work("small.json");
  relief::save_preset(path, preset);
  const relief::noise::WorldWindow& window = preset.window;
  const double spacing = static_cast<double>(window.extent) / 64;
  relief::terrain::TerrainMaps maps{relief::noise::generate_heightmap_cpu(preset.terrain, window, 65),
                                    spacing,
                                    spacing,
                                    {},
                                    relief::world_sea_level(preset)};
  relief::terrain::run_stages(maps, preset.stages);
  std::string input;
  std::vector<double> expected;
  for (const auto& [i, j] : {std::pair{10, 20}, std::pair{33, 33}, std::pair{50, 7}, std::pair{64, 64}}) {
    input += std::to_string(window.origin_x + i * spacing) + " " +
             std::to_string(window.origin_z + j * spacing) + "\n";
    expected.push_back(maps.height.at(i, j));
  }
  // Half-way between two samples: their mean.
  input += std::to_string(window.origin_x + 20.5 * spacing) + " " +
           std::to_string(window.origin_z + 30 * spacing) + "\n";
  expected.push_back(0.5 * (double(maps.height.at(20, 30)) + maps.height.at(21, 30)));
  input += "100 200 300\n";  // 3D
  const Result eroded = relief({"sample", "--preset", path, "--quiet"}, input);
  const Result plain = relief({"sample", "--preset", path, "--no-stages"}, input);
  ASSERT_EQ(eroded.exit_code, 0) << eroded;
  ASSERT_EQ(plain.exit_code, 0) << plain;
  EXPECT_EQ(eroded.err, "");
  std::istringstream got(eroded.out), layers(plain.out);
  std::vector<double> values, plain_values;
  for (double v; got >> v;) values.push_back(v);
  for (double v; layers >> v;) plain_values.push_back(v);
  ASSERT_EQ(values.size(), 6u) << eroded.out;
  ASSERT_EQ(plain_values.size(), 6u) << plain.out;
  int changed = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(values[k], expected[k], 1e-3 + 1e-6 * std::abs(expected[k])) << k;
    changed += std::abs(values[k] - plain_values[k]) > 0.01;
  }
  EXPECT_GE(changed, 3);
  EXPECT_EQ(values[5], plain_values[5]);  // the 3D point
  // Through the GPU passes: near the CPU reference's values.
  const Result gpu = relief({"sample", "--preset", path, "--path", "gpu", "--quiet"}, input);
  ASSERT_EQ(gpu.exit_code, 0) << gpu;
  std::istringstream gpu_lines(gpu.out);
  std::size_t k = 0;
  for (double v; gpu_lines >> v; ++k)
    if (k < expected.size()) {
      EXPECT_NEAR(v, expected[k], 0.01) << k;
    }
  EXPECT_EQ(k, 6u);

  const std::string outside = std::to_string(window.origin_x - 1.0) + " 0\n";
  expect_refused(relief({"sample", "--preset", path, "--quiet"}, "0 0\n" + outside),
                 {"point 2", "outside the preset's window", "--no-stages"}, {"eroded.json", "small.json"});
  EXPECT_EQ(relief({"sample", "--preset", path, "--no-stages"}, outside).exit_code, 0);
}
