// Analytic checks of the OSMesa reference rasterizer: planes at known distances, objects at known
// pixels, the pixel-centre and row-order conventions, and the sky.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/primitives.hpp"

namespace mapsim {
namespace {

constexpr uint8_t kBuilding = class_id(SemanticClass::kBuilding);
constexpr uint8_t kCar = class_id(SemanticClass::kCar);
constexpr uint8_t kRoad = class_id(SemanticClass::kRoad);
constexpr uint8_t kSky = class_id(SemanticClass::kSky);

TriangleMesh make_mesh(const char* name, uint16_t instance_id, uint32_t material = 0) {
  TriangleMesh mesh;
  mesh.name = name;
  mesh.instance_id = instance_id;
  mesh.material = material;
  return mesh;
}

// A camera at the origin looking east (+x), so image right is -y (south) and image down is -z.
Camera east_camera(int width, int height, double hfov_deg) {
  return Camera{Intrinsics::from_hfov(width, height, hfov_deg), look_at(Vec3d::Zero(), Vec3d::UnitX())};
}

// A wall facing the origin in the plane x = distance, spanning y and z in [-half, half].
Scene wall_scene(float distance, float half, bool facing_away = false) {
  Scene scene;
  TriangleMesh wall = make_mesh("wall", 1);
  const Vec3f a(distance, half, -half), b(distance, -half, -half), c(distance, -half, half),
      d(distance, half, half);
  if (facing_away)
    add_quad(wall, a, d, c, b, kBuilding);
  else
    add_quad(wall, a, b, c, d, kBuilding);
  scene.meshes.push_back(wall);
  return scene;
}

RenderOutput render_osmesa(const Scene& scene, const Camera& camera, const RenderOptions& options = {}) {
  return make_renderer("osmesa", scene)->render(camera, options);
}

TEST(OsmesaRenderer, OsmesaPlaneAtKnownDistanceGivesPlanarDepth) {
  const Camera camera = east_camera(64, 48, 60.0);
  const RenderOutput out = render_osmesa(wall_scene(20.0f, 1000.0f), camera);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_NEAR(out.depth_planar(x, y), 20.0f, 20.0f * 1e-4f) << "pixel " << x << ", " << y;
      const double range = 20.0 * camera.ray_camera(x + 0.5, y + 0.5).norm();
      ASSERT_NEAR(out.depth_range(x, y), range, range * 1e-4) << "pixel " << x << ", " << y;
    }
}

TEST(OsmesaRenderer, OsmesaTiltedGroundGivesAnalyticDepthAndSkyAboveHorizon) {
  // A ground plane that also extends behind the camera, so the rasterizer must clip it at the near plane.
  Scene scene;
  TriangleMesh ground = make_mesh("ground", 1);
  const float r = 5000.0f;
  add_quad(ground, {-r, -r, 0}, {r, -r, 0}, {r, r, 0}, {-r, r, 0}, kRoad);
  scene.meshes.push_back(ground);
  const double height = 7.0;
  const Camera camera{Intrinsics::from_hfov(80, 60, 90.0), look_at({0, 0, height}, {30, 10, 0})};
  const RenderOutput out = render_osmesa(scene, camera);
  int checked_ground = 0, checked_sky = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const Vec3d ray_camera = camera.ray_camera(x + 0.5, y + 0.5);
      const Vec3d ray_world = camera.world_from_camera.linear() * ray_camera;
      if (ray_world.z() < -0.01) {  // well below the horizon: the ray's parameter is the planar depth
        const double depth = height / -ray_world.z();
        if (depth > 1000.0) continue;
        ASSERT_NEAR(out.depth_planar(x, y), depth, depth * 1e-4) << "pixel " << x << ", " << y;
        ASSERT_EQ(out.labels(x, y), kRoad);
        ++checked_ground;
      } else if (ray_world.z() > 0.01) {
        ASSERT_EQ(out.labels(x, y), kSky) << "pixel " << x << ", " << y;
        ++checked_sky;
      }
    }
  EXPECT_GT(checked_ground, 1000);
  EXPECT_GT(checked_sky, 100);
}

