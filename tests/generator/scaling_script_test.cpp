// bench/scaling.sh at the ci preset: one round prints each configuration's ratio to the 1 x 1 and the
// ceiling's, having found every dataset equal to the 1 x 1's; a non-empty --out is refused.
#include <gtest/gtest.h>

#include <regex>

#include "generator_fixtures.hpp"

namespace mapsim {
namespace {

using test::TempDir;

test::RunResult scaling(const fs::path& out) {
  return test::run_program({(test::source_dir() / "bench/scaling.sh").string(), "--preset", "ci", "--case",
                            "srms", "--rounds", "1", "--out", out.string(), "--mapsim", MAPSIM_BINARY},
                           {"ASAN_OPTIONS=detect_leaks=0"});
}

TEST(ScalingScript, OneRoundPrintsTheRatiosOfDatasetsEqualToTheOneThreadOne) {
  if (!fs::exists("/usr/bin/mpirun")) GTEST_SKIP() << "no /usr/bin/mpirun";
  TempDir dir;
  const test::RunResult result = scaling(dir / "out");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const std::regex round(
      R"(round 1: 1 x 1 [0-9.]+ s \| 1 x 2 threads [0-9.]+ s = [0-9.]+x \| 2 ranks x 1 [0-9.]+ s = [0-9.]+x \| )"
      R"(2 copies of 1 x 1 at once [0-9.]+ s = [0-9.]+x \(the ceiling\))");
  EXPECT_TRUE(std::regex_search(result.out, round)) << result.out;
  EXPECT_TRUE(fs::is_empty(dir / "out")) << "the datasets are removed once compared";
}

TEST(ScalingScript, RefusesANonEmptyOut) {
  TempDir dir;
  fs::create_directories(dir / "out");
  write_text_atomic(dir / "out" / "keep.txt", "mine\n");
  const test::RunResult result = scaling(dir / "out");
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_NE(result.err.find("not empty"), std::string::npos) << result.err;
  EXPECT_EQ(read_text(dir / "out" / "keep.txt"), "mine\n");
}

}  // namespace
}  // namespace mapsim
