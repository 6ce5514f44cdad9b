// mapsim stats: frame counts and class frequencies of a dataset.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/generator/inspect.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

void add_stats_command(CLI::App& app) {
  auto dataset = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("stats", "Print a dataset's frame counts and class frequencies");
  cmd->add_option("DATASET", *dataset, "Dataset folder written by mapsim generate")->required();
  set_examples(cmd, {"mapsim stats data"});
  cmd->callback([dataset] { std::fputs(format_stats(dataset_stats(*dataset)).c_str(), stdout); });
}

}  // namespace mapsim::cli
