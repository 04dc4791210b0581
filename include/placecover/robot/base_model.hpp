#pragma once
/// @file
/// How the mobile base moves between placements (robot config `base:`, docs/robot-config.md):
/// plain data read by io and used by the mission layer (base legs, travel time).

#include <Eigen/Core>
#include <vector>

namespace placecover::robot {

/// Motion model of the base.
enum class BaseMotion {
  kNone,       ///< no `base:` section: the robot has no base model (no mission is planned)
  kHolonomic,  ///< translates and turns at once (x, y, yaw independent; OMPL SE2)
  kDiffDrive,  ///< turns on the spot and drives straight (turn-drive-turn between waypoints)
  kCar,        ///< car-like: Reeds-Shepp curves (reverse) or Dubins curves (forward only)
};

/// "none", "holonomic", "diff_drive" or "car".
const char* toString(BaseMotion motion);

/// The base's footprint for the base legs (robot config `base.footprint`): a vertical prism over a
/// convex polygon in the base frame, checked against the environment along the legs in place of
/// the whole robot in its transport configuration. An empty polygon: none (the default).
struct BaseFootprint {
  std::vector<Eigen::Vector2d> polygon;  ///< m, base frame, convex, counter-clockwise
  double bottom = 0.0;                   ///< m, base frame z of the prism's lower face
  double height = 0.0;                   ///< m, > 0: the prism spans [bottom, bottom + height]
  bool given() const { return !polygon.empty(); }
};

/// The base model (SI units).
struct BaseModel {
  BaseMotion motion = BaseMotion::kNone;
  double turning_radius = 0.0;    ///< m, > 0 for kCar (its minimum turning radius)
  bool reverse = true;            ///< kCar: may drive backwards (Reeds-Shepp) or not (Dubins)
  double max_speed = 0.0;         ///< m/s, > 0: largest speed of the base origin
  double max_yaw_rate = 0.0;      ///< rad/s, > 0: largest yaw rate
  double max_acceleration = 0.0;  ///< m/s^2, 0: none (speed changes are instantaneous)
  double setup_time = 0.0;        ///< s spent at every placement (stopping, outriggers, ...)
  BaseFootprint footprint;        ///< none: legs check the robot in its transport configuration

  /// motion != kNone.
  bool given() const { return motion != BaseMotion::kNone; }
};

}  // namespace placecover::robot
