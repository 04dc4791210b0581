#include "placecover/coverage/raster.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/motion/path.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::coverage {

namespace {
constexpr std::uint64_t kTransitionStream = 0x7a57;
}  // namespace

void ProcessSegment::reverse() {
  std::reverse(waypoints.begin(), waypoints.end());
  std::reverse(tool_poses.begin(), tool_poses.end());
  std::reverse(focus.begin(), focus.end());
}

RasterFrame rasterFrame(const std::vector<Eigen::Vector3d>& p,
                        const std::vector<Eigen::Vector3d>& n,
                        const std::optional<Eigen::Vector3d>& direction) {
  if (p.empty() || p.size() != n.size()) {
    throw InvalidArgument("rasterFrame: expected points with one normal each, got none");
  }
  RasterFrame f;
  Eigen::Vector3d mean_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    mean_n += n[i];
    centre += p[i];
  }
  centre /= static_cast<double>(p.size());
  f.normal =
      mean_n.norm() > 1e-12 ? Eigen::Vector3d(mean_n.normalized()) : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d d;
  if (direction) {
    d = *direction - direction->dot(f.normal) * f.normal;
    if (!(d.norm() > 1e-6)) {
      throw InvalidArgument("rasterFrame: the raster direction is along the surface normal");
    }
  } else {
    // The principal axis of the points in the tangent plane.
    const Eigen::Vector3d t1 = f.normal.unitOrthogonal();
    const Eigen::Vector3d t2 = f.normal.cross(t1);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& q : p) {
      const Eigen::Vector2d u((q - centre).dot(t1), (q - centre).dot(t2));
      cov += u * u.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d axis = eig.eigenvectors().col(1);  // largest eigenvalue last
    d = axis.x() * t1 + axis.y() * t2;
  }
  f.direction = d.normalized();
  // A sign that does not depend on the solver: the largest component positive.
  Eigen::Index big = 0;
  f.direction.cwiseAbs().maxCoeff(&big);
  if (f.direction[big] < 0.0) f.direction = -f.direction;
  f.across = f.normal.cross(f.direction).normalized();
  return f;
}

namespace {
// The cut of one triangle by a slicing plane, parametrised by the position along the lines.
struct Piece {
  double t0 = 0.0;
  double t1 = 0.0;
  Eigen::Vector3d p0, p1, n;
  Eigen::Vector3d at(double t) const {
    const double s = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    return p0 + s * (p1 - p0);
  }
};

std::vector<Piece> cutAt(const geometry::TriangleMesh& surface, const RasterFrame& frame,
                         double c) {
  std::vector<Piece> pieces;
  for (const auto& tri : surface.triangles) {
    const Eigen::Vector3d v[3] = {surface.vertices[static_cast<std::size_t>(tri[0])],
                                  surface.vertices[static_cast<std::size_t>(tri[1])],
                                  surface.vertices[static_cast<std::size_t>(tri[2])]};
    const Eigen::Vector3d cross = (v[1] - v[0]).cross(v[2] - v[0]);
    if (!(cross.norm() > 0.0) || cross.dot(frame.normal) <= 0.0) continue;
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = frame.across.dot(v[i]) - c;
    std::vector<Eigen::Vector3d> hits;
    for (int i = 0; i < 3; ++i) {
      const int k = (i + 1) % 3;
      if ((d[i] < 0.0) != (d[k] < 0.0)) hits.push_back(v[i] + d[i] / (d[i] - d[k]) * (v[k] - v[i]));
    }
    if (hits.size() != 2) continue;
    Piece piece;
    piece.n = cross.normalized();
    piece.p0 = hits[0];
    piece.p1 = hits[1];
    piece.t0 = frame.direction.dot(hits[0]);
    piece.t1 = frame.direction.dot(hits[1]);
    if (piece.t1 < piece.t0) {
      std::swap(piece.t0, piece.t1);
      std::swap(piece.p0, piece.p1);
    }
    pieces.push_back(piece);
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    return a.t0 < b.t0 || (a.t0 == b.t0 && a.t1 < b.t1);
  });
  return pieces;
}
}  // namespace

