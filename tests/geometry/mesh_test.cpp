// Mesh loading fidelity: Collada up axis and unit, mirroring scales.

#include "placecover/geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../support/temp_dir.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/geometry/surface_sampling.hpp"

namespace placecover::geometry {
namespace {

/// A Collada file holding one quad (two counter-clockwise triangles seen from +z) with corners
/// (0, 0, h), (s, 0, h), (s, s, h), (0, s, h) in file units, under a node translated by
/// (0, 0, lift); @p asset is the <asset> body (<unit>, <up_axis>, or nothing).
std::string colladaQuad(const std::string& asset, double s, double h, double lift = 0.0) {
  const std::string S = std::to_string(s);
  const std::string H = std::to_string(h);
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>)" +
         asset +
         R"(</asset>
  <library_geometries>
    <geometry id="quad" name="quad">
      <mesh>
        <source id="quad-pos">
          <float_array id="quad-pos-array" count="12">0 0 )" +
         H + " " + S + " 0 " + H + " " + S + " " + S + " " + H + " 0 " + S + " " + H +
         R"(</float_array>
          <technique_common>
            <accessor source="#quad-pos-array" count="4" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="quad-vtx"><input semantic="POSITION" source="#quad-pos"/></vertices>
        <triangles count="2">
          <input semantic="VERTEX" source="#quad-vtx" offset="0"/>
          <p>0 1 2 0 2 3</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="part" name="part">
        <translate>0 0 )" +
         std::to_string(lift) + R"(</translate>
        <instance_geometry url="#quad"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

/// Expects the unit quad of colladaQuad at height @p z (m), facing +z.
void expectQuadAt(const TriangleMesh& m, double z) {
  ASSERT_EQ(m.size(), 2U);
  for (const auto& v : m.vertices) {
    EXPECT_NEAR(v.z(), z, 1e-6) << v.transpose();
    EXPECT_GE(v.x(), -1e-6);
    EXPECT_LE(v.x(), 1.0 + 1e-6);
    EXPECT_GE(v.y(), -1e-6);
    EXPECT_LE(v.y(), 1.0 + 1e-6);
  }
  const auto [lo, hi] = m.bounds();
  EXPECT_NEAR(hi.x() - lo.x(), 1.0, 1e-6);
  EXPECT_NEAR(hi.y() - lo.y(), 1.0, 1e-6);
  EXPECT_NEAR(m.area(), 1.0, 1e-6);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(n.z(), 0.0) << "winding changed";
  }
}

TEST(ColladaLoading, ZUpKeepsTheAuthoredBasis) {
  testing::TempDir dir;
  const auto file = dir.write(
      "z_up.dae", colladaQuad(R"(<unit name="meter" meter="1"/><up_axis>Z_UP</up_axis>)", 1, 0.5));
  expectQuadAt(loadMesh(file), 0.5);
}

TEST(ColladaLoading, YUpAndXUpAndNoUpAxisKeepTheAuthoredBasis) {
  testing::TempDir dir;
  expectQuadAt(loadMesh(dir.write("y_up.dae", colladaQuad("<up_axis>Y_UP</up_axis>", 1, 0.5))),
               0.5);
  expectQuadAt(loadMesh(dir.write("x_up.dae", colladaQuad("<up_axis>X_UP</up_axis>", 1, 0.5))),
               0.5);
  expectQuadAt(loadMesh(dir.write("none.dae", colladaQuad("", 1, 0.5))), 0.5);
}

TEST(ColladaLoading, UnitScaleAppliesToVerticesAndNodeTransforms) {
  testing::TempDir dir;
  // Centimetres: a 100 cm quad at 30 cm under a node lifted by 20 cm ends 1 m wide at 0.5 m.
  const auto cm = dir.write(
      "cm.dae",
      colladaQuad(R"(<unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis>)", 100, 30, 20));
  expectQuadAt(loadMesh(cm), 0.5);
  const auto cm_y =
      dir.write("cm_y.dae", colladaQuad(R"(<unit name="centimeter" meter="0.01"/>)", 100, 30, 20));
  expectQuadAt(loadMesh(cm_y), 0.5);
  // The per-axis scale multiplies the metric result.
  const TriangleMesh scaled = loadMesh(cm, Eigen::Vector3d(1, 1, 2));
  ASSERT_EQ(scaled.size(), 2U);
  for (const auto& v : scaled.vertices) EXPECT_NEAR(v.z(), 1.0, 1e-6);
}

/// A closed box (outward counter-clockwise triangles) as OBJ text, off the origin.
std::string boxObj() {
  TriangleMesh box = makeBox(Eigen::Vector3d(0.4, 0.6, 0.2));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.3, 0.7, 0.1);
  box.transform(X);
  std::string text;
  for (const auto& v : box.vertices) {
    text += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
            std::to_string(v.z()) + "\n";
  }
  for (const auto& t : box.triangles) {
    text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
            std::to_string(t[2] + 1) + "\n";
  }
  return text;
}

/// Fraction of surface samples whose normal points away from the mesh's centre.
double outwardFraction(const TriangleMesh& m) {
  const auto [lo, hi] = m.bounds();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  Rng rng(7);
  const SurfaceSamples s = sampleSurface(m, 2000, rng);
  int outward = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.normals[i].dot(s.points[i] - centre) > 0.0) ++outward;
  }
  return static_cast<double>(outward) / static_cast<double>(s.points.size());
}

TEST(MeshLoading, MirroringScaleKeepsNormalsOutward) {
  testing::TempDir dir;
  const auto file = dir.write("box.obj", boxObj());
  EXPECT_EQ(outwardFraction(loadMesh(file)), 1.0);
  const TriangleMesh mirrored = loadMesh(file, Eigen::Vector3d(1, -1, 1));
  const auto [lo, hi] = mirrored.bounds();
  EXPECT_NEAR(lo.y(), -1.0, 1e-6);
  EXPECT_NEAR(hi.y(), -0.4, 1e-6);
  EXPECT_NEAR(mirrored.area(), loadMesh(file).area(), 1e-9);
  EXPECT_EQ(outwardFraction(mirrored), 1.0);
  // Two mirrors are a rotation: the winding stays.
  EXPECT_EQ(outwardFraction(loadMesh(file, Eigen::Vector3d(-1, -1, 1))), 1.0);
  EXPECT_EQ(outwardFraction(loadMesh(file, Eigen::Vector3d(-2, -1, -0.5))), 1.0);
}

}  // namespace
}  // namespace placecover::geometry
