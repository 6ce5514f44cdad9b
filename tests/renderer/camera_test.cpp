#include "mapsim/renderer/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mapsim/common/error.hpp"

namespace mapsim {
namespace {

TEST(Camera, HorizontalFovGivesFocalLength) {
  const Intrinsics k = Intrinsics::from_hfov(640, 480, 90.0);
  EXPECT_NEAR(k.fx, 320.0, 1e-9);
  EXPECT_NEAR(k.fy, 320.0, 1e-9);
  EXPECT_EQ(k.cx, 320.0);
  EXPECT_EQ(k.cy, 240.0);
}

TEST(Camera, LookAtFollowsOpenCvConventionWithZUp) {
  // Looking east (+x) from the origin: image right is south (-y), image down is -z.
  const Pose world_from_camera = look_at(Vec3d::Zero(), Vec3d(10, 0, 0));
  EXPECT_TRUE(world_from_camera.linear().col(2).isApprox(Vec3d(1, 0, 0)));
  EXPECT_TRUE(world_from_camera.linear().col(0).isApprox(Vec3d(0, -1, 0)));
  EXPECT_TRUE(world_from_camera.linear().col(1).isApprox(Vec3d(0, 0, -1)));
  EXPECT_NEAR(world_from_camera.linear().determinant(), 1.0, 1e-12);
}

TEST(Camera, PrincipalPointProjectsTheLookAtPoint) {
  Camera camera;
  camera.intrinsics = Intrinsics::from_hfov(101, 77, 60.0);
  camera.world_from_camera = look_at(Vec3d(3, -4, 5), Vec3d(-1, 2, 0.5));
  const auto pixel = camera.project(Vec3d(-1, 2, 0.5));
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->x(), 50.5, 1e-9);
  EXPECT_NEAR(pixel->y(), 38.5, 1e-9);
}

TEST(Camera, ProjectInvertsUnproject) {
  Camera camera;
  camera.intrinsics = Intrinsics::from_K(64, 48, (Mat3d() << 50, 0, 30, 0, 55, 20, 0, 0, 1).finished());
  camera.world_from_camera = look_at(Vec3d(1, 2, 3), Vec3d(4, 0, -1));
  const Vec3d p = camera.unproject(12.5, 7.5, 8.0);
  const auto pixel = camera.project(p);
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->x(), 12.5, 1e-9);
  EXPECT_NEAR(pixel->y(), 7.5, 1e-9);
  EXPECT_NEAR((camera.world_from_camera.inverse() * p).z(), 8.0, 1e-9);
}

TEST(Camera, PointBehindTheCameraDoesNotProject) {
  Camera camera;
  camera.intrinsics = Intrinsics::from_hfov(10, 10, 90.0);
  camera.world_from_camera = look_at(Vec3d::Zero(), Vec3d(1, 0, 0));
  EXPECT_FALSE(camera.project(Vec3d(-1, 0, 0)));
}

TEST(Camera, EyeEqualToLookAtIsAnError) { EXPECT_THROW(look_at(Vec3d(1, 1, 1), Vec3d(1, 1, 1)), Error); }

TEST(Camera, ViewParallelToUpIsAnError) { EXPECT_THROW(look_at(Vec3d(0, 0, 10), Vec3d(0, 0, 0)), Error); }

TEST(Camera, ZeroSizedImageIsAnError) {
  EXPECT_THROW(Intrinsics::from_hfov(0, 10, 90.0), Error);
  EXPECT_THROW(Intrinsics::from_hfov(10, -1, 90.0), Error);
}

TEST(Camera, FieldOfViewOutsideTheOpenIntervalIsAnError) {
  EXPECT_THROW(Intrinsics::from_hfov(10, 10, 0.0), Error);
  EXPECT_THROW(Intrinsics::from_hfov(10, 10, 180.0), Error);
}

}  // namespace
}  // namespace mapsim
