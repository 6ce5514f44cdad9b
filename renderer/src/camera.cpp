#include "mapsim/renderer/camera.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim {

Intrinsics Intrinsics::from_hfov(int width, int height, double hfov_deg) {
  if (!(hfov_deg > 0.0 && hfov_deg < 180.0))
    throw_error("field of view: {} degrees is outside (0, 180)", hfov_deg);
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * deg_to_rad(hfov_deg));
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.validate();
  return k;
}

Intrinsics Intrinsics::from_K(int width, int height, const Mat3d& K) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = K(0, 0);
  k.fy = K(1, 1);
  k.cx = K(0, 2);
  k.cy = K(1, 2);
  if (K(0, 1) != 0.0 || K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0)
    throw_error("K must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  k.validate();
  return k;
}

Mat3d Intrinsics::K() const {
  Mat3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

void Intrinsics::validate() const {
  if (width <= 0 || height <= 0) throw_error("image size: {}x{} is not a positive size", width, height);
  if (width > 16384 || height > 16384) throw_error("image size: {}x{} is larger than 16384", width, height);
  if (!(std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0))
    throw_error("intrinsics: focal lengths fx = {}, fy = {} must be finite and positive", fx, fy);
  if (!(std::isfinite(cx) && std::isfinite(cy))) throw_error("intrinsics: principal point is not finite");
}

Vec3d Camera::ray_camera(double u, double v) const {
  return {(u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, 1.0};
}

std::optional<Vec2d> Camera::project(const Vec3d& point_world) const {
  const Vec3d p_camera = world_from_camera.inverse() * point_world;
  if (p_camera.z() <= 0.0) return std::nullopt;
  return Vec2d(intrinsics.fx * p_camera.x() / p_camera.z() + intrinsics.cx,
               intrinsics.fy * p_camera.y() / p_camera.z() + intrinsics.cy);
}

Vec3d Camera::unproject(double u, double v, double depth_planar) const {
  return world_from_camera * (ray_camera(u, v) * depth_planar);
}

Pose look_at(const Vec3d& eye, const Vec3d& target, const Vec3d& up) {
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    throw_error("camera: eye, look-at and up must be finite");
  const Vec3d forward = target - eye;
  if (forward.norm() < 1e-9)
    throw_error("camera: eye ({}, {}, {}) equals the look-at point", eye.x(), eye.y(), eye.z());
  const Vec3d z = forward.normalized();
  const Vec3d x_unnormalised = z.cross(up);  // camera x (right) = forward x up
  if (x_unnormalised.norm() < 1e-9 * std::max(1.0, up.norm()))
    throw_error("camera: view direction is parallel to the up vector ({}, {}, {})", up.x(), up.y(), up.z());
  const Vec3d x = x_unnormalised.normalized();
  const Vec3d y = z.cross(x);  // camera y points down in the image
  Pose world_from_camera = Pose::Identity();
  world_from_camera.linear().col(0) = x;
  world_from_camera.linear().col(1) = y;
  world_from_camera.linear().col(2) = z;
  world_from_camera.translation() = eye;
  return world_from_camera;
}

Pose frame_box(const AlignedBox3d& box, const Vec3d& from, const Intrinsics& intrinsics, const Vec3d& up) {
  if (box.isEmpty()) throw_error("camera: there is no geometry to frame");
  if (!from.allFinite() || from.norm() < 1e-9)
    throw_error("camera: the direction to frame from must be non-zero");
  const Vec3d side = from.normalized();
  const Vec3d centre = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-6);
  // The narrowest half-angle of view: from the principal point to the nearest image edge.
  const double half_fov =
      std::min(std::atan(std::min(intrinsics.cx, intrinsics.width - intrinsics.cx) / intrinsics.fx),
               std::atan(std::min(intrinsics.cy, intrinsics.height - intrinsics.cy) / intrinsics.fy));
  if (!(half_fov > 0)) throw_error("camera: the principal point must lie inside the image to frame a scene");
  const double distance = radius / std::sin(half_fov);
  const bool from_above = side.cross(up).norm() < 1e-6 * std::max(1.0, up.norm());
  return look_at(centre + distance * side, centre, from_above ? Vec3d::UnitY() : up);
}

std::vector<Pose> read_look_at_list(const std::filesystem::path& path, const Vec3d& up) {
  std::istringstream lines(read_text(path));
  std::vector<Pose> poses;
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<double> v;
    for (std::string word; words >> word;) {
      double x = 0;
      const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), x);
      if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(x))
        throw_error("{}:{}: '{}' is not a finite number", path.string(), number, word);
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() != 6)
      throw_error(
          "{}:{}: expected six numbers, EX EY EZ LX LY LZ (the eye and the point it looks at), got {}",
          path.string(), number, v.size());
    try {
      poses.push_back(look_at(Vec3d(v[0], v[1], v[2]), Vec3d(v[3], v[4], v[5]), up));
    } catch (const Error& e) {
      throw_error("{}:{}: {}", path.string(), number, e.what());
    }
  }
  if (poses.empty()) throw_error("{}: no cameras (one per line: EX EY EZ LX LY LZ)", path.string());
  return poses;
}

}  // namespace mapsim
