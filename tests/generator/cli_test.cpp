// `mapsim generate`, `preview` and `stats` as a user runs them, bad input included: a one-line message
// naming what is at fault, exit 1, and nothing lost or half-written.
#include <gtest/gtest.h>

#include <fstream>

#include "generator_fixtures.hpp"
#include "mapsim/common/labels.hpp"

namespace mapsim {
namespace {

using test::run_mapsim;
using test::TempDir;

std::vector<std::string> generate_args(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"generate", "--preset", "ci", "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

void expect_user_error(const test::RunResult& result, const std::string& names) {
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(names), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

TEST(GenerateCli, ConfigWithAnUnknownKeyIsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  std::ofstream(dir / "bad.yaml") << "swarm:\n  altitude_m: 30\n  sped_mps: 4\n";
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--config", (dir / "bad.yaml").string()})),
                    "swarm.sped_mps");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GenerateCli, ImpossibleValuesNameTheirKey) {
  TempDir dir;
  std::ofstream(dir / "bad.yaml") << "camera:\n  hfov_deg: 0\n";
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--config", (dir / "bad.yaml").string()})),
                    "camera.hfov_deg");
  std::ofstream(dir / "edges.yaml") << "edges:\n  indices: [3, 99]\n";
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--config", (dir / "edges.yaml").string()})),
                    "edges.indices: 99");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GenerateCli, NonEmptyForeignFolderIsRefusedAndLeftAsItWas) {
  TempDir dir;
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "precious";
  expect_user_error(run_mapsim(generate_args(dir / "mine")), "not a MAPSim dataset");
  EXPECT_EQ(test::list_files(dir / "mine"), std::vector<std::string>{"thesis.tex"});
  EXPECT_EQ(read_text(dir / "mine" / "thesis.tex"), "precious");
}

TEST(GenerateCli, DatasetOfAnotherConfigIsRefusedNamingTheDifference) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto before = test::list_files(dir / "ds");
  const std::string frames = read_text(dir / "ds" / "frames.jsonl");
  expect_user_error(run_mapsim(generate_args(dir / "ds", {"--seed", "5"})), "seed differs");
  EXPECT_EQ(test::list_files(dir / "ds"), before);
  EXPECT_EQ(read_text(dir / "ds" / "frames.jsonl"), frames);
}

TEST(GenerateCli, ForceWritesBesideForeignFilesAndLeavesThemAlone) {
  TempDir dir;
  fs::create_directories(dir / "ds");
  write_text_atomic(dir / "ds" / "notes.txt", "mine");
  ASSERT_NE(run_mapsim(generate_args(dir / "ds")).exit_code, 0);
  const auto forced = run_mapsim(generate_args(dir / "ds", {"--force"}));
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(read_text(dir / "ds" / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(dir / "ds" / "frames.jsonl"));
  // Once it holds the dataset, the same command resumes it without --force.
  EXPECT_EQ(run_mapsim(generate_args(dir / "ds")).exit_code, 0);
}

TEST(GenerateCli, UnwritableOutputFolderIsRefused) {
  expect_user_error(run_mapsim(generate_args("/proc/mapsim-dataset")), "/proc/mapsim-dataset");
}

TEST(GenerateCli, ShardOutOfRangeOrMalformedIsRefused) {
  TempDir dir;
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--shard", "3/2"})), "--shard 3/2");
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--shard", "one/two"})), "--shard one/two");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GenerateCli, UnknownCaseAndPresetListTheKnownOnes) {
  TempDir dir;
  expect_user_error(run_mapsim(generate_args(dir / "out", {"--case", "crowd"})), "srms, mrms, mrmps");
  expect_user_error(run_mapsim({"generate", "--preset", "tiny", "--out", (dir / "out").string()}),
                    "ci, cpu, paper");
}

TEST(GenerateCli, StatsFlagPrintsRenderOnlyAndEndToEndRates) {
  TempDir dir;
  const auto result = run_mapsim(generate_args(dir / "ds", {"--stats"}));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("render only:"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("end to end:"), std::string::npos) << result.out;
}

TEST(GenerateCli, ProgressGoesToStderrUnlessQuiet) {
  TempDir dir;
  const auto loud = run_mapsim({"generate", "--preset", "ci", "--out", (dir / "a").string()});
  ASSERT_EQ(loud.exit_code, 0);
  EXPECT_NE(loud.err.find("6/6 frames"), std::string::npos) << loud.err;
  const auto quiet = run_mapsim(generate_args(dir / "b"));
  EXPECT_EQ(quiet.err, "");
}

TEST(PreviewCli, ContactSheetHasARowPerAgentOfRgbNoiseRgbDepthAndLabels) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto result =
      run_mapsim({"preview", (dir / "ds").string(), "--frame", "4", "--out", (dir / "sheet.png").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Image<Rgb8> sheet = read_png_rgb(dir / "sheet.png");
  constexpr int kTitles = 18;  // the strip naming the columns
  EXPECT_EQ(sheet.width(), 4 * 96);
  EXPECT_EQ(sheet.height(), kTitles + 5 * 96);
  // The labels column is drawn in the palette: its top-left pixel has a class colour.
  const Rgb8 label_pixel = sheet(3 * 96 + 10, kTitles + 10);
  EXPECT_NE(std::find(kClassPalette.begin(), kClassPalette.end(), label_pixel), kClassPalette.end());
  // Each column's title is written in black on white above it.
  for (int column = 0; column < 4; ++column) {
    int dark = 0;
    for (int y = 0; y < kTitles; ++y)
      for (int x = column * 96; x < column * 96 + 96; ++x) dark += sheet(x, y)[0] < 128;
    EXPECT_GT(dark, 20) << "column " << column << " has no title";
  }
}

TEST(PreviewCli, FrameBeyondTheDatasetIsAnError) {
  TempDir dir;
  test::generate(dir / "ds");
  expect_user_error(
      run_mapsim({"preview", (dir / "ds").string(), "--frame", "6", "--out", (dir / "s.png").string()}),
      "frames 0..5");
  EXPECT_FALSE(fs::exists(dir / "s.png"));
}

TEST(StatsCli, PrintsFrameCountsAndEveryClassFrequency) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto result = run_mapsim({"stats", (dir / "ds").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("6 frames x 5 agents = 30 agent-frames on 2 edges"), std::string::npos)
      << result.out;
  for (const auto name : kClassNames)
    EXPECT_NE(result.out.find(std::string(name)), std::string::npos) << name;
}

TEST(StatsCli, FolderWithoutADatasetIsAnError) {
  TempDir dir;
  expect_user_error(run_mapsim({"stats", dir.path().string()}), "no frames.jsonl");
}

}  // namespace
}  // namespace mapsim
