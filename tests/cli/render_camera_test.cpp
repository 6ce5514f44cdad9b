// How a user points the camera at a scene or mesh they do not know: --frame-from, --stats bounds,
// --mesh-up, the inside-an-object warning, and --K with --fov refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/render_folder.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;
using test::run_mapsim;
using test::TempDir;

constexpr uint8_t kSky = static_cast<uint8_t>(SemanticClass::kSky);

// An axis-aligned box from (0, 0, 0) to `size` as OBJ, its faces wound outwards.
void write_box_obj(const fs::path& path, const Vec3d& size) {
  std::ofstream obj(path);
  for (int i = 0; i < 8; ++i)
    obj << "v " << (i & 1 ? size.x() : 0) << ' ' << (i & 2 ? size.y() : 0) << ' ' << (i & 4 ? size.z() : 0)
        << '\n';
  obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

TEST(RenderCamera, FrameFromKeepsTheWholeSceneInsideTheImage) {
  TempDir dir;
  const auto result = run_mapsim({"render", "--frame-from", "1,-1,1", "--width", "64", "--height", "48",
                                  "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const RenderFolder folder = read_render_folder(dir / "out");
  const Image<uint8_t>& labels = folder.labels;
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(labels(x, 0), kSky) << x;
    EXPECT_EQ(labels(x, 47), kSky) << x;
  }
  for (int y = 0; y < 48; ++y) {
    EXPECT_EQ(labels(0, y), kSky) << y;
    EXPECT_EQ(labels(63, y), kSky) << y;
  }
  EXPECT_NE(labels(32, 24), kSky);  // the city fills the middle
}

TEST(RenderCamera, FrameFromStraightAboveTakesYAsTheImageUp) {
  TempDir dir;
  const auto result = run_mapsim({"render", "--frame-from", "0,0,1", "--width", "32", "--height", "32",
                                  "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const Pose world_from_camera = read_render_folder(dir / "out").camera.world_from_camera;
  EXPECT_NEAR(world_from_camera.linear().col(1).y(), -1.0, 1e-9);  // camera y (image down) is world -y
}

TEST(RenderCamera, StatsPrintTheSceneBoundsAndTheCamera) {
  TempDir dir;
  write_box_obj(dir / "box.obj", {2, 3, 4});
  const auto result =
      run_mapsim({"render", "--scene", (dir / "box.obj").string(), "--frame-from", "1,0,0", "--width", "16",
                  "--height", "16", "--stats", "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("bounds: min (0, 0, 0), max (2, 3, 4) m"), std::string::npos) << result.out;
}

TEST(RenderCamera, MeshUpYStandsAYUpMeshUpright) {
  TempDir dir;
  write_box_obj(dir / "tall.obj", {1, 10, 1});  // tall along y, as Y-up tools write it
  const auto result =
      run_mapsim({"render", "--scene", (dir / "tall.obj").string(), "--mesh-up", "y", "--frame-from", "1,0,0",
                  "--width", "16", "--height", "16", "--stats", "--out", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("max (1, 0, 10) m"), std::string::npos) << result.out;  // y up becomes z up
}

TEST(RenderCamera, MeshUpWithASceneFileIsAnError) {
  TempDir dir;
  const auto result =
      run_mapsim({"render", "--scene", (test::source_dir() / "scenes/examples/grid_city.yaml").string(),
                  "--mesh-up", "y", "--frame-from", "1,0,0", "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("each entry's `up:` key"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(RenderCamera, ACameraInsideAnObjectIsWarnedAboutAndOneOutsideIsNot) {
  TempDir dir;
  write_box_obj(dir / "box.obj", {4, 4, 4});
  const std::vector<std::string> base = {
      "render", "--scene", (dir / "box.obj").string(), "--width", "16", "--height", "16", "--look-at",
      "10,2,2", "--eye"};
  auto inside = base, outside = base;
  inside.insert(inside.end(), {"2,2,2", "--out", (dir / "inside").string()});
  outside.insert(outside.end(), {"-5,2,2", "--out", (dir / "outside").string()});
  const auto in = run_mapsim(inside), out = run_mapsim(outside);
  ASSERT_EQ(in.exit_code, 0) << in.err;
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_NE(in.err.find("warning: the camera at (2, 2, 2) is inside an object"), std::string::npos) << in.err;
  EXPECT_EQ(out.err.find("warning"), std::string::npos) << out.err;
}

TEST(RenderCamera, KWithFovIsAUsageError) {
  TempDir dir;
  const auto result = run_mapsim({"render", "--K", "50,50,32,24", "--fov", "60", "--frame-from", "1,0,0",
                                  "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("excludes"), std::string::npos) << result.err;
}

TEST(RenderCamera, NoCameraIsAnErrorNamingEveryWay) {
  TempDir dir;
  const auto result = run_mapsim({"render", "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--eye and --look-at, as --frame-from"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--cameras FILE"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace mapsim
