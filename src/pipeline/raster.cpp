#include "placecover/pipeline/raster.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/coverage/raster.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::pipeline {

namespace {
constexpr std::uint64_t kRasterStream = 0x7a51;
constexpr std::uint64_t kFillStream = 0x7a52;

// The index of the point of @p index nearest @p p (radius doubled from @p radius until one is
// found), or -1 for an empty index.
int nearestOf(const geometry::PointIndex& index, const std::vector<Eigen::Vector3d>& points,
              const Eigen::Vector3d& p, double radius, std::vector<int>& scratch) {
  if (points.empty()) return -1;
  for (int round = 0; round < 40; ++round, radius *= 2.0) {
    index.radiusSearch(p, radius, scratch);
    if (scratch.empty()) continue;
    int best = scratch.front();
    double d = std::numeric_limits<double>::infinity();
    for (int c : scratch) {
      const double dc = (points[static_cast<std::size_t>(c)] - p).squaredNorm();
      if (dc < d || (dc == d && c < best)) {
        d = dc;
        best = c;
      }
    }
    return best;
  }
  return -1;
}
}  // namespace

std::optional<Eigen::Vector3d> rasterDirection(const ProcessConfig& process, std::string* problem) {
  if (problem) problem->clear();
  if (!process.direction) return std::nullopt;
  const auto& v = *process.direction;
  if (v.size() == 1 && v[0] == "auto") return std::nullopt;
  const auto bad = [&]() -> std::optional<Eigen::Vector3d> {
    if (problem) *problem = "expected auto or [x, y, z] (three numbers, not all zero)";
    return std::nullopt;
  };
  if (v.size() != 3) return bad();
  Eigen::Vector3d d;
  for (int i = 0; i < 3; ++i) {
    const std::string& s = v[static_cast<std::size_t>(i)];
    char* end = nullptr;
    d[i] = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(d[i])) return bad();
  }
  if (!(d.norm() > 1e-9)) return bad();
  return d.normalized();
}

double footprintWidth(const robot::RobotModel& robot, const PlannerConfig& config) {
  if (config.process.width > 0.0) return config.process.width;
  return robot.toolWidth() > 0.0 ? robot.toolWidth() : 2.0 * config.task.coverage_radius;
}

