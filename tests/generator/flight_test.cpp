// Swarm flights: the camera mount, the capture clock, positions and yaw along an edge.
#include "mapsim/generator/flight.hpp"

#include <gtest/gtest.h>

namespace mapsim {
namespace {

RoadEdge east_edge() {
  RoadEdge edge;
  edge.from = Vec2d(0, 0);
  edge.to = Vec2d(80, 0);
  edge.length_m = 80;
  return edge;
}

GenerateConfig one_drone(double yaw_rate_dps = 0) {
  GenerateConfig config;
  config.speed_mps = 10;
  config.step_hz = 10;
  config.capture_every = 20;
  config.altitude_m = 30;
  config.agents = {AgentConfig{2, 3, 0, yaw_rate_dps}};
  return config;
}

TEST(Flight, LevelCameraLooksAlongBodyXWithImageDownAlongBodyMinusZ) {
  const Pose body_from_camera_0 = body_from_camera(0);
  EXPECT_TRUE(body_from_camera_0.linear().col(2).isApprox(Vec3d::UnitX()));
  EXPECT_TRUE(body_from_camera_0.linear().col(1).isApprox(-Vec3d::UnitZ()));
  EXPECT_TRUE(body_from_camera_0.linear().col(0).isApprox(-Vec3d::UnitY()));
}

TEST(Flight, NinetyDegreePitchLooksStraightDown) {
  const Mat3d r = body_from_camera(90).linear();
  EXPECT_TRUE(r.col(2).isApprox(-Vec3d::UnitZ(), 1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((r * r.transpose()).isApprox(Mat3d::Identity()));
}

TEST(Flight, FramesAreCapturedEveryNStepsOverTheWholeEdge) {
  // 80 m at 10 m/s = 8 s = 80 steps at 10 Hz; a frame every 20 steps: steps 0, 20, 40, 60, 80.
  EXPECT_EQ(frames_on_edge(east_edge(), one_drone()), 5);
  GenerateConfig capped = one_drone();
  capped.max_frames_per_edge = 2;
  EXPECT_EQ(frames_on_edge(east_edge(), capped), 2);
  EXPECT_DOUBLE_EQ(capture_frame(east_edge(), one_drone(), 3).time_s, 6.0);
}

TEST(Flight, DroneKeepsItsFormationOffsetAlongTheEdge) {
  const CapturedFrame first = capture_frame(east_edge(), one_drone(), 0);
  const CapturedFrame last = capture_frame(east_edge(), one_drone(), 4);
  EXPECT_TRUE(first.world_from_body[0].translation().isApprox(Vec3d(2, 3, 30)));
  EXPECT_TRUE(last.world_from_body[0].translation().isApprox(Vec3d(82, 3, 30)));
}

TEST(Flight, YawGrowsWithTheYawRate) {
  const CapturedFrame frame = capture_frame(east_edge(), one_drone(10), 1);  // t = 2 s: 20 degrees
  const Vec3d forward = frame.world_from_body[0].linear().col(0);
  EXPECT_NEAR(rad_to_deg(std::atan2(forward.y(), forward.x())), 20.0, 1e-9);
  EXPECT_TRUE(frame.world_from_camera[0].isApprox(frame.world_from_body[0] * body_from_camera(45)));
}

}  // namespace
}  // namespace mapsim