TEST(OsmesaRenderer, OsmesaTwoObjectsGiveTheirClassAndInstanceInside) {
  Scene scene;
  scene.materials = {Material{"red", {1, 0, 0}, nullptr}, Material{"blue", {0, 0, 1}, nullptr}};
  TriangleMesh building = make_mesh("building", 3, 0);
  add_box(building, {18, 2, -3}, {22, 6, 3}, kBuilding);  // left of the view axis (north)
  TriangleMesh car = make_mesh("car", 9, 1);
  add_sphere(car, {15, -4, 0}, 2.0f, kCar);  // right of it (south), nearer
  scene.meshes = {building, car};
  const Camera camera = east_camera(128, 96, 60.0);
  const RenderOutput out = render_osmesa(scene, camera);

  const Vec2d building_pixel = *camera.project({18, 4, 0});
  const Vec2d car_pixel = *camera.project({13, -4, 0});
  const int bx = static_cast<int>(building_pixel.x()), by = static_cast<int>(building_pixel.y());
  const int cx = static_cast<int>(car_pixel.x()), cy = static_cast<int>(car_pixel.y());
  ASSERT_LT(bx, 64);
  ASSERT_GT(cx, 64);
  EXPECT_EQ(out.labels(bx, by), kBuilding);
  EXPECT_EQ(out.instances(bx, by), 3);
  EXPECT_NEAR(out.depth_planar(bx, by), 18.0f, 1e-3f);
  EXPECT_EQ(out.rgb(bx, by), (Rgb8{255, 0, 0}));  // flat albedo, unlit
  EXPECT_EQ(out.labels(cx, cy), kCar);
  EXPECT_EQ(out.instances(cx, cy), 9);
  EXPECT_NEAR(out.depth_planar(cx, cy), 13.0f, 0.05f);  // the tessellated sphere is inside the true one
  EXPECT_EQ(out.rgb(cx, cy), (Rgb8{0, 0, 255}));
}

TEST(OsmesaRenderer, OsmesaSkyPixelsAreClassSkyInstanceZeroInfiniteDepth) {
  const Camera camera = east_camera(32, 32, 60.0);
  RenderOptions options;
  options.normals = true;
  const RenderOutput out = render_osmesa(wall_scene(10.0f, 0.5f), camera, options);
  // The small wall covers the middle; every corner sees the sky.
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{31, 0}, std::pair{0, 31}, std::pair{31, 31}}) {
    EXPECT_EQ(out.labels(x, y), kSky);
    EXPECT_EQ(out.instances(x, y), 0);
    EXPECT_EQ(out.depth_planar(x, y), std::numeric_limits<float>::infinity());
    EXPECT_EQ(out.depth_range(x, y), std::numeric_limits<float>::infinity());
    EXPECT_EQ(out.normals(x, y), Vec3f::Zero());
  }
  EXPECT_EQ(out.labels(16, 16), kBuilding);
  // Looking at the horizon, the top of the picture shows sky nearer the zenith than the middle does.
  EXPECT_NE(out.rgb(0, 0), out.rgb(0, 15));
}

TEST(OsmesaRenderer, OsmesaPixelCentresAreAtHalfIntegersAndRowZeroIsTheTop) {
  // An off-centre principal point and unequal focal lengths, so K is used in full.
  const Intrinsics k = Intrinsics::from_K(100, 80, (Mat3d() << 90, 0, 47, 0, 70, 36, 0, 0, 1).finished());
  const Camera camera{k, look_at(Vec3d::Zero(), Vec3d::UnitX())};
  // A wall at x = 10 whose left edge projects to u = 30.3 and top edge to v = 20.3 (image coordinates).
  const double depth = 10.0;
  const float left_y = static_cast<float>(-(30.3 - k.cx) * depth / k.fx);
  const float top_z = static_cast<float>(-(20.3 - k.cy) * depth / k.fy);
  Scene scene;
  TriangleMesh wall = make_mesh("wall", 1);
  add_quad(wall, {10, left_y, -100}, {10, -100, -100}, {10, -100, top_z}, {10, left_y, top_z}, kBuilding);
  scene.meshes.push_back(wall);
  const RenderOutput out = render_osmesa(scene, camera, RenderOptions{.shading = false});
  EXPECT_TRUE(out.rgb.empty());
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 100; ++x) {
      const bool inside = x >= 30 && y >= 20;  // the centre of pixel 30 is at 30.5 > 30.3
      ASSERT_EQ(out.labels(x, y), inside ? kBuilding : kSky) << "pixel " << x << ", " << y;
    }
}

