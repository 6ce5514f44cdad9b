// The Embree ray caster against scenes whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/grid_city.hpp"
#include "mapsim/scenes/primitives.hpp"

namespace mapsim {
namespace {

TriangleMesh& add_object(Scene& scene, const char* name) {
  TriangleMesh& mesh = scene.meshes.emplace_back();
  mesh.name = name;
  mesh.instance_id = static_cast<uint16_t>(scene.meshes.size());
  return mesh;
}

Camera make_camera(int w, int h, double fov, const Vec3d& eye, const Vec3d& target,
                   const Vec3d& up = Vec3d::UnitZ()) {
  Camera camera;
  camera.intrinsics = Intrinsics::from_hfov(w, h, fov);
  camera.world_from_camera = look_at(eye, target, up);
  return camera;
}

RenderOutput render(const Scene& scene, const Camera& camera, RenderOptions options = {}) {
  return make_renderer("embree", scene)->render(camera, options);
}

// A ground plane z = 0, 2 km wide, as two triangles.
Scene ground_scene() {
  Scene scene;
  add_quad(add_object(scene, "ground"), Vec3f(-1000, -1000, 0), Vec3f(1000, -1000, 0), Vec3f(1000, 1000, 0),
           Vec3f(-1000, 1000, 0), class_id(SemanticClass::kRoad));
  return scene;
}

TEST(EmbreeAnalytic, PlaneAtKnownDistanceGivesExactPlanarDepth) {
  // Straight down from 37.5 m: every pixel's planar depth is the height.
  const Camera camera = make_camera(64, 48, 90.0, Vec3d(3, 4, 37.5), Vec3d(3, 4, 0), Vec3d::UnitY());
  const RenderOutput out = render(ground_scene(), camera);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_NEAR(out.depth_planar(x, y), 37.5f, 37.5f * 4e-7f) << x << "," << y;
}

TEST(EmbreeAnalytic, TiltedPlaneGivesPlanarAndRangeDepthOfTheRayPlaneIntersection) {
  const Camera camera = make_camera(80, 60, 75.0, Vec3d(-5, -7, 12), Vec3d(20, 15, 0));
  const RenderOutput out = render(ground_scene(), camera);
  const Vec3d eye = camera.world_from_camera.translation();
  int hits = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const Vec3d d = camera.world_from_camera.linear() * camera.ray_camera(x + 0.5, y + 0.5);
      if (d.z() >= -1e-3) {
        EXPECT_TRUE(std::isinf(out.depth_planar(x, y)));
        continue;
      }
      const double t = -eye.z() / d.z();  // planar depth, since the camera-frame z of d is 1
      const Vec3d hit = eye + t * d;
      if (std::max(std::abs(hit.x()), std::abs(hit.y())) > 990) continue;  // beyond the quad's edge
      ASSERT_NEAR(out.depth_planar(x, y), t, t * 2e-6) << x << "," << y;
      ASSERT_NEAR(out.depth_range(x, y), t * d.norm(), t * d.norm() * 2e-6) << x << "," << y;
      ++hits;
    }
  EXPECT_GT(hits, 80 * 30);
}

TEST(EmbreeAnalytic, SphereGivesTheAnalyticRaySphereRange) {
  Scene scene;
  const Vec3d centre(10, 2, 3);
  const double radius = 2.0;
  const int rings = 256;
  add_sphere(add_object(scene, "sphere"), centre.cast<float>(), float(radius),
             class_id(SemanticClass::kPerson), rings, 2 * rings);
  const Camera camera = make_camera(96, 96, 40.0, Vec3d(0, 0, 4), centre);
  const RenderOutput out = render(scene, camera);
  // The tessellation is inscribed: it lies inside the sphere by at most the sagitta of one facet.
  const double sagitta = radius * (1.0 - std::cos(kPi / rings));
  const Vec3d eye = camera.world_from_camera.translation();
  int checked = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const Vec3d d = (camera.world_from_camera.linear() * camera.ray_camera(x + 0.5, y + 0.5)).normalized();
      const Vec3d oc = eye - centre;
      const double b = oc.dot(d), c = oc.squaredNorm() - radius * radius, disc = b * b - c;
      if (disc <= 0) continue;
      const double range = -b - std::sqrt(disc);
      const double cos_incidence = std::sqrt(disc) / radius;
      if (cos_incidence < 0.5) continue;  // near the silhouette the facets decide, not the sphere
      ASSERT_GE(out.depth_range(x, y), range - 1e-5) << x << "," << y;
      ASSERT_LE(out.depth_range(x, y), range + sagitta / cos_incidence + 1e-5) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

// Ray-box slab test in double precision; nullopt when the ray misses.
std::optional<double> ray_box(const Vec3d& o, const Vec3d& d, const Vec3d& lo, const Vec3d& hi) {
  double t0 = 0, t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

TEST(EmbreeAnalytic, TwoObjectsGiveExactClassAndInstanceIds) {
  Scene scene;
  const Vec3d lo_a(5, -3, 0), hi_a(7, -0.5, 4), lo_b(9, 0.5, 0), hi_b(12, 4, 6);
  add_box(add_object(scene, "car"), lo_a.cast<float>(), hi_a.cast<float>(), class_id(SemanticClass::kCar));
  add_box(add_object(scene, "bus"), lo_b.cast<float>(), hi_b.cast<float>(), class_id(SemanticClass::kBus));
  const Camera camera = make_camera(128, 96, 70.0, Vec3d(-2, -1, 3), Vec3d(9, 0.5, 2));
  const RenderOutput out = render(scene, camera);
  const Vec3d eye = camera.world_from_camera.translation();
  const Vec3d margin = Vec3d::Constant(0.02);
  int counts[3] = {0, 0, 0};
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) {
      const Vec3d d = camera.world_from_camera.linear() * camera.ray_camera(x + 0.5, y + 0.5);
      // Classify with the boxes shrunk and grown by 2 cm; skip the pixels where the two disagree.
      const auto classify = [&](const Vec3d& grow) {
        const auto ta = ray_box(eye, d, lo_a - grow, hi_a + grow),
                   tb = ray_box(eye, d, lo_b - grow, hi_b + grow);
        if (!ta && !tb) return 0;
        if (ta && (!tb || *ta < *tb)) return 1;
        return 2;
      };
      const int expected = classify(-margin);
      if (expected != classify(margin)) continue;
      const uint8_t expected_class[] = {class_id(SemanticClass::kSky), class_id(SemanticClass::kCar),
                                        class_id(SemanticClass::kBus)};
      ASSERT_EQ(out.labels(x, y), expected_class[expected]) << x << "," << y;
      ASSERT_EQ(out.instances(x, y), expected) << x << "," << y;
      ++counts[expected];
    }
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 100);
}

TEST(EmbreeAnalytic, ProjectedWorldPointComesBackFromItsPixelsDepth) {
  // Points on a tilted plane, placed where a pixel-centre ray meets it (computed here, not rendered).
  Scene scene;
  const Vec3d n = Vec3d(0.2, -0.3, 1).normalized();
  const double offset = 1.5;  // plane: n . p = offset
  const Vec3d u = n.cross(Vec3d::UnitX()).normalized(), v = n.cross(u);
  const Vec3d c = offset * n;
  const auto corner = [&](double a, double b) { return (c + 500 * a * u + 500 * b * v).cast<float>(); };
  add_quad(add_object(scene, "plane"), corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1),
           class_id(SemanticClass::kRoad));
  const Camera camera = make_camera(200, 150, 80.0, Vec3d(-20, 10, 30), Vec3d(15, -5, 0));
  const RenderOutput out = render(scene, camera);
  std::mt19937 rng(1337);
  const Vec3d eye = camera.world_from_camera.translation();
  for (int trial = 0; trial < 200; ++trial) {
    const int px = std::uniform_int_distribution<int>(0, 199)(rng),
              py = std::uniform_int_distribution<int>(0, 149)(rng);
    const Vec3d d = camera.world_from_camera.linear() * camera.ray_camera(px + 0.5, py + 0.5);
    const double t = (offset - n.dot(eye)) / n.dot(d);
    const Vec3d point = eye + t * d;
    if (!(t > 0) || std::abs((point - c).dot(u)) > 490 || std::abs((point - c).dot(v)) > 490) continue;
    const auto pixel = camera.project(point);
    ASSERT_TRUE(pixel);
    ASSERT_EQ(int(std::floor(pixel->x())), px);
    ASSERT_EQ(int(std::floor(pixel->y())), py);
    const Vec3d back = camera.unproject(px + 0.5, py + 0.5, out.depth_planar(px, py));
    ASSERT_LT((back - point).norm(), 1e-3) << "pixel " << px << "," << py << " at " << t << " m";
  }
}

