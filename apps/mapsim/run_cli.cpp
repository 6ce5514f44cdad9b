#include "run_cli.hpp"

#include <cstdio>
#include <exception>

#include "mapsim/common/error.hpp"
#include "mapsim/common/interrupt.hpp"

namespace mapsim::cli {

int run_cli(CLI::App& app, int argc, char** argv) {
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
    // tools do, 1 for what goes wrong while running.
    std::fprintf(stderr, "mapsim: error: %s (see %s --help)\n", e.what(), app.get_name().c_str());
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

}  // namespace mapsim::cli
