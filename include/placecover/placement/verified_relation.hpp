#pragma once
/// @file
/// The verified reachability relation: target point t is coverable from candidate pose p when
/// a configuration that passes the full StateValidator at p (limits, stability, self and
/// environment collision) has its tool focus within the coverage radius of t. Configurations come
/// from IK with the guard task (tool focus on a target point, tool axis within the normal
/// tolerance of its inward normal). A pose is checked once, against every point a conservative
/// reach bound from the map allows, and only when a selector asks for it (lazily).

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "placecover/coverage/coverage_types.hpp"
#include "placecover/placement/bitset.hpp"
#include "placecover/reachability/reachability_map.hpp"
#include "placecover/robot/ik.hpp"

namespace placecover::placement {

/// A conservative reach test: the map's reached voxels (any quality), dilated by a number of
/// voxels, so that it holds every tool-origin position the IK can reach (the map is built by
/// sampling, so voxels at the border of the workspace may be missing: the dilation covers them).
/// The orientation-aware test also asks for a tool-axis direction bin reached in the dilated
/// voxel within the axis tolerance plus the bins' covering radius of the wanted direction.
class ReachBound {
 public:
  /// @param dilation voxels added in every direction (Chebyshev distance), >= 0
  /// @param axis_tolerance rad, for mayReach(p_B, direction_B); negative: position only
  /// @throws InvalidArgument for a negative dilation
  ReachBound(const reachability::ReachabilityMap& map, int dilation, double axis_tolerance = -1.0);
  /// True when the tool origin may reach @p p_B (base frame, m).
  bool mayReach(const Eigen::Vector3d& p_B) const;
  /// True when the tool origin may reach @p p_B with the tool axis within the axis tolerance of
  /// unit @p direction_B (base frame); mayReach(p_B) when the bound is position only.
  bool mayReach(const Eigen::Vector3d& p_B, const Eigen::Vector3d& direction_B) const;
  /// Distance from the base origin beyond which mayReach is always false (m).
  double radius() const { return radius_; }

 private:
  double resolution_ = 1.0;
  double inv_resolution_ = 1.0;
  Eigen::Vector3i min_key_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> cells_;
  double radius_ = 0.0;
  // Orientation-aware: words_ words of reached direction bins per dilated voxel.
  std::size_t cellIndex(const Eigen::Vector3d& p_B) const;
  std::size_t words_ = 0;
  std::vector<std::uint64_t> masks_;
  std::vector<Eigen::Vector3d> bins_;
  double cos_limit_ = -1.0;
};

/// How hard the verified relation looks for a coverable pair's configuration.
enum class VerifyEffort {
  kDefault,  ///< IK only for points no configuration found so far covers
  /// IK for every pair of the position-only bound, kExhaustiveIkAttempts attempts at the point
  /// (after the witness seeds) and, for a point no earlier batch covers when they fail, 5 more
  /// at each of 6 slack targets 0.6 coverage_radius from it in its normal's plane (a ring, the
  /// first towards the base) whose tool origin the position bound allows (a reference).
  kExhaustive,
};

/// IK attempts per pair of VerifyEffort::kExhaustive (at least).
inline constexpr int kExhaustiveIkAttempts = 30;

/// Settings of the verified relation.
struct VerifySettings {
  /// IK budget per pair (the guard sampler's budget by default): the attempts from the transport
  /// configuration and random restarts, after those seeded from neighbouring witnesses; with the
  /// stall test on (an attempt stops once its cost falls by less than half in 8 iterations; off
  /// in the exhaustive effort).
  robot::IkSettings ik{.max_iterations = 40, .max_attempts = 4, .stall_window = 8};
  int reach_dilation = 1;      ///< voxels of ReachBound's dilation
  bool oriented_bound = true;  ///< the reach bound also checks the tool-axis direction bins
  /// Seed library: random configurations drawn once (from the seed) with their tool origin and
  /// axis in the base frame, which do not depend on the pose. A pair no witness covers is tried
  /// from the transport configuration, then from the library configurations whose tool origin
  /// lies within library_radius of the target and whose axis is within the normal tolerance
  /// + 0.3 rad of the wanted one (nearest first, at most min(library_seeds, ik.max_attempts - 1)),
  /// instead of random restarts. The last library seed (or, with none, the transport again) aims
  /// at the coverage-radius slack instead: a point slack_fraction coverage_radius from the target
  /// point towards the base, in the plane of its normal (a focus there still covers the point). 0:
  /// no library (the transport attempt and random restarts at the point; the exhaustive effort
  /// always).
  std::size_t library_size = 50000;
  double library_radius = 0.1;    ///< m
  std::size_t library_seeds = 2;  ///< library seeds per pair (at most)
  /// Where the last library seed aims, as a fraction of coverage_radius from the target point
  /// towards the base (algorithm.verify_slack); 0: at the point itself, as the other seeds.
  double slack_fraction = 0.6;
  /// Slack disc (algorithm.verify_slack_disc; default effort): a point no witness covers is
  /// tried from its witness seeds, and with the slack attempt, at the whole disc of
  /// coverage_radius around it in the plane of its normal (robot::IkTarget::disc_radius: the IK
  /// stops at the first disc point it reaches) instead of the point itself and the one slack
  /// point towards the base; a configuration still covers the point only when its focus lies
  /// within coverage_radius of it.
  bool slack_disc = false;
  /// Quick reject (algorithm.verify_quick_reject; default effort only): a point no witness
  /// covers is tried from its nearest witness only (not the two nearest), and when it has no
  /// library seed, the slack attempt (which would start from the transport configuration again)
  /// is skipped once the transport attempt stalled farther than coverage_radius from the target.
  bool quick_reject = false;
  VerifyEffort effort = VerifyEffort::kDefault;
  /// Polled before each pose's checks (thread-safe; may be empty): once it returns true, verify()
  /// checks nothing more (unchecked poses stay unchecked and report no coverable point).
  std::function<bool()> should_stop;
};

/// Counters of the verification work.
struct VerifyStats {
  std::size_t bound_pairs = 0;      ///< pairs allowed by the reach bound (all poses)
  std::size_t pairs_checked = 0;    ///< pairs checked with IK so far
  std::size_t pairs_coverable = 0;  ///< of those, coverable
  std::size_t poses_touched = 0;    ///< poses with at least one checked pair
  double bound_seconds = 0.0;       ///< computing the reach bound sets (s)
  double verify_seconds = 0.0;      ///< IK checks (s, wall)
};

/// The lazily verified relation over G x T. verify() is not thread-safe (it runs its checks in
/// parallel itself); the results depend only on (seed, pose index, point id), never on the order
/// of the calls or the thread count.
class VerifiedRelation {
 public:
  /// Computes the reach-bound sets of every pose (in parallel). The referenced objects must
  /// outlive the relation.
  VerifiedRelation(std::shared_ptr<const constraints::StateValidator> validator,
                   const coverage::TargetPoints& targets, const std::vector<Eigen::Isometry3d>& G,
                   const reachability::ReachabilityMap& map, const coverage::TaskSettings& task,
                   const VerifySettings& settings, std::uint64_t seed);
  ~VerifiedRelation();
  VerifiedRelation(const VerifiedRelation&) = delete;
  VerifiedRelation& operator=(const VerifiedRelation&) = delete;

