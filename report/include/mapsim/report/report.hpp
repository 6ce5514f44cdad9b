#pragma once
// mapsim report: tables, plots and graph pictures of one or more `mapsim bench` run folders, shown by
// one index.html (docs/report.md).
#include <filesystem>
#include <string>
#include <vector>

namespace mapsim::report {

namespace fs = std::filesystem;

struct ReportOptions {
  std::vector<fs::path> runs;  // RUNDIRs written by mapsim bench
  fs::path out;                // new, empty, or a previous report (replaced whole)
};

struct ReportSummary {
  fs::path out;
  std::vector<std::string> files;      // relative to out, report.json last
  std::vector<std::string> notes;      // what could not be drawn, and why
  std::vector<std::string> relations;  // each of the paper's relations with its verdicts (relation_lines)
};

// Reads every run, makes every file in memory, then writes them into a temporary folder beside `out`
// and renames it into place: `out` appears complete or not at all. Throws mapsim::Error naming the
// file or folder at fault before anything is written.
ReportSummary write_report(const ReportOptions& options);

// The name report.json gives itself, so that a later report may replace this one.
inline constexpr const char* kReportGenerator = "mapsim report";

}  // namespace mapsim::report
