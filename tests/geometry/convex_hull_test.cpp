#include "placecover/geometry/convex_hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "placecover/core/error.hpp"
#include "placecover/core/rng.hpp"

namespace placecover::geometry {
namespace {

// Signed distance of @p p to the plane of triangle @p t (positive outside).
double planeDistance(const TriangleMesh& m, const Eigen::Vector3i& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  return n.dot(p - a);
}

// Smallest distance from @p p (inside) to the planes of the convex mesh: its distance to the
// surface; negative when p is outside.
double insideDepth(const TriangleMesh& hull, const Eigen::Vector3d& p) {
  double depth = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : hull.triangles)
    depth = std::min(depth, -planeDistance(hull, t, p));
  return depth;
}

// An L-shaped (concave) prism: the vertices of a 0.4 x 0.4 square with a 0.2 x 0.2 notch,
// extruded 0.1 along z, plus points on its faces.
std::vector<Eigen::Vector3d> lShape(double mirror_x) {
  const double xy[6][2] = {{0, 0}, {0.4, 0}, {0.4, 0.2}, {0.2, 0.2}, {0.2, 0.4}, {0, 0.4}};
  std::vector<Eigen::Vector3d> points;
  for (const auto& v : xy) {
    for (double z : {0.0, 0.1}) points.emplace_back(mirror_x * v[0], v[1], z);
  }
  return points;
}

TEST(ConvexHull, CubeHullHasTwelveOutwardTriangles) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 0.5);  // interior: not a hull vertex
  const TriangleMesh hull = convexHull(points);
  EXPECT_EQ(hull.vertices.size(), 8U);
  EXPECT_EQ(hull.triangles.size(), 12U);
  EXPECT_NEAR(hull.area(), 6.0, 1e-12);
  EXPECT_NEAR(insideDepth(hull, {0.5, 0.5, 0.5}), 0.5, 1e-12);  // outward winding
}

TEST(ConvexHull, PaddedCubeIsTheBeveledCubeGrownByThePadding) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const TriangleMesh padded = paddedConvexHull(points, 0.05);
  const auto [lo, hi] = padded.bounds();
  EXPECT_NEAR(lo.minCoeff(), -0.05, 1e-6);
  EXPECT_NEAR(hi.maxCoeff(), 1.05, 1e-6);
  for (const auto& p : points) EXPECT_NEAR(insideDepth(padded, p), 0.05, 1e-6);
  // Bevelled edges and corners: no vertex is farther than 1.13 x padding from the cube (a box
  // grown per face would put its corners sqrt(3) x padding away).
  for (const Eigen::Vector3d& v : padded.vertices) {
    const Eigen::Vector3d outside =
        (v.cwiseMax(Eigen::Vector3d::Zero()) - v).cwiseMax(v - v.cwiseMin(Eigen::Vector3d::Ones()));
    EXPECT_LE(outside.norm(), 1.13 * 0.05) << v.transpose();
  }
}

TEST(ConvexHull, PaddedHullKeepsThePaddingToConcaveMirroredAndRandomPoints) {
  Rng rng(7);
  std::vector<std::vector<Eigen::Vector3d>> sets = {lShape(1.0), lShape(-1.0)};
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 300; ++i) {
    cloud.emplace_back(rng.uniform(-0.1, 0.3), rng.uniform(-0.05, 0.05), rng.uniform(0.0, 0.6));
  }
  sets.push_back(cloud);
  for (const double padding : {0.001, 0.01, 0.05}) {
    for (const auto& points : sets) {
      const TriangleMesh padded = paddedConvexHull(points, padding);
      ASSERT_GE(padded.triangles.size(), 4U);
      double closest = std::numeric_limits<double>::infinity();
      for (const auto& p : points) closest = std::min(closest, insideDepth(padded, p));
      EXPECT_GE(closest, padding * (1.0 - 1e-9)) << "padding " << padding;
      // Not wastefully large: the padded hull lies within 3 x padding of the points' box.
      Eigen::Vector3d lo = points[0];
      Eigen::Vector3d hi = points[0];
      for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const auto [plo, phi] = padded.bounds();
      EXPECT_GE((lo - plo).minCoeff(), padding * (1.0 - 1e-9));
      EXPECT_LE((plo - lo).cwiseAbs().maxCoeff(), 3.0 * padding);
      EXPECT_LE((phi - hi).cwiseAbs().maxCoeff(), 3.0 * padding);
    }
  }
}

TEST(ConvexHull, FlatInputIsJoggledAndBadInputIsAnError) {
  std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const TriangleMesh padded = paddedConvexHull(flat, 0.01);
  // Qhull joggles flat input (QJ), so the hull's corners are exact only to about 1e-8 m.
  for (const auto& p : flat) EXPECT_GE(insideDepth(padded, p), 0.01 - 1e-6);
  EXPECT_THROW(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), InvalidArgument);
  std::vector<Eigen::Vector3d> bad = flat;
  bad.emplace_back(std::nan(""), 0, 0);
  EXPECT_THROW(convexHull(bad), InvalidArgument);
  EXPECT_THROW(paddedConvexHull(flat, -0.01), InvalidArgument);
  EXPECT_THROW(paddedConvexHull(flat, std::numeric_limits<double>::infinity()), InvalidArgument);
}

}  // namespace
}  // namespace placecover::geometry
