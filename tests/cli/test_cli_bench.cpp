// End-to-end tests of `relief bench`: the measured report, its figures, baselines and the --compare guard.
// They use --quick --only heightmap where they can: a whole quick run takes minutes on llvmpipe.
#include <gtest/gtest.h>

#include "../support/cli_fixture.hpp"
#include "relief/terrain/stage.hpp"

namespace {
using namespace relief_cli_test;

// A saved report in the shape --write-baseline writes, for the figures given (a vector: a braced list of
// one json would be taken for that json itself).
std::string fabricated_report(const std::vector<nlohmann::json>& figures,
                              const nlohmann::json& options = {
                                  {"quick", true}, {"only", "heightmap"}, {"grid_size", 0}}) {
  return nlohmann::json{{"date", "2026-12-01T10:00:00Z"},
                        {"commit", "abc123def456"},
                        {"renderer", "llvmpipe (fabricated)"},
                        {"gl_version", "4.5 (Core Profile) Mesa"},
                        {"cpu", "Test CPU"},
                        {"cpu_threads", 2},
                        {"options", options},
                        {"figures", figures}}
      .dump(2);
}

nlohmann::json time_figure(const std::string& key, double ms) {
  return {{"key", key}, {"value", ms}, {"unit", "ms"}, {"lower_is_better", true}};
}

TEST_F(Cli, BenchQuickJsonHasPositiveTimings) {
  const Result result =
      relief({"bench", "--quick", "--json", "--species", std::string(RELIEF_SOURCE_DIR) + "/species",
              "--eroded-preset", std::string(RELIEF_SOURCE_DIR) + "/presets/alpine-eroded.json"});
  ASSERT_EQ(result.exit_code, 0) << result;
  nlohmann::json report;
  ASSERT_NO_THROW(report = nlohmann::json::parse(result.out)) << result;
  ASSERT_TRUE(report.at("renderer").is_string());
  EXPECT_FALSE(report.at("renderer").get<std::string>().empty());
  for (const char* part : {"heightmap_gpu", "heightmap_cpu", "frame"}) {
    SCOPED_TRACE(part);
    ASSERT_TRUE(report.contains(part));
    const nlohmann::json& cases = report.at(part);
    ASSERT_TRUE(cases.is_array());
    ASSERT_FALSE(cases.empty());
    for (const nlohmann::json& entry : cases) {
      ASSERT_TRUE(entry.at("median_ms").is_number()) << entry;
      EXPECT_GT(entry.at("median_ms").get<double>(), 0.0) << entry;
      if (entry.contains("gpu_ms")) {
        ASSERT_TRUE(entry.at("gpu_ms").is_number()) << entry;
        EXPECT_GT(entry.at("gpu_ms").get<double>(), 0.0) << entry;
      }
    }
  }
  // Trees: every species timed, and frames with 10,000 and 100,000 trees from two views.
  ASSERT_TRUE(report.contains("trees"));
  EXPECT_EQ(report.at("trees").at("species").size(), 5u);
  for (const nlohmann::json& species : report.at("trees").at("species"))
    EXPECT_GT(species.at("triangles").get<int>(), 0);
  ASSERT_EQ(report.at("trees").at("frames").size(), 4u);
  for (const nlohmann::json& frame : report.at("trees").at("frames"))
    EXPECT_GT(frame.at("frame_ms").get<double>(), 0.0);
  EXPECT_EQ(report.at("trees").at("frames")[2].at("trees"), 100000);

  // The figures: unique keys, each part present, positive values, and nothing in them that the run did
  // not measure: the FastNoiseLite constants sit in their own labelled block only.
  std::set<std::string> keys, parts;
  for (const nlohmann::json& figure : report.at("figures")) {
    const std::string key = figure.at("key").get<std::string>();
    EXPECT_TRUE(keys.insert(key).second) << "twice: " << key;
    parts.insert(key.substr(0, key.find('.')));
    EXPECT_GT(figure.at("value").get<double>(), 0.0) << figure;
    EXPECT_TRUE(figure.at("unit") == "ms" || figure.at("unit") == "M/s") << figure;
    EXPECT_EQ(figure.at("lower_is_better").get<bool>(), figure.at("unit") == "ms") << figure;
  }
  EXPECT_EQ(parts, (std::set<std::string>{"heightmap", "basis", "erosion", "flight", "planet", "trees",
                                          "frame", "viewer"}));
  // The viewer's frames while busy: each kind of work timed, frame by frame.
  ASSERT_TRUE(report.contains("viewer"));
  EXPECT_EQ(report.at("viewer").size(), 5u);
  for (const nlohmann::json& work : report.at("viewer")) {
    EXPECT_GT(work.at("frames").get<int>(), 0) << work.at("work");
    EXPECT_GT(work.at("idle_median_ms").get<double>(), 0.0);
    EXPECT_GE(work.at("busy_worst_ms").get<double>(), work.at("busy_median_ms").get<double>());
    EXPECT_EQ(work.at("frame_ms").size(), work.at("frames").get<std::size_t>());
  }
  EXPECT_TRUE(keys.contains("heightmap.gpu.256.8oct.ms"));
  // Erosion: every stage kind on its C++ reference, the GPU where it has a pass, and a whole eroded map.
  for (const relief::terrain::StageKind* kind : relief::terrain::stage_kinds())
    EXPECT_TRUE(keys.contains("erosion." + std::string(kind->name) + ".129.cpu.step.ms")) << kind->name;
  EXPECT_TRUE(keys.contains("erosion.thermal.129.gpu.step.ms"));
  EXPECT_TRUE(keys.contains("erosion.preset.129.gpu.ms"));
  EXPECT_TRUE(keys.contains("erosion.preset.129.cpu.ms"));
  EXPECT_TRUE(keys.contains("frame.320x180.tess.msaa1.ms"));
  for (const nlohmann::json& row : report.at("basis"))
    for (const auto& [name, value] : row.items())
      EXPECT_EQ(name.find("fastnoiselite"), std::string::npos) << name;
  ASSERT_TRUE(report.contains("published_not_measured"));
  EXPECT_FALSE(report.at("published_not_measured").empty());
  for (const nlohmann::json& published : report.at("published_not_measured"))
    EXPECT_FALSE(published.at("source").get<std::string>().empty()) << published;
  EXPECT_TRUE(files_in(work()).empty());
}

TEST_F(Cli, BenchTextLabelsPublishedFiguresAsNotMeasured) {
  const Result result = relief({"bench", "--quick", "--only", "basis"});
  ASSERT_EQ(result.exit_code, 0) << result;
  const std::size_t block = result.out.find("Published figures, not measured by this run");
  ASSERT_NE(block, std::string::npos) << result;
  // FastNoiseLite appears only in that block, after every measured row.
  EXPECT_EQ(result.out.find("FastNoiseLite"), result.out.find("FastNoiseLite", block)) << result;
  EXPECT_EQ(result.out.find("FNL"), std::string::npos) << result;
}

TEST_F(Cli, BenchRefusesBadOnlyAndGridSize) {
  expect_refused(relief({"bench", "--quick", "--only", "sky"}), {"--only", "sky"});
  expect_refused(relief({"bench", "--quick", "--grid-size", "-5"}), {"--grid-size -5"});
}

// A baseline written by one run, compared against by the next: the same figures, each with a ratio.
TEST_F(Cli, BenchWriteBaselineThenCompareWithIt) {
  const std::string baseline = in_work("baseline.json");
  const Result written = relief({"bench", "--quick", "--only", "heightmap", "--write-baseline", baseline});
  ASSERT_EQ(written.exit_code, 0) << written;
  ASSERT_EQ(files_in(work()), (std::set<std::string>{"baseline.json"}));
  nlohmann::json saved;
  ASSERT_NO_THROW(saved = nlohmann::json::parse(read_text(baseline)));
  for (const char* field : {"date", "commit", "renderer", "gl_version", "cpu"}) {
    ASSERT_TRUE(saved.at(field).is_string()) << field;
    EXPECT_FALSE(saved.at(field).get<std::string>().empty()) << field;
  }
  EXPECT_NE(saved.at("commit"), "unknown") << "the tests run from a checkout";
  EXPECT_GT(saved.at("cpu_threads").get<int>(), 0);
  EXPECT_EQ(saved.at("options"), (nlohmann::json{{"quick", true}, {"only", "heightmap"}, {"grid_size", 0}}));
  std::set<std::string> keys;
  for (const nlohmann::json& figure : saved.at("figures")) keys.insert(figure.at("key").get<std::string>());
  const std::set<std::string> expected = {
      "heightmap.gpu.256.1oct.ms",         "heightmap.gpu.256.8oct.ms",
      "heightmap.cpu.256.1oct.ms",         "heightmap.cpu.256.8oct.ms",
      "heightmap.cpu.1thread.256.8oct.ms", "heightmap.cpu_reference.256.8oct.ms"};
  EXPECT_EQ(keys, expected);

  // No --quick, no --only: the comparison runs the baseline's parts. The threshold is generous: the
  // machine running the tests is shared, and this checks the mechanism, not the speed.
  const Result compared = relief({"bench", "--compare", baseline, "--max-regression", "50", "--json"});
  ASSERT_EQ(compared.exit_code, 0) << compared;
  nlohmann::json report;
  ASSERT_NO_THROW(report = nlohmann::json::parse(compared.out)) << compared;
  const nlohmann::json& comparison = report.at("comparison");
  EXPECT_EQ(comparison.at("baseline"), baseline);
  EXPECT_EQ(comparison.at("baseline_commit"), saved.at("commit"));
  EXPECT_TRUE(comparison.at("regressed").empty()) << comparison;
  EXPECT_TRUE(comparison.at("missing_now").empty()) << comparison;
  EXPECT_TRUE(comparison.at("missing_from_baseline").empty()) << comparison;
  ASSERT_EQ(comparison.at("figures").size(), expected.size());
  for (const nlohmann::json& row : comparison.at("figures")) {
    const double ratio = row.at("now").get<double>() / row.at("baseline").get<double>();
    EXPECT_NEAR(row.at("ratio").get<double>(), ratio, 1e-9 * ratio) << row;
  }
  EXPECT_EQ(files_in(work()), (std::set<std::string>{"baseline.json"}));
}

TEST_F(Cli, BenchCompareFailsNamingTheRegressedFigure) {
  // 256² texels x 8 octaves x ~60 flops is 31 MFLOP: at least 0.075 ms at the two cores' measured FMA
  // peak (420 GFLOP/s), so a baseline of 0.0075 ms is ten times better than possible, and the run is at
  // least 10x worse than it, past 8x. The CPU figure's baseline is slower than any run; the GPU
  // 1-octave figure is missing from the baseline and an old key missing now: both listed, not failed.
  const std::string baseline = in_work("baseline.json");
  write_text(baseline, fabricated_report({time_figure("heightmap.gpu.256.8oct.ms", 0.0075),
                                          time_figure("heightmap.cpu.256.8oct.ms", 1e7),
                                          time_figure("heightmap.cpu.256.1oct.ms", 1e7),
                                          time_figure("heightmap.gpu.128.8oct.ms", 1.0)}));
  const Result result = relief({"bench", "--compare", baseline, "--max-regression", "8"});
  EXPECT_EQ(result.exit_code, 1) << result;
  EXPECT_NE(result.err.find("1 figure(s) worse than 8x"), std::string::npos) << result;
  EXPECT_NE(result.err.find("heightmap.gpu.256.8oct.ms"), std::string::npos) << result;
  EXPECT_EQ(result.err.find("heightmap.cpu.256.8oct.ms"), std::string::npos) << result;
  // The table names every compared figure; the one-sided keys are listed.
  EXPECT_NE(result.out.find("REGRESSED"), std::string::npos) << result;
  EXPECT_NE(result.out.find("heightmap.cpu.256.8oct.ms"), std::string::npos) << result;
  const std::size_t missing_now = result.out.find("missing_now (not compared): heightmap.gpu.128.8oct.ms");
  EXPECT_NE(missing_now, std::string::npos) << result;
  EXPECT_NE(result.out.find("missing_from_baseline (not compared): heightmap.gpu.256.1oct.ms"),
            std::string::npos)
      << result;
  EXPECT_EQ(files_in(work()), (std::set<std::string>{"baseline.json"}));
}

TEST_F(Cli, BenchCompareHigherIsBetterFiguresInvertTheRatio) {
  // A rate is worse when it falls: a baseline rate 1e9 times the possible one fails, a tiny one passes.
  const std::string baseline = in_work("baseline.json");
  write_text(baseline, fabricated_report({{{"key", "basis.gpu.fbm_of_perlin.8oct.256.mevals"},
                                           {"value", 1e12},
                                           {"unit", "M/s"},
                                           {"lower_is_better", false}},
                                          {{"key", "basis.cpu.fbm_of_perlin.8oct.128.mevals"},
                                           {"value", 1e-6},
                                           {"unit", "M/s"},
                                           {"lower_is_better", false}}},
                                         {{"quick", true}, {"only", "basis"}, {"grid_size", 0}}));
  const Result result = relief({"bench", "--compare", baseline});
  EXPECT_EQ(result.exit_code, 1) << result;
  EXPECT_NE(result.err.find("basis.gpu.fbm_of_perlin.8oct.256.mevals"), std::string::npos) << result;
  EXPECT_EQ(result.err.find("basis.cpu.fbm_of_perlin"), std::string::npos) << result;
}

TEST_F(Cli, BenchCompareRefusesMalformedBaselines) {
  const std::string baseline = in_work("baseline.json");
  const std::set<std::string> own = {"baseline.json"};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"figures\": [", "is not JSON"},
      {"[1, 2]", "has no \"figures\" array"},
      {fabricated_report({{{"value", 3.0}, {"unit", "ms"}, {"lower_is_better", true}}}),
       "figure 1 has no \"key\""},
      {fabricated_report({time_figure("heightmap.gpu.256.8oct.ms", 3.0),
                          {{"key", "heightmap.cpu.256.8oct.ms"},
                           {"value", "fast"},
                           {"unit", "ms"},
                           {"lower_is_better", true}}}),
       "figure 2 ('heightmap.cpu.256.8oct.ms') has no numeric \"value\""},
      {fabricated_report({time_figure("heightmap.gpu.256.8oct.ms", -2.0)}),
       "value -2 is not a positive number"},
      {fabricated_report(
           {time_figure("heightmap.gpu.256.8oct.ms", 3.0), time_figure("heightmap.gpu.256.8oct.ms", 4.0)}),
       "appears twice"},
      {fabricated_report({{{"key", "heightmap.gpu.256.8oct.ms"}, {"value", 3.0}, {"unit", "ms"}}}),
       "no \"lower_is_better\""},
      {fabricated_report({time_figure("heightmap.gpu.256.8oct.ms", 3.0)}, {{"quick", "yes"}}),
       "malformed \"options\""},
  };
  for (const auto& [text, fragment] : cases) {
    SCOPED_TRACE(fragment);
    write_text(baseline, text);
    expect_refused(relief({"bench", "--compare", baseline}), {"baseline '" + baseline + "'", fragment}, own);
  }
  expect_refused(relief({"bench", "--compare", in_work("absent.json")}),
                 {"cannot read baseline '" + in_work("absent.json") + "'"}, own);
}

