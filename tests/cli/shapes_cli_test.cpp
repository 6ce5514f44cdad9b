// `mapsim shapes` as a user runs it: the procedural CAD library written in ModelNet40's layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "mapsim/common/io.hpp"
#include "mapsim/scenes/cad_library.hpp"
#include "mapsim/scenes/off_io.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::TempDir;

TEST(ShapesCommand, WritesModelNetLayoutForTheChosenClasses) {
  TempDir dir;
  const auto result = test::run_mapsim({"shapes", "--out", (dir / "out").string(), "--per-class", "3",
                                        "--classes", "chair,airplane", "--seed", "5"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> expected = {"airplane/test/airplane_0003.off",
                                             "airplane/train/airplane_0001.off",
                                             "airplane/train/airplane_0002.off",
                                             "chair/test/chair_0003.off",
                                             "chair/train/chair_0001.off",
                                             "chair/train/chair_0002.off",
                                             "meta.json"};
  EXPECT_EQ(test::list_files(dir / "out"), expected);
  const auto meta = nlohmann::json::parse(read_text(dir / "out/meta.json"));
  EXPECT_EQ(meta["classes"], nlohmann::json({"airplane", "chair"}));
  EXPECT_EQ(meta["per_class"], 3);
  EXPECT_EQ(meta["seed"], 5);
  // The files hold the library's models: nnnn is the 1-based instance index.
  const CadModel chair = make_cad_model(modelnet40_class_id("chair"), 2, 5);
  EXPECT_EQ(read_text(dir / "out/chair/test/chair_0003.off"), format_off(chair.positions, chair.triangles));
}

TEST(ShapesCommand, DefaultFractionPutsTheLastFifthOfEachClassInTest) {
  TempDir dir;
  const auto result =
      test::run_mapsim({"shapes", "--out", dir.path().string(), "--per-class", "10", "--classes", "cup"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto files = test::list_files(dir.path());
  EXPECT_EQ(
      std::count_if(files.begin(), files.end(), [](const auto& f) { return f.starts_with("cup/train/"); }),
      8);
  EXPECT_EQ(files[0], "cup/test/cup_0009.off");
  EXPECT_EQ(files[1], "cup/test/cup_0010.off");
}

TEST(ShapesCommand, UnknownClassFailsNamingTheFlagAndWritesNothing) {
  TempDir dir;
  const auto result =
      test::run_mapsim({"shapes", "--out", (dir / "out").string(), "--classes", "chair,sofaa"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--classes"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("'sofaa'"), std::string::npos) << result.err;
  EXPECT_TRUE(test::list_files(dir / "out").empty());
}

TEST(ShapesCommand, BadCountsAndNonEmptyFolderAreRefused) {
  TempDir dir;
  auto result = test::run_mapsim({"shapes", "--out", (dir / "a").string(), "--per-class", "0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--per-class"), std::string::npos) << result.err;
  result = test::run_mapsim({"shapes", "--out", (dir / "a").string(), "--test-fraction", "1.5"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--test-fraction"), std::string::npos) << result.err;
  write_text_atomic(dir / "keep.txt", "user data\n");
  result = test::run_mapsim({"shapes", "--out", dir.path().string(), "--per-class", "1"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("not empty"), std::string::npos) << result.err;
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"keep.txt"});
}

TEST(ModelNetFolder, ReadsWhatMapsimShapesWrites) {
  TempDir dir;
  const auto result = test::run_mapsim({"shapes", "--out", dir.path().string(), "--per-class", "2",
                                        "--classes", "lamp,tent", "--test-fraction", "0.5"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto entries = scan_modelnet_folder(dir.path());
  ASSERT_EQ(entries.size(), 4u);
  for (const auto& e : entries) EXPECT_GT(read_off(e.path).triangles.size(), 0u) << e.path;
  EXPECT_EQ(entries[3].path, dir / "tent/test/tent_0002.off");
}

}  // namespace
}  // namespace mapsim
