#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../support/temp_folder.hpp"
#include "relief/core/error.hpp"
#include "relief/core/input_file.hpp"
#include "relief/io/preset.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using relief::TerrainPreset;

namespace {

// Every member compared on its own, so that a field to_json forgot would still be caught.
void expect_same(const TerrainPreset& a, const TerrainPreset& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.terrain.layers[0].noise.basis, b.terrain.layers[0].noise.basis);
  EXPECT_TRUE(a.terrain.layers[0].noise.cellular == b.terrain.layers[0].noise.cellular);
  EXPECT_EQ(a.terrain.layers[0].noise.fractal, b.terrain.layers[0].noise.fractal);
  EXPECT_EQ(a.terrain.layers[0].noise.ridge_offset, b.terrain.layers[0].noise.ridge_offset);
  EXPECT_EQ(a.terrain.layers[0].noise.ridge_gain, b.terrain.layers[0].noise.ridge_gain);
  EXPECT_EQ(a.terrain.layers[0].noise.warp_strength, b.terrain.layers[0].noise.warp_strength);
  EXPECT_EQ(a.terrain.layers[0].noise.warp_levels, b.terrain.layers[0].noise.warp_levels);
  EXPECT_EQ(a.terrain.layers[0].noise.octaves, b.terrain.layers[0].noise.octaves);
  EXPECT_EQ(a.terrain.layers[0].noise.lacunarity, b.terrain.layers[0].noise.lacunarity);
  EXPECT_EQ(a.terrain.layers[0].noise.gain, b.terrain.layers[0].noise.gain);
  EXPECT_EQ(a.terrain.layers[0].noise.frequency, b.terrain.layers[0].noise.frequency);
  EXPECT_EQ(a.terrain.layers[0].noise.amplitude, b.terrain.layers[0].noise.amplitude);
  EXPECT_EQ(a.terrain.layers[0].noise.offset, b.terrain.layers[0].noise.offset);
  EXPECT_EQ(a.terrain.layers[0].noise.seed, b.terrain.layers[0].noise.seed);
  EXPECT_EQ(a.window.origin_x, b.window.origin_x);
  EXPECT_EQ(a.window.origin_z, b.window.origin_z);
  EXPECT_EQ(a.window.extent, b.window.extent);
  EXPECT_EQ(a.heightmap_size, b.heightmap_size);
  EXPECT_EQ(a.grid_size, b.grid_size);
  EXPECT_EQ(a.shading.sun_azimuth_deg, b.shading.sun_azimuth_deg);
  EXPECT_EQ(a.shading.sun_elevation_deg, b.shading.sun_elevation_deg);
  EXPECT_EQ(a.shading.ambient, b.shading.ambient);
  EXPECT_EQ(a.shading.height_scale, b.shading.height_scale);
  EXPECT_EQ(a.shading.sea_level, b.shading.sea_level);
  EXPECT_EQ(a.shading.water, b.shading.water);
  EXPECT_EQ(a.shading.beach_height, b.shading.beach_height);
  EXPECT_EQ(a.shading.rock_height, b.shading.rock_height);
  EXPECT_EQ(a.shading.snow_height, b.shading.snow_height);
  EXPECT_EQ(a.shading.rock_slope_deg, b.shading.rock_slope_deg);
  EXPECT_EQ(a.shading.fog_density, b.shading.fog_density);
  EXPECT_EQ(a.camera.yaw_deg, b.camera.yaw_deg);
  EXPECT_EQ(a.camera.pitch_deg, b.camera.pitch_deg);
  EXPECT_EQ(a.camera.distance, b.camera.distance);
  EXPECT_EQ(a.camera.target_height, b.camera.target_height);
  EXPECT_EQ(a.camera.fov_deg, b.camera.fov_deg);
  EXPECT_TRUE(a.terrain == b.terrain);  // every layer, shape and mask
  EXPECT_EQ(relief::to_json(a), relief::to_json(b));
}

// A preset with every value changed from its default, several of them not exact in binary.
TerrainPreset unusual_preset() {
  TerrainPreset p;
  p.name = "unusual \u00e9t\u00e9";
  p.description = "a test \"preset\"";
  p.terrain.layers[0].noise.octaves = 11;
  p.terrain.layers[0].noise.lacunarity = 2.13f;
  p.terrain.layers[0].noise.gain = 0.47f;
  p.terrain.layers[0].noise.frequency = 0.0007f;
  p.terrain.layers[0].noise.amplitude = 812.3f;
  p.terrain.layers[0].noise.offset = -41.7f;
  p.terrain.layers[0].noise.seed = 4294967295u;
  p.window = {123.4f, -987.6f, 3000.1f};
  p.heightmap_size = 300;
  p.grid_size = 257;
  p.shading = {201.5f, 12.3f, 0.31f, 1.7f, -12.5f, false, 7.7f, 333.3f, 777.7f, 51.1f, 0.9f};
  p.camera = {44.4f, 17.7f, 1.3f, 55.5f, 61.1f};
  p.terrain.layers[0].noise.octaves = 6.35f;
  relief::noise::TerrainLayer ridges;
  ridges.noise.fractal = relief::noise::Fractal::ridged;
  ridges.noise.warp_octaves = 5;
  ridges.shape = {true, true, 1.7f, 33.3f, 0.71f, -0.4f, 12.5f, -250.5f, 600.25f};
  ridges.blend = relief::noise::LayerBlend::mask;
  ridges.mask_noise.basis = relief::noise::Basis::worley;
  ridges.mask_noise.cellular.jitter = 0.3f;
  ridges.mask_shape.clamp_high = 0.8f;
  relief::noise::TerrainLayer dunes;
  dunes.noise.basis = relief::noise::Basis::value;
  dunes.blend = relief::noise::LayerBlend::max;
  dunes.noise.period = 5;
  dunes.noise.lacunarity = 3.0f;
  p.terrain.layers = {p.terrain.layers[0], ridges, dunes};
  return p;
}

