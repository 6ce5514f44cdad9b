#include "mapsim/scenes/cad_library.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mapsim/common/io.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/off_io.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

constexpr int kInstances = 100;

// FNV-1a over the bits of every coordinate: equal only for identical geometry.
uint64_t geometry_hash(const CadModel& model) {
  uint64_t h = 1469598103934665603ull;
  const auto feed = [&](const void* data, size_t size) {
    for (size_t i = 0; i < size; ++i) h = (h ^ static_cast<const uint8_t*>(data)[i]) * 1099511628211ull;
  };
  for (const Vec3f& p : model.positions) feed(p.data(), sizeof(float) * 3);
  for (const Vec3u& t : model.triangles) feed(t.data(), sizeof(uint32_t) * 3);
  return h;
}

Vec3f extent(const CadModel& model) {
  Vec3f lo = Vec3f::Constant(1e30f), hi = -lo;
  for (const Vec3f& p : model.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

TEST(CadLibrary, ClassesAreModelNet40InItsAlphabeticalOrder) {
  const auto& names = modelnet40_classes();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::set<std::string_view>(names.begin(), names.end()).size(), 40u);
  EXPECT_EQ(names.front(), "airplane");
  EXPECT_EQ(names.back(), "xbox");
  EXPECT_EQ(modelnet40_class_id("chair"), 8);
  EXPECT_EQ(modelnet40_class_id("night_stand"), 23);
}

TEST(CadLibrary, UnknownClassNameThrowsListingTheKnownOnes) {
  try {
    modelnet40_class_id("chiar");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'chiar'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("airplane, bathtub"), std::string::npos) << e.what();
  }
}

TEST(CadLibrary, EveryModelIsCentredAndScaledToTheUnitSphere) {
  for (int id = 0; id < kNumCadClasses; ++id)
    for (int i = 0; i < kInstances; ++i) {
      const CadModel model = make_cad_model(id, i, 0);
      ASSERT_EQ(model.class_id, id);
      ASSERT_EQ(model.class_name, modelnet40_classes()[id]);
      Vec3f lo = Vec3f::Constant(1e30f), hi = -lo;
      float radius = 0;
      for (const Vec3f& p : model.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        radius = std::max(radius, p.norm());
      }
      ASSERT_NEAR(radius, 1.0f, 1e-4f) << model.class_name << " " << i;
      ASSERT_LT((0.5f * (lo + hi)).norm(), 1e-4f) << model.class_name << " " << i;
    }
}

TEST(CadLibrary, EveryModelHasValidTrianglesOfPositiveArea) {
  for (int id = 0; id < kNumCadClasses; ++id)
    for (int i = 0; i < kInstances; ++i) {
      const CadModel model = make_cad_model(id, i, 0);
      ASSERT_GT(model.triangles.size(), 12u) << model.class_name << " " << i;
      for (const Vec3f& p : model.positions) ASSERT_TRUE(p.allFinite()) << model.class_name << " " << i;
      for (const Vec3u& t : model.triangles) {
        ASSERT_LT(t.maxCoeff(), model.positions.size()) << model.class_name << " " << i;
        const Vec3f &a = model.positions[t[0]], &b = model.positions[t[1]], &c = model.positions[t[2]];
        ASSERT_GT(0.5f * (b - a).cross(c - a).norm(), 1e-10f) << model.class_name << " " << i;
      }
    }
}

// Every part is a closed surface wound counter-clockwise seen from outside, so the signed volume is
// positive; an inside-out part or walls that cross would pull it down.
TEST(CadLibrary, EveryModelEnclosesAPositiveVolume) {
  for (int id = 0; id < kNumCadClasses; ++id)
    for (int i = 0; i < kInstances; ++i) {
      const CadModel model = make_cad_model(id, i, 0);
      double volume = 0;
      for (const Vec3u& t : model.triangles)
        volume += model.positions[t[0]].cast<double>().dot(
                      model.positions[t[1]].cast<double>().cross(model.positions[t[2]].cast<double>())) /
                  6.0;
      EXPECT_GT(volume, 0.0) << model.class_name << " " << i;
    }
}

