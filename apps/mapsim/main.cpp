// mapsim: one executable, one subcommand per job (`mapsim --help`; the reference is SPEC section 12).
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/interrupt.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MAPSim: multi-agent perception datasets and benchmarks, rendered headlessly on the CPU"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mapsim 0.1.0");
  mapsim::cli::add_render_command(app);
  mapsim::cli::add_compare_command(app);
  mapsim::cli::add_shapes_command(app);
  mapsim::cli::add_city_command(app);
  mapsim::cli::add_generate_command(app);
  mapsim::cli::add_preview_command(app);
  mapsim::cli::add_stats_command(app);
#ifdef MAPSIM_WITH_BENCHMARK
  mapsim::cli::add_bench_command(app);
#endif
  mapsim::cli::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other user error; exit 2 for a command line mapsim cannot parse, as getopt
    // tools do, 1 for what goes wrong while running (docs/reliability.md, "Exit codes").
    std::fprintf(stderr, "mapsim: error: %s (see mapsim --help)\n", e.what());
    return 2;
  } catch (const mapsim::Interrupted& e) {
    std::fprintf(stderr, "mapsim: %s\n", e.what());
    return 130;
  } catch (const mapsim::Error& e) {
    std::fprintf(stderr, "mapsim: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapsim: unexpected error: %s\n", e.what());
    return 1;
  }
  return 0;
}
