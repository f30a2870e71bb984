// End-to-end tests of `relief analyze`: the table and JSON on the real DEM, the spacing from sidecars and
// --spacing, generated presets, and refusals. No GL: every map here is read or made on the CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../support/cli_fixture.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/heightmap.hpp"

namespace {
using namespace relief_cli_test;
using json = nlohmann::json;

const std::string dem = RELIEF_SOURCE_DIR "/tests/data/jacksboro-dem.pfm";
const std::string default_preset = RELIEF_SOURCE_DIR "/presets/default.json";

// The value column of the table row that starts with `name`.
double table_value(const std::string& table, const std::string& name) {
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(name, 0) == 0) return std::stod(line.substr(name.size()));
  }
  ADD_FAILURE() << "no row '" << name << "' in\n" << table;
  return std::nan("");
}

// The default preset's map at `size` samples, written with its sidecar the way `relief heightmap` writes
// one (the preset's parameters, whose window gives the spacing).
relief::HeightField export_default_preset(const fs::path& out, int size) {
  relief::TerrainPreset preset = relief::load_preset(default_preset);
  preset.heightmap_size = size;
  const relief::HeightField heights =
      relief::noise::generate_heightmap_cpu(preset.terrain, preset.window, size);
  json parameters = relief::to_json(preset);
  parameters["generator"] = {{"path", "cpu"}};
  relief::io::export_heightmap(out, heights, parameters);
  return heights;
}

TEST_F(Cli, AnalyzePrintsATableOfTheDemsStatistics) {
  const Result result = relief({"analyze", dem, "--spacing", "74.48,92.46"});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("403x344 samples, spacing 74.48 x 92.46 m"), std::string::npos) << result;
  EXPECT_NE(result.out.find("statistic"), std::string::npos) << result;
  // The reference values of tests/data/README.md, within ±0.05.
  EXPECT_NEAR(table_value(result.out, "concavity theta"), 0.41, 0.05);
  EXPECT_NEAR(table_value(result.out, "Hack exponent h"), 0.54, 0.05);
  EXPECT_NEAR(table_value(result.out, "hypsometric integral"), 0.35, 0.05);
  EXPECT_NEAR(table_value(result.out, "spectral slope beta"), 3.24, 0.05);
  for (const char* row :
       {"steepness k_s", "Hack coefficient C", "closed depressions", "drainage density", "channel cells"}) {
    EXPECT_GT(table_value(result.out, row), 0.0) << row;
  }
}

