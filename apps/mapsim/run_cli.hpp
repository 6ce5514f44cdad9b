#pragma once
// Parses and runs a CLI11 app with the exit codes of docs/reliability.md ("Exit codes"): shared by
// mapsim and mapsim-bench, so both report errors the same way.
#include <CLI/CLI.hpp>

namespace mapsim::cli {

int run_cli(CLI::App& app, int argc, char** argv);

// Ends `cmd`'s --help with these command lines, runnable in an empty folder in the order of `mapsim
// --help` (tests/cli/help_test.cpp runs them all but bench's and report's, which take minutes).
void set_examples(CLI::App* cmd, std::initializer_list<const char*> examples);

}  // namespace mapsim::cli
