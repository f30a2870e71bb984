// relief: generate, view, render and export procedural terrain.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "generation_options.hpp"
#include "relief/core/error.hpp"
#include "relief/core/log.hpp"

namespace {
// Results go to standard output through a buffer: a full disk or a closed pipe shows up only when it is
// flushed or closed, after the command "succeeded". Checked here, once for every command, so that a lost
// result is a failure ("writing standard output failed: No space left on device").
int with_standard_output_checked(int status) {
  // A write that failed earlier left its reason in errno (nothing since touches stdout); each step below
  // that fails sets it afresh. The first reason found is the one reported.
  int reason = std::ferror(stdout) != 0 ? errno : 0;
  bool failed = reason != 0;
  auto step = [&](bool step_failed) {
    if (step_failed && reason == 0) reason = errno;
    failed = failed || step_failed;
    errno = 0;
  };
  errno = 0;
  std::cout.flush();  // synchronised with stdio: this flushes stdout's buffer too
  step(!std::cout);
  step(std::fflush(stdout) != 0 || std::ferror(stdout) != 0);
  step(std::fclose(stdout) != 0);
  if (!failed) return status;
  std::fprintf(stderr, "relief: error: writing standard output failed: %s\n",
               reason != 0 ? std::strerror(reason) : "the stream reports an error");
  return status != 0 ? status : 1;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Relief: procedural terrain on the GPU"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Print debug messages (GL driver messages too)");
  relief::app::Runner run;
  relief::app::add_view_command(app, run);
  relief::app::add_render_command(app, run);
  relief::app::add_heightmap_command(app, run);
  relief::app::add_sample_command(app, run);
  relief::app::add_bench_command(app, run);
  relief::app::add_lsystem_command(app, run);
  relief::app::add_stages_command(app, run);
  relief::app::add_analyze_command(app, run);
  relief::app::refuse_malformed_option_values(app);
  // Parse errors read like every other refusal, and exit with one code (2, a usage error) rather than
  // CLI11's own per kind of mistake.
  app.failure_message([](const CLI::App*, const CLI::Error& error) {
    return "relief: error: " + std::string(error.what()) + "\nRun with --help for more information.\n";
  });
  constexpr int usage_error = 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 reports a mistyped subcommand (or an unknown option before any subcommand) only as "A
    // subcommand is required", hiding what was typed; that is still among the unparsed arguments, so
    // name it, with the subcommands there are.
    const std::vector<std::string> unparsed = app.remaining();
    if (dynamic_cast<const CLI::RequiredError*>(&error) && app.get_subcommands().empty() &&
        !unparsed.empty()) {
      const std::string& word = unparsed.front();
      std::string known;
      for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
        known += (known.empty() ? "" : ", ") + command->get_name();
      }
      std::fprintf(stderr, "relief: error: unknown %s '%s' (subcommands: %s)\n",
                   word.starts_with('-') ? "option" : "subcommand", word.c_str(), known.c_str());
      std::fprintf(stderr, "Run with --help for more information.\n");
      return usage_error;
    }
    // --help and --version end here too, with 0.
    return with_standard_output_checked(app.exit(error) == 0 ? 0 : usage_error);
  }
  if (verbose) relief::log::set_level(relief::log::Level::debug);
  try {
    return with_standard_output_checked(run());
  } catch (const relief::Error& error) {
    std::fprintf(stderr, "relief: error: %s\n", error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "relief: internal error: %s\n", error.what());
    return 3;
  }
}
