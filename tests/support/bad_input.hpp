#pragma once
// The harness of every bad-input table (docs/reliability.md): each row is one CTest case, run in a fresh
// folder, and passes when mapsim refuses it cleanly.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mapsim::test {

struct BadInput {
  const char* name;  // the test's name, and its row in docs/reliability.md
  // Writes the case's input files under `dir` and returns mapsim's arguments; output goes under dir.
  std::function<std::vector<std::string>(const std::filesystem::path& dir)> setup;
  std::vector<std::string> message;  // substrings of the one-line message ("{dir}" = the test folder)
};

// gtest prints a parameter in test listings (and so in CTest's names): the case's name, not its bytes.
void PrintTo(const BadInput& c, std::ostream* os);
std::string bad_input_name(const testing::TestParamInfo<BadInput>& info);

// Runs the case: one line on stderr holding every part of `message`, a non-zero exit (not a signal),
// and no file or folder under the test folder appears or changes. Records the line as the test's
// "message" property (the docs' tables are made from these).
void expect_refused_cleanly(const BadInput& c);

// Writes `text` at `path`, creating its folders (test input, so not atomic).
void write(const std::filesystem::path& path, const std::string& text);

}  // namespace mapsim::test
