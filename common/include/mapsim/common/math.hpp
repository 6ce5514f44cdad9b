#pragma once
// Math types. Conventions (docs/conventions.md): world frame in metres, right-handed, z up; camera frame
// OpenCV (x right, y down, z forward); a transform named a_from_b maps points in frame b to frame a.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>

namespace mapsim {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Vec2d = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;
using Mat4d = Eigen::Matrix4d;
using Vec3u = Eigen::Matrix<uint32_t, 3, 1>;
using AlignedBox3d = Eigen::AlignedBox3d;
// A rigid transform; the variable name says which frames it maps (world_from_camera).
using Pose = Eigen::Isometry3d;

constexpr double kPi = std::numbers::pi;
inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace mapsim
