#include "mapsim/generator/overlap.hpp"

#include <cmath>

#include "mapsim/common/error.hpp"

namespace mapsim {

Eigen::MatrixXd view_overlap(const std::vector<Camera>& cameras,
                             const std::vector<const Image<float>*>& depth_planar,
                             double relative_tolerance) {
  MAPSIM_CHECK_EQ(cameras.size(), depth_planar.size());
  const int n = static_cast<int>(cameras.size());
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(n, n);
  std::vector<Pose> camera_from_world;
  for (const Camera& camera : cameras) camera_from_world.push_back(camera.world_from_camera.inverse());
  for (int i = 0; i < n; ++i) {
    const Image<float>& depth_i = *depth_planar[static_cast<size_t>(i)];
    const Camera& camera_i = cameras[static_cast<size_t>(i)];
    MAPSIM_CHECK_EQ(depth_i.width(), camera_i.intrinsics.width);
    MAPSIM_CHECK_EQ(depth_i.height(), camera_i.intrinsics.height);
    std::vector<size_t> seen(static_cast<size_t>(n), 0);
    size_t hits = 0;
    for (int y = 0; y < depth_i.height(); ++y)
      for (int x = 0; x < depth_i.width(); ++x) {
        const float z = depth_i(x, y);
        if (!std::isfinite(z)) continue;
        ++hits;
        const Vec3d point_world = camera_i.unproject(x + 0.5, y + 0.5, z);
        for (int j = 0; j < n; ++j) {
          if (j == i) continue;
          const Intrinsics& k = cameras[static_cast<size_t>(j)].intrinsics;
          const Vec3d point_camera_j = camera_from_world[static_cast<size_t>(j)] * point_world;
          if (point_camera_j.z() <= 0) continue;
          // Continuous pixel coordinates (centres at integer + 0.5), floored to the pixel they fall in.
          const double u_c = k.fx * point_camera_j.x() / point_camera_j.z() + k.cx;
          const double v_c = k.fy * point_camera_j.y() / point_camera_j.z() + k.cy;
          if (!(u_c >= 0 && v_c >= 0 && u_c < k.width && v_c < k.height)) continue;
          const int u = static_cast<int>(u_c), v = static_cast<int>(v_c);
          const float z_j = (*depth_planar[static_cast<size_t>(j)])(u, v);
          if (std::isfinite(z_j) &&
              std::abs(z_j - point_camera_j.z()) <= relative_tolerance * point_camera_j.z())
            ++seen[static_cast<size_t>(j)];
        }
      }
    if (hits == 0) continue;
    overlap(i, i) = 1;
    for (int j = 0; j < n; ++j)
      if (j != i)
        overlap(i, j) = static_cast<double>(seen[static_cast<size_t>(j)]) / static_cast<double>(hits);
  }
  return overlap;
}

std::vector<int> best_supporters(const Eigen::MatrixXd& overlap) {
  std::vector<int> best(static_cast<size_t>(overlap.rows()), -1);
  for (int i = 0; i < overlap.rows(); ++i)
    for (int j = 0; j < overlap.cols(); ++j)
      if (j != i &&
          (best[static_cast<size_t>(i)] < 0 || overlap(i, j) > overlap(i, best[static_cast<size_t>(i)])))
        best[static_cast<size_t>(i)] = j;
  return best;
}

}  // namespace mapsim
