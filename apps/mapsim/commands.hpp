#pragma once
// Each subcommand lives in its own file: it declares its flags and calls one library function.
#include <CLI/CLI.hpp>
#include <string_view>

namespace mapsim::cli {

void add_render_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_shapes_command(CLI::App& app);
void add_city_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_preview_command(CLI::App& app);
void add_stats_command(CLI::App& app);
// Runs mapsim-bench (bench_main.cpp) with the arguments that follow `bench`.
void add_bench_forward(CLI::App& app);

inline constexpr std::string_view kBenchDescription =
    "Train and evaluate When2com and the baselines on a dataset; writes config.yaml, log.txt, checkpoints "
    "and "
    "results.json/.csv/.md into RUNDIR; --resume continues a killed run";
void add_report_command(CLI::App& app);

}  // namespace mapsim::cli
