#pragma once
// Pinhole camera with the OpenCV convention: camera frame x right, y down, z forward; pixel (u, v) has
// its centre at (x + 0.5, y + 0.5); K = [fx 0 cx; 0 fy cy; 0 0 1] in pixels.
#include <filesystem>
#include <optional>
#include <vector>

#include "mapsim/common/math.hpp"

namespace mapsim {

struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  // Square pixels, principal point at the image centre, `hfov_deg` the horizontal field of view.
  static Intrinsics from_hfov(int width, int height, double hfov_deg);
  static Intrinsics from_K(int width, int height, const Mat3d& K);
  Mat3d K() const;
  // Throws mapsim::Error for a zero or negative size, non-finite or non-positive focal lengths.
  void validate() const;
};

struct Camera {
  Intrinsics intrinsics;
  Pose world_from_camera = Pose::Identity();

  // Direction of the ray through continuous pixel coordinates (u, v), camera frame, with z = 1.
  Vec3d ray_camera(double u, double v) const;
  // Pixel coordinates of a world point, or nullopt when it is behind the camera (z <= 0).
  std::optional<Vec2d> project(const Vec3d& point_world) const;
  // World point seen at (u, v) with planar depth z.
  Vec3d unproject(double u, double v, double depth_planar) const;
};

// world_from_camera for a camera at `eye` looking at `target`, image up towards `up`.
// Throws mapsim::Error when eye == target or the view direction is parallel to `up`.
Pose look_at(const Vec3d& eye, const Vec3d& target, const Vec3d& up = Vec3d::UnitZ());

// The cameras of a text file, one per line: "EX EY EZ LX LY LZ", the eye and the point it looks at (world
// metres), as look_at with `up`; blank lines and text after '#' are skipped. Throws mapsim::Error naming
// the file and line of a line that is not six finite numbers or not a camera, or a file with none.
std::vector<Pose> read_look_at_list(const std::filesystem::path& path, const Vec3d& up = Vec3d::UnitZ());

// world_from_camera for a camera on the side `from` of `box` (a direction from its centre, world frame),
// looking at the centre, far enough that the box's bounding sphere fits the narrower field of view. A
// direction parallel to `up` (a view from straight above) takes +y as the image's up.
Pose frame_box(const AlignedBox3d& box, const Vec3d& from, const Intrinsics& intrinsics,
               const Vec3d& up = Vec3d::UnitZ());

}  // namespace mapsim
