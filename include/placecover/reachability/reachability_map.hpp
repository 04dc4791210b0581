#pragma once
/// @file
/// The reachability map RM (paper Section III-B, Fig. 3): a voxel grid in the robot base frame
/// holding, per voxel, the best normalised manipulability with which the tool origin reached it,
/// overall and per tool-axis direction bin. Immutable; every query is const, thread-safe and
/// allocation-free.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "placecover/reachability/direction_set.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::reachability {

/// Voxel grid geometry. Voxel (i, j, k) spans [i, i+1) x [j, j+1) x [k, k+1) times resolution in
/// the base frame (the lattice is anchored at the base origin); the grid holds the voxels
/// min_key + [0, dims).
struct GridSpec {
  double resolution = 0.05;                           ///< voxel edge (m)
  Eigen::Vector3i min_key = Eigen::Vector3i::Zero();  ///< lattice index of the first voxel
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();     ///< voxels per axis

  /// Total voxels of the box (dense).
  std::size_t numVoxels() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
  /// Lower corner of the box in the base frame (m).
  Eigen::Vector3d minCorner() const { return min_key.cast<double>() * resolution; }
  /// Upper corner of the box in the base frame (m).
  Eigen::Vector3d maxCorner() const { return (min_key + dims).cast<double>() * resolution; }
};

/// Filled-voxel count after a number of samples (the growth report).
struct GrowthPoint {
  std::uint64_t samples = 0;        ///< configurations drawn so far
  std::uint64_t valid_samples = 0;  ///< of which counted (collision-free, within limits)
  std::uint64_t filled_voxels = 0;  ///< distinct voxels reached so far
};

/// What a map was built from and with.
struct MapMetadata {
  std::string robot_name;
  std::uint64_t robot_hash = 0;  ///< RobotModel::hash()
  std::uint64_t map_hash = 0;    ///< mapHash(): everything the map depends on except samples/seed
  std::uint64_t samples = 0;     ///< configurations drawn
  std::uint64_t valid_samples = 0;  ///< self-collision-free samples within all joint limits
  std::uint64_t seed = 0;
  double max_manipulability = 0.0;  ///< the normaliser: largest manipulability of any sample
  robot::ManipulabilitySettings manipulability;
  std::vector<GrowthPoint> growth;  ///< at the build's checkpoints, ascending samples
};

/// Immutable reachability map. Qualities are stored as bytes: 0 = never reached, else
/// code = max(1, round(255 * m / max_manipulability)), quality = code / 255 in (0, 1].
/// Positions are a dense byte grid over the bounding box of the reached voxels; the direction
/// bins are stored only for reached voxels (in voxel order, found through a rank index).
class ReachabilityMap {
 public:
  /// An empty map (no voxels; every query returns 0).
  ReachabilityMap() = default;
  /// Assembles a map. @p position_codes: one code per voxel of @p grid (x fastest, then y, z);
  /// @p direction_codes: directions.size() codes per reached voxel, in voxel order.
  /// @throws InvalidArgument when the sizes disagree or a direction is set for an unreached voxel.
  ReachabilityMap(MapMetadata metadata, GridSpec grid, DirectionSet directions,
                  std::vector<std::uint8_t> position_codes,
                  std::vector<std::uint8_t> direction_codes);

  /// Linear index of the voxel containing @p p_B (base frame, m), -1 outside the grid.
  std::int64_t voxelIndex(const Eigen::Vector3d& p_B) const {
    const double fx = std::floor(p_B.x() * inv_res_) - key0_[0];
    const double fy = std::floor(p_B.y() * inv_res_) - key0_[1];
    const double fz = std::floor(p_B.z() * inv_res_) - key0_[2];
    if (!(fx >= 0.0 && fx < dimd_[0] && fy >= 0.0 && fy < dimd_[1] && fz >= 0.0 && fz < dimd_[2])) {
      return -1;
    }
    return (static_cast<std::int64_t>(fz) * grid_.dims.y() + static_cast<std::int64_t>(fy)) *
               grid_.dims.x() +
           static_cast<std::int64_t>(fx);
  }

