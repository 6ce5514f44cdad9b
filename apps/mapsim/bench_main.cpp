// mapsim-bench, which `mapsim bench` runs: train and evaluate When2com and the baselines on a dataset
// (SPEC sections 9-12, docs/benchmark.md). The one executable that links Torch.
#include <fmt/ranges.h>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/benchmark/bench.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct BenchFlags {
  bench::BenchOptions options;
  std::string data, config, out;
  bool stats = false;
  bool print_config = false;
  bool print_methods = false;
};

void run_bench(BenchFlags& f) {
  if (f.print_config) {  // what a run would write to config.yaml, for scripts that need a resolved value
    bench::BenchConfig config = bench::resolve_config(f.options.preset, f.config);
    if (!f.options.variant.empty()) config.variant = f.options.variant;
    if (!f.options.test_split.empty()) config.test_split = f.options.test_split;
    std::printf("%s", bench::to_yaml(config).c_str());
    return;
  }
  if (f.print_methods) {  // what --methods all runs on the case, for scripts that split a run by method
    const CaseInfo* info = find_case(f.options.split);
    if (!info)
      throw_error("bench: --print-methods needs --split {} (got '{}')", case_names(), f.options.split);
    for (const std::vector<std::string>& run :
         bench::method_runs(info->task, f.options.variant == "reference"))
      fmt::print("{}\n", fmt::join(run, ","));
    return;
  }
  for (const auto& [flag, value] :
       {std::pair{"--data", f.data}, {"--split", f.options.split}, {"--out", f.out}})
    if (value.empty())
      throw_error("bench: {} is required (only --print-config and --print-methods run without it)", flag);
  f.options.data = f.data;
  f.options.config = f.config;
  f.options.out = f.out;
  const std::vector<bench::MethodResult> results = bench::run_benchmark(f.options);
  if (f.stats)
    for (const bench::MethodResult& r : results)
      std::printf("%-16s %.1f training images/s (%.1f s timed)\n", r.method.c_str(), r.train_images_per_s,
                  r.train_seconds);
  std::printf("%s", read_text(fs::path(f.out) / "results.md").c_str());
  if (f.options.preset == "smoke")
    std::printf(
        "note: the smoke preset trains a few steps to show that every method runs end to end; that is too "
        "little "
        "to learn, so these figures compare nothing (the cpu preset's do: docs/results)\n");
  std::printf("results in %s\n", f.out.c_str());
}

void add_bench_options(CLI::App* cmd, const std::shared_ptr<BenchFlags>& flags) {
  cmd->add_option("--data", flags->data, "Dataset folder (meta.json + frames.jsonl, or AirSim-MAP roots)");
  cmd->add_option("--split", flags->options.split, "The dataset's case: srms, mrms, mrmps or shapes");
  cmd->add_option(
         "--methods", flags->options.methods,
         "all, or names separated by commas: allnorm, nocom, catall, auxattend, commnet, vain, tarmac, "
         "mvcnn, randcom, who2com, when2com_no_hcom, when2com")
      ->capture_default_str();
  cmd->add_option("--preset", flags->options.preset,
                  "smoke (seconds), cpu (minutes per method) or paper (GPU)")
      ->capture_default_str();
  cmd->add_option("--config", flags->config,
                  "YAML overriding the preset's keys (benchmark/examples/bench.yaml)");
  cmd->add_option("--out", flags->out,
                  "Run folder: new or empty, a killed run's with --resume, or any with --force");
  cmd->add_option(
         "--variant", flags->options.variant,
         "paper (the paper's formulas) or reference (the released code's, for the methods it has), "
         "over the config's; with --print-methods, lists only the methods the reference variant changes")
      ->check(CLI::IsMember({"paper", "reference"}));
  cmd->add_option("--test-split", flags->options.test_split,
                  "The split the figures are of, over the config's (test): val or train score another, for a "
                  "dataset without test frames; results.json names it")
      ->check(CLI::IsMember({"test", "val", "train"}));
  cmd->add_option("--threads", flags->options.threads, "Intra-op threads (0 = the cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--resume", flags->options.resume, "Continue the run in RUNDIR from its checkpoints");
  cmd->add_flag("--force", flags->options.force,
                "Write into a non-empty RUNDIR that is not a run, beside its files (never over one)");
  cmd->add_flag("--quiet", flags->options.quiet, "No progress bar");
  cmd->add_flag("--stats", flags->stats, "Print each method's training images/s");
  cmd->add_flag(
      "--print-config", flags->print_config,
      "Print the resolved configuration (the preset, then --config) as config.yaml holds it, and exit");
  cmd->add_flag("--print-methods", flags->print_methods,
                "Print the methods --methods all runs on --split's case, one run per line (a method, then "
                "those that test its checkpoint: who2com,auxattend), and exit");
  cmd->callback([flags] { run_bench(*flags); });
}

}  // namespace

}  // namespace mapsim::cli

int main(int argc, char** argv) {
  CLI::App app{std::string(mapsim::cli::kBenchDescription), "mapsim bench"};
  auto flags = std::make_shared<mapsim::cli::BenchFlags>();
  mapsim::cli::add_bench_options(&app, flags);
  mapsim::cli::set_examples(
      &app, {"mapsim bench --data data --split mrms --preset smoke --test-split train --out run",
             "mapsim bench --split mrms --print-methods"});
  return mapsim::cli::run_cli(app, argc, argv);
}
