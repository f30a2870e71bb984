// End-to-end tests of the `relief` command (the fixture: tests/support/cli_fixture.hpp). Topics with files
// of their own: test_cli_inputs.cpp (hostile input), test_cli_outputs.cpp (destinations and write failures),
// test_cli_exports.cpp (height-map exports).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "../support/cli_fixture.hpp"
#include "relief/core/grid.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/io/png.hpp"
#include "relief/noise/fbm.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/noise/permutation.hpp"
#include "relief/noise/planet.hpp"
#include "relief/render/planet_terrain.hpp"

namespace fs = std::filesystem;

namespace {
using namespace relief_cli_test;
// --- help and subcommand selection -------------------------------------------------------------------

TEST_F(Cli, HelpExitsZeroAndListsSubcommands) {
  const Result result = relief({"--help"});
  EXPECT_EQ(result.exit_code, 0) << result;
  for (const char* command : {"render", "heightmap", "sample", "bench", "view"}) {
    EXPECT_NE(result.out.find(command), std::string::npos) << command << "\n" << result;
  }
  EXPECT_TRUE(files_in(work()).empty());
}

TEST_F(Cli, RenderHelpExitsZeroAndListsOptions) {
  const Result result = relief({"render", "--help"});
  EXPECT_EQ(result.exit_code, 0) << result;
  for (const char* option : {"--out", "--width", "--height", "--samples", "--preset", "--seed"}) {
    EXPECT_NE(result.out.find(option), std::string::npos) << option << "\n" << result;
  }
}

TEST_F(Cli, NoSubcommandFails) {
  expect_refused(relief({}), {"subcommand is required"});
}

TEST_F(Cli, UnknownSubcommandIsNamed) {
  expect_refused(relief({"rendr", "--out", in_work("x.png")}), {"unknown subcommand 'rendr'", "render"});
}

TEST_F(Cli, UnknownOptionBeforeSubcommandIsNamed) {
  expect_refused(relief({"--bogus-option"}), {"unknown option '--bogus-option'"});
}

TEST_F(Cli, UnknownOptionIsNamed) {
  expect_refused(relief({"heightmap", "--out", in_work("h.png"), "--bogus-option", "3"}), {"--bogus-option"});
}

// Mistakes CLI11 finds read like the command's own refusals: "relief: error:" first, exit 2 (a usage
// error) whatever the kind, and --help still exits 0.
TEST_F(Cli, ParseErrorsSayReliefErrorAndExitTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"heightmap", "--out", in_work("h.png"), "--bogus-option", "3"},
        std::vector<std::string>{"heightmap", "--size"}, std::vector<std::string>{"rendr"},
        std::vector<std::string>{}, std::vector<std::string>{"render", "--width", "12", "13"}}) {
    const Result result = relief(args);
    EXPECT_EQ(result.exit_code, 2) << result;
    EXPECT_EQ(result.err.rfind("relief: error: ", 0), 0u) << result;
    EXPECT_EQ(result.out, "") << result;
  }
  const Result help = relief({"heightmap", "--help"});
  EXPECT_EQ(help.exit_code, 0) << help;
  EXPECT_NE(help.out.find("--size"), std::string::npos);
}

// --- render ------------------------------------------------------------------------------------------

TEST_F(Cli, RenderWritesNonBlankPngOfRequestedSize) {
  const std::string out = in_work("terrain.png");
  const Result result = relief(render_args(out));
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(result.out, out + "\n");
  EXPECT_EQ(files_in(work()), std::set<std::string>{"terrain.png"});
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(out);
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 90);
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      colours.insert(std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3]);
    }
  }
  // Sky, water, sand, grass and rock shaded by a sun: far more than a handful of colours.
  EXPECT_GT(colours.size(), 50u);
}

TEST_F(Cli, RenderRefusesOutputNotEndingInPng) {
  expect_refused(relief(render_args(in_work("terrain.jpg"))), {"terrain.jpg", ".png"});
}

TEST_F(Cli, RenderRefusesMissingFolder) {
  expect_refused(relief(render_args(in_work("missing/terrain.png"))), {"output folder", in_work("missing")});
}

TEST_F(Cli, RenderRefusesZeroSamples) {
  std::vector<std::string> args = render_args(in_work("terrain.png"));
  args.insert(args.end(), {"--samples", "0"});
  expect_refused(relief(args), {"--samples 0"});
}

// Mesa can be told to offer an older OpenGL; the error must say which version was found. The
// surfaceless platform is Mesa's, so the override applies on GPU machines too.
TEST_F(Cli, OlderOpenGlIsRefusedNamingTheVersionFound) {
  ::setenv("MESA_GL_VERSION_OVERRIDE", "4.1", 1);
  ::setenv("RELIEF_EGL_PLATFORM", "surfaceless", 1);
  const Result result = relief(render_args(in_work("terrain.png")));
  ::unsetenv("MESA_GL_VERSION_OVERRIDE");
  ::unsetenv("RELIEF_EGL_PLATFORM");
  expect_refused(result, {"OpenGL 4.5 core is required", "4.1"});
}