std::vector<RasterLine> sliceSurface(const geometry::TriangleMesh& surface,
                                     const RasterFrame& frame, double lo, double hi, double spacing,
                                     double step,
                                     const std::function<bool(const Eigen::Vector3d&)>& inside) {
  if (!(spacing > 0.0) || !(step > 0.0) || !(hi >= lo)) {
    throw InvalidArgument("sliceSurface: expected spacing > 0, step > 0 and hi >= lo");
  }
  const int m = std::max(1, static_cast<int>(std::ceil((hi - lo) / spacing - 1e-9)));
  const double margin = 0.5 * (hi - lo - (m - 1) * spacing);
  std::vector<RasterLine> lines;
  for (int j = 0; j < m; ++j) {
    const std::vector<Piece> pieces = cutAt(surface, frame, lo + margin + j * spacing);
    std::size_t k = 0;
    while (k < pieces.size()) {
      // One chain: pieces that touch or overlap along the line (gaps below half a step close).
      std::size_t end = k + 1;
      double t_end = pieces[k].t1;
      while (end < pieces.size() && pieces[end].t0 <= t_end + 0.5 * step) {
        t_end = std::max(t_end, pieces[end].t1);
        ++end;
      }
      const double t_start = pieces[k].t0;
      const int samples = std::max(1, static_cast<int>(std::ceil((t_end - t_start) / step - 1e-9)));
      RasterLine current;
      current.index = j;
      std::size_t first = k;
      for (int s = 0; s <= samples; ++s) {
        const double t = t_start + (t_end - t_start) * s / samples;
        while (first + 1 < end && pieces[first].t1 < t) ++first;
        std::size_t use = first;
        for (std::size_t q = first; q < end && pieces[q].t0 <= t; ++q) {
          if (pieces[q].t1 >= t) {
            use = q;
            break;
          }
        }
        const Eigen::Vector3d p = pieces[use].at(t);
        if (inside(p)) {
          current.p.push_back(p);
          current.n.push_back(pieces[use].n);
        } else if (!current.p.empty()) {
          lines.push_back(std::move(current));
          current = RasterLine{};
          current.index = j;
        }
        if (samples == 0) break;
      }
      if (!current.p.empty()) lines.push_back(std::move(current));
      k = end;
    }
  }
  return lines;
}

namespace {
double sampleLength(const RasterLine& line, std::size_t a, std::size_t b) {
  double l = 0.0;
  for (std::size_t i = a; i < b; ++i) l += (line.p[i + 1] - line.p[i]).norm();
  return l;
}
}  // namespace