void rasterSolution(placement::Solution& solution, const PreparedProblem& p,
                    const PlannerConfig& config, const coverage::CoveragePlanners& planners) {
  if (config.process.kind != "raster") return;
  if (!p.surface_cells || !p.target_surface || !p.targets) {
    throw InvalidArgument("task.process: raster needs a target surface (targets in the scenario)");
  }
  const coverage::SurfaceCells& cells = *p.surface_cells;
  const coverage::TargetPoints& T = *p.targets;
  // Each target point belongs to the first partial solution covering it.
  std::vector<int> point_owner(T.size(), -1);
  for (std::size_t k = solution.partials.size(); k-- > 0;) {
    for (int t : solution.partials[k].plan.covered) {
      point_owner[static_cast<std::size_t>(t)] = static_cast<int>(k);
    }
  }
  // Each cell to the owner of its nearest target point.
  std::vector<int> cell_owner(cells.size(), -1);
  {
    std::vector<int> scratch;
    const double r0 = std::max(cells.max_edge, 1e-3);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const int t = nearestOf(T.index, T.p_W, cells.centre[c], r0, scratch);
      if (t >= 0) cell_owner[c] = point_owner[static_cast<std::size_t>(t)];
    }
  }
  coverage::RasterSettings rs;
  rs.width = footprintWidth(*p.robot, config);
  rs.overlap = config.process.overlap;
  rs.direction = rasterDirection(config.process);
  rs.max_joint_step = config.process.max_joint_step;
  rs.check_step = config.algorithm.edge_check_step;
  rs.wrap_continuous = config.algorithm.continuous_joints == "wrap";

  const std::size_t n = solution.partials.size();
  const robot::RobotModel& model = p.validator->robot();
  // Per partial: its frame, the farthest of its cells from the base (m) and its segments.
  std::vector<coverage::RasterFrame> frames(n);
  std::vector<double> reach(n, -1.0);
  std::vector<coverage::RasterPlan> plans(n);
  std::vector<std::vector<coverage::ProcessSegment>> segments(n);
  std::vector<double> seconds(n, 0.0);
  std::vector<int> fill_lines(n, 0);
  const auto contextOf = [&](std::size_t k) {
    coverage::PlacementContext ctx;
    ctx.validator = p.validator;
    ctx.targets = p.targets.get();
    ctx.X_WB = solution.partials[k].X_WB;
    ctx.task = config.task;
    ctx.seed = config.seed;
    ctx.stream = static_cast<std::uint64_t>(solution.partials[k].pose_index);
    return ctx;
  };
  // Slices the cells @p in_region of partial k in its frame and follows the lines (in parallel,
  // seeds from @p stream), adding to segments[k] and plans[k]'s figures.
  const auto rasterRegion = [&](std::size_t k, const std::function<bool(std::size_t)>& in_region,
                                std::uint64_t stream) {
    const coverage::RasterFrame& frame = frames[k];
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!in_region(c)) continue;
      const double a = frame.across.dot(cells.centre[c]);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    if (!(hi >= lo)) return;
    // The centres lie up to about half a cell inside the region's edge.
    lo -= 0.5 * cells.max_edge;
    hi += 0.5 * cells.max_edge;
    std::vector<int> scratch;
    const auto inside = [&](const Eigen::Vector3d& q) {
      const int c =
          nearestOf(*cells.index, cells.centre, q, std::max(cells.max_edge, 1e-3), scratch);
      return c >= 0 && in_region(static_cast<std::size_t>(c));
    };
    const std::vector<coverage::RasterLine> lines =
        coverage::sliceSurface(*p.target_surface, frame, lo, hi, rs.spacing(), rs.step(), inside);
    coverage::RasterPlan& plan = plans[k];
    plan.lines += static_cast<int>(lines.size());
    const coverage::PlacementContext ctx = contextOf(k);
    std::vector<std::vector<coverage::ProcessSegment>> followed(lines.size());
    std::vector<double> unfollowed(lines.size(), 0.0);
    std::vector<int> splits(lines.size(), 0);
    tbb::parallel_for(std::size_t{0}, lines.size(), [&](std::size_t i) {
      const std::uint64_t seed = deriveSeed(config.seed, {stream, ctx.stream, i});
      followed[i] = coverage::followLine(ctx, lines[i], rs, seed, unfollowed[i], splits[i]);
    });
    for (std::size_t i = 0; i < lines.size(); ++i) {
      for (std::size_t j = 1; j < lines[i].p.size(); ++j) {
        plan.line_length_m += (lines[i].p[j] - lines[i].p[j - 1]).norm();
      }
      plan.unfollowed_m += unfollowed[i];
      plan.splits += splits[i];
      for (auto& seg : followed[i]) segments[k].push_back(std::move(seg));
    }
  };

  // Round 1, partials in parallel: each its own region.
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    Stopwatch watch;
    std::vector<Eigen::Vector3d> pts, nrm;
    for (std::size_t t = 0; t < T.size(); ++t) {
      if (point_owner[t] != static_cast<int>(k)) continue;
      pts.push_back(T.p_W[t]);
      nrm.push_back(T.n_W[t]);
    }
    if (pts.empty()) return;
    frames[k] = coverage::rasterFrame(pts, nrm, rs.direction);
    const Eigen::Vector3d base = solution.partials[k].X_WB.translation();
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cell_owner[c] == static_cast<int>(k)) {
        reach[k] = std::max(reach[k], (cells.centre[c] - base).norm());
      }
    }
    rasterRegion(
        k, [&](std::size_t c) { return cell_owner[c] == static_cast<int>(k); }, kRasterStream);
    seconds[k] += watch.seconds();
  });

  // Round 2, partials in order: the cells no segment reaches yet, within each partial's reach
  // (the farthest of its own cells from its base), filled by the first partial that can.
  coverage::FootprintSettings fs;
  fs.width = rs.width;
  fs.max_normal_offset = 0.5 * rs.width;
  std::vector<bool> reached(cells.size(), false);
  const auto mark = [&](const std::vector<coverage::ProcessSegment>& segs, std::size_t from) {
    std::vector<coverage::FootprintPass> passes;
    for (std::size_t i = from; i < segs.size(); ++i) passes.push_back(segs[i].focus);
    if (passes.empty()) return;
    const coverage::SweptCoverage sc = coverage::sweptCoverage(cells, passes, fs);
    for (std::size_t c = 0; c < cells.size(); ++c) reached[c] = reached[c] || sc.hits[c] > 0;
  };
  for (std::size_t k = 0; k < n; ++k) mark(segments[k], 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (reach[k] < 0.0) continue;
    Stopwatch watch;
    const Eigen::Vector3d base = solution.partials[k].X_WB.translation();
    const double r = reach[k];
    const std::size_t before = segments[k].size();
    const int lines = plans[k].lines;
    const double line_length = plans[k].line_length_m;
    const double unfollowed = plans[k].unfollowed_m;
    rasterRegion(
        k,
        [&](std::size_t c) {
          return !reached[c] && cell_owner[c] >= 0 && (cells.centre[c] - base).norm() <= r;
        },
        kFillStream);
    // lines, line_length_m and unfollowed_m stay round 1's (the fill's lines cross its holes);
    // the fill's own lines are counted apart.
    plans[k].fill_line_length_m = plans[k].line_length_m - line_length;
    plans[k].line_length_m = line_length;
    plans[k].unfollowed_m = unfollowed;
    fill_lines[k] = plans[k].lines - lines;
    plans[k].fill_lines = fill_lines[k];
    plans[k].lines = lines;
    mark(segments[k], before);
    seconds[k] += watch.seconds();
  }

  // Order and connect, partials in parallel.
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    if (plans[k].lines == 0 && fill_lines[k] == 0) return;
    Stopwatch watch;
    placement::PartialSolution& part = solution.partials[k];
    coverage::RasterPlan& plan = plans[k];
    robot::RobotData data(model);
    robot::toolForwardKinematics(model, data, model.transport());
    const Eigen::Vector3d start = coverage::toolFocus(model, data, part.X_WB, config.task.standoff);
    plan.segments = coverage::orderSegments(std::move(segments[k]), start);
    coverage::connectSegments(contextOf(k), *planners.edges, plan, rs.wrap_continuous);
    plan.process_time_s = plan.process_length_m / config.process.speed;
    plan.seconds = seconds[k] + watch.seconds();
    part.raster = std::move(plan);
  });
}

}  // namespace placecover::pipeline
