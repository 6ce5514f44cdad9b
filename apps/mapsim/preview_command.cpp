// mapsim preview: a contact sheet of one frame of a dataset.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/generator/inspect.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct PreviewFlags {
  std::string dataset, out;
  size_t frame = 0;
};

}  // namespace

void add_preview_command(CLI::App& app) {
  auto flags = std::make_shared<PreviewFlags>();
  CLI::App* cmd =
      app.add_subcommand("preview", "Write a contact sheet of one frame: per agent RGB, depth, labels");
  cmd->add_option("DATASET", flags->dataset, "Dataset folder written by mapsim generate")->required();
  cmd->add_option("--frame", flags->frame, "Frame: 0-based line of frames.jsonl")->required();
  cmd->add_option("--out", flags->out, "Output PNG")->required();
  set_examples(cmd, {"mapsim preview data --frame 0 --out frame0.png"});
  cmd->callback([flags] {
    write_preview(flags->dataset, flags->frame, flags->out);
    std::printf("wrote %s\n", flags->out.c_str());
  });
}

}  // namespace mapsim::cli
