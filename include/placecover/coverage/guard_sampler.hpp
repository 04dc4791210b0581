#pragma once
/// @file
/// Guard selection (the paper's Algorithm 4) behind a small interface.

#include "placecover/coverage/coverage_types.hpp"
#include "placecover/robot/ik.hpp"

namespace placecover::coverage {

/// Chooses guards covering a set of target points from one placement.
class GuardSampler {
 public:
  virtual ~GuardSampler() = default;
  /// Guards for @p targets (ids into ctx.targets) from placement ctx.X_WB.
  virtual std::vector<Guard> select(const PlacementContext& ctx,
                                    const std::vector<int>& targets) const = 0;
};

/// Settings of Algorithm 4.
struct RandomGuardSettings {
  int n_guards = 10;                    ///< candidates sampled near each chosen point
  int f_max = 10;                       ///< consecutive failures before giving up
  double sample_radius_fraction = 0.5;  ///< candidates within this fraction of delta (tangent)
  robot::IkSettings ik{.max_iterations = 40, .max_attempts = 4};
  /// Branch alignment (mode best): after the selection, a guard whose configuration lies more
  /// than align_distance (rad, joint-space norm) from the transport configuration and from the
  /// guards whose focus is nearest to its own gets one IK attempt seeded from each of them for
  /// its own tool origin and axis; the first valid one that keeps every point the guard covers
  /// and lies nearer to its seed replaces it. Off at 0 (the paper).
  double align_distance = 0.0;
  int align_neighbours = 3;  ///< guards tried as seeds besides the transport configuration
};

/// Algorithm 4: pick a random uncovered point, sample n_guards IK candidates near it (tool axis
/// facing the surface, validated by the shared StateValidator), keep the one covering the most
/// still-uncovered points, stop after f_max consecutive failures. Candidates are evaluated in
/// parallel; each draws from its own stream, so results do not depend on thread count.
class RandomGuardSampler : public GuardSampler {
 public:
  explicit RandomGuardSampler(RandomGuardSettings settings = {}) : settings_(settings) {}
  std::vector<Guard> select(const PlacementContext& ctx,
                            const std::vector<int>& targets) const override;
  const RandomGuardSettings& settings() const { return settings_; }

 private:
  RandomGuardSettings settings_;
};

}  // namespace placecover::coverage
