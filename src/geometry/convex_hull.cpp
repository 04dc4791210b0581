#include "placecover/geometry/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

#include "placecover/core/error.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace placecover::geometry {

namespace {

/// One hull facet: outward unit normal, offset (n . x + offset = 0 on the plane) and vertex ids.
struct Facet {
  Eigen::Vector3d normal;
  double offset = 0.0;
  std::vector<int> vertices;
};

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"

/// Runs Qhull with @p options ("Qt": triangulated; merged facets otherwise) on @p points.
/// Returns false (and Qhull's message) when Qhull fails.
bool runQhull(const std::vector<Eigen::Vector3d>& points, const char* options,
              std::vector<Facet>& facets, std::string& message) {
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* err = open_memstream(&buffer, &size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  std::string command = std::string("qhull ") + options;
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                command.data(), nullptr, err);
  facets.clear();
  if (code == 0) {
    facetT* facet = nullptr;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FORALLfacets {
      Facet f;
      f.normal = Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]);
      f.offset = facet->offset;
      FOREACHvertex_(facet->vertices) { f.vertices.push_back(qh_pointid(qh, vertex->point)); }
      facets.push_back(std::move(f));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0;
  int totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  message.assign(buffer != nullptr ? buffer : "", size);
  std::free(buffer);
  if (const auto nl = message.find('\n'); nl != std::string::npos) message.resize(nl);
  return code == 0 && !facets.empty();
}

#pragma GCC diagnostic pop

void checkPoints(const std::vector<Eigen::Vector3d>& points, const char* function) {
  if (points.size() < 4) {
    throw InvalidArgument(std::string(function) + ": expected at least 4 points, got " +
                          std::to_string(points.size()));
  }
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) {
      throw InvalidArgument(std::string(function) + ": a point has a non-finite coordinate");
    }
  }
}

/// Hull facets of @p points, joggled (QJ) when the exact hull fails (flat input). @p options:
/// Qhull's ("Qt": triangulated; "C-n": facets merged whose centrums are within n).
std::vector<Facet> hullFacets(const std::vector<Eigen::Vector3d>& points,
                              const std::string& options) {
  std::vector<Facet> facets;
  std::string message;
  if (runQhull(points, options.c_str(), facets, message)) return facets;
  if (runQhull(points, "QJ", facets, message)) return facets;
  throw Error("convexHull: Qhull failed on " + std::to_string(points.size()) +
              " points: " + message);
}

}  // namespace

TriangleMesh convexHull(const std::vector<Eigen::Vector3d>& points) {
  checkPoints(points, "convexHull");
  const std::vector<Facet> facets = hullFacets(points, "Qt");
  TriangleMesh mesh;
  std::vector<int> index(points.size(), -1);
  for (const Facet& f : facets) {
    if (f.vertices.size() != 3) continue;  // Qt and QJ give simplicial facets
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      const int v = f.vertices[static_cast<std::size_t>(k)];
      int& id = index[static_cast<std::size_t>(v)];
      if (id < 0) {
        id = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(points[static_cast<std::size_t>(v)]);
      }
      tri[k] = id;
    }
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    if ((b - a).cross(c - a).dot(f.normal) < 0.0) std::swap(tri[1], tri[2]);
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

TriangleMesh paddedConvexHull(const std::vector<Eigen::Vector3d>& points, double padding,
                              bool bevels) {
  if (!(padding >= 0.0) || !std::isfinite(padding)) {
    throw InvalidArgument("paddedConvexHull: expected a finite padding >= 0, got " +
                          std::to_string(padding));
  }
  checkPoints(points, "paddedConvexHull");
  if (padding == 0.0) return convexHull(points);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) c += p;
  c /= static_cast<double>(points.size());
  // Half-spaces n . (x - c) <= h: h from the points themselves plus the padding, and a margin
  // (1e-6 relative + 1 nm) that keeps the rounding of the dual hulls below, which depends on the
  // compiler's floating-point code (1e-10 m seen with clang -O1), inside the guarantee.
  const double pad = padding * (1.0 + 1e-6) + 1e-9;
  std::vector<Eigen::Vector3d> dual;
  // Planes of the hull with facets merged within a tenth of the padding (Qhull C-n): a fine
  // mesh's hull has a plane per triangle pair (600 on a Fetch arm link), the merged one about
  // 100, whose polytope (offsets recomputed below, so it still holds every point) reaches at most
  // about 0.8 x padding further than the exact one (docs/scenario-format.md "Clearance").
  std::ostringstream merge;
  merge.precision(17);
  merge << "C-" << 0.1 * padding;
  std::vector<Eigen::Vector3d> normals;
  for (const Facet& f : hullFacets(points, merge.str())) normals.push_back(f.normal.normalized());
  // Bevels: the 20 edge and corner directions of the 26-DOP (the frame's axes are the others).
  // A box's padded form would reach sqrt(3) x padding out at its corners and sqrt(2) x at its
  // edges; with them it reaches about 1.1 x padding out everywhere.
  for (int x = -1; x <= 1 && bevels; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (std::abs(x) + std::abs(y) + std::abs(z) >= 2) {
          normals.push_back(Eigen::Vector3d(x, y, z).normalized());
        }
      }
    }
  }
  for (const Eigen::Vector3d& n : normals) {
    double h = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : points) h = std::max(h, n.dot(p - c));
    dual.push_back(n / (h + pad));
  }
  // Polar duality: the facets of the hull of the points n / h are the vertices of the
  // intersection of the half-spaces (c is strictly inside it: every h + pad > 0).
  std::vector<Eigen::Vector3d> corners;
  for (const Facet& f : hullFacets(dual, "")) {
    if (!(f.offset < 0.0)) continue;  // cannot happen for a bounded intersection around c
    corners.push_back(c + f.normal / -f.offset);
  }
  return convexHull(corners);
}

}  // namespace placecover::geometry
