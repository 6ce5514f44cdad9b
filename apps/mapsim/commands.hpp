#pragma once
// Each subcommand lives in its own file: it declares its flags and calls one library function.
#include <CLI/CLI.hpp>

namespace mapsim::cli {

void add_render_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_shapes_command(CLI::App& app);
void add_city_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_preview_command(CLI::App& app);
void add_stats_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_report_command(CLI::App& app);

}  // namespace mapsim::cli
