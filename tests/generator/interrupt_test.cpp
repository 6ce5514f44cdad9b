// Ctrl-C during generation: the current frame is finished, the process says how to continue and exits
// 130, and the same command completes the same dataset.
#include <gtest/gtest.h>

#include "generator_fixtures.hpp"

namespace mapsim {
namespace {

using test::TempDir;

TEST(Interrupt, SigintStopsAfterTheCurrentFrameAndTheSameCommandContinues) {
  TempDir dir;
  test::generate(dir / "whole", {"--preset", "ci", "--threads", "1"});
  const std::vector<std::string> command = {MAPSIM_BINARY, "generate", "--preset",
                                            "ci",          "--quiet",  "--threads",
                                            "1",           "--out",    (dir / "stopped").string()};
  const auto stopped = test::run_program(command, {"MAPSIM_TEST_SIGINT_AFTER=2"});
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("interrupted: 2 of 6 frames are complete"), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find("run the same command again"), std::string::npos) << stopped.err;
  EXPECT_FALSE(fs::exists(dir / "stopped" / "frames.jsonl"));
  for (const auto& name : test::list_files(dir / "stopped")) EXPECT_FALSE(name.ends_with(".tmp")) << name;

  const auto resumed = test::run_program(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::expect_same_tree(dir / "whole", dir / "stopped");
}

TEST(Interrupt, SigintStopsTheShapesCaseBetweenUnitsToo) {
  TempDir dir;
  test::generate(dir / "whole", {"--preset", "ci", "--case", "shapes"});
  const std::vector<std::string> command = {MAPSIM_BINARY, "generate", "--preset",
                                            "ci",          "--case",   "shapes",
                                            "--quiet",     "--out",    (dir / "stopped").string()};
  const auto stopped = test::run_program(command, {"MAPSIM_TEST_SIGINT_AFTER=3"});
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("interrupted: 3 of"), std::string::npos) << stopped.err;
  const auto resumed = test::run_program(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::expect_same_tree(dir / "whole", dir / "stopped");
}

}  // namespace
}  // namespace mapsim
