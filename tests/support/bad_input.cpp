#include "bad_input.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mapsim::test {

namespace fs = std::filesystem;

namespace {

// Every file and folder under `dir` with its contents, to see that nothing changed.
std::vector<std::string> snapshot(const fs::path& dir) {
  std::vector<std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string entry = fs::relative(e.path(), dir).string();
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      entry += "=" + bytes.str();
    } else {
      entry += "/";
    }
    entries.push_back(std::move(entry));
  }
  std::sort(entries.begin(), entries.end());
  return entries;
}

std::string replace_dir(std::string text, const fs::path& dir) {
  const std::string key = "{dir}";
  if (const size_t at = text.find(key); at != std::string::npos) text.replace(at, key.size(), dir.string());
  return text;
}

}  // namespace

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string bad_input_name(const testing::TestParamInfo<BadInput>& info) { return info.param.name; }

void expect_refused_cleanly(const BadInput& c) {
  TempDir dir;
  const std::vector<std::string> args = c.setup(dir.path());
  const std::vector<std::string> before = snapshot(dir.path());
  const RunResult result = run_mapsim(args);
  testing::Test::RecordProperty("message", result.err);
  EXPECT_EQ(result.signal, 0) << result.err;
  EXPECT_GT(result.exit_code, 0) << result.out;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  for (const std::string& part : c.message)
    EXPECT_NE(result.err.find(replace_dir(part, dir.path())), std::string::npos)
        << "expected '" << replace_dir(part, dir.path()) << "' in: " << result.err;
  EXPECT_EQ(snapshot(dir.path()), before) << "something was written";
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace mapsim::test
