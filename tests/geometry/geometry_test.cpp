#include <gtest/gtest.h>

#include <algorithm>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/geometry/mesh.hpp"
#include "placecover/geometry/point_index.hpp"
#include "placecover/geometry/surface_sampling.hpp"

namespace placecover::geometry {
namespace {

TEST(SurfaceSampling, AreaWeightedWithTriangleNormals) {
  // Two triangles: one of area 0.5 (normal +z), one of area 1.5 (normal -z).
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 3, 1}, {1, 0, 1}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  Rng rng(1);
  const auto s = sampleSurface(m, 20000, rng);
  ASSERT_EQ(s.points.size(), 20000U);
  const auto second = std::count(s.triangles.begin(), s.triangles.end(), 1);
  EXPECT_NEAR(static_cast<double>(second) / 20000.0, 0.75, 0.02);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto& p = s.points[i];
    if (s.triangles[i] == 0) {
      EXPECT_NEAR(p.z(), 0.0, 1e-12);
      EXPECT_LE(p.x() + p.y(), 1.0 + 1e-12);
      EXPECT_NEAR(s.normals[i].z(), 1.0, 1e-12);
    } else {
      EXPECT_NEAR(p.z(), 1.0, 1e-12);
      EXPECT_NEAR(s.normals[i].z(), -1.0, 1e-12);
    }
  }
  Rng again(1);
  Rng other(1);
  EXPECT_EQ(sampleSurface(m, 100, again).points[99], sampleSurface(m, 100, other).points[99]);
}

TEST(SurfaceSampling, ZeroAreaIsAnError) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}};
  Rng rng(1);
  EXPECT_THROW(sampleSurface(m, 5, rng), InvalidArgument);
}

TEST(PointIndex, RadiusSearchEqualsBruteForce) {
  Rng rng(2);
  std::vector<Eigen::Vector3d> pts(2000);
  for (auto& p : pts) p = Eigen::Vector3d(rng.uniform(), rng.uniform(), rng.uniform());
  const PointIndex index(pts);
  std::vector<int> hits;
  for (int q = 0; q < 50; ++q) {
    const Eigen::Vector3d c(rng.uniform(), rng.uniform(), rng.uniform());
    index.radiusSearch(c, 0.15, hits);
    std::vector<int> brute;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if ((pts[i] - c).norm() <= 0.15) brute.push_back(static_cast<int>(i));
    }
    EXPECT_EQ(hits, brute);
  }
}

TEST(MeshLoading, StlAndObjLoadAndMissingFileIsNamed) {
  testing::TempDir dir;
  const auto obj = dir.write("quad.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const TriangleMesh m = loadMesh(obj, Eigen::Vector3d(1, 1, 3));
  EXPECT_EQ(m.size(), 2U);
  EXPECT_NEAR(m.area(), 2.0, 1e-12);
  const auto stl = dir.write("t.stl",
                             "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                             "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  EXPECT_NEAR(loadMesh(stl).area(), 0.5, 1e-12);
  try {
    loadMesh(dir.path() / "nope.stl");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "nope.stl").string() + ": mesh file not found");
  }
  const auto bad = dir.write("bad.stl", "this is not a mesh\n");
  EXPECT_THROW(loadMesh(bad), ParseError);
}

}  // namespace
}  // namespace placecover::geometry