  /// Best quality in [0, 1] with which the tool origin reached the voxel of @p p_B (base frame);
  /// 0 when never reached or outside the map.
  float quality(const Eigen::Vector3d& p_B) const {
    const std::int64_t v = voxelIndex(p_B);
    return v < 0 ? 0.0F : kCodeScale * position_[static_cast<std::size_t>(v)];
  }
  /// Best quality at @p p_B with the tool axis in the direction bin nearest to @p direction_B
  /// (base frame; need not be unit). For a surface with outward normal n that the tool must
  /// face, pass -n.
  float quality(const Eigen::Vector3d& p_B, const Eigen::Vector3d& direction_B) const {
    const std::int64_t v = voxelIndex(p_B);
    if (v < 0 || position_[static_cast<std::size_t>(v)] == 0) return 0.0F;
    const std::size_t block = rank(static_cast<std::size_t>(v)) * dir_count_;
    return kCodeScale * dir_codes_[block + static_cast<std::size_t>(dirs_.nearest(direction_B))];
  }
  /// Best quality at @p p_B over every direction bin within @p max_angle (rad) of
  /// @p direction_B (the nearest bin always counts).
  float quality(const Eigen::Vector3d& p_B, const Eigen::Vector3d& direction_B,
                double max_angle) const;
  /// True when the voxel of @p p_B was reached by at least one counted sample.
  bool reached(const Eigen::Vector3d& p_B) const { return quality(p_B) > 0.0F; }

  /// quality(p_B[i]) into out[i]. @throws InvalidArgument on a size mismatch.
  void quality(std::span<const Eigen::Vector3d> p_B, std::span<float> out) const;
  /// quality(p_B[i], direction_B[i]) into out[i]. @throws InvalidArgument on a size mismatch.
  void quality(std::span<const Eigen::Vector3d> p_B, std::span<const Eigen::Vector3d> direction_B,
               std::span<float> out) const;

  /// quality() of world point @p p_W for the base standing at @p X_WB (base pose in the world).
  float qualityWorld(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W) const {
    return quality(X_WB.inverse() * p_W);
  }
  /// Orientation-aware quality of world point @p p_W, tool direction @p direction_W (world).
  float qualityWorld(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W,
                     const Eigen::Vector3d& direction_W) const {
    return quality(X_WB.inverse() * p_W, X_WB.linear().transpose() * direction_W);
  }
  /// Batched qualityWorld(X_WB, p_W[i]). @throws InvalidArgument on a size mismatch.
  void qualityWorld(const Eigen::Isometry3d& X_WB, std::span<const Eigen::Vector3d> p_W,
                    std::span<float> out) const;
  /// Batched qualityWorld(X_WB, p_W[i], direction_W[i]). @throws InvalidArgument on a mismatch.
  void qualityWorld(const Eigen::Isometry3d& X_WB, std::span<const Eigen::Vector3d> p_W,
                    std::span<const Eigen::Vector3d> direction_W, std::span<float> out) const;

  /// Build inputs and statistics.
  const MapMetadata& metadata() const { return meta_; }
  /// Grid geometry.
  const GridSpec& grid() const { return grid_; }
  /// The tool-axis direction bins (base frame).
  const DirectionSet& directions() const { return dirs_; }
  /// Number of reached voxels.
  std::size_t numFilled() const { return filled_; }
  /// Dense position codes (see class comment), x fastest.
  const std::vector<std::uint8_t>& positionCodes() const { return position_; }
  /// Direction codes, directions().size() per reached voxel, in voxel order.
  const std::vector<std::uint8_t>& directionCodes() const { return dir_codes_; }
  /// Centre (base frame, m) of the voxel with linear index @p v.
  Eigen::Vector3d voxelCenter(std::size_t v) const;
  /// Counts of reached voxels per quality bin: bin b holds codes with (code - 1) * bins / 255 = b.
  std::vector<std::uint64_t> histogram(int bins) const;
  /// Heap bytes of the query structures.
  std::size_t memoryBytes() const;

  /// Quality of a stored code.
  static constexpr float kCodeScale = 1.0F / 255.0F;

 private:
  std::size_t rank(std::size_t v) const {
    const std::size_t w = v >> 6U;
    const std::uint64_t below = (std::uint64_t{1} << (v & 63U)) - 1U;
    return rank_[w] + static_cast<std::size_t>(std::popcount(bits_[w] & below));
  }

  MapMetadata meta_;
  GridSpec grid_;
  DirectionSet dirs_;
  std::vector<std::uint8_t> position_;   // dense, one code per voxel
  std::vector<std::uint64_t> bits_;      // reached-voxel bitmap
  std::vector<std::uint32_t> rank_;      // reached voxels before each 64-voxel word
  std::vector<std::uint8_t> dir_codes_;  // dir_count_ codes per reached voxel
  std::size_t dir_count_ = 0;
  std::size_t filled_ = 0;
  double inv_res_ = 0.0;
  std::array<double, 3> key0_{0.0, 0.0, 0.0};
  std::array<double, 3> dimd_{0.0, 0.0, 0.0};
};

}  // namespace placecover::reachability