TEST_F(Cli, RenderRefusesZeroWidth) {
  std::vector<std::string> args = {"render",   "--out", in_work("terrain.png"), "--width", "0",
                                   "--height", "90"};
  expect_refused(relief(args), {"--width 0"});
}

TEST_F(Cli, RenderRefusesHugeHeight) {
  std::vector<std::string> args = {"render",   "--out", in_work("terrain.png"), "--width", "16",
                                   "--height", "100000"};
  expect_refused(relief(args), {"--height 100000"});
}

TEST_F(Cli, RenderRefusesBadHeightmapSize) {
  std::vector<std::string> args = {"render", "--out", in_work("terrain.png"), "--heightmap-size", "1"};
  expect_refused(relief(args), {"heightmap_size", "= 1 "});
}

TEST_F(Cli, RenderRefusesBadLevelOfDetail) {
  expect_refused(relief({"render", "--out", in_work("t.png"), "--lod", "quadtree"}),
                 {"--lod", "quadtree", "grid, tess"});
  expect_refused(relief({"render", "--out", in_work("t.png"), "--lod", "tess", "--target-edge-px", "0"}),
                 {"target_edge_px", "= 0 "});
  expect_refused(relief({"render", "--out", in_work("t.png"), "--patches", "1000"}), {"patches", "= 1000 "});
}

TEST_F(Cli, RenderDrawsTessellatedTerrain) {
  const std::string out = in_work("tess.png");
  const Result result = relief({"render", "--out", out, "--lod", "tess", "--width", "160", "--height", "90",
                                "--heightmap-size", "128", "--show-levels", "--samples", "1"});
  ASSERT_EQ(result.exit_code, 0) << result;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(out);
  EXPECT_EQ(image.width, 160);
}

// Where tessellation is missing, --lod tess draws the grid and says so (RELIEF_NO_TESSELLATION=1 makes
// the renderer see no tessellation support).
TEST_F(Cli, RenderFallsBackToTheGridWithoutTessellation) {
  const std::string out = in_work("fallback.png");
  ::setenv("RELIEF_NO_TESSELLATION", "1", 1);
  const Result result =
      relief({"render", "--lod", "tess", "--width", "64", "--height", "36", "--heightmap-size", "64",
              "--grid-size", "64", "--samples", "1", "--out", out});
  ::unsetenv("RELIEF_NO_TESSELLATION");
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_NE(result.err.find("tessellation is not available here: drawing the terrain as a grid"),
            std::string::npos)
      << result;
  EXPECT_TRUE(fs::is_regular_file(out));
}