TEST(OsmesaRenderer, OsmesaNormalsAreUnitAndFaceTheCamera) {
  RenderOptions options;
  options.normals = true;
  for (const bool facing_away : {false, true}) {
    const RenderOutput out =
        render_osmesa(wall_scene(5.0f, 100.0f, facing_away), east_camera(16, 16, 60.0), options);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) ASSERT_TRUE(out.normals(x, y).isApprox(Vec3f(-1, 0, 0), 1e-6f));
  }
}

TEST(OsmesaRenderer, OsmesaRepeatedRendersAreIdentical) {
  Scene scene;
  TriangleMesh ball = make_mesh("ball", 1);
  add_sphere(ball, {12, 1, 0}, 3.0f, kCar, 24, 48);
  scene.meshes.push_back(ball);
  const auto renderer = make_renderer("osmesa", scene);
  const Camera camera = east_camera(96, 64, 50.0);
  const RenderOutput first = renderer->render(camera, {});
  // A render at another size in between must not disturb the next one.
  const RenderOutput other = renderer->render(east_camera(33, 17, 50.0), {});
  EXPECT_EQ(other.labels.width(), 33);
  const RenderOutput second = renderer->render(camera, {});
  EXPECT_EQ(first.depth_planar, second.depth_planar);
  EXPECT_EQ(first.labels, second.labels);
  EXPECT_EQ(first.instances, second.instances);
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST(OsmesaRenderer, OsmesaConcurrentRendersMatchSerialOnes) {
  Scene scene;
  TriangleMesh ball = make_mesh("ball", 1);
  add_sphere(ball, {12, 1, 0}, 3.0f, kCar, 24, 48);
  scene.meshes.push_back(ball);
  const auto renderer = make_renderer("osmesa", scene);
  std::vector<Camera> cameras;
  for (int i = 0; i < 4; ++i)
    cameras.push_back({Intrinsics::from_hfov(40 + 8 * i, 30, 50.0), look_at({0, 0.5 * i, 0}, {12, 1, 0})});
  std::vector<RenderOutput> concurrent(cameras.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < cameras.size(); ++i)
    threads.emplace_back([&, i] { concurrent[i] = renderer->render(cameras[i], {}); });
  for (auto& thread : threads) thread.join();
  for (size_t i = 0; i < cameras.size(); ++i) {
    const RenderOutput serial = renderer->render(cameras[i], {});
    EXPECT_EQ(concurrent[i].depth_planar, serial.depth_planar) << "camera " << i;
    EXPECT_EQ(concurrent[i].instances, serial.instances) << "camera " << i;
  }
}

TEST(OsmesaRenderer, OsmesaEmptySceneIsAllSky) {
  const RenderOutput out = render_osmesa(Scene{}, east_camera(8, 8, 60.0));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) ASSERT_EQ(out.labels(x, y), kSky);
}

TEST(OsmesaRenderer, OsmesaZeroSizedCameraIsRejected) {
  Camera camera = east_camera(8, 8, 60.0);
  camera.intrinsics.width = 0;
  const auto renderer = make_renderer("osmesa", wall_scene(5.0f, 1.0f));
  EXPECT_THROW(renderer->render(camera, {}), Error);
}

}  // namespace
}  // namespace mapsim
