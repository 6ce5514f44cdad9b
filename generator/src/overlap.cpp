#include "mapsim/generator/overlap.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

#include "mapsim/common/error.hpp"

namespace mapsim {

namespace {

// Agent i's hits and, per agent j, how many of them j sees, over the rows [rows.begin(), rows.end()).
struct Counts {
  size_t hits = 0;
  std::vector<size_t> seen;

  Counts& operator+=(const Counts& other) {
    hits += other.hits;
    for (size_t j = 0; j < seen.size(); ++j) seen[j] += other.seen[j];
    return *this;
  }
};

Counts count_rows(int i, const tbb::blocked_range<int>& rows, const std::vector<Camera>& cameras,
                  const std::vector<Pose>& camera_from_world,
                  const std::vector<const Image<float>*>& depth_planar, double relative_tolerance) {
  const size_t n = cameras.size();
  const Image<float>& depth_i = *depth_planar[static_cast<size_t>(i)];
  const Camera& camera_i = cameras[static_cast<size_t>(i)];
  Counts c{0, std::vector<size_t>(n, 0)};
  for (int y = rows.begin(); y < rows.end(); ++y)
    for (int x = 0; x < depth_i.width(); ++x) {
      const float z = depth_i(x, y);
      if (!std::isfinite(z)) continue;
      ++c.hits;
      const Vec3d point_world = camera_i.unproject(x + 0.5, y + 0.5, z);
      for (size_t j = 0; j < n; ++j) {
        if (j == static_cast<size_t>(i)) continue;
        const Intrinsics& k = cameras[j].intrinsics;
        const Vec3d point_camera_j = camera_from_world[j] * point_world;
        if (point_camera_j.z() <= 0) continue;
        // Continuous pixel coordinates (centres at integer + 0.5), floored to the pixel they fall in.
        const double u_c = k.fx * point_camera_j.x() / point_camera_j.z() + k.cx;
        const double v_c = k.fy * point_camera_j.y() / point_camera_j.z() + k.cy;
        if (!(u_c >= 0 && v_c >= 0 && u_c < k.width && v_c < k.height)) continue;
        const int u = static_cast<int>(u_c), v = static_cast<int>(v_c);
        const float z_j = (*depth_planar[j])(u, v);
        if (std::isfinite(z_j) &&
            std::abs(z_j - point_camera_j.z()) <= relative_tolerance * point_camera_j.z())
          ++c.seen[j];
      }
    }
  return c;
}

}  // namespace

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
    MAPSIM_CHECK_EQ(depth_i.width(), cameras[static_cast<size_t>(i)].intrinsics.width);
    MAPSIM_CHECK_EQ(depth_i.height(), cameras[static_cast<size_t>(i)].intrinsics.height);
    // Integer counts: the sum is the same however the rows are split among threads.
    const Counts c = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, depth_i.height()),
        Counts{0, std::vector<size_t>(static_cast<size_t>(n), 0)},
        [&](const tbb::blocked_range<int>& rows, Counts total) {
          return total += count_rows(i, rows, cameras, camera_from_world, depth_planar, relative_tolerance);
        },
        [](Counts a, const Counts& b) { return a += b; });
    if (c.hits == 0) continue;
    overlap(i, i) = 1;
    for (int j = 0; j < n; ++j)
      if (j != i)
        overlap(i, j) = static_cast<double>(c.seen[static_cast<size_t>(j)]) / static_cast<double>(c.hits);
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