TEST_F(Cli, RenderDrawsTheEndlessTerrainAnywhere) {
  const std::string out = in_work("far.png");
  const Result result =
      relief({"render", "--infinite", "--camera-pos", "1000000,800,-1000000", "--look-at",
              "1000400,500,-1000900", "--width", "160", "--height", "90", "--samples", "1", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(out);
  EXPECT_EQ(image.height, 90);
}

TEST_F(Cli, RenderRefusesBadEndlessCameras) {
  expect_refused(relief({"render", "--infinite", "--camera-pos", "1,2", "--out", in_work("t.png")}),
                 {"--camera-pos", "'1,2'", "X,Y,Z"});
  expect_refused(relief({"render", "--infinite", "--camera-pos", "0,nan,0", "--out", in_work("t.png")}),
                 {"--camera-pos", "0,nan,0"});
  expect_refused(relief({"render", "--infinite", "--camera-pos", "5,5,5", "--look-at", "5,5,5", "--out",
                         in_work("t.png")}),
                 {"same place"});
  expect_refused(relief({"render", "--camera-pos", "5,5,5", "--out", in_work("t.png")}), {"--look-at"});
}

// --- heightmap ---------------------------------------------------------------------------------------

TEST_F(Cli, HeightmapWritesEveryFormatWithSidecar) {
  for (const std::string extension : {".png", ".r16", ".raw", ".pfm", ".tif"}) {
    SCOPED_TRACE(extension);
    const std::string out = in_work("terrain" + extension);
    const Result result =
        relief({"heightmap", "--size", "64", "--seed", "7", "--octaves", "5", "--out", out});
    ASSERT_EQ(result.exit_code, 0) << result;
    EXPECT_NE(result.out.find(out + " ("), std::string::npos) << result;
    EXPECT_NE(result.out.find(out + ".json"), std::string::npos) << result;
    ASSERT_TRUE(fs::is_regular_file(out));
    ASSERT_TRUE(fs::is_regular_file(out + ".json"));

    const nlohmann::json sidecar = nlohmann::json::parse(read_text(out + ".json"));
    EXPECT_EQ(sidecar.at("width"), 64);
    EXPECT_EQ(sidecar.at("height"), 64);
    const double min = sidecar.at("min_height").get<double>();
    const double max = sidecar.at("max_height").get<double>();
    EXPECT_LT(min, max);
    const nlohmann::json& fbm = sidecar.at("parameters").at("layers").at(0).at("noise");
    EXPECT_EQ(fbm.at("seed"), 7);
    EXPECT_EQ(fbm.at("octaves"), 5);
    EXPECT_EQ(fbm.at("noise"), "perlin");
    EXPECT_EQ(fbm.at("gain").get<double>(), 0.5);
    EXPECT_EQ(fbm.at("lacunarity").get<double>(), 2.0);
    EXPECT_EQ(fbm.at("amplitude").get<double>(), 450.0);
    EXPECT_EQ(sidecar.at("parameters").at("heightmap_size"), 64);

    const relief::HeightField field = relief::io::read_heightmap(out);
    EXPECT_EQ(field.width(), 64);
    EXPECT_EQ(field.height(), 64);
    const auto [low, high] = std::minmax_element(field.values().begin(), field.values().end());
    const double tolerance = 1e-4 * (max - min);  // the 16-bit formats restore heights to 1/65535 of the span
    EXPECT_NEAR(*low, min, tolerance);
    EXPECT_NEAR(*high, max, tolerance);
  }
  EXPECT_EQ(files_in(work()).size(), 10u);
}

TEST_F(Cli, HeightmapWindowGoesToSidecar) {
  const std::string out = in_work("tile.pfm");
  const Result result =
      relief({"heightmap", "--size", "32", "--origin", "1000.5,-250", "--extent", "512", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result;
  const nlohmann::json window = nlohmann::json::parse(read_text(out + ".json")).at("parameters").at("window");
  EXPECT_EQ(window.at("origin_x").get<double>(), 1000.5);
  EXPECT_EQ(window.at("origin_z").get<double>(), -250.0);
  EXPECT_EQ(window.at("extent").get<double>(), 512.0);

  // The window moves the data: the same size over the default window gives other heights.
  const std::string default_window = in_work("default.pfm");
  ASSERT_EQ(relief({"heightmap", "--size", "32", "--out", default_window}).exit_code, 0);
  EXPECT_NE(heights_of(out), heights_of(default_window));
}

// --path: the CPU path writes the C++ reference's floats exactly, the GPU path agrees with them within
// its tolerance, auto takes one of the two and says which (and why) in the sidecar.
TEST_F(Cli, HeightmapPathsAgreeAndTheSidecarSaysWhichRan) {
  const std::vector<std::string> window = {"--size", "97", "--origin", "-3000.5,12000", "--extent", "2500"};
  std::map<std::string, std::vector<float>> heights;
  std::map<std::string, nlohmann::json> generators;
  for (const std::string path : {"cpu", "gpu", "auto"}) {
    const std::string out = in_work(path + ".pfm");
    std::vector<std::string> args = {"heightmap", "--path", path, "--out", out};
    args.insert(args.end(), window.begin(), window.end());
    const Result result = relief(args);
    ASSERT_EQ(result.exit_code, 0) << result;
    heights[path] = heights_of(out);
    generators[path] = nlohmann::json::parse(read_text(out + ".json")).at("parameters").at("generator");
  }
  EXPECT_EQ(generators["cpu"].at("path"), "cpu");
  EXPECT_EQ(generators["cpu"].at("chosen_by"), "--path cpu");
  EXPECT_FALSE(generators["cpu"].at("simd_target").get<std::string>().empty());
  EXPECT_EQ(generators["gpu"].at("path"), "gpu");
  EXPECT_FALSE(generators["gpu"].at("renderer").get<std::string>().empty());
  const std::string chosen = generators["auto"].at("path");
  EXPECT_EQ(generators["auto"].at("chosen_by").get<std::string>().rfind("auto: ", 0), 0u)
      << generators["auto"];
  EXPECT_EQ(heights["auto"], heights[chosen]);

  const relief::noise::WorldWindow world{-3000.5, 12000.0, 2500.0f};
  const relief::HeightField reference = relief::noise::generate_heightmap_cpu(
      relief::noise::FbmParams{}, world, 97, {relief::noise::CpuKernel::reference, 1});
  ASSERT_EQ(heights["cpu"].size(), reference.size());
  for (std::size_t k = 0; k < reference.size(); ++k) {
    ASSERT_EQ(heights["cpu"][k], reference.values()[k]) << "sample " << k;
    ASSERT_NEAR(heights["gpu"][k], reference.values()[k], 1e-4 * relief::noise::FbmParams{}.amplitude)
        << "sample " << k;
  }
}

// The CPU path makes no GL context: a headless platform that cannot exist stops only the GPU path.
TEST_F(Cli, HeightmapCpuPathNeedsNoGl) {
  ::setenv("RELIEF_EGL_PLATFORM", "none-such", 1);
  const Result cpu = relief({"heightmap", "--size", "33", "--path", "cpu", "--out", in_work("c.png")});
  EXPECT_EQ(cpu.exit_code, 0) << cpu;
  EXPECT_EQ(files_in(work()).size(), 2u);  // the map and its sidecar
  for (const auto& file : files_in(work())) fs::remove(fs::path(work()) / file);
  const Result gpu = relief({"heightmap", "--size", "33", "--path", "gpu", "--out", in_work("g.png")});
  ::unsetenv("RELIEF_EGL_PLATFORM");
  expect_refused(gpu, {"RELIEF_EGL_PLATFORM", "none-such"});
  expect_refused(relief({"heightmap", "--path", "fpga", "--out", in_work("f.png")}), {"--path", "fpga"});
  expect_refused(relief({"heightmap", "--planet", "--path", "gpu", "--out", in_work("p.png")}),
                 {"--path gpu", "--planet"});
}

// The planet export: an equirectangular 2:1 map of the whole sphere (or one cube face), its projection
// written into the sidecar.
TEST_F(Cli, HeightmapExportsThePlanet) {
  const std::string out = in_work("planet.exr");
  const Result result = relief({"heightmap", "--planet", "--radius", "100000", "--size", "32", "--noise",
                                "simplex", "--frequency", "0.00005", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_NE(result.out.find("64x32"), std::string::npos) << result;
  const nlohmann::json sidecar = nlohmann::json::parse(read_text(out + ".json"));
  EXPECT_EQ(sidecar.at("width"), 64);
  EXPECT_EQ(sidecar.at("height"), 32);
  EXPECT_EQ(sidecar.at("parameters").at("projection").at("kind"), "equirectangular");
  EXPECT_EQ(sidecar.at("parameters").at("planet").at("radius_m").get<double>(), 100000.0);
  // The file holds the CPU reference's map exactly: the built-in planet terrain (no --preset), its first
  // layer changed by the options.
  relief::noise::PlanetParams planet;
  planet.radius = 100000.0;
  planet.terrain = relief::render::default_planet_terrain();
  planet.terrain.layers[0].noise.basis = relief::noise::Basis::simplex;
  planet.terrain.layers[0].noise.frequency = 0.00005f;
  const relief::HeightField expected = relief::noise::planet_equirectangular(planet, 32);
  const relief::HeightField written = relief::io::read_heightmap(out);
  ASSERT_EQ(written.width(), 64);
  EXPECT_TRUE(std::equal(written.values().begin(), written.values().end(), expected.values().begin()));
  const std::string face = in_work("face.tif");
  ASSERT_EQ(relief({"heightmap", "--planet", "--face", "2", "--size", "17", "--out", face}).exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(read_text(face + ".json")).at("parameters").at("projection").at("face"), 2);
}

// --geo stands the camera over a latitude/longitude at an altitude above the ground: looking at the
// horizon from 50 m, the top row is sky and the bottom row ground.
TEST_F(Cli, RenderPlacesThePlanetCameraByLatitudeLongitudeAndAltitude) {
  const std::string out = in_work("geo.png");
  const Result result =
      relief({"render", "--planet", "--radius", "200000", "--geo", "10,40,50", "--yaw", "90", "--pitch", "5",
              "--samples", "1", "--width", "96", "--height", "54", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result;
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(out);
  const std::uint8_t* sky = image.pixel(48, 1);
  const std::uint8_t* ground = image.pixel(48, 52);
  EXPECT_GT(int(sky[2]), int(sky[0]) + 20) << "the top row is not sky";
  EXPECT_LT(int(ground[2]), int(sky[2]) - 20) << "the bottom row is not ground";
  expect_refused(relief({"render", "--planet", "--geo", "91,0,10", "--out", in_work("x.png")}),
                 {"latitude 91", "[-90, 90]"}, {"geo.png"});
  expect_refused(relief({"render", "--planet", "--geo", "0,190,10", "--out", in_work("x.png")}),
                 {"longitude 190", "[-180, 180]"}, {"geo.png"});
  expect_refused(relief({"render", "--planet", "--geo", "0,0,0.1", "--out", in_work("x.png")}),
                 {"altitude 0.1", "0.5 m"}, {"geo.png"});
  expect_refused(
      relief({"render", "--planet", "--geo", "0,0,10", "--pitch", "-30", "--out", in_work("x.png")}),
      {"--pitch -30", "[-20, 90]"}, {"geo.png"});
  expect_refused(relief({"render", "--planet", "--geo", "0,0", "--out", in_work("x.png")}), {"--geo '0,0'"},
                 {"geo.png"});
  expect_refused(
      relief({"render", "--planet", "--geo", "0,0,10", "--camera-pos", "0,0,1e7", "--out", in_work("x.png")}),
      {"--geo", "--camera-pos"}, {"geo.png"});
}

// relief lsystem: the derived string, an OBJ with its materials, a picture; bad input refused by name.
TEST_F(Cli, LsystemPrintsExportsAndRendersAPlant) {
  const std::string algae = in_work("algae.lsys");
  {
    std::ofstream out(algae);
    out << "axiom: A\nrule: A -> AB\nrule: B -> A\n";
  }
  Result result = relief({"lsystem", "--grammar", algae, "--iterations", "5", "--print"});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(result.out, "ABAABABAABAAB\n");
  const std::string species = std::string(RELIEF_SOURCE_DIR) + "/species/hazel.lsys";
  const std::string obj = in_work("hazel.obj"), png = in_work("hazel.png");
  result = relief({"lsystem", "--grammar", species, "--iterations", "3", "--out", obj, "--render", png,
                   "--width", "64", "--height", "80"});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(files_in(work()), (std::set<std::string>{"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"}));
  const std::string text = read_text(obj);
  EXPECT_NE(text.find("mtllib hazel.mtl"), std::string::npos);
  EXPECT_NE(text.find("o bark"), std::string::npos);
  EXPECT_NE(text.find("o leaves"), std::string::npos);
  EXPECT_NE(text.find("\nf 1/1/1 "), std::string::npos);
  EXPECT_NE(read_text(in_work("hazel.mtl")).find("newmtl leaves"), std::string::npos);
  const relief::ImageRgba8 image = relief::io::read_png_rgba8(png);
  EXPECT_EQ(image.width, 64);
  int plant = 0;  // pixels that are not the plain sky
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) plant += image.pixel(x, y)[2] < 200;
  EXPECT_GT(plant, 200);

  expect_refused(relief({"lsystem", "--grammar", in_work("missing.lsys"), "--print"}), {"missing.lsys"},
                 {"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"});
  expect_refused(relief({"lsystem", "--grammar", algae, "--iterations", "70", "--print"}),
                 {"iterations 70", "[0, 64]"}, {"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"});
  expect_refused(relief({"lsystem", "--grammar", algae, "--out", in_work("tree.stl")}), {"tree.stl", ".obj"},
                 {"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"});
  expect_refused(relief({"lsystem", "--grammar", algae}), {"--print", "--out", "--render"},
                 {"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"});
  expect_refused(relief({"lsystem", "--grammar", algae, "--out", (work() / "no/such/tree.obj").string()}),
                 {"no/such"}, {"algae.lsys", "hazel.obj", "hazel.mtl", "hazel.png"});
}

// --trees over the window and over the endless terrain; refused with --planet; --scene materials.
TEST_F(Cli, RenderGrowsTreesAndShowsMaterials) {
  const std::string species = std::string(RELIEF_SOURCE_DIR) + "/species";
  Result result =
      relief({"render", "--trees", "--species", species, "--heightmap-size", "257", "--grid-size", "257",
              "--samples", "1", "--width", "96", "--height", "54", "--out", in_work("window.png")});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_NE(result.err.find("trees of 5 species"), std::string::npos) << result;
  result = relief({"render", "--infinite", "--trees", "--species", species, "--camera-pos", "0,300,0",
                   "--look-at", "300,200,-300", "--samples", "1", "--width", "96", "--height", "54", "--out",
                   in_work("endless.png")});
  ASSERT_EQ(result.exit_code, 0) << result;
  // Both worlds report what they planted through the one path: some trees, of every species.
  EXPECT_NE(result.err.find("trees of 5 species"), std::string::npos) << result;
  EXPECT_NE(result.err.rfind("0 trees", 0), 0u) << result;
  result = relief({"render", "--scene", "materials", "--samples", "1", "--width", "96", "--height", "54",
                   "--out", in_work("materials.png")});
  ASSERT_EQ(result.exit_code, 0) << result;
  const std::set<std::string> made = {"window.png", "endless.png", "materials.png"};
  EXPECT_EQ(files_in(work()), made);
  expect_refused(relief({"render", "--planet", "--trees", "--out", in_work("p.png")}),
                 {"--trees", "--planet"}, made);
  expect_refused(relief({"render", "--trees", "--species", in_work("none"), "--out", in_work("p.png")}),
                 {"species folder", "none"}, made);
  expect_refused(relief({"render", "--trees", "--tree-density", "50", "--out", in_work("p.png")}),
                 {"--tree-density 50", "[0, 20]"}, made);
  expect_refused(relief({"render", "--scene", "materials", "--trees", "--out", in_work("p.png")}),
                 {"--scene"}, made);
}

TEST_F(Cli, HeightmapRefusesBadPlanetOptions) {
  expect_refused(relief({"heightmap", "--planet", "--face", "6", "--out", in_work("p.pfm")}),
                 {"--face 6", "[0, 5]"});
  expect_refused(relief({"heightmap", "--face", "1", "--out", in_work("p.pfm")}), {"--face", "--planet"});
  expect_refused(relief({"heightmap", "--planet", "--radius", "0", "--out", in_work("p.pfm")}),
                 {"radius 0", "[1, 1e8]"});
  expect_refused(relief({"heightmap", "--planet", "--extent", "100", "--out", in_work("p.pfm")}),
                 {"--extent", "--planet"});
  expect_refused(relief({"heightmap", "--planet", "--size", "9000", "--out", in_work("p.pfm")}),
                 {"9000", "16384"});
}

TEST_F(Cli, HeightmapIsDeterministicPerSeed) {
  fs::create_directories(work() / "a");
  fs::create_directories(work() / "b");
  const std::string a = in_work("a/terrain.tif"), b = in_work("b/terrain.tif"), c = in_work("c.tif");
  ASSERT_EQ(relief({"heightmap", "--size", "64", "--seed", "42", "--out", a}).exit_code, 0);
  ASSERT_EQ(relief({"heightmap", "--size", "64", "--seed", "42", "--out", b}).exit_code, 0);
  ASSERT_EQ(relief({"heightmap", "--size", "64", "--seed", "43", "--out", c}).exit_code, 0);
  EXPECT_EQ(read_text(a), read_text(b));
  EXPECT_EQ(read_text(a + ".json"), read_text(b + ".json"));
  EXPECT_NE(heights_of(a), heights_of(c));
}

TEST_F(Cli, HeightmapRefusesUnsupportedExtension) {
  expect_refused(relief({"heightmap", "--size", "64", "--out", in_work("terrain.jpg")}),
                 {"'.jpg'", ".png", ".tif"});
}

TEST_F(Cli, HeightmapRefusesMissingFolder) {
  expect_refused(relief({"heightmap", "--size", "64", "--out", in_work("missing/terrain.png")}),
                 {"output folder", "'" + in_work("missing") + "'", "does not exist"});
}

TEST_F(Cli, HeightmapRefusesSizeZero) {
  expect_refused(relief({"heightmap", "--size", "0", "--out", in_work("terrain.png")}),
                 {"size 0 ", "[2, 16384]"});
}

TEST_F(Cli, HeightmapRefusesSizeTooLarge) {
  expect_refused(relief({"heightmap", "--size", "100000", "--out", in_work("terrain.png")}),
                 {"size 100000 ", "[2, 16384]"});
}

TEST_F(Cli, HeightmapRefusesBadOrigin) {
  expect_refused(relief({"heightmap", "--size", "64", "--origin", "1,abc", "--out", in_work("terrain.png")}),
                 {"--origin", "'1,abc'"});
}

TEST_F(Cli, HeightmapRefusesOriginWithoutComma) {
  expect_refused(relief({"heightmap", "--size", "64", "--origin", "12", "--out", in_work("terrain.png")}),
                 {"--origin", "'12'"});
}

TEST_F(Cli, HeightmapRefusesZeroExtent) {
  expect_refused(relief({"heightmap", "--size", "64", "--extent", "0", "--out", in_work("terrain.png")}),
                 {"extent 0"});
}

TEST_F(Cli, HeightmapRefusesOutputThatIsAFolder) {
  fs::create_directories(work() / "taken.png");
  expect_refused(relief({"heightmap", "--size", "64", "--out", in_work("taken.png")}), {in_work("taken.png")},
                 {"taken.png"});
}

// --- bad generation options, for every generating subcommand -------------------------------------------

struct BadGeneration {
  std::string name;
  std::vector<std::string> args;       // "{dir}" is replaced by the work folder
  std::vector<std::string> fragments;  // each must appear in stderr
  std::string preset;                  // written to {dir}/preset.json when not empty
};

// Names the case instead of dumping the struct's bytes in test listings.
void PrintTo(const BadGeneration& bad, std::ostream* out) {
  *out << bad.name;
}

std::string substitute(std::string text, const std::string& dir) {
  for (auto at = text.find("{dir}"); at != std::string::npos; at = text.find("{dir}"))
    text.replace(at, 5, dir);
  return text;
}

class CliBadGeneration : public Cli,
                         public ::testing::WithParamInterface<std::tuple<std::string, BadGeneration>> {};

TEST_P(CliBadGeneration, FailsNamingTheValueAndLeavesNothing) {
  const auto& [command, bad] = GetParam();
  std::set<std::string> own_files;
  if (!bad.preset.empty()) {
    write_text(work() / "preset.json", bad.preset);
    own_files.insert("preset.json");
  }
  std::vector<std::string> args;
  std::string input;
  if (command == "heightmap") {
    args = {"heightmap", "--size", "64", "--out", in_work("terrain.png")};
  } else if (command == "render") {
    args = render_args(in_work("terrain.png"));
  } else {
    args = {"sample"};
    input = "1 2\n3 4 5\n";
  }
  for (const std::string& arg : bad.args) args.push_back(substitute(arg, work().string()));
  std::vector<std::string> fragments;
  for (const std::string& fragment : bad.fragments)
    fragments.push_back(substitute(fragment, work().string()));
  expect_refused(relief(args, input), fragments, own_files);
}

const BadGeneration bad_generations[] = {
    {"OctavesZero", {"--octaves", "0"}, {"octaves = 0 ", "[1, 16]"}, ""},
    {"OctavesHundred", {"--octaves", "100"}, {"octaves = 100 ", "[1, 16]"}, ""},
    {"OctavesNotANumber", {"--octaves", "many"}, {"--octaves", "many"}, ""},
    {"PeriodWithFractionalLacunarity",
     {"--period", "4", "--lacunarity", "2.1"},
     {"period = 4", "whole lacunarity", "2.1"},
     ""},
    {"PeriodOfSimplex", {"--period", "4", "--noise", "simplex"}, {"period = 4", "simplex"}, ""},
    {"DerivativeOfWorley", {"--fractal", "derivative", "--noise", "worley"}, {"derivative", "worley"}, ""},
    {"GainTwo", {"--gain", "2"}, {"gain = 2"}, ""},
    {"LacunarityNan", {"--lacunarity", "nan"}, {"--lacunarity: 'nan' is not a finite number"}, ""},
    {"LacunarityInfinite", {"--lacunarity", "inf"}, {"--lacunarity: 'inf' is not a finite number"}, ""},
    {"FrequencyNegative", {"--frequency", "-1"}, {"frequency = -1"}, ""},
    {"SeedNegative", {"--seed", "-1"}, {"--seed", "-1"}, ""},
    {"SeedTooLarge", {"--seed", "4294967296"}, {"--seed", "4294967296"}, ""},
    {"UnknownNoise", {"--noise", "gabor"}, {"'gabor'", "perlin, value, simplex, worley"}, ""},
    {"UnknownWorleyDistance",
     {"--noise", "worley", "--worley-distance", "taxicab"},
     {"'taxicab'", "chebyshev"},
     ""},
    {"JitterOutOfRange", {"--jitter", "1.5"}, {"jitter = 1.5", "[0, 1]"}, ""},
    {"PresetUnknownKey",
     {"--preset", "{dir}/preset.json"},
     {"{dir}/preset.json", "unknown preset key 'fbm.roughness'"},
     R"({"fbm": {"seed": 3, "roughness": 0.5}})"},
    {"PresetWrongType",
     {"--preset", "{dir}/preset.json"},
     {"{dir}/preset.json", "'fbm.seed'", "must be an integer", "\"three\""},
     R"({"fbm": {"seed": "three"}})"},
    {"PresetOutOfRange",
     {"--preset", "{dir}/preset.json"},
     {"{dir}/preset.json", "'camera.fov_deg' = 200", "[5, 150]"},
     R"({"camera": {"fov_deg": 200}})"},
    {"PresetMalformed",
     {"--preset", "{dir}/preset.json"},
     {"malformed preset", "{dir}/preset.json", "line 3, column"},
     "{\n  \"fbm\": {\n    \"seed\": 3,,\n  }\n}\n"},
    {"PresetMissing", {"--preset", "{dir}/nothere.json"}, {"{dir}/nothere.json"}, ""},
};

INSTANTIATE_TEST_SUITE_P(Each, CliBadGeneration,
                         ::testing::Combine(::testing::Values("heightmap", "render", "sample"),
                                            ::testing::ValuesIn(bad_generations)),
                         [](const auto& test) {
                           return std::get<0>(test.param) + "_" + std::get<1>(test.param).name;
                         });

// --- presets -----------------------------------------------------------------------------------------

TEST_F(Cli, PresetChangesTheResult) {
  write_text(work() / "seeded.json", R"({"name": "seeded", "fbm": {"seed": 1234, "octaves": 4}})");
  const std::string input = "10 20\n-300.5 777\n4000 -4000\n";
  const Result plain = relief({"sample"}, input);
  const Result preset = relief({"sample", "--preset", in_work("seeded.json")}, input);
  const Result flags = relief({"sample", "--seed", "1234", "--octaves", "4"}, input);
  ASSERT_EQ(plain.exit_code, 0) << plain;
  ASSERT_EQ(preset.exit_code, 0) << preset;
  ASSERT_EQ(flags.exit_code, 0) << flags;
  EXPECT_NE(preset.out, plain.out);
  EXPECT_EQ(preset.out, flags.out);

  // An option given with the preset overrides it.
  const Result overridden =
      relief({"sample", "--preset", in_work("seeded.json"), "--seed", "0", "--octaves", "8"}, input);
  ASSERT_EQ(overridden.exit_code, 0) << overridden;
  EXPECT_EQ(overridden.out, plain.out);

  // And the height map records what the preset set.
  const std::string out = in_work("terrain.pfm");
  ASSERT_EQ(relief({"heightmap", "--size", "16", "--preset", in_work("seeded.json"), "--out", out}).exit_code,
            0);
  const nlohmann::json parameters = nlohmann::json::parse(read_text(out + ".json")).at("parameters");
  EXPECT_EQ(parameters.at("layers").at(0).at("noise").at("seed"), 1234);
  EXPECT_EQ(parameters.at("layers").at(0).at("noise").at("octaves"), 4);
  EXPECT_EQ(parameters.at("name"), "seeded");
}

// --- sample ------------------------------------------------------------------------------------------

struct SampleInput {
  std::string text;
  std::vector<std::vector<double>> points;  // 2 or 3 coordinates each, in output order
};

// The coordinate `relief sample` reads from "%.9g" text: it parses double (precision far out).
double as_printed(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(value));
  return std::strtod(text, nullptr);
}

// Points spread over several kilometres plus a few fixed ones, as 2D "x z" and 3D "x y z" lines mixed
// with blank lines, comments, tabs and a CRLF line end.
SampleInput sample_input() {
  SampleInput input;
  std::mt19937 random(5);
  std::uniform_real_distribution<float> coordinate(-6000.0f, 6000.0f);
  input.text = "# x z, or x y z\n\n";
  char line[128];
  for (int i = 0; i < 120; ++i) {
    const float x = coordinate(random), y = coordinate(random), z = coordinate(random);
    std::vector<double> point;
    if (i % 3 == 2) {
      std::snprintf(line, sizeof line, "%.9g %.9g\t%.9g   # 3D\n", double(x), double(y), double(z));
      point = {as_printed(x), as_printed(y), as_printed(z)};
    } else {
      std::snprintf(line, sizeof line, "%.9g %.9g%s\n", double(x), double(z), i == 4 ? "\r" : "");
      point = {as_printed(x), as_printed(z)};
    }
    input.text += line;
    if (i % 10 == 0) input.text += "\n   \n# comment line\n";
    input.points.push_back(point);
  }
  input.text += "0 0\n1024 1024\n0.5 0.25 0.125\n";
  input.points.push_back({0.0, 0.0});
  input.points.push_back({1024.0, 1024.0});
  input.points.push_back({0.5, 0.25, 0.125});
  return input;
}

std::vector<float> reference(const relief::noise::FbmParams& params, const SampleInput& input) {
  const relief::noise::Fbm fbm(params);
  std::vector<float> values;
  for (const std::vector<double>& p : input.points) {
    values.push_back(p.size() == 2 ? fbm.at(p[0], p[1]) : fbm.at(p[0], p[1], p[2]));
  }
  return values;
}

TEST_F(Cli, SampleCpuEqualsTheReference) {
  const SampleInput input = sample_input();
  const std::vector<std::vector<std::string>> commands = {{"sample"}, {"sample", "--path", "cpu"}};
  for (const std::vector<std::string>& args : commands) {
    const Result result = relief(args, input.text);
    ASSERT_EQ(result.exit_code, 0) << result;
    EXPECT_EQ(result.err, "");
    const std::vector<float> printed = parse_floats(result.out);
    const std::vector<float> expected = reference(relief::noise::FbmParams{}, input);
    ASSERT_EQ(printed.size(), expected.size());
    // Nine significant digits round-trip a float, so the printed value is the computed one exactly.
    for (std::size_t i = 0; i < printed.size(); ++i) EXPECT_EQ(printed[i], expected[i]) << "point " << i;
  }
  EXPECT_TRUE(files_in(work()).empty());
}

TEST_F(Cli, SampleGpuAgreesWithCpu) {
  const SampleInput input = sample_input();
  const Result cpu = relief({"sample", "--path", "cpu"}, input.text);
  const Result gpu = relief({"sample", "--path", "gpu"}, input.text);
  ASSERT_EQ(cpu.exit_code, 0) << cpu;
  ASSERT_EQ(gpu.exit_code, 0) << gpu;
  const std::vector<float> a = parse_floats(cpu.out), b = parse_floats(gpu.out);
  ASSERT_EQ(a.size(), input.points.size());
  ASSERT_EQ(b.size(), input.points.size());
  const float amplitude = relief::noise::FbmParams{}.amplitude;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-4f * amplitude) << "point " << i;
}

TEST_F(Cli, SampleOverridesChangeTheOutput) {
  const SampleInput input = sample_input();
  const Result plain = relief({"sample"}, input.text);
  ASSERT_EQ(plain.exit_code, 0) << plain;
  relief::noise::FbmParams params;
  params.seed = 99;
  const Result seeded = relief({"sample", "--seed", "99"}, input.text);
  ASSERT_EQ(seeded.exit_code, 0) << seeded;
  EXPECT_NE(seeded.out, plain.out);
  EXPECT_EQ(parse_floats(seeded.out), reference(params, input));

  params = {};
  params.octaves = 2;
  params.gain = 0.25f;
  params.frequency = 0.01f;
  params.amplitude = 10.0f;
  const Result tuned = relief(
      {"sample", "--octaves", "2", "--gain", "0.25", "--frequency", "0.01", "--amplitude", "10"}, input.text);
  ASSERT_EQ(tuned.exit_code, 0) << tuned;
  EXPECT_NE(tuned.out, plain.out);
  EXPECT_EQ(parse_floats(tuned.out), reference(params, input));
}

TEST_F(Cli, SampleEmptyInputPrintsNothing) {
  const Result result = relief({"sample"}, "\n# nothing here\n\n");
  EXPECT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(result.out, "");
}

TEST_F(Cli, SampleRefusesBadTokenNamingTheLine) {
  for (const char* path : {"cpu", "gpu"}) {
    SCOPED_TRACE(path);
    expect_refused(relief({"sample", "--path", path}, "1 2\n# fine\n3 4\n5 oops\n6 7\n"),
                   {"input line 4", "'oops'"});
  }
}

TEST_F(Cli, SampleRefusesNonFiniteInput) {
  expect_refused(relief({"sample"}, "1 2\nnan 3\n"), {"input line 2", "'nan'"});
}

TEST_F(Cli, SampleRefusesFourNumbers) {
  expect_refused(relief({"sample"}, "1 2\n\n1 2 3 4\n"), {"input line 3", "4 numbers"});
}

TEST_F(Cli, SampleRefusesOneNumber) {
  expect_refused(relief({"sample"}, "17\n"), {"input line 1", "1 numbers"});
}

TEST_F(Cli, SampleRefusesAnUnknownPath) {
  expect_refused(relief({"sample", "--path", "fast"}, "1 2\n"), {"--path", "fast"});
}

}  // namespace