TEST_F(Cli, AnalyzeJsonHoldsTheSameStatistics) {
  const Result table = relief({"analyze", dem, "--spacing", "74.48,92.46"});
  const Result result = relief({"analyze", dem, "--spacing", "74.48,92.46", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result;
  const json j = json::parse(result.out);
  EXPECT_EQ(j.at("file"), dem);
  EXPECT_EQ(j.at("spacing_from"), "--spacing");
  EXPECT_EQ(j.at("width"), 403);
  EXPECT_EQ(j.at("height"), 344);
  EXPECT_EQ(j.at("spacing_m").at("dx"), 74.48);
  EXPECT_EQ(j.at("spacing_m").at("dz"), 92.46);
  EXPECT_EQ(j.at("options").at("channel_area_m2"), 1e5);
  EXPECT_EQ(j.at("options").at("reach_cells"), 10);
  EXPECT_EQ(j.at("heights_m").at("min"), 236.0);
  EXPECT_EQ(j.at("heights_m").at("max"), 1076.0);
  for (const auto& [key, row] :
       std::vector<std::pair<std::string, std::string>>{{"concavity", "concavity theta"},
                                                        {"hack_exponent", "Hack exponent h"},
                                                        {"hypsometric_integral", "hypsometric integral"},
                                                        {"spectral_slope", "spectral slope beta"}}) {
    EXPECT_NEAR(j.at(key).get<double>(), table_value(table.out, row), 0.0005) << key;
  }
  EXPECT_NEAR(j.at("depression_fraction").get<double>() * 100.0, table_value(table.out, "closed depressions"),
              0.005);
  EXPECT_NEAR(j.at("drainage_density_per_m").get<double>() * 1000.0,
              table_value(table.out, "drainage density"), 0.0005);
  EXPECT_EQ(j.at("channel_cells").get<double>(), table_value(table.out, "channel cells"));
}

// The spacing of an exported map comes from its sidecar (window extent over size - 1), and analysing the
// file with the preset's sea level gives what analysing the preset itself gives (which takes its sea
// level from the preset).
TEST_F(Cli, AnalyzeTakesTheSpacingFromTheSidecarAndMatchesThePreset) {
  export_default_preset(work() / "map.pfm", 129);
  const Result file = relief({"analyze", in_work("map.pfm"), "--sea-level", "0", "--json"});
  ASSERT_EQ(file.exit_code, 0) << file;
  const json from_file = json::parse(file.out);
  EXPECT_EQ(from_file.at("spacing_from"), "sidecar");
  EXPECT_EQ(from_file.at("spacing_m").at("dx"), 4096.0 / 128);
  EXPECT_EQ(from_file.at("spacing_m").at("dz"), 4096.0 / 128);

  const Result generated = relief({"analyze", "--preset", default_preset, "--size", "129", "--json"});
  ASSERT_EQ(generated.exit_code, 0) << generated;
  const json from_preset = json::parse(generated.out);
  EXPECT_EQ(from_preset.at("generator"), "cpu");
  EXPECT_EQ(from_preset.at("size"), 129);
  for (const char* key : {"concavity", "steepness", "hack_exponent", "hypsometric_integral", "spectral_slope",
                          "depression_fraction", "drainage_density_per_m", "channel_cells"}) {
    EXPECT_EQ(from_file.at(key), from_preset.at(key)) << key;
  }
  // Without the sea, the sea floor's basins count as closed depressions and its cells as channels.
  const Result dry = relief({"analyze", in_work("map.pfm"), "--json"});
  ASSERT_EQ(dry.exit_code, 0) << dry;
  EXPECT_GT(json::parse(dry.out).at("depression_fraction").get<double>(),
            from_file.at("depression_fraction").get<double>());
  // --spacing overrides the sidecar.
  const Result overridden = relief({"analyze", in_work("map.pfm"), "--spacing", "64", "--json"});
  ASSERT_EQ(overridden.exit_code, 0) << overridden;
  EXPECT_EQ(json::parse(overridden.out).at("spacing_m").at("dx"), 64.0);
}

TEST_F(Cli, AnalyzePresetPrintsATable) {
  const Result result = relief({"analyze", "--preset", default_preset, "--size", "65"});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_NE(result.out.find("(65x65, CPU reference): 65x65 samples, spacing 64 x 64 m"), std::string::npos)
      << result;
  EXPECT_GT(table_value(result.out, "hypsometric integral"), 0.0);
}

TEST_F(Cli, AnalyzeChannelAreaAndReachChangeTheMeasurement) {
  const Result base = relief({"analyze", dem, "--spacing", "74.48,92.46", "--json"});
  const Result coarse =
      relief({"analyze", dem, "--spacing", "74.48,92.46", "--json", "--channel-area", "1e6"});
  const Result single = relief({"analyze", dem, "--spacing", "74.48,92.46", "--json", "--reach", "1"});
  ASSERT_EQ(coarse.exit_code, 0) << coarse;
  ASSERT_EQ(single.exit_code, 0) << single;
  const json b = json::parse(base.out), c = json::parse(coarse.out), s = json::parse(single.out);
  EXPECT_EQ(c.at("options").at("channel_area_m2"), 1e6);
  EXPECT_LT(c.at("channel_cells").get<double>(), 0.5 * b.at("channel_cells").get<double>());
  EXPECT_EQ(s.at("options").at("reach_cells"), 1);
  EXPECT_LT(s.at("concavity").get<double>(), b.at("concavity").get<double>() - 0.05);
}

// --- refusals ------------------------------------------------------------------------------------------

TEST_F(Cli, AnalyzeWithoutSidecarOrSpacingIsRefusedNamingTheFile) {
  fs::copy_file(dem, work() / "dem.pfm");
  expect_refused(relief({"analyze", in_work("dem.pfm")}),
                 {"relief: error: '" + in_work("dem.pfm") + "' has no sidecar '" + in_work("dem.pfm.json") +
                  "' that gives its sample spacing: give --spacing"},
                 {"dem.pfm"});
}

TEST_F(Cli, AnalyzeRefusesSpacingsThatAreNotFinitePositiveDistances) {
  expect_refused(relief({"analyze", dem, "--spacing", "0"}),
                 {"relief: error: --spacing '0': DX '0' is not a finite distance above 0 m"});
  expect_refused(relief({"analyze", dem, "--spacing", "nan"}),
                 {"relief: error: --spacing 'nan': DX 'nan' is not a finite distance above 0 m"});
  expect_refused(relief({"analyze", dem, "--spacing", "74.48,-1"}),
                 {"relief: error: --spacing '74.48,-1': DZ '-1' is not a finite distance above 0 m"});
  expect_refused(relief({"analyze", dem, "--spacing", "74.48,inf"}), {"DZ 'inf' is not a finite distance"});
  expect_refused(relief({"analyze", dem, "--spacing", ""}), {"--spacing: empty value"});
}

TEST_F(Cli, AnalyzeRefusesA4x4Map) {
  relief::io::export_heightmap(work() / "tiny.pfm", relief::HeightField(4, 4, 1.0f), json::object());
  expect_refused(relief({"analyze", in_work("tiny.pfm"), "--spacing", "1"}),
                 {"relief: error: the height map is 4x4; the analysis needs at least 16x16 samples"},
                 {"tiny.pfm", "tiny.pfm.json"});
}

TEST_F(Cli, AnalyzeRefusesDevicesAndMissingFiles) {
  expect_refused(relief({"analyze", "/dev/zero", "--spacing", "1"}), {"relief: error:", "'/dev/zero'"});
  // Named like a height map, through a link (removed before the check: the fixture's file listing
  // would follow it).
  fs::create_symlink("/dev/zero", work() / "zero.pfm");
  const Result linked = relief({"analyze", in_work("zero.pfm"), "--spacing", "1"});
  fs::remove(work() / "zero.pfm");
  expect_refused(linked, {"'" + in_work("zero.pfm") + "' is a character device, not a regular file"});
  expect_refused(relief({"analyze", in_work("missing.pfm"), "--spacing", "1"}),
                 {"height map '" + in_work("missing.pfm") + "' does not exist"});
}

// A --planet map's sidecar gives a projection, not a spacing: refused unless --spacing says to treat it
// as flat.
TEST_F(Cli, AnalyzeRefusesAPlanetMapWithoutSpacing) {
  const Result made =
      relief({"heightmap", "--planet", "--face", "4", "--size", "64", "--out", in_work("face.pfm")});
  ASSERT_EQ(made.exit_code, 0) << made;
  expect_refused(relief({"analyze", in_work("face.pfm")}),
                 {"'" + in_work("face.pfm") + "' is a --planet map", "give --spacing DX,DZ"},
                 {"face.pfm", "face.pfm.json"});
}

TEST_F(Cli, AnalyzeRefusesBadOptionValuesAndCombinations) {
  expect_refused(relief({"analyze", dem, "--spacing", "74.48,92.46", "--channel-area", "-1"}),
                 {"relief: error: --channel-area -1: not an area above 0 m²"});
  expect_refused(relief({"analyze", dem, "--spacing", "74.48,92.46", "--channel-area", "nan"}),
                 {"--channel-area: 'nan' is not a finite number"});
  expect_refused(relief({"analyze", dem, "--spacing", "74.48,92.46", "--reach", "0"}),
                 {"relief: error: --reach 0 is outside [1, 10000] cells"});
  expect_refused(
      relief({"analyze", dem, "--spacing", "74.48,92.46", "--channel-area", "1e9"}),
      {"relief: error: too few channel cells to fit: 0 of the map's 138632 cells drain at least 1e+09 m²"});
  expect_refused(relief({"analyze"}),
                 {"relief: error: give a height-map FILE to analyse, or --preset PRESET"});
  expect_refused(relief({"analyze", dem, "--preset", default_preset}), {"FILE excludes --preset"});
  expect_refused(relief({"analyze", dem, "--size", "64"}), {"FILE excludes --size"});
  expect_refused(relief({"analyze", "--preset", default_preset, "--spacing", "3"}),
                 {"--spacing requires FILE"});
  expect_refused(relief({"analyze", "--preset", default_preset, "--size", "8"}),
                 {"relief: error: --size 8 is outside [16, 16384]"});
}

}  // namespace

// Issue 12's realism bar: every eroded shipped preset (presets/*-eroded.json, the four named places at
// least) has a slope-area concavity in [0.35, 0.60] and under 1 % of its land in closed depressions, by
// `relief analyze`; its un-eroded original misses the bar. Channels from 2e4 m²: the islands' largest
// basins drain less than the default 1e5 m².
TEST_F(Cli, ErodedShippedPresetsMeasureLikeRealTerrainAndTheirOriginalsDoNot) {
  const fs::path folder = fs::path(RELIEF_SOURCE_DIR) / "presets";
  std::vector<std::string> eroded;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.ends_with("-eroded.json"))
      eroded.push_back(name.substr(0, name.size() - 12));
  }
  std::sort(eroded.begin(), eroded.end());
  for (const char* place : {"alpine", "canyons", "default", "volcanic-islands"})
    EXPECT_NE(std::find(eroded.begin(), eroded.end(), place), eroded.end())
        << place << "-eroded.json missing";
  auto measure = [&](const std::string& file) {
    const Result result = relief(
        {"analyze", "--preset", (folder / file).string(), "--json", "--quiet", "--channel-area", "2e4"});
    EXPECT_EQ(result.exit_code, 0) << file << ": " << result;
    return result.exit_code == 0 ? json::parse(result.out) : json::object();
  };
  for (const std::string& place : eroded) {
    SCOPED_TRACE(place);
    const json after = measure(place + "-eroded.json");
    const json before = measure(place + ".json");
    if (!after.contains("concavity") || !before.contains("concavity")) continue;
    const double theta = after["concavity"], depressions = after["depression_fraction"];
    RecordProperty(place + "_theta_before", std::to_string(before["concavity"].get<double>()));
    RecordProperty(place + "_theta_after", std::to_string(theta));
    EXPECT_GE(theta, 0.35);
    EXPECT_LE(theta, 0.60);
    EXPECT_LT(depressions, 0.01);
    EXPECT_GT(after["stages"].get<int>(), 0);
    const double theta_before = before["concavity"], depressions_before = before["depression_fraction"];
    EXPECT_TRUE(theta_before < 0.35 || theta_before > 0.60 || depressions_before >= 0.01)
        << "the un-eroded preset already passes: theta " << theta_before << ", depressions "
        << depressions_before;
  }
}
