#pragma once
/// @file
/// Building a reachability map by randomized sampling of the planning joints (paper Section
/// III-B, after Vahrenkamp et al.): parallel (TBB) and deterministic for a seed and sample count
/// at any thread count.

#include <cstdint>
#include <functional>
#include <vector>

#include "placecover/collision/collision_model.hpp"
#include "placecover/reachability/reachability_map.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::reachability {

/// Samples per random stream: chunk c draws from Rng(deriveSeed(seed, {c})). Part of the format:
/// changing it changes every map.
inline constexpr std::uint64_t kSamplesPerChunk = 1024;

/// Settings of a map build (plain data; units m).
struct BuildSettings {
  double resolution = 0.05;         ///< voxel edge (m), e.g. 0.05 humanoid, 0.5 manlift
  int num_directions = 48;          ///< tool-axis bins on a Fibonacci sphere
  std::uint64_t samples = 1000000;  ///< configurations drawn
  std::uint64_t seed = 0;
  /// Quality measure (defaults: translational Yoshikawa with the joint-limit penalty).
  robot::ManipulabilitySettings manipulability;
  /// Worker threads; 0: all cores (TBB default). Never changes the result.
  int threads = 0;
  /// Growth-report checkpoints spread evenly over the build (besides the doubling ones).
  int checkpoints = 32;
};

/// Statistics of a build. growth mirrors the map's MapMetadata::growth; seconds per checkpoint.
struct BuildReport {
  std::vector<GrowthPoint> growth;
  std::vector<double> checkpoint_seconds;  ///< wall time (s) at each growth checkpoint
  std::uint64_t samples = 0;
  std::uint64_t valid_samples = 0;
  std::uint64_t self_colliding = 0;   ///< rejected by the self-collision check
  std::uint64_t limit_violating = 0;  ///< rejected: a coupled joint left its URDF limits
  std::uint64_t out_of_range = 0;     ///< rejected: tool origin beyond the voxel key range
  double seconds = 0.0;               ///< wall time of the whole build (s)
  int threads = 0;                    ///< threads used

  /// Drawn samples per second.
  double samplesPerSecond() const { return seconds > 0.0 ? samples / seconds : 0.0; }
  /// First checkpoint index whose filled voxels reach @p fraction of the final count (-1: none).
  int checkpointReaching(double fraction) const;
};

/// Called on the building thread after each growth checkpoint with the growth so far and the
/// total sample count.
using BuildProgress = std::function<void(const GrowthPoint& so_far, std::uint64_t total)>;

/// Hash of everything a map built from @p collision with @p settings depends on except the
/// sample count and seed: the robot hash (kinematics, limits, planning joints, couplings, tool,
/// collision shapes), the allowed self-collision pairs, resolution, direction count,
/// manipulability settings and the algorithm version.
std::uint64_t mapHash(const collision::CollisionModel& collision, const BuildSettings& settings);

/// Builds the map of collision.robot(): draws settings.samples uniform planning configurations
/// within the limits (couplings applied), skips the ones in self-collision or with a coupled
/// joint beyond its limits, and keeps per voxel (and per tool-axis bin) the best manipulability;
/// normalises by the largest one. Fills @p report when given.
/// @throws InvalidArgument for a resolution <= 0, a direction count out of range or samples 0.
ReachabilityMap buildMap(const collision::CollisionModel& collision, const BuildSettings& settings,
                         const BuildProgress& progress = {}, BuildReport* report = nullptr);

}  // namespace placecover::reachability
