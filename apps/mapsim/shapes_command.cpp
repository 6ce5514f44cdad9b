// mapsim shapes: the procedural CAD library written in ModelNet40's folder layout (SPEC section 12).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/scenes/cad_library.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct ShapesFlags {
  std::string out;
  CadDatasetOptions options;
};

void run_shapes(const ShapesFlags& f) {
  const CadDatasetSummary summary = write_cad_dataset(f.out, f.options);
  std::printf("wrote %d models (%zu triangles) to %s in %.2f s\n", summary.models, summary.triangles,
              f.out.c_str(), summary.seconds);
}

}  // namespace

void add_shapes_command(CLI::App& app) {
  auto flags = std::make_shared<ShapesFlags>();
  auto& o = flags->options;
  CLI::App* cmd = app.add_subcommand(
      "shapes",
      "Write procedural models of the ModelNet40 classes as DIR/<class>/<train|test>/<class>_<nnnn>.off");
  cmd->add_option("--out", flags->out, "Output folder (new or empty)")->required();
  cmd->add_option("--per-class", o.per_class, "Models per class (1..9999)")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Random seed; the same seed gives the same files")->capture_default_str();
  cmd->add_option("--classes", o.classes, "Comma-separated ModelNet40 class names (default: all 40)")
      ->delimiter(',');
  cmd->add_option("--test-fraction", o.test_fraction,
                  "Fraction of each class's models in test/ (the last ones)")
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Worker threads (0 = all cores); the files never depend on it")
      ->capture_default_str();
  set_examples(cmd, {"mapsim shapes --out shapes --per-class 2"});
  cmd->callback([flags] { run_shapes(*flags); });
}

}  // namespace mapsim::cli