  /// Number of poses.
  std::size_t size() const { return bound_.size(); }
  /// U(p): points whose tool-origin position passes the reach bound from pose @p g.
  const Bitset& bound(std::size_t g) const { return bound_[g]; }
  /// On the first call for @p g: checks g against every point of bound(g) in batches of points
  /// delta, then delta/2 apart, then the rest; every valid configuration found is a witness for
  /// the bound points within delta of its tool focus, and IK of a later batch starts from the
  /// nearest witnesses of earlier ones. Points already covered by a witness are not checked
  /// (unless the effort is exhaustive). Returns the coverable points of g.
  const Bitset& verify(std::size_t g);
  /// Checks every pose against its whole bound, in parallel over poses (the eager relation).
  void verifyEverything();
  /// Coverable points of g among the checked ones.
  const Bitset& coverable(std::size_t g) const { return coverable_[g]; }
  /// Checked points of g.
  const Bitset& checked(std::size_t g) const { return checked_[g]; }
  /// The configuration that proved (g, t) coverable, or null when it is not (or not checked).
  const Eigen::VectorXd* solution(std::size_t g, int t) const;
  /// Work so far.
  const VerifyStats& stats() const { return stats_; }

  /// One pair check (IK + validator from the transport configuration and random restarts, or the
  /// library seeds and the slack attempt; no witness seeds), deterministic in (seed, g, t);
  /// exposed for tests. @p q_out: the valid
  /// configuration whose focus lies within the coverage radius of t.
  bool checkPair(std::size_t g, int t, Eigen::VectorXd* q_out) const;

 private:
  struct Pool;
  struct Library;
  struct Witness;
  struct Check;
  void checkPoints(std::size_t g, const std::vector<int>& todo);
  void runCheck(std::size_t g, int t, const std::vector<Witness>& witnesses, Check& check) const;
  std::vector<int> librarySeeds(std::size_t g, int t) const;
  void markCovered(std::size_t g, const Witness& w,
                   std::vector<std::pair<int, Eigen::VectorXd>>& found);

  std::shared_ptr<const constraints::StateValidator> validator_;
  const coverage::TargetPoints& T_;
  const std::vector<Eigen::Isometry3d>& G_;
  coverage::TaskSettings task_;
  VerifySettings settings_;
  std::uint64_t seed_;
  std::vector<Bitset> bound_;
  std::vector<Bitset> checked_;
  std::vector<Bitset> coverable_;
  std::vector<std::vector<std::pair<int, Eigen::VectorXd>>> solutions_;  // sorted by point id
  VerifyStats stats_;
  std::unique_ptr<Pool> pool_;
  std::unique_ptr<Library> library_;
  std::unique_ptr<ReachBound> position_bound_;  // the exhaustive effort's slack ring
  std::vector<int> hits_;
};

}  // namespace placecover::placement