TEST_F(Cli, BenchCompareRefusesOptionsTheBaselineWasNotMeasuredWith) {
  const std::string baseline = in_work("baseline.json");
  const std::set<std::string> own = {"baseline.json"};
  write_text(baseline, fabricated_report({time_figure("frame.1280x720.tess.msaa1.ms", 50.0)},
                                         {{"quick", false}, {"only", "frame"}, {"grid_size", 0}}));
  expect_refused(relief({"bench", "--compare", baseline, "--quick"}), {"--quick", "without --quick"}, own);
  expect_refused(relief({"bench", "--compare", baseline, "--only", "heightmap"}),
                 {"--only heightmap", "only the frame part"}, own);
  expect_refused(relief({"bench", "--compare", baseline, "--grid-size", "256"}),
                 {"--grid-size 256", "--grid-size 0"}, own);
  expect_refused(relief({"bench", "--compare", baseline, "--max-regression", "0.5"}),
                 {"--max-regression 0.5", "[1, 1000]"}, own);
  expect_refused(relief({"bench", "--compare", baseline, "--max-regression", "nan"}), {"--max-regression"},
                 own);
  expect_refused(relief({"bench", "--quick", "--max-regression", "2"}), {"--max-regression", "--compare"},
                 own);
}

TEST_F(Cli, BenchWriteBaselineRefusesAMissingFolder) {
  const std::string target = in_work("absent/baseline.json");
  expect_refused(relief({"bench", "--quick", "--only", "heightmap", "--write-baseline", target}),
                 {"output folder", "absent"});
}

