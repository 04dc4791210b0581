#pragma once
/// @file
/// Raster process paths on a target surface (issue 25, parts 2-4): the surface region a placement
/// covers sliced by parallel planes at the line spacing, each line followed by Cartesian path
/// following (tool focus on the line at the standoff, tool axis on the inward normal, IK seeded
/// along the line, every step validated), split into process segments where it cannot be
/// followed, the segments ordered (direction and order over their ends) and joined by free-space
/// transitions of the edge solver.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <vector>

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::coverage {

/// How rasters are laid out and followed (units: m, rad).
struct RasterSettings {
  double width = 0.2;    ///< m, > 0: the tool footprint across the pass
  double overlap = 0.2;  ///< [0, 1): line spacing = width (1 - overlap)
  /// Unit direction of the lines (projected onto the patch's tangent plane); unset: the patch's
  /// principal axis (the longest extent of its points).
  std::optional<Eigen::Vector3d> direction;
  double sample_step = 0.0;      ///< m along a line between followed samples (0: width / 10)
  double max_joint_step = 0.2;   ///< rad or m: largest joint change between two samples
  double check_step = 0.01;      ///< rad or m: dense validation step between samples
  bool wrap_continuous = false;  ///< continuous planning joints wrap (robot::JointSpace)
  double spacing() const { return width * (1.0 - overlap); }
  double step() const { return sample_step > 0.0 ? sample_step : width / 10.0; }
};

/// The raster frame of a surface patch: lines run along `direction`, the slicing planes are
/// `across . x = c`, both orthogonal to the patch's mean outward normal.
struct RasterFrame {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d across = Eigen::Vector3d::UnitY();
};

/// The frame of the patch of points @p p with outward normals @p n (not empty):
/// @p direction (projected) or the principal axis of the points in the tangent plane.
/// @throws InvalidArgument for no points, or a direction along the normal
RasterFrame rasterFrame(const std::vector<Eigen::Vector3d>& p,
                        const std::vector<Eigen::Vector3d>& n,
                        const std::optional<Eigen::Vector3d>& direction);

/// One raster line of a region: samples (m, world) on the surface with the outward normal of the
/// triangle they lie on, in line order, consecutive samples at most the sample step apart.
struct RasterLine {
  int index = 0;  ///< which slicing plane (0 = lowest offset)
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> n;
};

/// Slices @p surface with the planes across . x = c for c = lo + margin + j spacing, j = 0..m-1,
/// m = ceil((hi - lo) / spacing) (at least one; margin centres the lines in [lo, hi]), samples
/// each cut every @p step along the frame direction (the end of each piece included), and keeps
/// the samples for which @p inside holds as lines (a sample outside, or a gap in the surface
/// longer than the step, ends a line). Only triangles whose normal faces the frame normal
/// (positive dot product) are cut.
std::vector<RasterLine> sliceSurface(const geometry::TriangleMesh& surface,
                                     const RasterFrame& frame, double lo, double hi, double spacing,
                                     double step,
                                     const std::function<bool(const Eigen::Vector3d&)>& inside);

/// A stretch of a raster line the tool follows: joint waypoints (one per sample, densely valid
/// between them), the tool frame's world pose and the tool focus at each, and the length of the
/// focus path (m).
struct ProcessSegment {
  int line = 0;
  std::vector<Eigen::VectorXd> waypoints;
  std::vector<Eigen::Isometry3d> tool_poses;  ///< X_WT (world)
  std::vector<Eigen::Vector3d> focus;         ///< m, world
  double length_m = 0.0;
  void reverse();
};

/// A free-space motion between process segments: from / to are segment indices (-1: the
/// transport configuration); ok false when the edge solver found no path (the segment `to`
/// is then left out of the sequence and counted as unconnected).
struct Transition {
  int from = -1;
  int to = -1;
  EdgePath path;
};

/// The raster of one placement.
struct RasterPlan {
  std::vector<ProcessSegment> segments;  ///< in process order, each in its process direction
  std::vector<Transition> transitions;   ///< transport -> segment 0 -> ... -> transport
  int lines = 0;                         ///< raster lines of the region
  double line_length_m = 0.0;            ///< their total length (m)
  /// Lines of the fill round (cells no segment reached yet, within the partial's reach; the
  /// pipeline's raster step) and their length (m): the fill's segments follow these.
  int fill_lines = 0;
  double fill_line_length_m = 0.0;
  /// Length of line samples not followed (IK failed, invalid, or a jump above max_joint_step
  /// with no new branch) or in segments of one sample (m).
  double unfollowed_m = 0.0;
  int splits = 0;       ///< segments started inside a line (after a failed or jumping step)
  int unconnected = 0;  ///< segments left out because no transition reached them
  double process_length_m = 0.0;     ///< focus path length over the segments (m)
  double transition_length_m = 0.0;  ///< tool path length of the transitions (m)
  double process_time_s = 0.0;       ///< process_length_m / task.process_speed (s)
  double seconds = 0.0;              ///< wall time of slicing, following and ordering
};

/// Follows @p line from the placement of @p ctx: tool origin at p + standoff n with the tool axis
/// on -n (exactly first, else within ctx.task.normal_tolerance), IK seeded from the previous
/// sample, each step's joint change at most max_joint_step and valid at check_step; where a step
/// fails a new segment starts from a fresh IK solve (restarts drawn from @p seed). @p unfollowed
/// and @p splits add up what could not be followed.
std::vector<ProcessSegment> followLine(const PlacementContext& ctx, const RasterLine& line,
                                       const RasterSettings& settings, std::uint64_t seed,
                                       double& unfollowed, int& splits);

/// The order and direction of @p segments starting and ending at @p start (the transport
/// configuration's tool focus): nearest neighbour over the focus distance between segment ends,
/// then 2-opt (a reversed stretch reverses its segments). @return the segments in order.
std::vector<ProcessSegment> orderSegments(std::vector<ProcessSegment> segments,
                                          const Eigen::Vector3d& start);

/// Joins @p plan's ordered segments by transitions of @p edges from and to the transport
/// configuration (planned in parallel, each from its own seed; a segment no transition reaches is
/// dropped from the sequence and counted in plan.unconnected). Continuous joints that wrap: each
/// segment moved by whole turns to start where its transition ends.
void connectSegments(const PlacementContext& ctx, const EdgeSolver& edges, RasterPlan& plan,
                     bool wrap_continuous);

}  // namespace placecover::coverage
