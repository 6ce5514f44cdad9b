#pragma once
// Geometric communication ground truth (SPEC section 6, MRMPS): how much of agent i's view agent j also
// sees, from the depth and pose of both.
#include <Eigen/Core>
#include <vector>

#include "mapsim/common/image.hpp"
#include "mapsim/renderer/camera.hpp"

namespace mapsim {

// overlap(i, j) = the fraction of agent i's pixels with a hit (finite planar depth) whose 3D point,
// seen from camera j, lands inside j's image, in front of it, and on j's own surface there (j's planar
// depth at that pixel within `relative_tolerance` of the point's, so occluded points do not count).
// The diagonal is 1 (0 for an agent that sees only sky, whose row is all 0). Row i need not equal
// column i: a wide view can contain a narrow one. Rows are counted in parallel in the caller's TBB arena;
// the result does not depend on the thread count.
Eigen::MatrixXd view_overlap(const std::vector<Camera>& cameras,
                             const std::vector<const Image<float>*>& depth_planar,
                             double relative_tolerance = 0.01);

// Per agent, the other agent j != i with the largest overlap(i, j) (the lowest index among equals);
// -1 when there is a single agent.
std::vector<int> best_supporters(const Eigen::MatrixXd& overlap);

}  // namespace mapsim
