#pragma once
/// @file
/// The allowed-collision matrix (ACM): which robot link pairs are never checked, and why.

#include <cstdint>
#include <string>
#include <vector>

namespace placecover::collision {

/// Why a link pair is not checked for self-collision (kChecked: it is checked).
enum class AllowReason : std::uint8_t {
  kChecked = 0,      ///< not allowed: the pair is checked
  kAdjacent,         ///< connected by a joint (links without geometry in between are skipped)
  kRigid,            ///< rigidly attached through a chain of fixed joints
  kStatic,           ///< relative pose independent of the planning joints, free at transport
  kStaticColliding,  ///< relative pose independent of the planning joints, colliding always
  kSrdf,             ///< SRDF <disable_collisions> (RobotModel::disabledCollisions())
  kUser,             ///< CollisionSettings::allowed_pairs
  kDefault,          ///< colliding at the transport configuration (optional, MoveIt "default")
  kNever,            ///< never colliding over the sampled configurations
  kAlways,           ///< colliding in every sampled configuration
};

/// Short lower-case name of @p reason ("adjacent", "never", ...).
const char* toString(AllowReason reason);

/// One allowed link pair (link indices of the RobotModel, link_a < link_b).
struct AllowedPair {
  int link_a = -1;                             ///< smaller link index
  int link_b = -1;                             ///< larger link index
  AllowReason reason = AllowReason::kChecked;  ///< why the pair is not checked
};

/// Symmetric link x link matrix of AllowReason. The first reason given to a pair is kept.
class AllowedCollisionMatrix {
 public:
  AllowedCollisionMatrix() = default;
  /// An all-checked matrix for @p num_links links.
  explicit AllowedCollisionMatrix(int num_links);

  /// Number of links (rows).
  int numLinks() const { return n_; }
  /// True when the pair (@p a, @p b) is not checked; a link is always allowed with itself.
  bool allowed(int a, int b) const { return a == b || reason(a, b) != AllowReason::kChecked; }
  /// Why the pair is allowed (kChecked when it is checked).
  AllowReason reason(int a, int b) const { return static_cast<AllowReason>(m_[index(a, b)]); }
  /// Allows the pair with @p reason unless it is already allowed. @throws InvalidArgument on a
  /// bad index or reason kChecked.
  void allow(int a, int b, AllowReason reason);
  /// Every allowed pair (a < b), row-major order.
  std::vector<AllowedPair> pairs() const;
  /// Number of allowed pairs (a < b) with @p reason.
  int count(AllowReason reason) const;

 private:
  std::size_t index(int a, int b) const {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b);
  }

  int n_ = 0;
  std::vector<std::uint8_t> m_;
};

}  // namespace placecover::collision