std::string message_of(const json& document) {
  try {
    (void)relief::preset_from_json(document);
  } catch (const relief::Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted: " << document.dump();
  return {};
}

std::string message_of_text(const std::string& text) {
  try {
    (void)relief::parse_preset(text);
  } catch (const relief::Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

::testing::AssertionResult has_substring(const char* text_expression, const char* part_expression,
                                         const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << text_expression << " does not contain " << part_expression
                                       << "\n  text: " << text << "\n  part: " << part;
}
#define EXPECT_HAS(text, part) EXPECT_PRED_FORMAT2(has_substring, text, part)

class PresetFile : public ::testing::Test {
 protected:
  const fs::path& folder() const { return temp_.path; }

 private:
  TempFolder temp_{"relief-test-preset"};
};

}  // namespace

TEST(Preset, RoundTripThroughJsonKeepsEveryField) {
  const TerrainPreset original = unusual_preset();
  expect_same(relief::preset_from_json(relief::to_json(original)), original);
  expect_same(relief::preset_from_json(relief::to_json(TerrainPreset{})), TerrainPreset{});
}

TEST(Preset, JsonShowsTheShortestDecimalOfEachFloat) {
  const json document = relief::to_json(TerrainPreset{});
  EXPECT_EQ(document["shading"]["ambient"].get<double>(), 0.22);
  EXPECT_EQ(document["camera"]["distance"].get<double>(), 0.95);
  EXPECT_EQ(document["shading"]["fog_density"].get<double>(), 0.35);
  const std::string text = document.dump();
  EXPECT_HAS(text, "\"ambient\":0.22,");
  EXPECT_EQ(text.find("0.2199999"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.9499999"), std::string::npos) << text;
  // Whole-valued floats stay floats in the file, so that they read back into float fields as written.
  EXPECT_TRUE(document["layers"][0]["noise"]["amplitude"].is_number_float());
  EXPECT_TRUE(document["layers"][0]["noise"]["warp_octaves"].is_number_integer());
}

TEST_F(PresetFile, SaveThenLoadKeepsEveryFieldAndWritesShortDecimals) {
  const fs::path path = folder() / "saved.json";
  const TerrainPreset original = unusual_preset();
  relief::save_preset(path, original);
  expect_same(relief::load_preset(path), original);
  const std::string text = read_text(path);
  EXPECT_HAS(text, "0.31");
  EXPECT_HAS(text, "2.13");
  EXPECT_HAS(text, "812.3");
  EXPECT_EQ(text.find("0.3100000"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.3099999"), std::string::npos) << text;

  relief::save_preset(path, TerrainPreset{});
  const std::string default_text = read_text(path);
  EXPECT_HAS(default_text, "\"ambient\": 0.22,");
  EXPECT_EQ(default_text.find("0.2199999"), std::string::npos) << default_text;
  expect_same(relief::load_preset(path), TerrainPreset{});
}

TEST(Preset, EveryExamplePresetLoadsAndValidates) {
  const fs::path folder = fs::path(RELIEF_SOURCE_DIR) / "presets";
  std::set<std::string> names;
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    TerrainPreset preset;
    ASSERT_NO_THROW(preset = relief::load_preset(entry.path()));
    EXPECT_NO_THROW(relief::validate(preset));
    EXPECT_FALSE(preset.name.empty());
    EXPECT_TRUE(names.insert(preset.name).second) << "name used twice: " << preset.name;
    // A saved example reads back the same: nothing in it depends on the text it was written as.
    expect_same(relief::preset_from_json(relief::to_json(preset)), preset);
    const json raw = json::parse(read_text(entry.path()));
    EXPECT_EQ(raw.value("version", 0), TerrainPreset::format_version);
    // The gallery (scripts/render-gallery.sh) shows every preset but the default with its description.
    if (entry.path().stem() != "default") {
      EXPECT_FALSE(preset.description.empty());
    }
  }
  EXPECT_GE(count, 9);  // the default and at least eight named places
}

TEST(Preset, DefaultFileIsTheBuiltInDefaultWithEveryKey) {
  const fs::path path = fs::path(RELIEF_SOURCE_DIR) / "presets" / "default.json";
  expect_same(relief::load_preset(path), TerrainPreset{});
  // Every key written out: the raw file is exactly what the built-in default saves as.
  EXPECT_EQ(json::parse(read_text(path)), relief::to_json(TerrainPreset{}));
}

TEST(Preset, ExamplePresetsDifferFromTheDefault) {
  const fs::path folder = fs::path(RELIEF_SOURCE_DIR) / "presets";
  for (const char* name : {"alpine.json", "archipelago.json", "rolling-hills.json", "desert.json",
                           "canyons.json", "volcanic-islands.json", "mesas.json", "glacial-valleys.json"}) {
    SCOPED_TRACE(name);
    const TerrainPreset preset = relief::load_preset(folder / name);
    EXPECT_NE(relief::to_json(preset)["layers"], relief::to_json(TerrainPreset{})["layers"]);
  }
  // What the files say they show.
  const TerrainPreset alpine = relief::load_preset(folder / "alpine.json");
  EXPECT_GT(alpine.terrain.layers[0].noise.offset + alpine.terrain.layers[0].noise.amplitude,
            alpine.shading.sea_level + alpine.shading.snow_height);
  const TerrainPreset archipelago = relief::load_preset(folder / "archipelago.json");
  EXPECT_LT(archipelago.terrain.layers[0].noise.offset, archipelago.shading.sea_level);
  EXPECT_TRUE(archipelago.shading.water);
  const TerrainPreset hills = relief::load_preset(folder / "rolling-hills.json");
  EXPECT_LT(hills.terrain.layers[0].noise.octaves, TerrainPreset{}.terrain.layers[0].noise.octaves);
  EXPECT_LT(hills.terrain.layers[0].noise.amplitude, TerrainPreset{}.terrain.layers[0].noise.amplitude);
  EXPECT_GT(hills.shading.snow_height,
            2.0f * (hills.terrain.layers[0].noise.offset + 1.9f * hills.terrain.layers[0].noise.amplitude));
  EXPECT_FALSE(relief::load_preset(folder / "desert.json").shading.water);
  // The layered places use the layer system: terraces for the mesas and canyons, a crater by min.
  const TerrainPreset mesas = relief::load_preset(folder / "mesas.json");
  EXPECT_GE(mesas.terrain.layers.size(), 2u);
  EXPECT_TRUE(std::any_of(mesas.terrain.layers.begin(), mesas.terrain.layers.end(),
                          [](const auto& layer) { return layer.shape.terrace_step > 0.0f; }));
  const TerrainPreset volcanoes = relief::load_preset(folder / "volcanic-islands.json");
  EXPECT_TRUE(std::any_of(volcanoes.terrain.layers.begin(), volcanoes.terrain.layers.end(),
                          [](const auto& layer) { return layer.blend == relief::noise::LayerBlend::min; }));
  EXPECT_GE(relief::load_preset(folder / "canyons.json").terrain.layers.size(), 3u);
  EXPECT_GE(relief::load_preset(folder / "glacial-valleys.json").terrain.layers.size(), 2u);
}

TEST(Preset, EmptyObjectGivesTheDefaults) {
  expect_same(relief::preset_from_json(json::object()), TerrainPreset{});
  expect_same(relief::parse_preset("{}"), TerrainPreset{});
  expect_same(relief::parse_preset("{\"fbm\": {}, \"shading\": {}, \"camera\": {}, \"window\": {}}"),
              TerrainPreset{});
}

TEST(Preset, PartialSectionsKeepTheOtherDefaults) {
  const TerrainPreset preset = relief::parse_preset(
      R"({"fbm": {"octaves": 3}, "shading": {"water": false}, "camera": {"fov_deg": 70}})");
  TerrainPreset expected;
  expected.terrain.layers[0].noise.octaves = 3;
  expected.shading.water = false;
  expected.camera.fov_deg = 70.0f;
  expect_same(preset, expected);
}

TEST(Preset, MissingVersionIsAllowedAndTheCurrentOneAccepted) {
  EXPECT_NO_THROW((void)relief::preset_from_json(json{{"name", "x"}}));
  EXPECT_NO_THROW((void)relief::preset_from_json(json{{"version", TerrainPreset::format_version}}));
}

TEST(Preset, NewerVersionIsRefusedNamingTheSupportedVersions) {
  const std::string message = message_of(json{{"version", TerrainPreset::format_version + 1}});
  EXPECT_HAS(message, "'version'");
  EXPECT_HAS(message, "= " + std::to_string(TerrainPreset::format_version + 1));
  EXPECT_HAS(message, "supported");
  EXPECT_HAS(message, "[1, " + std::to_string(TerrainPreset::format_version) + "]");
  EXPECT_HAS(message, "newer");
  // Reported before the keys that version may have added.
  EXPECT_HAS(message_of(json{{"version", 99}, {"erosion", {{"passes", 3}}}}), "'version' = 99");
  EXPECT_HAS(message_of(json{{"version", 0}}), "'version' = 0 is outside the supported");
  EXPECT_HAS(message_of(json{{"version", -1}}), "'version' = -1");
  EXPECT_HAS(message_of(json{{"version", "1"}}), "'version' must be an integer, not \"1\"");
  EXPECT_HAS(message_of(json{{"version", 1.0}}), "'version' must be an integer, not 1.0");
}

TEST(Preset, OutOfRangeIntegerNamesKeyValueAndRange) {
  EXPECT_HAS(message_of(json{{"fbm", {{"octaves", 100}}}}),
             "preset key 'fbm.octaves' = 100 is outside [1, 16]");
  EXPECT_HAS(message_of(json{{"fbm", {{"octaves", 0}}}}), "'fbm.octaves' = 0 is outside [1, 16]");
  EXPECT_HAS(message_of(json{{"grid_size", 1}}), "'grid_size' = 1 is outside [2, 4096]");
  EXPECT_HAS(message_of(json{{"heightmap_size", 20000}}), "'heightmap_size' = 20000 is outside [2, 16384]");
  EXPECT_HAS(message_of(json{{"grid_size", 18446744073709551615ull}}),
             "'grid_size' = 18446744073709551615 is outside [2, 4096]");
}

TEST(Preset, SeedTakesEveryUnsigned32BitValueAndNothingElse) {
  EXPECT_EQ(relief::preset_from_json(json{{"fbm", {{"seed", 4294967295u}}}}).terrain.layers[0].noise.seed,
            4294967295u);
  EXPECT_EQ(relief::preset_from_json(json{{"fbm", {{"seed", 0}}}}).terrain.layers[0].noise.seed, 0u);
  EXPECT_HAS(message_of(json{{"fbm", {{"seed", 4294967296ll}}}}),
             "'fbm.seed' = 4294967296 is outside [0, 4294967295]");
  EXPECT_HAS(message_of(json{{"fbm", {{"seed", -1}}}}), "'fbm.seed' = -1 is outside [0, 4294967295]");
}

TEST(Preset, OutOfRangeNumberNamesKeyValueAndRange) {
  EXPECT_HAS(message_of(json{{"shading", {{"ambient", 1.5}}}}),
             "preset key 'shading.ambient' = 1.5 is outside [0, 1]");
  EXPECT_HAS(message_of(json{{"fbm", {{"amplitude", 250000}}}}),
             "'fbm.amplitude' = 250000 is outside [-100000, 100000]");
  EXPECT_HAS(message_of(json{{"camera", {{"pitch_deg", -90.5}}}}),
             "'camera.pitch_deg' = -90.5 is outside [-89, 89]");
  EXPECT_HAS(message_of(json{{"fbm", {{"frequency", 1e-9}}}}), "'fbm.frequency' = 1e-09 is outside [");
  EXPECT_HAS(message_of(json{{"window", {{"extent", 1e300}}}}), "'window.extent' = 1e+300 is outside");
}

TEST(Preset, LimitsWrittenInFullAreAccepted) {
  const TerrainPreset low = relief::preset_from_json(json{{"fbm", {{"frequency", 1e-7}, {"gain", 0}}}});
  EXPECT_EQ(low.terrain.layers[0].noise.frequency, 1e-7f);
  EXPECT_EQ(low.terrain.layers[0].noise.gain, 0.0f);
  const TerrainPreset high =
      relief::preset_from_json(json{{"fbm", {{"frequency", 10}, {"lacunarity", 4.0}}}});
  EXPECT_EQ(high.terrain.layers[0].noise.frequency, 10.0f);
  EXPECT_EQ(high.terrain.layers[0].noise.lacunarity, 4.0f);
}

TEST(Preset, WrongTypeNamesKeyAndValue) {
  EXPECT_HAS(message_of(json{{"shading", {{"water", 3}}}}),
             "preset key 'shading.water' must be true or false, not 3");
  EXPECT_HAS(message_of(json{{"shading", {{"water", "yes"}}}}), "must be true or false, not \"yes\"");
  EXPECT_HAS(message_of(json{{"fbm", {{"gain", "half"}}}}),
             "preset key 'fbm.gain' must be a number, not \"half\"");
  EXPECT_HAS(message_of(json{{"fbm", {{"gain", true}}}}), "'fbm.gain' must be a number, not true");
  EXPECT_HAS(message_of(json{{"fbm", {{"gain", nullptr}}}}), "'fbm.gain' must be a number, not null");
  EXPECT_HAS(message_of(json{{"name", 5}}), "preset key 'name' must be a string, not 5");
  EXPECT_HAS(message_of(json{{"fbm", {{"noise", "gabor"}}}}), "'fbm.noise'");
  EXPECT_HAS(message_of(json{{"fbm", {{"noise", "gabor"}}}}), "gabor");
  EXPECT_HAS(message_of(json{{"fbm", {{"cellular", {{"distance", "taxicab"}}}}}}), "'fbm.cellular.distance'");
  EXPECT_HAS(message_of(json{{"fbm", {{"cellular", {{"jitter", 2}}}}}}), "'fbm.cellular.jitter' = 2");
}

TEST(Preset, IntegerWrittenAsAFloatIsRefused) {
  EXPECT_HAS(message_of_text(R"({"fbm": {"warp_octaves": 3.0}})"),
             "preset key 'fbm.warp_octaves' must be an integer, not 3.0");
  EXPECT_HAS(message_of_text(R"({"grid_size": 512.5})"), "'grid_size' must be an integer, not 512.5");
  EXPECT_HAS(message_of_text(R"({"fbm": {"seed": 1e3}})"), "'fbm.seed' must be an integer, not 1000.0");
}

TEST(Preset, UnknownKeyIsNamedWithTheKnownKeys) {
  const std::string message = message_of(json{{"camera", {{"zoom", 2}}}});
  EXPECT_HAS(message, "'camera.zoom'");
  EXPECT_HAS(message, "unknown");
  for (const char* key : {"yaw_deg", "pitch_deg", "distance", "target_height", "fov_deg"}) {
    EXPECT_HAS(message, key);
  }
  const std::string top = message_of(json{{"colour", "red"}});
  EXPECT_HAS(top, "'colour'");
  for (const char* key :
       {"version", "name", "fbm", "window", "heightmap_size", "grid_size", "shading", "camera"}) {
    EXPECT_HAS(top, key);
  }
  EXPECT_HAS(message_of(json{{"fbm", {{"Octaves", 8}}}}), "'fbm.Octaves'");
}

TEST(Preset, SectionThatIsNotAnObjectIsRefusedWithItsPath) {
  EXPECT_HAS(message_of(json{{"fbm", 3}}), "preset key 'fbm' must be an object, not 3");
  EXPECT_HAS(message_of(json{{"camera", json::array({1, 2})}}),
             "preset key 'camera' must be an object, not [1,2]");
  EXPECT_HAS(message_of(json{{"shading", nullptr}}), "'shading' must be an object, not null");
  EXPECT_HAS(message_of(json{{"window", "big"}}), "'window' must be an object, not \"big\"");
  EXPECT_HAS(message_of(json::array({1, 2})), "must be a JSON object, not [1,2]");
  EXPECT_HAS(message_of_text("3"), "must be a JSON object, not 3");
}

TEST(Preset, NanAndInfinityAreRefusedNamingTheKey) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_HAS(message_of(json{{"fbm", {{"gain", nan}}}}), "'fbm.gain' = NaN is outside [0, 1]");
  EXPECT_HAS(message_of(json{{"shading", {{"sea_level", inf}}}}),
             "'shading.sea_level' = infinity is outside [-100000, 100000]");
  EXPECT_HAS(message_of(json{{"camera", {{"yaw_deg", -inf}}}}), "'camera.yaw_deg' = -infinity");

  TerrainPreset preset;
  preset.terrain.layers[0].noise.amplitude = std::numeric_limits<float>::quiet_NaN();
  try {
    relief::validate(preset);
    ADD_FAILURE() << "NaN amplitude validated";
  } catch (const relief::Error& error) {
    EXPECT_HAS(std::string(error.what()), "'layers[0].noise.amplitude' = NaN");
  }
  preset = TerrainPreset{};
  preset.camera.distance = std::numeric_limits<float>::infinity();
  EXPECT_THROW(relief::validate(preset), relief::Error);
}

TEST(Preset, NumberBeyondTheRangeOfADoubleIsRefusedNamingTheKey) {
  const std::string message = message_of_text("{\n  \"fbm\": {\n    \"amplitude\": 1e999\n  }\n}");
  EXPECT_HAS(message, "'fbm.amplitude' = infinity is outside [-100000, 100000]");
  EXPECT_HAS(message, "1e999");
  EXPECT_HAS(message, "line 3, column 18");
  EXPECT_HAS(message_of_text(R"({"shading": {"sea_level": -1e999}})"),
             "'shading.sea_level' = -infinity is outside");
  EXPECT_HAS(message_of_text(R"({"fbm": {"warp_levels": 1e400}})"), "'fbm.warp_levels' must be an integer");
  EXPECT_HAS(message_of_text(R"({"camera": {"zoom": 1e999}})"), "unknown preset key 'camera.zoom'");
  EXPECT_HAS(message_of_text(R"({"fbm": [0, 1e999]})"), "'fbm' must be an object");
}

TEST(Preset, KeyGivenTwiceIsRefused) {
  EXPECT_HAS(message_of_text(R"({"fbm": {"octaves": 4, "octaves": 5}})"),
             "preset key 'fbm.octaves' is given twice");
  EXPECT_HAS(message_of_text(R"({"name": "a", "name": "b"})"), "'name' is given twice");
}

TEST(Preset, MalformedTextNamesLineAndColumn) {
  const std::string message = message_of_text("{\n  \"fbm\": {\n    \"octaves\": 8,\n  }\n}");
  EXPECT_HAS(message, "malformed");
  EXPECT_HAS(message, "line 4, column 3");
  EXPECT_HAS(message_of_text("{\"fbm\": {\"gain\": NaN}}"), "line 1, column ");
  EXPECT_HAS(message_of_text("{\"name\": \"x\"} trailing"), "line 1, column ");
  EXPECT_HAS(message_of_text(""), "line 1, column ");
}

TEST_F(PresetFile, MalformedFileNamesItsPathLineAndColumn) {
  const fs::path path = folder() / "broken.json";
  write_text(path, "{\n  \"version\": 1,\n  \"name\": \"broken\"\n  \"fbm\": {}\n}\n");
  try {
    (void)relief::load_preset(path);
    ADD_FAILURE() << "accepted";
  } catch (const relief::Error& error) {
    const std::string message = error.what();
    EXPECT_HAS(message, path.string());
    EXPECT_HAS(message, "line 4, column");
  }
}

TEST_F(PresetFile, RefusalInAFileNamesThePathAndTheKey) {
  const fs::path path = folder() / "bad.json";
  write_text(path, R"({"fbm": {"octaves": 100}})");
  try {
    (void)relief::load_preset(path);
    ADD_FAILURE() << "accepted";
  } catch (const relief::Error& error) {
    const std::string message = error.what();
    EXPECT_HAS(message, path.string());
    EXPECT_HAS(message, "'fbm.octaves' = 100 is outside [1, 16]");
  }
}

TEST_F(PresetFile, MissingFileOrFolderNamesThePath) {
  const fs::path missing = folder() / "missing.json";
  try {
    (void)relief::load_preset(missing);
    ADD_FAILURE() << "accepted";
  } catch (const relief::Error& error) {
    EXPECT_HAS(std::string(error.what()), missing.string());
    EXPECT_HAS(std::string(error.what()), "does not exist");
  }
  try {
    (void)relief::load_preset(folder());
    ADD_FAILURE() << "accepted";
  } catch (const relief::Error& error) {
    EXPECT_HAS(std::string(error.what()), "is a folder");
  }
}

// A preset of 70,000 nested arrays overflowed the stack (describing the value for the message recursed
// once a level); the depth is now refused while the text is read.
TEST(Preset, DeepNestingIsRefusedWhileParsing) {
  const std::string arrays = "{\"layers\": " + std::string(70'000, '[') + std::string(70'000, ']') + "}";
  EXPECT_HAS(message_of_text(arrays),
             "preset nests arrays and objects 70001 levels deep, more than the limit of 64");
  std::string objects;
  for (int k = 0; k < 70'000; ++k) objects += "{\"a\": ";
  objects += "1" + std::string(70'000, '}');
  EXPECT_HAS(message_of_text(objects), "70000 levels deep, more than the limit of 64");
  // Just within the limit: read, and refused by the ordinary reader with a short description.
  const std::string within = "{\"layers\": " + std::string(63, '[') + std::string(63, ']') + "}";
  EXPECT_HAS(message_of_text(within), "preset key 'layers[0]' must be an object, not [[[[...]]]]");
}

TEST(Preset, DescriptionsOfDeepValuesStayShort) {
  json deep = 1;
  for (int k = 0; k < 60; ++k) deep = json::array({deep});
  const std::string message = message_of(json{{"name", deep}});
  EXPECT_HAS(message, "preset key 'name' must be a string, not [[[[...]]]]");
  json wide = json::array();
  for (int k = 0; k < 1000; ++k) wide.push_back(k);
  const std::string wide_message = message_of(json{{"name", wide}});
  EXPECT_HAS(wide_message, "not [0,1,2,");
  EXPECT_LT(wide_message.size(), 120u) << wide_message;
}

// A colour element beyond a double's range used to be reported as the wrong count of numbers.
TEST(Preset, ColourElementThatIsNotFiniteIsNamed) {
  const std::string message = message_of_text(R"({"materials": {"bark": {"light": [0.5, 1e309, 0.2]}}})");
  EXPECT_HAS(message, "preset key 'materials.bark.light[1]' = infinity is not a finite number");
  EXPECT_HAS(message, "(the file has 1e309 at line 1, column");
  EXPECT_HAS(message_of(json{{"materials", {{"wood", {{"dark", {0.5, "x", 0.2}}}}}}}),
             "'materials.wood.dark[1]' must be a number in [0, 1], not \"x\"");
  EXPECT_HAS(message_of(json{{"materials", {{"wood", {{"dark", {0.5, 2, 0.2}}}}}}}),
             "'materials.wood.dark[1]' = 2 is outside [0, 1]");
}

// An overflowing number inside an array used to be rebuilt after null placeholders, so the message named
// an earlier element ("layers[0] must be an object, not null").
TEST(Preset, OverflowInALaterArrayElementNamesThatElement) {
  const std::string message = message_of_text(R"({"layers": [{}, {"noise": {"gain": 1e999}}]})");
  EXPECT_HAS(message, "'layers[1].noise.gain' = infinity is outside");
}

TEST_F(PresetFile, NonRegularFilesAreRefusedBeforeReading) {
  for (const char* device : {"/dev/zero", "/dev/null"}) {
    try {
      (void)relief::load_preset(device);
      ADD_FAILURE() << "accepted " << device;
    } catch (const relief::Error& error) {
      EXPECT_HAS(std::string(error.what()),
                 "preset '" + std::string(device) + "' is a character device, not a regular file");
    }
  }
  const fs::path fifo = folder() / "preset.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    (void)relief::load_preset(fifo);  // must not wait for a writer
    ADD_FAILURE() << "accepted the FIFO";
  } catch (const relief::Error& error) {
    EXPECT_HAS(std::string(error.what()), "is a FIFO (named pipe), not a regular file");
  }
  const fs::path big = folder() / "big.json";
  fs::resize_file((write_text(big, "{}"), big), relief::max_text_input_bytes + 1);
  try {
    (void)relief::load_preset(big);
    ADD_FAILURE() << "accepted the big file";
  } catch (const relief::Error& error) {
    EXPECT_HAS(std::string(error.what()),
               "is 16777217 bytes, over the limit of 16777216 bytes (16 MiB) for a preset");
  }
}

TEST_F(PresetFile, SaveIntoAMissingFolderThrowsAndLeavesNothing) {
  const fs::path path = folder() / "no-such-folder" / "p.json";
  EXPECT_THROW(relief::save_preset(path, TerrainPreset{}), relief::Error);
  EXPECT_FALSE(fs::exists(path.parent_path()));
  EXPECT_TRUE(fs::is_empty(folder()));
}

TEST_F(PresetFile, SavingAnInvalidPresetThrowsAndLeavesTheOldFile) {
  const fs::path path = folder() / "p.json";
  relief::save_preset(path, TerrainPreset{});
  const std::string before = read_text(path);
  TerrainPreset invalid;
  invalid.terrain.layers[0].noise.octaves = 0;
  EXPECT_THROW(relief::save_preset(path, invalid), relief::Error);
  EXPECT_EQ(read_text(path), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder()), fs::directory_iterator()), 1);
}

TEST(Preset, EveryFloatReadsBackAsItself) {
  // The short decimal is a double nearest to the float's shortest text: it must still land on that float.
  std::uint32_t state = 12345u;
  for (int i = 0; i < 5000; ++i) {
    state = state * 1664525u + 1013904223u;
    TerrainPreset preset;
    preset.shading.ambient = static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    preset.terrain.layers[0].noise.amplitude = (static_cast<float>(state % 2000001u) - 1000000.0f) * 0.0999f;
    const TerrainPreset back = relief::preset_from_json(json::parse(relief::to_json(preset).dump()));
    ASSERT_EQ(back.shading.ambient, preset.shading.ambient) << i;
    ASSERT_EQ(back.terrain.layers[0].noise.amplitude, preset.terrain.layers[0].noise.amplitude) << i;
  }
}

// A version 1 file (one "fbm" object, as Relief 0.1 wrote them) loads as the one-layer terrain: the
// shipped alpine preset, upgraded to version 2, is the same terrain.
TEST(Preset, VersionOneFilesLoadAsTheOneLayerTerrain) {
  const fs::path source(RELIEF_SOURCE_DIR);
  const TerrainPreset old = relief::load_preset(source / "tests/data/preset-v1-alpine.json");
  const TerrainPreset current = relief::load_preset(source / "presets/alpine.json");
  EXPECT_EQ(json::parse(read_text(source / "tests/data/preset-v1-alpine.json")).at("version"), 1);
  ASSERT_EQ(old.terrain.layers.size(), 1u);
  EXPECT_EQ(old.terrain.layers[0].noise.amplitude, 950.0f);
  TerrainPreset described = old;
  described.name = current.name;  // both written into the upgraded file by hand
  described.description = current.description;
  expect_same(described, current);
  // Saved again, it is written in the current format with a "layers" list.
  const json upgraded = relief::to_json(old);
  EXPECT_EQ(upgraded.at("version"), TerrainPreset::format_version);
  EXPECT_FALSE(upgraded.contains("fbm"));
  EXPECT_EQ(upgraded.at("layers").size(), 1u);
}

TEST(Preset, LayersAreReadInOrderWithTheirShapesAndMasks) {
  const TerrainPreset preset = relief::parse_preset(R"({"version": 2, "layers": [
      {"noise": {"amplitude": 300}},
      {"noise": {"fractal": "ridged", "seed": 4}, "blend": "mask",
       "shape": {"terrace_step": 40, "clamp_low": 0},
       "mask": {"noise": {"amplitude": 0.5, "offset": 0.5}, "shape": {"power": 2}}},
      {"noise": {"noise": "simplex"}, "blend": "min", "shape": {"invert": true, "scale": 0.5}}]})");
  ASSERT_EQ(preset.terrain.layers.size(), 3u);
  const auto& layers = preset.terrain.layers;
  EXPECT_EQ(layers[0].noise.amplitude, 300.0f);
  EXPECT_EQ(layers[1].noise.fractal, relief::noise::Fractal::ridged);
  EXPECT_EQ(layers[1].blend, relief::noise::LayerBlend::mask);
  EXPECT_EQ(layers[1].shape.terrace_step, 40.0f);
  EXPECT_EQ(layers[1].shape.clamp_low, 0.0f);
  EXPECT_FALSE(layers[1].shape.clamp_high.has_value());
  EXPECT_EQ(layers[1].mask_noise.offset, 0.5f);
  EXPECT_EQ(layers[1].mask_shape.power, 2.0f);
  EXPECT_EQ(layers[2].blend, relief::noise::LayerBlend::min);
  EXPECT_TRUE(layers[2].shape.invert);
  EXPECT_EQ(layers[2].shape.scale, 0.5f);
  EXPECT_EQ(relief::preset_from_json(relief::to_json(preset)), preset);
}

TEST(Preset, BadLayersAreRefusedNamingTheirPath) {
  EXPECT_HAS(message_of_text(R"({"layers": {"noise": {}}})"), "'layers' must be an array");
  EXPECT_HAS(message_of_text(R"({"layers": []})"), "'layers' has 0 layers, outside [1, 8]");
  EXPECT_HAS(message_of_text(R"({"layers": [{},{},{},{},{},{},{},{},{}]})"), "9 layers, outside [1, 8]");
  EXPECT_HAS(message_of_text(R"({"layers": [{}, {"noise": {"octaves": 40}}]})"),
             "'layers[1].noise.octaves' = 40 is outside [1, 16]");
  EXPECT_HAS(message_of_text(R"({"layers": [{}, {"blend": "screen"}]})"),
             "'layers[1].blend': unknown blend 'screen'");
  EXPECT_HAS(message_of_text(R"({"layers": [{}, {"blend": "mask"}]})"), "'layers[1].mask' is missing");
  EXPECT_HAS(message_of_text(R"({"layers": [{}, {"mask": {}}]})"),
             "'layers[1].mask' is only used by blend 'mask'");
  EXPECT_HAS(message_of_text(R"({"layers": [{"shape": {"power": 0}}]})"),
             "'layers[0].shape.power' = 0 is outside");
  EXPECT_HAS(message_of_text(R"({"layers": [{"shape": {"clamp_low": 5, "clamp_high": 1}}]})"),
             "'layers[0].shape.clamp_low' = 5 is above clamp_high = 1");
  EXPECT_HAS(message_of_text(R"({"layers": [{"shape": {"terrace": 5}}]})"),
             "unknown preset key 'layers[0].shape.terrace'");
  EXPECT_HAS(message_of_text(R"({"layers": [{"colour": 5}]})"), "unknown preset key 'layers[0].colour'");
  EXPECT_HAS(message_of_text(R"({"fbm": {}, "layers": [{}]})"), "'fbm' and 'layers' are both given");
  EXPECT_HAS(
      message_of_text(
          R"({"layers": [{}, {"blend": "mask", "mask": {"noise": {"fractal": "derivative", "noise": "worley"}}}]})"),
      "layers[1]: mask: fractal derivative needs the gradient of its basis");
  EXPECT_HAS(message_of_text(R"({"layers": [{"noise": {"period": 4, "lacunarity": 2.5}}]})"),
             "layers[0]: period = 4 needs a whole lacunarity");
}

TEST(Preset, MaterialsAndTreesAreReadAndRoundTrip) {
  const TerrainPreset p = relief::parse_preset(
      R"({"materials": {"wood": {"ring_spacing": 0.01, "light": [0.9, 0.8, 0.7]}, "granite": {"crystal_size": 0.03}},
          "trees": {"density": 2.5, "spacing": 6, "boulders": 0, "seed": 9}})");
  EXPECT_EQ(p.materials.wood.ring_spacing, 0.01f);
  EXPECT_EQ(p.materials.wood.light[1], 0.8f);
  EXPECT_EQ(p.materials.wood.dark, TerrainPreset{}.materials.wood.dark);
  EXPECT_EQ(p.materials.granite.crystal_size, 0.03f);
  EXPECT_EQ(p.materials.marble, TerrainPreset{}.materials.marble);
  EXPECT_EQ(p.trees.density, 2.5f);
  EXPECT_EQ(p.trees.spacing, 6.0f);
  EXPECT_EQ(p.trees.boulders, 0.0f);
  EXPECT_EQ(p.trees.seed, 9u);
  EXPECT_EQ(relief::preset_from_json(relief::to_json(p)), p);
  EXPECT_HAS(message_of_text(R"({"materials": {"wood": {"light": [1, 0]}}})"),
             "'materials.wood.light' must be three numbers");
  EXPECT_HAS(message_of_text(R"({"materials": {"marble": {"dark": [0, 2, 0]}}})"),
             "'materials.marble.dark[1]' = 2 is outside [0, 1]");
  EXPECT_HAS(message_of_text(R"({"materials": {"granite": {"crystal_size": 0}}})"),
             "'materials.granite.crystal_size' = 0 is outside");
  EXPECT_HAS(message_of_text(R"({"materials": {"oak": {}}})"), "unknown preset key 'materials.oak'");
  EXPECT_HAS(message_of_text(R"({"trees": {"spacing": 0.1}})"),
             "'trees.spacing' = 0.1 is outside [0.5, 1000]");
  EXPECT_HAS(message_of_text(R"({"trees": {"density": -1}})"), "'trees.density' = -1 is outside [0, 20]");
}

