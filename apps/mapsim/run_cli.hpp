#pragma once
// Parses and runs a CLI11 app with the exit codes of docs/reliability.md ("Exit codes"): shared by
// mapsim and mapsim-bench, so both report errors the same way.
#include <CLI/CLI.hpp>

namespace mapsim::cli {

int run_cli(CLI::App& app, int argc, char** argv);

}  // namespace mapsim::cli
