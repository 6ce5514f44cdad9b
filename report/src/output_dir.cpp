#include "output_dir.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <nlohmann/json.hpp>
#include <set>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/report/report.hpp"

namespace mapsim::report {

namespace {

// A sibling of `out` named for this process: ".<name>.<pid>.<what>".
fs::path beside(const fs::path& out, const char* what) {
  return out.parent_path() / fmt::format(".{}.{}.{}", out.filename().string(), ::getpid(), what);
}

// The files a previous report says it wrote, or nothing when `dir` holds no report of ours.
std::set<std::string> report_files(const fs::path& dir) {
  const fs::path marker = dir / "report.json";
  std::error_code ec;
  if (!fs::is_regular_file(marker, ec)) return {};
  const nlohmann::json j = nlohmann::json::parse(read_text(marker), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("generator", "") != kReportGenerator ||
      !j.contains("files") || !j["files"].is_array())
    return {};
  std::set<std::string> files = {"report.json"};
  for (const auto& f : j["files"])
    if (f.is_string()) files.insert(f.get<std::string>());
  return files;
}

// Removes what a killed report left beside `out`: ".<name>.<pid>.tmp" and ".old" folders of dead pids.
void remove_stale_siblings(const fs::path& out) {
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string prefix = fmt::format(".{}.", out.filename().string());
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix) || !(name.ends_with(".tmp") || name.ends_with(".old"))) continue;
    const std::string pid = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) stale.push_back(entry.path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

void check_report_dir(const fs::path& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw_error("{}: exists and is not a folder", out.string());
  check_can_create_dir(out);
  if (!fs::exists(out, ec)) return;
  if (fs::is_empty(out, ec)) return;
  const std::set<std::string> ours = report_files(out);
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.is_directory()) continue;
    const std::string rel = fs::relative(entry.path(), out).generic_string();
    if (ours.count(rel) == 0)
      throw_error(
          "{}: not empty and not a previous report ({} is not a file of one); give a new or empty folder",
          out.string(), rel);
  }
}

void install_report(const fs::path& out, const std::vector<OutputFile>& files) {
  std::error_code ec;
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  if (ec) throw_error("{}: cannot create folder: {}", out.parent_path().string(), ec.message());
  remove_stale_siblings(out);
  const fs::path staging = beside(out, "tmp"), old = beside(out, "old");
  try {
    for (const OutputFile& f : files) {
      const fs::path path = staging / f.path;
      fs::create_directories(path.parent_path(), ec);
      if (ec) throw_error("{}: cannot create folder: {}", path.parent_path().string(), ec.message());
      write_file_atomic(path, f.bytes);
    }
    const bool replacing = fs::exists(out, ec);
    if (replacing) {
      fs::rename(out, old, ec);
      if (ec) throw_error("{}: cannot move the previous report aside: {}", out.string(), ec.message());
    }
    fs::rename(staging, out, ec);
    if (ec) {
      if (replacing) fs::rename(old, out);
      throw_error("{}: cannot rename the report into place: {}", out.string(), ec.message());
    }
    if (replacing) fs::remove_all(old, ec);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace mapsim::report