std::vector<ProcessSegment> followLine(const PlacementContext& ctx, const RasterLine& line,
                                       const RasterSettings& settings, std::uint64_t seed,
                                       double& unfollowed, int& splits) {
  const constraints::StateValidator& validator = *ctx.validator;
  const robot::RobotModel& model = validator.robot();
  const Eigen::Isometry3d X_BW = ctx.X_WB.inverse();
  robot::IkSettings local_settings;
  local_settings.max_attempts = 1;  // from the previous sample only
  local_settings.wrap_continuous = settings.wrap_continuous;
  robot::IkSettings fresh_settings = local_settings;
  fresh_settings.max_attempts = 6;  // from the last configuration, then 5 random restarts
  robot::IkSolver local(model, local_settings);
  robot::IkSolver fresh(model, fresh_settings);
  robot::RobotData data(model);
  constraints::ValidatorData vd(validator);
  const robot::JointSpace space(model, settings.wrap_continuous);
  Rng rng(seed);
  const auto accept = [&](const Eigen::VectorXd& q) { return validator.isValid(vd, q, ctx.X_WB); };
  const auto target = [&](std::size_t i, double tolerance) {
    robot::IkTarget t;
    t.kind = robot::IkTaskKind::kPositionAxis;
    t.p_BT = X_BW * (line.p[i] + ctx.task.standoff * line.n[i]);
    t.direction_B = X_BW.linear() * (-line.n[i]);
    t.axis_tolerance = tolerance;
    return t;
  };
  const double tolerances[2] = {0.0, ctx.task.normal_tolerance};

  std::vector<ProcessSegment> out;
  double followed = 0.0;
  ProcessSegment seg;
  std::size_t seg_first = 0;
  Eigen::VectorXd last_q = model.transport();
  const auto close = [&](std::size_t last_index) {
    if (seg.waypoints.size() >= 2) {
      followed += sampleLength(line, seg_first, last_index);
      out.push_back(std::move(seg));
    }
    seg = ProcessSegment{};
    seg.line = line.index;
  };
  const auto append = [&](const Eigen::VectorXd& q) {
    robot::toolForwardKinematics(model, data, q);
    const Eigen::Vector3d f = toolFocus(model, data, ctx.X_WB, ctx.task.standoff);
    if (!seg.focus.empty()) seg.length_m += (f - seg.focus.back()).norm();
    seg.waypoints.push_back(q);
    seg.tool_poses.push_back(ctx.X_WB * data.X_BT);
    seg.focus.push_back(f);
    last_q = q;
  };
  seg.line = line.index;
  for (std::size_t i = 0; i < line.p.size(); ++i) {
    bool appended = false;
    if (!seg.waypoints.empty()) {
      const Eigen::VectorXd prev = seg.waypoints.back();
      for (double tol : tolerances) {
        robot::IkResult r = local.solve(data, target(i, tol), prev, rng, accept);
        if (!r.ok()) continue;
        space.moveNear(prev, r.q);
        if (space.difference(prev, r.q).cwiseAbs().maxCoeff() > settings.max_joint_step) continue;
        if (!motion::validatePath(validator, vd, {prev, r.q}, ctx.X_WB, settings.check_step)) {
          continue;
        }
        append(r.q);
        appended = true;
        break;
      }
      if (!appended) {
        close(i - 1);
        ++splits;
      }
    }
    if (appended) continue;
    // A new segment: within the axis tolerance (the steps after it try the exact axis first).
    robot::IkResult r = fresh.solve(data, target(i, tolerances[1]), last_q, rng, accept);
    if (r.ok()) {
      space.moveNear(last_q, r.q);
      seg_first = i;
      append(r.q);
    }
  }
  if (!line.p.empty()) close(line.p.size() - 1);
  unfollowed += sampleLength(line, 0, line.p.empty() ? 0 : line.p.size() - 1) - followed;
  return out;
}

std::vector<ProcessSegment> orderSegments(std::vector<ProcessSegment> segments,
                                          const Eigen::Vector3d& start) {
  const std::size_t n = segments.size();
  if (n == 0) return segments;
  // Nearest neighbour over the segments' ends (entering at the nearer end).
  std::vector<ProcessSegment> order;
  std::vector<bool> used(n, false);
  Eigen::Vector3d cur = start;
  for (std::size_t k = 0; k < n; ++k) {
    double best = 0.0;
    std::size_t pick = n;
    bool flip = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (used[i]) continue;
      const double a = (segments[i].focus.front() - cur).norm();
      const double b = (segments[i].focus.back() - cur).norm();
      if (pick == n || std::min(a, b) < best) {
        best = std::min(a, b);
        pick = i;
        flip = b < a;
      }
    }
    used[pick] = true;
    if (flip) segments[pick].reverse();
    cur = segments[pick].focus.back();
    order.push_back(std::move(segments[pick]));
  }
  // 2-opt: reversing order[i..j] reverses each of its segments too.
  const auto entry = [&](std::size_t i) -> const Eigen::Vector3d& {
    return i < n ? order[i].focus.front() : start;
  };
  const auto exit = [&](std::ptrdiff_t i) -> const Eigen::Vector3d& {
    return i >= 0 ? order[static_cast<std::size_t>(i)].focus.back() : start;
  };
  for (int round = 0; round < 50; ++round) {
    bool improved = false;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i; j < n; ++j) {
        const auto ii = static_cast<std::ptrdiff_t>(i) - 1;
        const double before = (exit(ii) - entry(i)).norm() +
                              (exit(static_cast<std::ptrdiff_t>(j)) - entry(j + 1)).norm();
        const double after = (exit(ii) - order[j].focus.back()).norm() +
                             (order[i].focus.front() - entry(j + 1)).norm();
        if (after < before - 1e-9) {
          std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i),
                       order.begin() + static_cast<std::ptrdiff_t>(j) + 1);
          for (std::size_t k = i; k <= j; ++k) order[k].reverse();
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return order;
}

