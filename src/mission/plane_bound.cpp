#include "placecover/mission/plane_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "placecover/collision/footprint.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::mission {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;  // m: grazing a corner or sliding along an edge is not entering
constexpr int kOctagon = 8;

// A disc about the base axis of radius r (m) spanning base-frame heights [lo, hi].
struct Disc {
  double r = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Convex hull (counter-clockwise, no collinear points) of @p p (Andrew's monotone chain).
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The discs every valid pose keeps free of the environment (see PlaneBound).
std::vector<Disc> discsOf(const constraints::StateValidator& v, const robot::BaseModel& base) {
  std::vector<Disc> discs;
  if (base.footprint.given()) {
    const auto& poly = base.footprint.polygon;  // counter-clockwise
    double r = kInf;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
      r = std::min(r, cross(e, -poly[i]) / e.norm());  // > 0: the axis on the inner side
    }
    if (r > 0.0) {
      discs.push_back({r, base.footprint.bottom, base.footprint.bottom + base.footprint.height});
    }
    return discs;
  }
  const robot::RobotModel& robot = v.robot();
  robot::RobotData data(robot);
  robot::forwardKinematics(robot, data, robot.transport());
  std::vector<std::string> ignored;
  if (v.collisionPtr()) ignored = v.collisionPtr()->settings().environment_ignored_links;
  const auto& links = robot.links();
  for (std::size_t l = 0; l < links.size() && l < data.X_BL.size(); ++l) {
    if (std::find(ignored.begin(), ignored.end(), links[l].name) != ignored.end()) continue;
    for (const robot::Shape& s : links[l].collisions) {
      const Eigen::Isometry3d X_BS = data.X_BL[l] * s.X_LS;
      if (std::abs(X_BS.linear()(2, 2)) < 1.0 - 1e-9) continue;  // the shape's z not vertical
      const Eigen::Vector3d axis_S = X_BS.inverse() * Eigen::Vector3d::Zero();
      double r = 0.0, half = 0.0;
      if (s.type == robot::ShapeType::kBox) {
        r = std::min(0.5 * s.size.x() - std::abs(axis_S.x()),
                     0.5 * s.size.y() - std::abs(axis_S.y()));
        half = 0.5 * s.size.z();
      } else if (s.type == robot::ShapeType::kCylinder) {
        r = s.size.x() - std::hypot(axis_S.x(), axis_S.y());
        half = 0.5 * s.size.y();
      }
      if (r > 0.0) {
        const double zc = X_BS.translation().z();
        discs.push_back({r, zc - half, zc + half});
      }
    }
  }
  return discs;
}

// The part of triangle @p t with z in [lo, hi] (a convex polygon, its xy), by clipping.
std::vector<Eigen::Vector2d> clipToBand(const std::vector<Eigen::Vector3d>& t, double lo,
                                        double hi) {
  std::vector<Eigen::Vector3d> poly = t;
  for (int side = 0; side < 2; ++side) {
    std::vector<Eigen::Vector3d> out;
    const auto in = [&](const Eigen::Vector3d& p) { return side == 0 ? p.z() >= lo : p.z() <= hi; };
    const double level = side == 0 ? lo : hi;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector3d& a = poly[i];
      const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
      if (in(a)) out.push_back(a);
      if (in(a) != in(b)) out.push_back(a + (level - a.z()) / (b.z() - a.z()) * (b - a));
    }
    poly = std::move(out);
    if (poly.empty()) return {};
  }
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : poly) xy.push_back(p.head<2>());
  return xy;
}

}  // namespace

PlaneBound::PlaneBound(const constraints::StateValidator& validator, const robot::BaseModel& base,
                       double z, double check_step) {
  if (!validator.collisionPtr()) return;
  const collision::CollisionModel& model = *validator.collisionPtr();
  std::vector<Disc> discs = discsOf(validator, base);
  if (discs.empty()) return;
  // The widest disc only (any subset of the obstacles keeps the bound a bound; one keeps it cheap).
  Disc d = *std::max_element(discs.begin(), discs.end(),
                             [](const Disc& x, const Disc& y) { return x.r < y.r; });
  d.r -= check_step;
  if (d.r <= 0.0) return;
  std::vector<Eigen::Vector2d> octagon;
  for (int k = 0; k < kOctagon; ++k) {
    const double a = 2.0 * M_PI * k / kOctagon;
    octagon.emplace_back(d.r * std::cos(a), d.r * std::sin(a));
  }
  for (std::size_t i = 0; i < model.numEnvironmentMeshes(); ++i) {
    const geometry::TriangleMesh mesh = collision::environmentMesh(model, i);
    if (mesh.triangles.size() > kMaxItemTriangles) continue;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const std::vector<Eigen::Vector2d> part =
          clipToBand({mesh.vertices[static_cast<std::size_t>(t[0])],
                      mesh.vertices[static_cast<std::size_t>(t[1])],
                      mesh.vertices[static_cast<std::size_t>(t[2])]},
                     z + d.lo, z + d.hi);
      if (part.empty()) continue;
      std::vector<Eigen::Vector2d> sum;
      for (const auto& p : part) {
        for (const auto& q : octagon) sum.push_back(p + q);
      }
      std::vector<Eigen::Vector2d> h = hull(std::move(sum));
      if (h.size() >= 3) polygons_.push_back(std::move(h));
    }
  }
  for (const auto& poly : polygons_) {
    for (const auto& c : poly) {
      if (!inside(c)) corners_.push_back(c);
    }
  }
  const auto n = static_cast<Eigen::Index>(corners_.size());
  corner_length_ = Eigen::MatrixXd::Constant(n, n, kInf);
  for (Eigen::Index i = 0; i < n; ++i) {
    corner_length_(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const auto& a = corners_[static_cast<std::size_t>(i)];
      const auto& b = corners_[static_cast<std::size_t>(j)];
      if (visible(a, b)) corner_length_(i, j) = corner_length_(j, i) = (b - a).norm();
    }
  }
}

