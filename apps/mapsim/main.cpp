// mapsim: one executable, one subcommand per job (`mapsim --help`; the reference is SPEC section 12).
// It links no Torch, so every command starts at once; `mapsim bench` runs mapsim-bench.
#include "commands.hpp"
#include "mapsim/version.hpp"
#include "run_cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MAPSim: multi-agent perception datasets and benchmarks, rendered headlessly on the CPU",
               "mapsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mapsim " MAPSIM_VERSION);
  mapsim::cli::add_render_command(app);
  mapsim::cli::add_compare_command(app);
  mapsim::cli::add_shapes_command(app);
  mapsim::cli::add_city_command(app);
  mapsim::cli::add_generate_command(app);
  mapsim::cli::add_preview_command(app);
  mapsim::cli::add_stats_command(app);
  mapsim::cli::add_bench_forward(app);
  mapsim::cli::add_report_command(app);
  mapsim::cli::set_examples(&app, {"mapsim render --frame-from 1,-1,1 --out view",
                                   "mapsim generate --preset ci --case mrms --out data"});
  return mapsim::cli::run_cli(app, argc, argv);
}
