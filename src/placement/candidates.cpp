#include "placecover/placement/candidates.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include "placecover/geometry/se3.hpp"

namespace placecover::placement {

std::vector<Eigen::Isometry3d> gridPoses(const std::vector<GroundRegion>& regions) {
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& r : regions) {
    const int nx = static_cast<int>(std::floor((r.max.x() - r.min.x()) / r.spacing + 1e-9)) + 1;
    const int ny = static_cast<int>(std::floor((r.max.y() - r.min.y()) / r.spacing + 1e-9)) + 1;
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < ny; ++iy) {
        for (int k = 0; k < r.yaw_count; ++k) {
          const double yaw = r.yaw_offset + 2.0 * std::numbers::pi * k / r.yaw_count;
          poses.push_back(
              geometry::planarPose(r.min.x() + ix * r.spacing, r.min.y() + iy * r.spacing, yaw));
        }
      }
    }
  }
  return poses;
}

std::vector<Eigen::Isometry3d> filterByTransport(const constraints::StateValidator& validator,
                                                 const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<char> keep(poses.size(), 0);
  tbb::enumerable_thread_specific<constraints::ValidatorData> scratch(
      [&] { return constraints::ValidatorData(validator); });
  tbb::parallel_for(std::size_t{0}, poses.size(), [&](std::size_t i) {
    keep[i] = validator.isValid(scratch.local(), validator.robot().transport(), poses[i]) ? 1 : 0;
  });
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (keep[i]) out.push_back(poses[i]);
  }
  return out;
}

}  // namespace placecover::placement