// Stages (format 3): every key, type and range comes from the stage's parameter description, and a
// preset with stages reads back as it was written.
TEST(Preset, StagesRoundTripWithTheirParameters) {
  TerrainPreset preset;
  relief::terrain::Stage stage(relief::terrain::find_stage_kind("stream_power"));
  stage.values.set("erodibility", 3.5e-5, "");
  stage.values.set("steps", 40, "");
  stage.values.set("uplift_from_terrain", 0, "");
  preset.stages = {stage, relief::terrain::Stage(relief::terrain::find_stage_kind("stream_power"))};
  const json written = relief::to_json(preset);
  EXPECT_EQ(written.at("stages").at(0).at("kind"), "stream_power");
  EXPECT_EQ(written.at("stages").at(0).at("steps"), 40);
  EXPECT_EQ(written.at("stages").at(0).at("uplift_from_terrain"), false);
  const TerrainPreset read = relief::preset_from_json(written);
  EXPECT_TRUE(read == preset);
  EXPECT_EQ(read.stages.at(0).values["erodibility"], 3.5e-5);
  // Keys left out keep the description's defaults; older files have no stages at all.
  json sparse = written;
  sparse["stages"] = json::array({{{"kind", "stream_power"}}});
  EXPECT_EQ(relief::preset_from_json(sparse).stages.at(0).values["erodibility"],
            relief::find_parameter(relief::terrain::find_stage_kind("stream_power").parameters, "erodibility")
                ->default_value);
  json version_2 = relief::to_json(TerrainPreset{});
  version_2["version"] = 2;
  version_2.erase("stages");
  EXPECT_TRUE(relief::preset_from_json(version_2).stages.empty());
}