TEST_F(Cli, BenchMarkdownPrintsTheFiguresOfASavedReport) {
  const std::string report = in_work("report.json");
  write_text(report, fabricated_report({time_figure("heightmap.gpu.1024.8oct.ms", 25.04),
                                        time_figure("frame.1280x720.tess.msaa1.ms", 61.0),
                                        {{"key", "basis.gpu.fbm_of_perlin.8oct.1024.mevals"},
                                         {"value", 398.2},
                                         {"unit", "M/s"},
                                         {"lower_is_better", false}}}));
  const Result result = relief({"bench", "--markdown", report});
  ASSERT_EQ(result.exit_code, 0) << result;
  EXPECT_EQ(result.err, "") << result;
  for (const char* fragment :
       {"Measured 2026-12-01T10:00:00Z, commit `abc123def456`, llvmpipe (fabricated)", "CPU Test CPU, 2",
        "`relief bench --quick --only heightmap`", "| heightmap | value | unit |",
        "| `heightmap.gpu.1024.8oct.ms` | 25.0 | ms |", "| frame | value | unit |",
        "| `frame.1280x720.tess.msaa1.ms` | 61.0 | ms |",
        "| `basis.gpu.fbm_of_perlin.8oct.1024.mevals` | 398 | M/s (higher is better) |"})
    EXPECT_NE(result.out.find(fragment), std::string::npos) << fragment << "\n" << result;
  EXPECT_EQ(files_in(work()), (std::set<std::string>{"report.json"}));
  write_text(report, "not json");
  expect_refused(relief({"bench", "--markdown", report}), {"report '" + report + "' is not JSON"},
                 {"report.json"});
}

}  // namespace
