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
