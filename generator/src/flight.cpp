#include "mapsim/generator/flight.hpp"

#include <cmath>

#include "mapsim/common/error.hpp"

namespace mapsim {

Pose body_from_camera(double pitch_deg) {
  const double p = deg_to_rad(pitch_deg);
  // Columns: the camera's x (right), y (down) and z (forward) axes in the body frame (x fwd, y left, z up).
  const Vec3d forward(std::cos(p), 0, -std::sin(p));
  const Vec3d right(0, -1, 0);
  Mat3d rotation;
  rotation.col(0) = right;
  rotation.col(1) = forward.cross(right);
  rotation.col(2) = forward;
  Pose pose = Pose::Identity();
  pose.linear() = rotation;
  return pose;
}

int frames_on_edge(const RoadEdge& edge, const GenerateConfig& config) {
  // Steps whose time is within the edge's flight time; a tiny slack keeps an exact end step.
  const double flight_s = edge.length_m / config.speed_mps;
  const auto last_step = static_cast<int64_t>(std::floor(flight_s * config.step_hz + 1e-9));
  const int frames = static_cast<int>(last_step / config.capture_every) + 1;
  return config.max_frames_per_edge > 0 ? std::min(frames, config.max_frames_per_edge) : frames;
}

CapturedFrame capture_frame(const RoadEdge& edge, const GenerateConfig& config, int frame) {
  MAPSIM_CHECK(frame >= 0 && frame < frames_on_edge(edge, config));
  CapturedFrame out;
  out.frame = frame;
  out.step = int64_t{frame} * config.capture_every;
  out.time_s = static_cast<double>(out.step) / config.step_hz;
  const Vec2d along = (edge.to - edge.from).normalized();
  const Vec2d left(-along.y(), along.x());
  const double edge_yaw = std::atan2(along.y(), along.x());
  const Vec2d centre = edge.from + along * (config.speed_mps * out.time_s);
  const Pose camera_mount = body_from_camera(config.pitch_deg);
  for (const AgentConfig& agent : config.agents) {
    const Vec2d xy = centre + along * agent.along_m + left * agent.across_m;
    const double yaw = edge_yaw + deg_to_rad(agent.yaw_deg + agent.yaw_rate_dps * out.time_s);
    Pose world_from_body = Pose::Identity();
    world_from_body.linear() = Eigen::AngleAxisd(yaw, Vec3d::UnitZ()).toRotationMatrix();
    world_from_body.translation() = Vec3d(xy.x(), xy.y(), config.altitude_m);
    out.world_from_body.push_back(world_from_body);
    out.world_from_camera.push_back(world_from_body * camera_mount);
  }
  return out;
}

}  // namespace mapsim
