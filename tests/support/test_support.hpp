#pragma once
// Helpers shared by the test suites: temporary folders and running the mapsim binary.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mapsim::test {

// A fresh empty folder under the build's temporary area, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct RunResult {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string out;
  std::string err;
};

// Runs the built `mapsim` with `args`, capturing stdout and stderr.
RunResult run_mapsim(const std::vector<std::string>& args);

// Files (recursively) under `dir`, relative to it, sorted.
std::vector<std::string> list_files(const std::filesystem::path& dir);

std::filesystem::path source_dir();

// The message of the mapsim::Error that `f` throws, or "" when it throws none.
std::string error_of(const std::function<void()>& f);

}  // namespace mapsim::test
