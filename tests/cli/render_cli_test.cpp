// `mapsim render` and `mapsim compare` as a user runs them.
#include <gtest/gtest.h>

#include <fstream>

#include "mapsim/common/io.hpp"
#include "mapsim/renderer/render_folder.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::list_files;
using test::run_mapsim;
using test::TempDir;

const std::vector<std::string> kDroneView = {"--eye", "-150,-170,90", "--look-at", "0,0,0"};

std::vector<std::string> render_args(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"render", "--width", "96", "--height", "72", "--out", out.string()};
  args.insert(args.end(), kDroneView.begin(), kDroneView.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(RenderCli, WritesExactlyTheFilesOfTheSpec) {
  TempDir dir;
  const auto result = run_mapsim(render_args(dir / "out"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> expected = {"camera.json", "depth.npy",        "instances.png",
                                             "labels.png",  "labels_color.png", "rgb.png"};
  EXPECT_EQ(list_files(dir / "out"), expected);
  const RenderFolder folder = read_render_folder(dir / "out");
  EXPECT_EQ(folder.rgb.width(), 96);
  EXPECT_EQ(folder.depth_planar.height(), 72);
}

TEST(RenderCli, UsageErrorsExitTwoAndRuntimeErrorsOne) {
  TempDir dir;
  const auto mistyped = run_mapsim({"render", "--widht", "96", "--out", (dir / "a").string()});
  EXPECT_EQ(mistyped.exit_code, 2) << mistyped.err;
  EXPECT_NE(mistyped.err.find("--widht (did you mean --width?) (see mapsim render --help)"),
            std::string::npos)
      << mistyped.err;
  const auto no_command = run_mapsim({"rendr"});
  EXPECT_EQ(no_command.exit_code, 2);
  EXPECT_NE(no_command.err.find("'rendr' is not a command (did you mean render?)"), std::string::npos)
      << no_command.err;
  const auto far = run_mapsim({"render", "--completely-else", "--out", (dir / "c").string()});
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;  // nothing near: no guess
  const auto missing = run_mapsim(render_args(dir / "b", {"--scene", (dir / "none.obj").string()}));
  EXPECT_EQ(missing.exit_code, 1) << missing.err;
  EXPECT_EQ(run_mapsim({"--version"}).exit_code, 0);
}

// OSMesa renders unlit albedo: against Embree its RGB is reported, not held, unless --min-psnr is given.
TEST(RenderCli, CompareHoldsAnOsmesaFolderToLabelsAndDepthOnly) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "embree")).exit_code, 0);
  ASSERT_EQ(run_mapsim(render_args(dir / "osmesa", {"--backend", "osmesa"})).exit_code, 0);
  const auto unheld = run_mapsim({"compare", (dir / "embree").string(), (dir / "osmesa").string()});
  EXPECT_EQ(unheld.exit_code, 0) << unheld.out << unheld.err;
  EXPECT_NE(unheld.out.find("(not held: osmesa renders unlit albedo"), std::string::npos) << unheld.out;
  const auto held =
      run_mapsim({"compare", (dir / "embree").string(), (dir / "osmesa").string(), "--min-psnr", "30"});
  EXPECT_EQ(held.exit_code, 2) << held.out;  // shaded against unlit: far below 30 dB
  EXPECT_EQ(run_mapsim({"compare", (dir / "embree").string(), (dir / "embree").string()}).exit_code, 0);
}

TEST(RenderCli, ANonEmptyFolderIsRefusedAndForceNeverWritesOverARender) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "out")).exit_code, 0);
  const std::string before = read_text(dir / "out" / "camera.json");
  const auto again = run_mapsim(render_args(dir / "out"));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("not empty"), std::string::npos) << again.err;
  const auto forced = run_mapsim(render_args(dir / "out", {"--force"}));
  EXPECT_EQ(forced.exit_code, 1);
  EXPECT_NE(forced.err.find("rgb.png exists"), std::string::npos) << forced.err;
  EXPECT_EQ(read_text(dir / "out" / "camera.json"), before);
  // Beside other files: with --force only.
  fs::create_directories(dir / "notes");
  std::ofstream(dir / "notes" / "readme.txt") << "mine\n";
  EXPECT_EQ(run_mapsim(render_args(dir / "notes")).exit_code, 1);
  ASSERT_EQ(run_mapsim(render_args(dir / "notes", {"--force"})).exit_code, 0);
  EXPECT_EQ(list_files(dir / "notes").size(), 7u);
}