void connectSegments(const PlacementContext& ctx, const EdgeSolver& edges, RasterPlan& plan,
                     bool wrap_continuous) {
  const Eigen::VectorXd& transport = ctx.validator->robot().transport();
  std::vector<ProcessSegment> segs = std::move(plan.segments);
  plan.segments.clear();
  plan.transitions.clear();
  const std::size_t n = segs.size();
  const auto seedOf = [&](std::size_t k, std::uint64_t attempt) {
    return deriveSeed(ctx.seed, {ctx.stream, kTransitionStream, k, attempt});
  };
  // The planned sequence's transitions, in parallel: k = 0..n (n: back to transport).
  std::vector<EdgePath> first(n + 1);
  tbb::parallel_for(std::size_t{0}, n + 1, [&](std::size_t k) {
    const Eigen::VectorXd& from = k == 0 ? transport : segs[k - 1].waypoints.back();
    const Eigen::VectorXd& to = k == n ? transport : segs[k].waypoints.front();
    first[k] = edges.connect(ctx, from, to, seedOf(k, 0));
  });
  // Walk the sequence; a segment no transition reaches is left out (and the next transition is
  // planned again from where the tool really is).
  std::vector<int> kept;  // indices into segs
  std::vector<EdgePath> into;
  for (std::size_t k = 0; k < n; ++k) {
    const int prev = kept.empty() ? -1 : kept.back();
    EdgePath path;
    if (prev == static_cast<int>(k) - 1) {
      path = std::move(first[k]);
    } else {
      const Eigen::VectorXd& from =
          prev < 0 ? transport : segs[static_cast<std::size_t>(prev)].waypoints.back();
      path = edges.connect(ctx, from, segs[k].waypoints.front(), seedOf(k, 1));
    }
    if (!path.ok) {
      ++plan.unconnected;
      continue;
    }
    kept.push_back(static_cast<int>(k));
    into.push_back(std::move(path));
  }
  // Back to the transport configuration; when that fails, drop segments from the end.
  EdgePath back;
  while (true) {
    const int last = kept.empty() ? -1 : kept.back();
    if (last == static_cast<int>(n) - 1 && first[n].ok) {
      back = std::move(first[n]);
    } else if (last < 0) {
      back = EdgePath{};
      back.ok = true;
      back.waypoints = {transport};
    } else {
      back = edges.connect(ctx, segs[static_cast<std::size_t>(last)].waypoints.back(), transport,
                           seedOf(n + static_cast<std::size_t>(last), 2));
    }
    if (back.ok || kept.empty()) break;
    kept.pop_back();
    into.pop_back();
    ++plan.unconnected;
    first[n].ok = false;
  }
  // Assemble; on wrapping joints every piece starts where the previous one ended.
  Eigen::VectorXd end = transport;
  int from = -1;
  for (std::size_t m = 0; m < kept.size(); ++m) {
    EdgePath& path = into[m];
    if (wrap_continuous) robot::JointSpace::continueFrom(end, path.waypoints);
    ProcessSegment& seg = segs[static_cast<std::size_t>(kept[m])];
    if (wrap_continuous) robot::JointSpace::continueFrom(path.waypoints.back(), seg.waypoints);
    end = seg.waypoints.back();
    plan.transition_length_m += path.length_m;
    plan.transitions.push_back({from, static_cast<int>(m), std::move(path)});
    plan.process_length_m += seg.length_m;
    plan.segments.push_back(std::move(seg));
    from = static_cast<int>(m);
  }
  if (!kept.empty()) {
    if (wrap_continuous) robot::JointSpace::continueFrom(end, back.waypoints);
    plan.transition_length_m += back.length_m;
    plan.transitions.push_back({from, -1, std::move(back)});
  }
}

}  // namespace placecover::coverage
