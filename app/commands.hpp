#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace relief::app {

// Each subcommand registers itself on the app and sets `run` to what executes it once parsing succeeded.
using Runner = std::function<int()>;

void add_render_command(CLI::App& app, Runner& run);
void add_heightmap_command(CLI::App& app, Runner& run);
void add_sample_command(CLI::App& app, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);
void add_view_command(CLI::App& app, Runner& run);
void add_lsystem_command(CLI::App& app, Runner& run);
void add_stages_command(CLI::App& app, Runner& run);
void add_analyze_command(CLI::App& app, Runner& run);

}  // namespace relief::app