TEST(RenderCli, NormalsFlagAddsNormalsNpy) {
  TempDir dir;
  const auto result = run_mapsim(render_args(dir / "out", {"--normals"}));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "normals.npy"));
}

TEST(RenderCli, OneAndTwoThreadsGiveByteIdenticalFiles) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "one", {"--threads", "1", "--supersampling", "2"})).exit_code, 0);
  ASSERT_EQ(run_mapsim(render_args(dir / "two", {"--threads", "2", "--supersampling", "2"})).exit_code, 0);
  for (const auto& name : list_files(dir / "one"))
    EXPECT_EQ(read_file(dir / "one" / name), read_file(dir / "two" / name)) << name;
}

// A list of cameras renders each as its own command would, from one scene load.
TEST(RenderCli, CamerasFileWritesTheFolderEachCameraAloneWould) {
  TempDir dir;
  std::ofstream(dir / "cams.txt") << "# two drones\n-150 -170 90  0 0 0\n\n-150 -160 90 0 0 0  # closer\n";
  const auto listed = run_mapsim({"render", "--width", "96", "--height", "72", "--cameras",
                                  (dir / "cams.txt").string(), "--out", (dir / "list").string(), "--stats"});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("rendered 2 x 96x72"), std::string::npos) << listed.out;
  EXPECT_EQ(list_files(dir / "list").size(), 12u);  // 0000/ and 0001/, six files each
  ASSERT_EQ(run_mapsim(render_args(dir / "a")).exit_code, 0);
  ASSERT_EQ(run_mapsim({"render", "--width", "96", "--height", "72", "--out", (dir / "b").string(), "--eye",
                        "-150,-160,90", "--look-at", "0,0,0"})
                .exit_code,
            0);
  for (const auto& [alone, listed_folder] : {std::pair{"a", "0000"}, {"b", "0001"}}) {
    ASSERT_EQ(list_files(dir / alone), list_files(dir / "list" / listed_folder));
    for (const auto& name : list_files(dir / alone))
      EXPECT_EQ(read_file(dir / alone / name), read_file(dir / "list" / listed_folder / name)) << name;
  }
}

TEST(RenderCli, CompareOfIdenticalFoldersPasses) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "a")).exit_code, 0);
  const auto result = run_mapsim({"compare", (dir / "a").string(), (dir / "a").string()});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("PASS"), std::string::npos);
}

TEST(RenderCli, CompareOfDifferentViewsFailsWithExitTwoAndPrintsFigures) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "a")).exit_code, 0);
  ASSERT_EQ(run_mapsim({"render", "--width", "96", "--height", "72", "--out", (dir / "b").string(), "--eye",
                        "-150,-160,90", "--look-at", "0,0,0"})
                .exit_code,
            0);
  const auto result = run_mapsim({"compare", (dir / "a").string(), (dir / "b").string()});
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_NE(result.out.find("label agreement"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("FAIL"), std::string::npos) << result.out;
}

TEST(RenderCli, CompareOfFoldersOfDifferentSizesIsAnError) {
  TempDir dir;
  ASSERT_EQ(run_mapsim(render_args(dir / "a")).exit_code, 0);
  ASSERT_EQ(run_mapsim({"render", "--width", "50", "--height", "40", "--out", (dir / "b").string(), "--eye",
                        "-150,-170,90", "--look-at", "0,0,0"})
                .exit_code,
            0);
  const auto result = run_mapsim({"compare", (dir / "a").string(), (dir / "b").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("50x40"), std::string::npos) << result.err;
}

// Golden images: small renders kept in tests/golden/, regenerated by scripts/update_golden.sh.
void expect_matches_golden(const std::string& backend, const std::string& golden) {
  TempDir dir;
  const auto rendered = run_mapsim(render_args(dir / "out", {"--backend", backend, "--supersampling", "2"}));
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  const auto result =
      run_mapsim({"compare", (test::source_dir() / "tests/golden" / golden).string(), (dir / "out").string(),
                  "--min-psnr", "40", "--min-label-agreement", "0.998", "--max-depth-error", "0.001"});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
}

TEST(RenderCli, EmbreeRenderMatchesGoldenImages) { expect_matches_golden("embree", "embree_city_96x72"); }
TEST(RenderCli, OsmesaRenderMatchesGoldenImages) { expect_matches_golden("osmesa", "osmesa_city_96x72"); }

}  // namespace
}  // namespace mapsim