bool PlaneBound::inside(const Eigen::Vector2d& p) const {
  for (const auto& poly : polygons_) {
    bool in = true;
    for (std::size_t i = 0; i < poly.size() && in; ++i) {
      const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
      in = cross(e, p - poly[i]) > kEps * e.norm();
    }
    if (in) return true;
  }
  return false;
}

// The segment a-b enters no polygon's interior (Cyrus-Beck clipping against each polygon).
bool PlaneBound::visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  for (const auto& poly : polygons_) {
    double t_in = 0.0, t_out = 1.0;
    bool outside = false;
    for (std::size_t i = 0; i < poly.size() && !outside; ++i) {
      const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
      const Eigen::Vector2d n(e.y(), -e.x());  // outward (counter-clockwise polygon)
      const double nn = n.norm();
      const double f0 = n.dot(a - poly[i]) / nn;  // signed distance of a, > 0 outside
      const double fd = n.dot(d) / nn;
      if (std::abs(fd) < 1e-15) {
        outside = f0 > -kEps;
      } else if (fd < 0.0) {
        t_in = std::max(t_in, (-kEps - f0) / fd);
      } else {
        t_out = std::min(t_out, (-kEps - f0) / fd);
      }
    }
    if (!outside && (t_out - t_in) * len > kEps) return false;
  }
  return true;
}

Eigen::MatrixXd PlaneBound::lengths(const std::vector<Eigen::Vector2d>& points) const {
  const auto m = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd out(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      out(i, j) =
          (points[static_cast<std::size_t>(j)] - points[static_cast<std::size_t>(i)]).norm();
    }
  }
  if (polygons_.empty()) return out;
  const auto n = static_cast<Eigen::Index>(corners_.size());
  // A point inside an obstacle (no valid pose should be there): its straight distances stay.
  std::vector<char> in(static_cast<std::size_t>(m), 0);
  for (Eigen::Index i = 0; i < m; ++i)
    in[static_cast<std::size_t>(i)] = inside(points[static_cast<std::size_t>(i)]);
  // Dijkstra from every point over the corners (dense: the graph is small).
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(i)];
    if (in[static_cast<std::size_t>(i)]) continue;
    std::vector<double> dist(static_cast<std::size_t>(n), kInf);
    std::vector<char> done(static_cast<std::size_t>(n), 0);
    for (Eigen::Index c = 0; c < n; ++c) {
      const auto& q = corners_[static_cast<std::size_t>(c)];
      if (visible(p, q)) dist[static_cast<std::size_t>(c)] = (q - p).norm();
    }
    for (Eigen::Index round = 0; round < n; ++round) {
      Eigen::Index u = -1;
      for (Eigen::Index c = 0; c < n; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (!done[cu] && std::isfinite(dist[cu]) &&
            (u < 0 || dist[cu] < dist[static_cast<std::size_t>(u)])) {
          u = c;
        }
      }
      if (u < 0) break;
      done[static_cast<std::size_t>(u)] = 1;
      for (Eigen::Index c = 0; c < n; ++c) {
        const double via = dist[static_cast<std::size_t>(u)] + corner_length_(u, c);
        if (via < dist[static_cast<std::size_t>(c)]) dist[static_cast<std::size_t>(c)] = via;
      }
    }
    for (Eigen::Index j = i + 1; j < m; ++j) {
      const Eigen::Vector2d& q = points[static_cast<std::size_t>(j)];
      if (in[static_cast<std::size_t>(j)] || visible(p, q)) continue;
      double best = kInf;
      for (Eigen::Index c = 0; c < n; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (std::isfinite(dist[cu]) && visible(corners_[cu], q)) {
          best = std::min(best, dist[cu] + (q - corners_[cu]).norm());
        }
      }
      // No way around (the obstacles close the point in): keep the straight distance, a bound.
      if (std::isfinite(best)) out(i, j) = out(j, i) = best;
    }
  }
  return out;
}

}  // namespace placecover::mission
