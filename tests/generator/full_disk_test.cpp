// A full disk during generation: a clear error naming the file, no half-written file, and once space is
// freed the same command completes the same dataset. Needs a size-limited tmpfs, so root (as in CI).
#include <gtest/gtest.h>
#include <unistd.h>

#include "generator_fixtures.hpp"

namespace mapsim {
namespace {

using test::TempDir;

// A tmpfs of `size` mounted on `dir` for the test's lifetime.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ =
        ::geteuid() == 0 &&
        test::run_program({"mount", "-t", "tmpfs", "-o", "size=" + size, "tmpfs", dir.string()}).exit_code ==
            0;
  }
  ~SmallDisk() {
    if (mounted_) test::run_program({"umount", dir_.string()});
  }
  bool mounted() const { return mounted_; }
  bool grow(const std::string& size) {
    return test::run_program({"mount", "-o", "remount,size=" + size, dir_.string()}).exit_code == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

TEST(FullDisk, GenerationStopsWithAClearErrorAndContinuesOnceSpaceIsFreed) {
  TempDir dir;
  SmallDisk disk(dir / "disk", "300k");
  if (!disk.mounted()) GTEST_SKIP() << "needs root to mount a size-limited tmpfs";
  const std::vector<std::string> command = {
      MAPSIM_BINARY, "generate", "--preset", "ci", "--quiet", "--out", (dir / "disk" / "ds").string()};
  const auto full = test::run_program(command);
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find((dir / "disk" / "ds").string()), std::string::npos) << full.err;
  EXPECT_EQ(std::count(full.err.begin(), full.err.end(), '\n'), 1) << full.err;
  for (const auto& name : test::list_files(dir / "disk" / "ds")) EXPECT_FALSE(name.ends_with(".tmp")) << name;
  EXPECT_FALSE(fs::exists(dir / "disk" / "ds" / "frames.jsonl"));

  ASSERT_TRUE(disk.grow("64m"));
  const auto resumed = test::run_program(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::generate(dir / "whole");
  test::expect_same_tree(dir / "whole", dir / "disk" / "ds");
}

}  // namespace
}  // namespace mapsim