TEST(EmbreeAnalytic, NothingHitIsSkyInstanceZeroAndInfiniteDepth) {
  const Camera camera = make_camera(16, 16, 60.0, Vec3d(0, 0, 5), Vec3d(10, 0, 25));
  const RenderOutput out = render(ground_scene(), camera);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(out.labels(x, y), class_id(SemanticClass::kSky));
      EXPECT_EQ(out.instances(x, y), 0);
      EXPECT_TRUE(std::isinf(out.depth_planar(x, y)) && out.depth_planar(x, y) > 0);
    }
}

TEST(EmbreeAnalytic, NormalsFaceTheCameraAndAreUnit) {
  const Camera camera =
      make_camera(8, 8, 60.0, Vec3d(0, 0, -10), Vec3d(1, 0, 0));  // below the ground, looking up
  RenderOptions options;
  options.normals = true;
  const RenderOutput out = render(ground_scene(), camera, options);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_TRUE(out.normals(x, y).isApprox(Vec3f(0, 0, -1), 1e-6f));
}

TEST(EmbreeAnalytic, ShadowedGroundIsDarkerThanLitGround) {
  Scene scene = ground_scene();
  scene.sun.direction_to_sun = Vec3f(0, 0, 1);
  add_box(add_object(scene, "roof"), Vec3f(-2, -2, 5), Vec3f(2, 2, 5.5f), class_id(SemanticClass::kBuilding));
  // Look at the ground under the roof from the side, below the roof.
  const Camera camera = make_camera(64, 64, 90.0, Vec3d(-12, 0, 1), Vec3d(0, 0, 0));
  RenderOptions options;
  const RenderOutput out = render(scene, camera, options);
  const auto pixel_of = [&](const Vec3d& p) {
    const auto uv = camera.project(p);
    return out.rgb(int(uv->x()), int(uv->y()));
  };
  const Rgb8 shadowed = pixel_of(Vec3d(0, 0, 0)), lit = pixel_of(Vec3d(-6, 0, 0));
  EXPECT_EQ(out.labels(int(camera.project(Vec3d(0, 0, 0))->x()), int(camera.project(Vec3d(0, 0, 0))->y())),
            class_id(SemanticClass::kRoad));
  EXPECT_LT(int(shadowed[0]) + 40, int(lit[0]));
  options.shadows = false;
  const RenderOutput unshadowed = render(scene, camera, options);
  const auto uv = camera.project(Vec3d(0, 0, 0));
  EXPECT_EQ(unshadowed.rgb(int(uv->x()), int(uv->y())), lit);
}

