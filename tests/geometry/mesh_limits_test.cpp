// Mesh files under the input-limits policy (docs/limits.md, issue 12): finite vertices and
// scale, regular files only (checked before assimp opens them).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::geometry {
namespace {

using ::testing::HasSubstr;

// A binary STL of one triangle whose first vertex is (x, 0, 0).
std::string binaryStl(float x) {
  std::string s(80, ' ');
  const auto put = [&s](const auto& v) { s.append(reinterpret_cast<const char*>(&v), sizeof(v)); };
  put(std::uint32_t{1});
  const float data[12] = {0, 0, 1, x, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float f : data) put(f);
  put(std::uint16_t{0});
  return s;
}

std::string errorOf(const std::filesystem::path& p,
                    const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  try {
    loadMesh(p, scale);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshLimits, FiniteMeshLoads) {
  testing::TempDir dir;
  EXPECT_EQ(errorOf(dir.write("ok.stl", binaryStl(0.5F))), "(no error)");
}

TEST(MeshLimits, NonFiniteVerticesAreRefused) {
  testing::TempDir dir;
  // Before: loaded; Release and ASan builds then disagreed on the mesh.
  const auto nan = dir.write("nan.stl", binaryStl(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_THAT(errorOf(nan), HasSubstr(nan.string() + ": vertex 0 ("));
  EXPECT_THAT(errorOf(nan), HasSubstr(") is not finite (NaN or infinite coordinates, or out of "
                                      "range once scaled)"));
  const auto inf = dir.write("inf.stl", binaryStl(std::numeric_limits<float>::infinity()));
  EXPECT_THAT(errorOf(inf), HasSubstr("inf.stl: vertex 0 (inf, "));
  const auto big = dir.write("big.stl", binaryStl(3e38F));
  EXPECT_THAT(errorOf(big, Eigen::Vector3d(1e300, 1, 1)), HasSubstr("is not finite"));
}

TEST(MeshLimits, NonFiniteOrZeroScaleIsRefused) {
  testing::TempDir dir;
  const auto ok = dir.write("ok.stl", binaryStl(0.5F));
  EXPECT_EQ(errorOf(ok, Eigen::Vector3d(std::nan(""), 1, 1)),
            ok.string() + ": mesh scale (nan, 1, 1) must be finite and non-zero");
  EXPECT_THAT(errorOf(ok, Eigen::Vector3d(1, 0, 1)), HasSubstr("must be finite and non-zero"));
}

TEST(MeshLimits, OnlyRegularFiles) {
  testing::TempDir dir;
  EXPECT_EQ(errorOf(dir.path()), dir.path().string() + ": not a regular file (a directory)");
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: not a regular file (a character device)");
  const auto fifo = dir.path() / "m.stl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo.string() + ": not a regular file (a FIFO)");
  EXPECT_EQ(errorOf(dir.path() / "none.stl"),
            (dir.path() / "none.stl").string() + ": mesh file not found");
}

// Found by fuzz/mesh_fuzzer: assimp 5.2 aborts or allocates gigabytes on a Collada primitive
// without <input> or <p>.
TEST(MeshLimits, ColladaPrimitiveWithoutInputsIsRefused) {
  testing::TempDir dir;
  const auto dae = dir.write(
      "bad.dae",
      "<?xml version=\"1.0\"?><COLLADA><library_geometries><geometry id=\"g\"><mesh>"
      "<source id=\"s\"><float_array id=\"f\" count=\"3\">0 0 0</float_array></source>"
      "<triangles count=\"1\"></triangles></mesh></geometry></library_geometries></COLLADA>");
  EXPECT_THAT(errorOf(dae), HasSubstr(dae.string() + ": Collada <triangles> at byte "));
  EXPECT_THAT(errorOf(dae), HasSubstr("has no <input> or no <p> indices"));
}

}  // namespace
}  // namespace placecover::geometry
