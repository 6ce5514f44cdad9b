#pragma once
// The report's output folder: what may be replaced, and writing it whole.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mapsim::report {

namespace fs = std::filesystem;

struct OutputFile {
  std::string path;  // relative to the report folder, '/'-separated
  std::vector<uint8_t> bytes;
};

// `out` may be absent, an empty folder, or a previous report holding only the files its report.json
// lists. Anything else throws naming the folder and a file that is not the report's; nothing is written.
void check_report_dir(const fs::path& out);

// Writes `files` into a temporary folder beside `out`, then renames it onto `out` (a previous report is
// moved aside first and removed after): `out` holds the old report or the new one, never a mixture.
void install_report(const fs::path& out, const std::vector<OutputFile>& files);

}  // namespace mapsim::report