TEST(EmbreeAnalytic, ImageIsIdenticalForOneAndTwoThreads) {
  Scene scene;
  add_grid_city(scene, GridCityOptions{});
  const auto renderer = make_renderer("embree", scene);
  const Camera camera =
      make_camera(203, 157, 90.0, Vec3d(-150, -170, 90), Vec3d(0, 0, 0));  // not tile multiples
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.supersampling = two.supersampling = 2;
  const RenderOutput a = renderer->render(camera, one), b = renderer->render(camera, two);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_planar, b.depth_planar);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.instances, b.instances);
}

TEST(EmbreeAnalytic, GeometryOnlyRenderLeavesRgbEmptyAndKeepsLabels) {
  Scene scene;
  add_grid_city(scene, GridCityOptions{});
  const auto renderer = make_renderer("embree", scene);
  const Camera camera = make_camera(64, 64, 90.0, Vec3d(-150, -170, 90), Vec3d(0, 0, 0));
  RenderOptions geometry;
  geometry.shading = false;
  const RenderOutput a = renderer->render(camera, geometry), b = renderer->render(camera, RenderOptions{});
  EXPECT_TRUE(a.rgb.empty());
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.depth_planar, b.depth_planar);
}

TEST(EmbreeAnalytic, UnknownBackendNamesTheKnownOnes) {
  try {
    make_renderer("optix", ground_scene());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("embree"), std::string::npos) << e.what();
  }
}

TEST(EmbreeAnalytic, NonFiniteVertexIsRejectedNamingTheMesh) {
  Scene scene = ground_scene();
  scene.meshes[0].positions[2].y() = NAN;
  try {
    make_renderer("embree", scene);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ground"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mapsim
