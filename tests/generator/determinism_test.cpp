// The guarantees: byte-identical datasets for any thread count, shard count or MPI rank count, and a
// killed run completed by running the same command again.
#include <gtest/gtest.h>

#include "generator_fixtures.hpp"

namespace mapsim {
namespace {

using test::TempDir;

TEST(Determinism, OneAndTwoThreadsWriteIdenticalDatasets) {
  TempDir dir;
  test::generate(dir / "one", {"--preset", "ci", "--threads", "1"});
  test::generate(dir / "two", {"--preset", "ci", "--threads", "2"});
  test::expect_same_tree(dir / "one", dir / "two");
}

TEST(Determinism, TwoShardsTogetherWriteTheSameDatasetAsOneRun) {
  TempDir dir;
  test::generate(dir / "whole");
  test::generate(dir / "sharded", {"--preset", "ci", "--shard", "1/2"});
  EXPECT_FALSE(fs::exists(dir / "sharded" / "frames.jsonl")) << "complete after one shard of two";
  test::generate(dir / "sharded", {"--preset", "ci", "--shard", "0/2"});
  test::expect_same_tree(dir / "whole", dir / "sharded");
}

TEST(Determinism, SecondRunOfACompleteDatasetRendersNothingAndChangesNothing) {
  TempDir dir;
  test::generate(dir / "a");
  test::generate(dir / "b");
  const auto result =
      test::run_mapsim({"generate", "--preset", "ci", "--quiet", "--out", (dir / "b").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("0 rendered now, 6 already there"), std::string::npos) << result.out;
  test::expect_same_tree(dir / "a", dir / "b");
}

// Killed in the middle of file write N: the partial file is never under its final name, and the same
// command completes the dataset, byte-identical to an uninterrupted run.
void expect_resumed_run_matches(int kill_at_write) {
  TempDir dir;
  test::generate(dir / "whole");
  const std::vector<std::string> command = {
      MAPSIM_BINARY, "generate", "--preset", "ci", "--quiet", "--out", (dir / "killed").string()};
  const auto killed = test::run_program(command, {"MAPSIM_TEST_KILL_AT=" + std::to_string(kill_at_write)});
  ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  EXPECT_FALSE(fs::exists(dir / "killed" / "frames.jsonl"));
  const auto resumed = test::run_program(std::vector<std::string>(command.begin(), command.end()));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::expect_same_tree(dir / "whole", dir / "killed");
}

TEST(Resume, KilledInTheFirstUnitCompletesIdentically) { expect_resumed_run_matches(3); }
// Unit 0 of the ci preset: 5 agents x 11 files (7 clean and native, 4 in the noise root), the 2 degraded
// agents' native degraded images, then the record.
TEST(Resume, KilledWritingAUnitRecordCompletesIdentically) { expect_resumed_run_matches(58); }
TEST(Resume, KilledInALaterUnitCompletesIdentically) { expect_resumed_run_matches(100); }

TEST(Resume, KilledRunLeavesOnlyCompleteFilesUnderFinalNames) {
  TempDir dir;
  // One thread: exactly one file is being written when the process dies.
  const auto killed = test::run_program({MAPSIM_BINARY, "generate", "--preset", "ci", "--quiet", "--threads",
                                         "1", "--out", (dir / "killed").string()},
                                        {"MAPSIM_TEST_KILL_AT=50"});
  ASSERT_EQ(killed.signal, SIGKILL);
  size_t temporaries = 0;
  for (const auto& name : test::list_files(dir / "killed")) {
    const fs::path path = dir / "killed" / name;
    if (path.filename().string().ends_with(".tmp")) {
      ++temporaries;
    } else if (name.starts_with("airsim-mrmps-data/scene/") ||
               name.starts_with("airsim-mrmps-data/segmentation")) {
      EXPECT_NO_THROW(read_png_rgb(path)) << name;  // scene and segmentation: complete RGB PNGs
    }
  }
  EXPECT_EQ(temporaries, 1u);  // the file being written when the process died
}

TEST(Distributed, TwoMpiRanksWriteTheSameDatasetAsOneProcess) {
  if (!fs::exists("/usr/bin/mpirun")) GTEST_SKIP() << "no /usr/bin/mpirun";
  TempDir dir;
  test::generate(dir / "one");
  // Open MPI leaves its unloaded components' memory allocated at exit, where LeakSanitizer cannot tell
  // whose it is: a sanitized build checks the ranks for memory errors and undefined behaviour, not leaks.
  const auto result = test::run_program(
      {"/usr/bin/mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", MAPSIM_BINARY, "generate",
       "--preset", "ci", "--quiet", "--out", (dir / "two").string()},
      {"ASAN_OPTIONS=detect_leaks=0"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  test::expect_same_tree(dir / "one", dir / "two");
  // Rank 0 alone reports: one summary line.
  EXPECT_EQ(result.out.find("frames:"), result.out.rfind("frames:")) << result.out;
}

}  // namespace
}  // namespace mapsim