// +z is up: classes that stand tall are taller than they are wide, flat ones are low.
TEST(CadLibrary, ModelsStandUprightAlongZ) {
  for (const char* name : {"person", "bottle", "door", "wardrobe", "guitar", "vase", "bookshelf"})
    for (int i = 0; i < 20; ++i) {
      const Vec3f e = extent(make_cad_model(modelnet40_class_id(name), i, 0));
      EXPECT_GT(e.z(), std::max(e.x(), e.y())) << name << " " << i;
    }
  for (const char* name : {"keyboard", "bed", "tv_stand", "car", "bench"})
    for (int i = 0; i < 20; ++i) {
      const Vec3f e = extent(make_cad_model(modelnet40_class_id(name), i, 0));
      EXPECT_LT(e.z(), std::max(e.x(), e.y())) << name << " " << i;
    }
}

TEST(CadLibrary, InstancesOfAClassAreAllDifferent) {
  for (int id = 0; id < kNumCadClasses; ++id) {
    std::set<uint64_t> hashes;
    for (int i = 0; i < kInstances; ++i) hashes.insert(geometry_hash(make_cad_model(id, i, 0)));
    EXPECT_EQ(hashes.size(), size_t(kInstances)) << modelnet40_classes()[id];
  }
}

TEST(CadLibrary, SameSeedGivesTheSameModelAndAnotherSeedAnother) {
  for (int id = 0; id < kNumCadClasses; ++id) {
    const uint64_t h = geometry_hash(make_cad_model(id, 7, 42));
    EXPECT_EQ(geometry_hash(make_cad_model(id, 7, 42)), h) << modelnet40_classes()[id];
    EXPECT_NE(geometry_hash(make_cad_model(id, 7, 43)), h) << modelnet40_classes()[id];
  }
}

// The MVCNN rig of the 3D-shape case: 12 cameras every 30 degrees around +z at 30 degrees elevation,
// 2.5 units from the origin with a 60 degree field of view, so the unit sphere fits the view.
TEST(CadLibrary, EveryClassRendersWholeAndCentredInAllTwelveMvcnnViews) {
  constexpr int kSize = 64;
  for (int id = 0; id < kNumCadClasses; ++id)
    for (int instance : {0, 1, 2}) {
      const CadModel model = make_cad_model(id, instance, 0);
      Scene scene;
      TriangleMesh& mesh = scene.meshes.emplace_back();
      mesh.name = model.class_name;
      mesh.positions = model.positions;
      mesh.triangles = model.triangles;
      mesh.triangle_classes.assign(model.triangles.size(), 0);
      mesh.instance_id = 1;
      const auto renderer = make_renderer("embree", scene);
      RenderOptions options;
      options.shading = false;
      for (int view = 0; view < 12; ++view) {
        const double azimuth = deg_to_rad(30.0 * view), elevation = deg_to_rad(30.0);
        const Vec3d eye = 2.5 * Vec3d(std::cos(elevation) * std::cos(azimuth),
                                      std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        Camera camera;
        camera.intrinsics = Intrinsics::from_hfov(kSize, kSize, 60.0);
        camera.world_from_camera = look_at(eye, Vec3d::Zero());
        const RenderOutput out = renderer->render(camera, options);
        double sx = 0, sy = 0;
        int count = 0;
        bool on_border = false;
        for (int y = 0; y < kSize; ++y)
          for (int x = 0; x < kSize; ++x)
            if (out.instances(x, y) == 1) {
              sx += x + 0.5;
              sy += y + 0.5;
              ++count;
              on_border = on_border || x == 0 || y == 0 || x == kSize - 1 || y == kSize - 1;
            }
        const std::string what =
            model.class_name + " " + std::to_string(instance) + " view " + std::to_string(view);
        ASSERT_GT(count, 0) << what;
        EXPECT_FALSE(on_border) << what;
        EXPECT_LT(std::hypot(sx / count - 0.5 * kSize, sy / count - 0.5 * kSize), 0.2 * kSize) << what;
      }
    }
}

}  // namespace
}  // namespace mapsim
