// Every command's --help ends with examples, and the examples run as they stand.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <sstream>

#include "test_support.hpp"

namespace mapsim {
namespace {

using test::run_mapsim;

const std::vector<std::string> kCommands = {"render",  "compare", "city",  "shapes", "generate",
                                            "preview", "stats",   "bench", "report"};

// The argument lists of the "  mapsim ..." lines after "Examples:" in `help`.
std::vector<std::vector<std::string>> examples_in(const std::string& help) {
  std::vector<std::vector<std::string>> examples;
  std::istringstream lines(help.substr(std::min(help.size(), help.find("\nExamples:"))));
  for (std::string line; std::getline(lines, line);) {
    if (!line.starts_with("  mapsim ")) continue;
    std::istringstream words(line.substr(9));
    examples.emplace_back(std::istream_iterator<std::string>(words), std::istream_iterator<std::string>());
  }
  return examples;
}

TEST(Help, EveryCommandEndsWithItsOwnExamples) {
  for (const std::string& command : kCommands) {
    const auto help = run_mapsim({command, "--help"});
    ASSERT_EQ(help.exit_code, 0) << command << ": " << help.err;
    const auto examples = examples_in(help.out);
    ASSERT_FALSE(examples.empty()) << command << " --help has no examples:\n" << help.out;
    for (const auto& example : examples) EXPECT_EQ(example.front(), command) << help.out;
  }
  EXPECT_FALSE(examples_in(run_mapsim({"--help"}).out).empty());
}

TEST(Help, TheExamplesRunInAnEmptyFolder) {
  test::TempDir dir;
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  for (const char* command : {"generate", "preview", "stats", "render", "compare", "city", "shapes"})
    for (const auto& example : examples_in(run_mapsim({command, "--help"}).out)) {
      const auto result = run_mapsim(example);
      EXPECT_EQ(result.exit_code, 0) << "mapsim " << ::testing::PrintToString(example) << ": " << result.err;
    }
  std::filesystem::current_path(before);
}

}  // namespace
}  // namespace mapsim
