#include "mapsim/scenes/city.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/mesh_writer.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/scene_file.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

// The default city, built once for the whole suite.
const Scene& reference_city() {
  static const Scene scene = [] {
    Scene s;
    add_city(s, reference_road_graph(), CityOptions{});
    return s;
  }();
  return scene;
}

const Renderer& reference_renderer() {
  static const auto renderer = make_renderer("embree", reference_city());
  return *renderer;
}

uint64_t geometry_hash(const Scene& scene) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over positions, indices and classes
  const auto mix = [&](const void* data, size_t size) {
    for (size_t i = 0; i < size; ++i) h = (h ^ static_cast<const uint8_t*>(data)[i]) * 1099511628211ull;
  };
  for (const auto& m : scene.meshes) {
    mix(m.positions.data(), m.positions.size() * sizeof(Vec3f));
    mix(m.triangles.data(), m.triangles.size() * sizeof(Vec3u));
    mix(m.triangle_classes.data(), m.triangle_classes.size());
    mix(&m.instance_id, sizeof(m.instance_id));
  }
  return h;
}

TEST(City, SameSeedGivesIdenticalGeometryAndAnotherSeedAnother) {
  const RoadGraph graph = grid_road_graph(3, 3, 110.0);
  Scene a, b, c;
  CityOptions options;
  options.seed = 5;
  add_city(a, graph, options);
  add_city(b, graph, options);
  options.seed = 6;
  add_city(c, graph, options);
  EXPECT_EQ(geometry_hash(a), geometry_hash(b));
  EXPECT_NE(geometry_hash(a), geometry_hash(c));
}

TEST(City, EveryClassOccursAndObjectsHaveTheirOwnInstances) {
  const Scene& scene = reference_city();
  EXPECT_NO_THROW(scene.validate());
  std::set<uint8_t> classes;
  std::set<uint16_t> instances;
  for (const auto& m : scene.meshes) {
    classes.insert(m.triangle_classes.begin(), m.triangle_classes.end());
    instances.insert(m.instance_id);
  }
  for (int id = 0; id < kNumClasses; ++id)
    if (id != class_id(SemanticClass::kSky)) {
      EXPECT_TRUE(classes.contains(uint8_t(id))) << kClassNames[id];
    }
  EXPECT_GT(instances.size(), 3000u);
}

double point_segment_distance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

TEST(City, NoBuildingStandsOnARoad) {
  const RoadGraph graph = reference_road_graph();
  size_t checked = 0;
  for (const auto& m : reference_city().meshes)
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.triangle_classes[t] != class_id(SemanticClass::kBuilding)) continue;
      for (int k = 0; k < 3; ++k) {
        const Vec3f& p = m.positions[m.triangles[t][k]];
        for (const auto& e : graph.edges)
          ASSERT_GT(point_segment_distance(p.head<2>().cast<double>(), e.from, e.to),
                    0.5 * road_width_m(e.region))
              << m.name << " on edge " << e.folder;
        ++checked;
      }
    }
  EXPECT_GT(checked, 10000u);
}

Camera camera(const Vec3d& eye, const Vec3d& target, const Vec3d& up = Vec3d::UnitZ(), int size = 256) {
  Camera c;
  c.intrinsics = Intrinsics::from_hfov(size, size, 90.0);
  c.world_from_camera = look_at(eye, target, up);
  return c;
}

TEST(City, LookingDownAtEveryEdgeMidpointShowsRoad) {
  RenderOptions geometry;
  geometry.shading = false;
  for (const auto& e : reference_road_graph().edges) {
    const Vec2d mid = 0.5 * (e.from + e.to);
    const Vec2d dir = (e.to - e.from).normalized();
    const Camera c =
        camera(Vec3d(mid.x(), mid.y(), 40.0), Vec3d(mid.x(), mid.y(), 0.0), Vec3d(dir.x(), dir.y(), 0), 33);
    const RenderOutput out = reference_renderer().render(c, geometry);
    EXPECT_EQ(out.labels(16, 16), class_id(SemanticClass::kRoad)) << e.folder;
  }
}

TEST(City, DroneViewsOfTheDefaultCityShowEveryClass) {
  // Drone height over one edge of each region, looking along the road, pitched down.
  std::set<uint8_t> seen;
  RenderOptions geometry;
  geometry.shading = false;
  const RoadGraph graph = reference_road_graph();
  for (const int index : {0, 20, 45, 60, 80, 100}) {
    const RoadEdge& e = graph.edges[index];
    const Vec2d dir = (e.to - e.from).normalized();
    const Vec3d eye(e.from.x(), e.from.y(), 40.0);
    const Vec3d target(e.from.x() + 60 * dir.x(), e.from.y() + 60 * dir.y(), 0.0);
    const RenderOutput out = reference_renderer().render(camera(eye, target, Vec3d::UnitZ(), 512), geometry);
    seen.insert(out.labels.pixels().begin(), out.labels.pixels().end());
  }
  for (int id = 0; id < kNumClasses; ++id) EXPECT_TRUE(seen.contains(uint8_t(id))) << kClassNames[id];
}

// (instance, class) -> triangle count: what a labelled export must give back.
std::map<std::pair<uint16_t, uint8_t>, size_t> labelled_triangles(const Scene& scene) {
  std::map<std::pair<uint16_t, uint8_t>, size_t> counts;
  for (const auto& m : scene.meshes)
    for (const uint8_t c : m.triangle_classes) ++counts[{m.instance_id, c}];
  return counts;
}

class CityRoundTrip : public testing::TestWithParam<std::string> {};

TEST_P(CityRoundTrip, ExportedCityReimportsWithClassesAndInstancesIntact) {
  Scene city;
  CityOptions options;
  options.seed = 7;
  add_city(city, grid_road_graph(3, 3, 110.0), options);
  test::TempDir dir;
  const auto path = dir / ("city" + GetParam());
  write_scene_mesh(path, city);
  const Scene back = load_scene(path);  // glTF comes back from its +y-up frame
  EXPECT_EQ(labelled_triangles(back), labelled_triangles(city));
  // The same camera sees the same classes, instances and depths.
  const Camera c = camera(Vec3d(-150, -170, 90), Vec3d(0, 0, 0), Vec3d::UnitZ(), 128);
  RenderOptions geometry;
  geometry.shading = false;
  const RenderOutput a = make_renderer("embree", city)->render(c, geometry);
  const RenderOutput b = make_renderer("embree", back)->render(c, geometry);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.instances, b.instances);
  for (size_t i = 0; i < a.depth_planar.size(); ++i) {
    if (std::isfinite(a.depth_planar.data()[i])) {
      ASSERT_NEAR(b.depth_planar.data()[i], a.depth_planar.data()[i], 1e-3f * a.depth_planar.data()[i]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, CityRoundTrip, testing::Values(".glb", ".obj"),
                         [](const testing::TestParamInfo<std::string>& param) {
                           return param.param.substr(1);
                         });

}  // namespace
}  // namespace mapsim