TEST(Preset, BadStagesAreRefusedNamingTheKeyAndRange) {
  auto with_stage = [](const json& stage) {
    json document = relief::to_json(TerrainPreset{});
    document["stages"] = json::array({stage});
    return document;
  };
  EXPECT_HAS(message_of(with_stage({{"kind", "glaciers"}})),
             "preset key 'stages[0].kind': unknown stage kind 'glaciers' (known: stream_power");
  EXPECT_HAS(message_of(with_stage({{"steps", 3}})), "'stages[0].kind' is missing");
  EXPECT_HAS(message_of(with_stage({{"kind", "stream_power"}, {"erodibility", 0.5}})),
             "'stages[0].erodibility' = 0.5 is outside [1e-09, 0.01] m^(1-2m)/yr");
  EXPECT_HAS(message_of(with_stage({{"kind", "stream_power"}, {"steps", 2.5}})),
             "'stages[0].steps' must be an integer");
  EXPECT_HAS(message_of(with_stage({{"kind", "stream_power"}, {"diffusion", "a lot"}})),
             "'stages[0].diffusion' must be a number");
  EXPECT_HAS(
      message_of(with_stage({{"kind", "stream_power"}, {"rainfall", 1}})),
      "unknown preset key 'stages[0].rainfall' (known here: kind, steps, levels, finest_steps, time_step");
  EXPECT_HAS(message_of(with_stage(json::array())), "'stages[0]' must be an object");
  json many = relief::to_json(TerrainPreset{});
  many["stages"] = json::array();
  for (int i = 0; i < 33; ++i) many["stages"].push_back({{"kind", "stream_power"}});
  EXPECT_HAS(message_of(many), "more than 32 stages");
}
