// mapsim report: tables, plots and communication-graph pictures of mapsim bench runs (docs/report.md).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/report/report.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct ReportFlags {
  std::vector<std::string> runs;
  std::string out;
};

void run_report(const ReportFlags& f) {
  report::ReportOptions options;
  options.runs.assign(f.runs.begin(), f.runs.end());
  options.out = f.out;
  const report::ReportSummary summary = report::write_report(options);
  for (const std::string& relation : summary.relations) std::printf("relation: %s\n", relation.c_str());
  for (const std::string& note : summary.notes) std::printf("note: %s\n", note.c_str());
  std::printf("report in %s (%zu files): open %s\n", summary.out.c_str(), summary.files.size(),
              (summary.out / "index.html").c_str());
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto flags = std::make_shared<ReportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Tables (as the paper's, beside its numbers), SVG plots and learned-graph pictures of mapsim bench "
      "runs; writes tables.md, plots/, graphs/, index.html and report.json into DIR");
  cmd->add_option(
         "RUNDIR", flags->runs,
         "Run folders written by mapsim bench; several runs of one case that differ only in query_size "
         "(or key_size) give the query-size (key-size) curve")
      ->required();
  cmd->add_option("--out", flags->out, "Report folder: new, empty, or a previous report (replaced whole)")
      ->required();
  set_examples(cmd, {"mapsim report run --out report"});
  cmd->callback([flags] { run_report(*flags); });
}

}  // namespace mapsim::cli
