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

// Camera j's homogeneous pixel coordinates (u z_j, v z_j, z_j) of a point in camera i's frame:
// K_j camera_j_from_camera_i, as a 3x3 part and an offset.
struct PixelFromCamera {
  Mat3d linear;
  Vec3d offset;
};

PixelFromCamera pixel_from_camera(const Camera& i, const Camera& j) {
  const Pose camera_j_from_camera_i = j.world_from_camera.inverse() * i.world_from_camera;
  const Mat3d K = j.intrinsics.K();
  return {K * camera_j_from_camera_i.linear(), K * camera_j_from_camera_i.translation()};
}

// Camera j is the inner loop's only camera and a row of i's depth its only input: both stay in cache,
// and a point of i's frame is the pixel's ray, which is linear in x, scaled by its depth.
Counts count_rows(int i, const tbb::blocked_range<int>& rows, const std::vector<Camera>& cameras,
                  const std::vector<PixelFromCamera>& pixel_from_camera_i,
                  const std::vector<const Image<float>*>& depth_planar, double relative_tolerance) {
  const size_t n = cameras.size();
  const Image<float>& depth_i = *depth_planar[static_cast<size_t>(i)];
  const Camera& camera_i = cameras[static_cast<size_t>(i)];
  const int width = depth_i.width();
  std::vector<double> ray_x(static_cast<size_t>(width));
  for (int x = 0; x < width; ++x) ray_x[static_cast<size_t>(x)] = camera_i.ray_camera(x + 0.5, 0.5).x();
  Counts c{0, std::vector<size_t>(n, 0)};
  for (int y = rows.begin(); y < rows.end(); ++y) {
    const float* row = &depth_i(0, y);
    for (int x = 0; x < width; ++x) c.hits += std::isfinite(row[x]) ? 1 : 0;
    const double ray_y = camera_i.ray_camera(0.5, y + 0.5).y();
    for (size_t j = 0; j < n; ++j) {
      if (j == static_cast<size_t>(i)) continue;
      const PixelFromCamera& p = pixel_from_camera_i[j];
      const Intrinsics& k_j = cameras[j].intrinsics;
      const Image<float>& depth_j = *depth_planar[j];
      const Vec3d column_x = p.linear.col(0);
      const Vec3d row_part = p.linear.col(1) * ray_y + p.linear.col(2);
      size_t seen = 0;
      for (int x = 0; x < width; ++x) {
        const double z = row[x];
        if (!std::isfinite(z)) continue;
        const Vec3d h = z * (column_x * ray_x[static_cast<size_t>(x)] + row_part) + p.offset;
        const double z_j = h.z();  // the point's planar depth in camera j
        if (z_j <= 0) continue;
        // Continuous pixel coordinates (centres at integer + 0.5), floored to the pixel they fall in.
        const double u_c = h.x() / z_j, v_c = h.y() / z_j;
        if (!(u_c >= 0 && v_c >= 0 && u_c < k_j.width && v_c < k_j.height)) continue;
        const float surface_j = depth_j(static_cast<int>(u_c), static_cast<int>(v_c));
        if (std::isfinite(surface_j) && std::abs(surface_j - z_j) <= relative_tolerance * z_j) ++seen;
      }
      c.seen[j] += seen;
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
  for (int i = 0; i < n; ++i) {
    const Image<float>& depth_i = *depth_planar[static_cast<size_t>(i)];
    MAPSIM_CHECK_EQ(depth_i.width(), cameras[static_cast<size_t>(i)].intrinsics.width);
    MAPSIM_CHECK_EQ(depth_i.height(), cameras[static_cast<size_t>(i)].intrinsics.height);
    std::vector<PixelFromCamera> pixel_from_camera_i;
    for (const Camera& camera_j : cameras)
      pixel_from_camera_i.push_back(pixel_from_camera(cameras[static_cast<size_t>(i)], camera_j));
    // Integer counts: the sum is the same however the rows are split among threads.
    const Counts c = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, depth_i.height()),
        Counts{0, std::vector<size_t>(static_cast<size_t>(n), 0)},
        [&](const tbb::blocked_range<int>& rows, Counts total) {
          return total += count_rows(i, rows, cameras, pixel_from_camera_i, depth_planar, relative_tolerance);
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
