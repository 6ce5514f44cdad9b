// Multi-view geometry on generated data: a pixel of agent i, unprojected with its depth and pose and
// projected into agent j, lands where j sees the same depth and the same class.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "generator_fixtures.hpp"
#include "mapsim/renderer/camera.hpp"

namespace mapsim {
namespace {

using test::TempDir;

struct View {
  Camera camera;
  Image<float> depth;
  Image<uint8_t> labels;
};

std::vector<View> read_views(const fs::path& dataset, size_t frame) {
  const auto meta = test::read_json(dataset / "meta.json");
  Mat3d K;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = meta["K"][r][c];
  std::vector<View> views;
  const auto frames = test::read_frames(dataset);
  for (const auto& agent : frames[frame]["agents"]) {
    View v;
    v.camera.intrinsics = Intrinsics::from_K(meta["image_size"]["width"], meta["image_size"]["height"], K);
    Mat4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = agent["world_from_camera"][r][c];
    v.camera.world_from_camera.matrix() = m;
    v.depth = read_npy_f32(dataset / agent["depth"].get<std::string>());
    v.labels = read_png_u8(dataset / agent["labels"].get<std::string>());
    views.push_back(std::move(v));
  }
  return views;
}

struct Agreement {
  size_t landed = 0;      // pixels of i that project inside j's image, in front of it
  size_t same_depth = 0;  // ... where j sees the point itself (not something in front of it)
  size_t same_class = 0;  // ... and the same class
};

Agreement reproject(const View& i, const Camera& j_camera, const View& j) {
  Agreement a;
  for (int y = 0; y < i.depth.height(); ++y)
    for (int x = 0; x < i.depth.width(); ++x) {
      const float d = i.depth(x, y);
      if (!std::isfinite(d)) continue;
      const Vec3d point = i.camera.unproject(x + 0.5, y + 0.5, d);
      const auto uv = j_camera.project(point);
      if (!uv) continue;
      const int u = static_cast<int>(std::floor(uv->x())), v = static_cast<int>(std::floor(uv->y()));
      if (u < 0 || v < 0 || u >= j.depth.width() || v >= j.depth.height()) continue;
      ++a.landed;
      const double z_in_j = (j_camera.world_from_camera.inverse() * point).z();
      // Neighbouring pixels differ in depth by a pixel's footprint: a few per cent at grazing angles.
      if (std::abs(j.depth(u, v) - z_in_j) < 0.03 * z_in_j + 0.1) {
        ++a.same_depth;
        if (j.labels(u, v) == i.labels(x, y)) ++a.same_class;
      }
    }
  return a;
}

// A formation close enough for every pair of views to overlap: no yaw, 6 m apart.
fs::path overlapping_dataset(const TempDir& dir) {
  const fs::path config = dir / "overlap.yaml";
  std::ofstream(config)
      << "swarm:\n  formation_spacing_m: 6\n  agents:\n"
         "    - {offset_m: [-6, -6]}\n    - {offset_m: [-6, 6]}\n    - {offset_m: [6, -6]}\n"
         "    - {offset_m: [6, 6]}\n    - {offset_m: [0, 0]}\n"
         "camera: {pitch_deg: 60, width: 96, height: 96}\n";
  test::generate(dir / "ds", {"--preset", "ci", "--config", config.string()});
  return dir / "ds";
}

TEST(MultiView, ReprojectedPixelsLandWhereTheOtherAgentSeesTheSameDepthAndClass) {
  TempDir dir;
  const auto views = read_views(overlapping_dataset(dir), 1);
  ASSERT_EQ(views.size(), 5u);
  for (size_t j = 0; j < 4; ++j) {
    const Agreement a = reproject(views[4], views[j].camera, views[j]);
    ASSERT_GT(a.landed, 2000u) << "agent " << j;
    EXPECT_GT(static_cast<double>(a.same_depth) / a.landed, 0.8) << "agent " << j;
    // Coplanar class borders on the ground (road, sidewalk, lots) agree in depth but not always in class
    // at the nearest pixel: a few per cent at 96 x 96.
    EXPECT_GT(static_cast<double>(a.same_class) / a.same_depth, 0.93) << "agent " << j;
  }
}

TEST(MultiView, AWrongPoseBreaksTheAgreement) {
  TempDir dir;
  const auto views = read_views(overlapping_dataset(dir), 1);
  // Agent 0's images with agent 3's pose: the check above must see the difference.
  const Agreement a = reproject(views[4], views[3].camera, views[0]);
  ASSERT_GT(a.landed, 2000u);
  EXPECT_LT(static_cast<double>(a.same_depth) / a.landed, 0.5);
}

}  // namespace
}  // namespace mapsim
