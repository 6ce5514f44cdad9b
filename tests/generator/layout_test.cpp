// The AirSim-MAP compatible root of SPEC section 8, exactly, and what the native files hold.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include "generator_fixtures.hpp"
#include "mapsim/generator/airsim_images.hpp"
#include "mapsim/scenes/road_graph.hpp"

namespace mapsim {
namespace {

using test::TempDir;

const std::vector<std::string> kMrmpsCameras = {"DroneNN_main", "DroneNP_main", "DronePN_main",
                                                "DronePP_main", "DroneZZ_main"};

// The ci preset flies the first two edges of a 3 x 2 grid of 80 m, three frames each.
std::vector<std::string> ci_edge_folders() {
  const RoadGraph graph = grid_road_graph(3, 2, 80);
  return {graph.edges[0].folder, graph.edges[1].folder};
}

TEST(DatasetLayout, AirsimRootHoldsExactlyTheFilesOfSpecSection8) {
  TempDir dir;
  test::generate(dir / "ds");
  std::vector<std::string> expected = {"gt_mimo_communicate.txt"};
  for (const auto& edge : ci_edge_folders())
    for (const auto& camera : kMrmpsCameras)
      for (const std::string frame : {"000000", "000001", "000002"}) {
        for (const std::string modality : {"scene", "segmentation_decoded", "depth_encoded"})
          expected.push_back(modality + "/async_rotate_fog_000_clear/" + edge + "/" + camera + "/" + frame +
                             ".png");
        expected.push_back("pose/async_rotate_fog_000_clear/" + edge + "/" + camera + "/" + frame + ".txt");
      }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(test::list_files(dir / "ds" / "airsim-mrmps-data"), expected);
  EXPECT_TRUE(fs::exists(dir / "ds" / "meta.json"));
  EXPECT_TRUE(fs::exists(dir / "ds" / "frames.jsonl"));
}

TEST(DatasetLayout, MimoLabelLinesHaveTheReferenceFormatAndKeyAnExistingImage) {
  TempDir dir;
  test::generate(dir / "ds");
  const fs::path root = dir / "ds" / "airsim-mrmps-data";
  std::istringstream lines(read_text(root / "gt_mimo_communicate.txt"));
  const std::regex format(
      R"(\(0, 0, 0, 0, 0\) \(0, 1, 2, 3, 4\) airsim-mrmps-data/scene/async_rotate_fog_000_clear/([^/]+)/DroneNN_main/(\d{6}))");
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, format)) << line;
    // The reference loader keys a label by "<edge folder>/<frame>.png" of the image it belongs to.
    EXPECT_TRUE(fs::exists(root / "scene/async_rotate_fog_000_clear" / match[1].str() / "DroneZZ_main" /
                           (match[2].str() + ".png")))
        << line;
    ++count;
  }
  EXPECT_EQ(count, 6);
}

TEST(DatasetLayout, SrmsCaseUsesItsCamerasAndWhenToCommunicateLines) {
  TempDir dir;
  test::generate(dir / "ds", {"--preset", "ci", "--case", "srms"});
  const fs::path root = dir / "ds" / "airsim-srms-data";
  std::set<std::string> cameras;
  for (const auto& e :
       fs::directory_iterator(root / "scene/async_rotate_fog_000_clear" / ci_edge_folders()[0]))
    cameras.insert(e.path().filename().string());
  EXPECT_EQ(cameras, (std::set<std::string>{"normal1", "normal2", "normal3", "normal4", "target"}));
  std::istringstream lines(read_text(root / "gt_when_to_communicate.txt"));
  const std::regex format(R"((\d+) -1 airsim-srms-data/scene/async_rotate_fog_000_clear/[^/]+/target/\d{6})");
  std::string line;
  int index = 0;
  while (std::getline(lines, line)) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, format)) << line;
    EXPECT_EQ(std::stoi(match[1].str()), index++);
  }
  EXPECT_EQ(index, 6);
}

TEST(DatasetLayout, SegmentationHasTheClassIdInEveryChannelAndMatchesNativeLabels) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto agent = test::read_frames(dir / "ds")[2]["agents"][1];
  const Image<Rgb8> decoded = read_png_rgb(dir / "ds" / agent["segmentation"].get<std::string>());
  const Image<uint8_t> labels = read_png_u8(dir / "ds" / agent["labels"].get<std::string>());
  ASSERT_EQ(decoded.size(), labels.size());
  std::set<uint8_t> classes;
  for (size_t i = 0; i < labels.size(); ++i) {
    const Rgb8 p = decoded.data()[i];
    ASSERT_TRUE(p[0] == labels.data()[i] && p[1] == p[0] && p[2] == p[0]) << i;
    classes.insert(p[0]);
  }
  EXPECT_GE(classes.size(), 3u);
}

TEST(DatasetLayout, DepthEncodedPngHoldsTheFloatBytesOfTheNativeDepth) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto agent = test::read_frames(dir / "ds")[0]["agents"][0];
  const Image<float> encoded = read_depth_rgba_png(dir / "ds" / agent["depth_encoded"].get<std::string>());
  const Image<float> native = read_npy_f32(dir / "ds" / agent["depth"].get<std::string>());
  ASSERT_EQ(encoded.size(), native.size());
  EXPECT_EQ(std::memcmp(encoded.data(), native.data(), native.size() * sizeof(float)), 0);
  const float d = native(48, 80);  // the lower image half looks down at the ground at 40 m
  EXPECT_TRUE(std::isfinite(d) && d > 1 && d < 200) << d;
}

TEST(DatasetLayout, PoseFileIsTimestampPositionAndUnitQuaternionOfWorldFromCamera) {
  TempDir dir;
  test::generate(dir / "ds");
  const auto frame = test::read_frames(dir / "ds")[1];
  const auto agent = frame["agents"][3];
  std::istringstream lines(read_text(dir / "ds" / agent["pose"].get<std::string>()));
  std::vector<double> values;
  std::string line;
  while (std::getline(lines, line)) values.push_back(std::stod(line));
  ASSERT_EQ(values.size(), 8u);
  EXPECT_DOUBLE_EQ(values[0], frame["time_s"].get<double>() * 1e9);
  const Eigen::Quaterniond q(values[7], values[4], values[5], values[6]);  // file order qx, qy, qz, qw
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  Mat4d world_from_camera;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) world_from_camera(r, c) = agent["world_from_camera"][r][c];
  EXPECT_TRUE(q.toRotationMatrix().isApprox(world_from_camera.topLeftCorner<3, 3>(), 1e-12));
  EXPECT_TRUE(
      Vec3d(values[1], values[2], values[3]).isApprox(world_from_camera.topRightCorner<3, 1>(), 1e-12));
}

TEST(DatasetLayout, MetaHoldsClassesIntrinsicsAgentsSeedAndResolvedConfig) {
  TempDir dir;
  test::generate(dir / "ds", {"--preset", "ci", "--seed", "77"});
  const auto meta = test::read_json(dir / "ds" / "meta.json");
  EXPECT_EQ(meta["classes"].size(), 11u);
  EXPECT_EQ(meta["classes"][4]["name"], "sky");
  EXPECT_EQ(meta["agents"].size(), 5u);
  EXPECT_EQ(meta["seed"], 77);
  EXPECT_EQ(meta["config"]["seed"], 77);
  EXPECT_DOUBLE_EQ(meta["K"][0][2].get<double>(), 48.0);  // cx = W / 2
  EXPECT_EQ(meta["frames"], 6);
}

}  // namespace
}  // namespace mapsim
