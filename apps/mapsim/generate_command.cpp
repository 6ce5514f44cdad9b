// mapsim generate: the swarm flights rendered into a dataset (SPEC sections 8 and 12).
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/generator/cases.hpp"
#include "mapsim/generator/dataset.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct GenerateFlags {
  std::string config, preset, case_name, shard;
  std::optional<uint64_t> seed;
  GenerateOptions options;
  bool stats = false;
};

void run_generate(const GenerateFlags& f) {
  if (f.config.empty() && f.preset.empty()) throw_error("generate: give --config FILE or --preset NAME");
  // The preset (default paper) first, then the file's keys, then the flags.
  GenerateConfig config = preset_config(f.preset.empty() ? "paper" : f.preset);
  if (!f.config.empty()) apply_config_file(config, f.config);
  if (!f.case_name.empty()) {
    if (!find_case(f.case_name)) throw_error("--case {}: unknown (known: {})", f.case_name, case_names());
    if (f.case_name != config.case_name) config.agents.clear();  // the new case's own formation
    config.case_name = f.case_name;
  }
  if (f.seed) config.seed = *f.seed;
  GenerateOptions options = f.options;
  if (!f.shard.empty()) options.shard = parse_shard(f.shard);
  const GenerateSummary s = generate_dataset(config, options);
  if (!s.reporter) return;
  if (f.stats) {
    std::printf("scene and renderer built in %.2f s\n", s.scene_s);
    std::printf("render only: %.2f agent-frames/s (summed over %d rank(s))\n", s.render_fps, s.ranks);
    std::printf("end to end:  %.2f agent-frames/s, every modality written (%zu agent-frames, %d rank(s))\n",
                s.end_to_end_fps, s.agent_frames, s.ranks);
  }
  std::printf("%zu frames: %zu rendered now, %zu already there; %s %s\n", s.units, s.units_rendered,
              s.units_skipped, options.out.c_str(),
              s.complete ? "complete" : "incomplete (other shards still to run)");
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto flags = std::make_shared<GenerateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Fly the swarm along the road graph and write a dataset (native files + AirSim-MAP root); "
      "resumes a killed run; under mpirun the ranks split the frames");
  cmd->add_option("--config", flags->config,
                  "YAML config (docs/dataset-format.md); its keys override the preset");
  cmd->add_option("--preset", flags->preset, "ci, cpu or paper (default paper)");
  cmd->add_option(
      "--case", flags->case_name,
      "srms, mrms or mrmps (the swarm and its camera names), or shapes (CAD models, 9-agent trials); "
      "default: the config's case, mrmps without one");
  cmd->add_option("--out", flags->options.out,
                  "Dataset folder: new, empty, or this config's dataset to resume")
      ->required();
  cmd->add_option("--threads", flags->options.threads,
                  "Threads per process (0 = the cores, shared by the ranks of a node)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--force", flags->options.force,
                "Write into a non-empty folder that is not a MAPSim dataset (its files are left alone)");
  cmd->add_option("--shard", flags->shard,
                  "I/K: generate only frames with index % K == I (without MPI, e.g. Slurm arrays)");
  cmd->add_option("--seed", flags->seed, "Seed of the procedural city (default: the config's)");
  cmd->add_flag("--quiet", flags->options.quiet, "No progress output");
  cmd->add_flag("--stats", flags->stats, "Print render-only and end-to-end agent-frames/s");
  set_examples(cmd, {"mapsim generate --preset ci --case mrms --out data",
                     "mpirun -np 2 mapsim generate --preset ci --case srms --out data-srms"});
  cmd->callback([flags] { run_generate(*flags); });
}

}  // namespace mapsim::cli
