// mapsim compare: the smoke-render check; exits 2 when two render folders differ beyond tolerances.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/renderer/render_folder.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct CompareFlags {
  std::string a, b;
  CompareTolerances tolerances;
};

}  // namespace

void add_compare_command(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare two render folders against tolerances (exit 2 beyond them): labels and depth "
      "always; RGB too, unless one folder is OSMesa's (unlit) and the other is not");
  cmd->add_option("DIR_A", flags->a, "First render folder")->required();
  cmd->add_option("DIR_B", flags->b, "Second render folder")->required();
  auto& tol = flags->tolerances;
  CLI::Option* min_psnr =
      cmd->add_option(
             "--min-psnr", tol.min_psnr_db,
             "Minimum RGB PSNR in dB; an OSMesa folder (unlit) against another backend's is held to it "
             "only when given")
          ->capture_default_str();
  cmd->add_option("--min-label-agreement", tol.min_label_agreement,
                  "Minimum fraction of pixels with the same class")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-depth-error", tol.max_depth_error_m,
                  "Maximum 99th-percentile |depth difference| in metres where both hit")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  set_examples(cmd, {"mapsim compare view view-osmesa"});
  cmd->callback([flags, min_psnr] {
    flags->tolerances.hold_unlit_rgb = min_psnr->count() > 0;
    const CompareResult result = compare_render_folders(flags->a, flags->b, flags->tolerances);
    std::fputs(result.summary.c_str(), stdout);
    std::printf("%s\n", result.passed ? "PASS" : "FAIL");
    std::fflush(stdout);
    if (!result.passed) std::exit(2);
  });
}

}  // namespace mapsim::cli
