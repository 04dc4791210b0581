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

/// A Collada quad (4 vertices, 2 triangles) whose parts can be replaced one at a time.
struct ColladaQuad {
  std::string array =
      R"(<float_array id="pos-array" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>)";
  std::string accessor = R"(<accessor source="#pos-array" count="4" stride="3">)";
  std::string primitive =
      R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 1 2 0 2 3</p></triangles>)";
  std::string text() const {
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_geometries><geometry id="quad"><mesh>
    <source id="pos">)" +
           array + "<technique_common>" + accessor +
           R"(<param name="X" type="float"/><param name="Y" type="float"/>
      <param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="vtx"><input semantic="POSITION" source="#pos"/></vertices>
    )" + primitive +
           R"(
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="part">
    <instance_geometry url="#quad"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  }
};

TEST(MeshLimits, AConsistentColladaQuadLoads) {
  testing::TempDir dir;
  const auto mesh = loadMesh(dir.write("quad.dae", ColladaQuad().text()));
  EXPECT_EQ(mesh.vertices.size(), 4U);
  EXPECT_EQ(mesh.triangles.size(), 2U);
  ColladaQuad polylist;
  polylist.primitive = R"(<polylist count="1"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <vcount>4</vcount><p>0 1 2 3</p></polylist>)";
  EXPECT_EQ(loadMesh(dir.write("polylist.dae", polylist.text())).triangles.size(), 2U);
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
  EXPECT_EQ(errorOf(dae), dae.string() +
                              ": Collada <triangles> at line 1: no <input> (assimp cannot read "
                              "such a primitive)");
  ColladaQuad no_p;
  no_p.primitive = R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      </triangles>)";
  EXPECT_THAT(errorOf(dir.write("no_p.dae", no_p.text())),
              HasSubstr(": Collada <triangles> at line 7: no <p> indices"));
}

// Found by fuzz/mesh_fuzzer (fuzz/regressions/mesh/collada_p_short_and_out_of_range_oom.dae): one
// index of an 8 KB file dropped and another made out of range; assimp then allocated 18 GB over
// 68 s in a Release build and failed with std::bad_alloc. Each of the two faults is refused.
TEST(MeshLimits, ColladaIndicesMustMatchTheCountAndStayInRange) {
  testing::TempDir dir;
  ColladaQuad range;
  range.primitive = R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 1 2 0 2 23</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("range.dae", range.text())),
              HasSubstr("range.dae: Collada <p> at line 8: index 23 at position 5 is out of "
                        "range: its source has 4 elements"));
  ColladaQuad shorter;
  shorter.primitive = R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 1 2 0 2</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("short.dae", shorter.text())),
              HasSubstr("short.dae: Collada <triangles> at line 7: count=\"2\" needs 6 vertices, "
                        "<p> holds 5"));
  ColladaQuad stride;
  stride.primitive = R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <input semantic="TEXCOORD" source="#pos" offset="1"/><p>0 1 2 0 2 3 0</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("stride.dae", stride.text())),
              HasSubstr("7 indices, not a multiple of the 2 inputs per vertex"));
  ColladaQuad vcount;
  vcount.primitive = R"(<polylist count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <vcount>4</vcount><p>0 1 2 3</p></polylist>)";
  EXPECT_THAT(errorOf(dir.write("vcount.dae", vcount.text())),
              HasSubstr("count=\"2\" but <vcount> has 1 entries"));
  ColladaQuad negative;
  negative.primitive = R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 1 2 0 2 -3</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("negative.dae", negative.text())),
              HasSubstr("index 5 is not a non-negative integer"));
}

// assimp reserves an array's 'count' before reading it, and reads accessors without bounds.
TEST(MeshLimits, ColladaArraysAndAccessorsMustHoldWhatTheyClaim) {
  testing::TempDir dir;
  ColladaQuad array;
  array.array = R"(<float_array id="pos-array" count="13">0 0 0 1 0 0 1 1 0 0 1 0</float_array>)";
  EXPECT_THAT(errorOf(dir.write("array.dae", array.text())),
              HasSubstr("array.dae: Collada <float_array> at line 4: count=\"13\" but it holds "
                        "12 values"));
  ColladaQuad huge;
  huge.array =
      R"(<float_array id="pos-array" count="1000000000">0 0 0 1 0 0 1 1 0 0 1 0</float_array>)";
  EXPECT_THAT(errorOf(dir.write("huge.dae", huge.text())),
              HasSubstr("huge.dae: Collada <float_array> at line 4: 'count' of 1000000000 is "
                        "more than the file's "));
  ColladaQuad wraps;  // 3 x 6148914691236517206 wraps to 2 in 64 bits
  wraps.primitive =
      R"(<triangles count="6148914691236517206"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p>0 1</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("wraps.dae", wraps.text())),
              HasSubstr("'count' of 6148914691236517206 is more than the file's"));
  ColladaQuad accessor;
  accessor.accessor = R"(<accessor source="#pos-array" count="5" stride="3">)";
  EXPECT_THAT(errorOf(dir.write("accessor.dae", accessor.text())),
              HasSubstr("Collada <accessor> at line 4: count=\"5\" stride=\"3\" offset=\"0\" "
                        "reads past its array of 12 values"));
  ColladaQuad dangling;
  dangling.accessor = R"(<accessor source="#nowhere" count="4" stride="3">)";
  EXPECT_THAT(errorOf(dir.write("dangling.dae", dangling.text())),
              HasSubstr("'source' names no element: #nowhere"));
}

TEST(MeshLimits, MalformedColladaXmlIsRefused) {
  testing::TempDir dir;
  std::string text = ColladaQuad().text();
  text.resize(text.size() / 2);
  const auto dae = dir.write("cut.dae", text);
  EXPECT_THAT(errorOf(dae), HasSubstr(dae.string() + ": not well-formed Collada XML (line "));
  EXPECT_EQ(errorOf(dir.write("other.dae", "<?xml version=\"1.0\"?><mesh/>")),
            (dir.path() / "other.dae").string() +
                ": not a Collada document (no <COLLADA> element at the top level)");
}

// Finding 12 (docs/benchmarks.md): assimp 5.2 reads Collada with pugixml, and the check read it
// with tinyxml2. A quote inside a DOCTYPE or an XML declaration ends that construct at a
// different place for each parser, so a <COLLADA> that tinyxml2 read as part of a comment was the
// one assimp read: with a primitive without <input>, the Release CLI aborted (ai_assert) after
// the check had passed. These tests abort the test binary with the tinyxml2 check.
TEST(MeshLimits, ColladaCheckReadsTheTreeAssimpReads) {
  testing::TempDir dir;
  const std::string quad = ColladaQuad().text();
  const std::string body = quad.substr(quad.find("<COLLADA"));
  const std::string hidden =
      "\n<COLLADA><library_geometries><geometry><mesh><triangles count=\"1\"></triangles>"
      "</mesh></geometry></library_geometries></COLLADA>\n<!-- -->\n" +
      body;
  const auto doctype = dir.write("doctype.dae", "<!DOCTYPE COLLADA [ '> <!-- ' ]>" + hidden);
  EXPECT_EQ(errorOf(doctype), doctype.string() +
                                  ": Collada <triangles> at line 2: no <input> (assimp cannot "
                                  "read such a primitive)");
  const auto declaration = dir.write("declaration.dae", R"(<?xml a="?><!--" />)" + hidden);
  EXPECT_THAT(errorOf(declaration),
              HasSubstr("declaration.dae: Collada <triangles> at line 2: no <input>"));
  // A DOCTYPE both parsers read alike is no obstacle.
  EXPECT_EQ(
      loadMesh(dir.write("plain_doctype.dae", "<!DOCTYPE COLLADA>\n" + body)).triangles.size(), 2U);
  // Text is read as assimp reads it (pugixml's text(): the first PCDATA child, also after a
  // comment): tinyxml2's GetText() saw no indices here and refused a file assimp reads.
  ColladaQuad commented;
  commented.primitive =
      R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p><!-- c -->0 1 2 0 2 3</p></triangles>)";
  EXPECT_EQ(loadMesh(dir.write("commented.dae", commented.text())).triangles.size(), 2U);
  commented.primitive =
      R"(<triangles count="2"><input semantic="VERTEX" source="#vtx" offset="0"/>
      <p><!-- c -->0 1 2 0 2 23</p></triangles>)";
  EXPECT_THAT(errorOf(dir.write("commented_range.dae", commented.text())),
              HasSubstr("index 23 at position 5 is out of range"));
}

// Finding 12: assimp sniffs the content of a file whose extension no importer (or several)
// claims, so a Collada text named .txt or .xml reached the Collada importer without the check
// (the Release CLI aborted), and a zipped .zae would have too. Only .stl, .obj and .dae are read,
// and each of them names one importer: a Collada text named .stl or .obj is not sniffed.
TEST(MeshLimits, OnlyStlObjAndDaeFilesAreRead) {
  testing::TempDir dir;
  const std::string bad =
      "<COLLADA><library_geometries><geometry><mesh><triangles count=\"1\"></triangles>"
      "</mesh></geometry></library_geometries></COLLADA>";
  for (const char* name : {"bad.txt", "bad.xml", "bad.zae", "bad.dae.bak"}) {
    const auto p = dir.write(name, bad);
    EXPECT_EQ(errorOf(p), p.string() + ": unsupported mesh format '" + p.extension().string() +
                              "' (placecover reads .stl, .obj and .dae files)");
  }
  const auto bare = dir.write("bad", bad);
  EXPECT_EQ(errorOf(bare), bare.string() +
                               ": a mesh file needs an extension (placecover reads .stl, .obj "
                               "and .dae files)");
  EXPECT_THAT(errorOf(dir.write("quad.stl", ColladaQuad().text())),
              HasSubstr("quad.stl: cannot read mesh: "));
  EXPECT_THAT(errorOf(dir.write("quad.obj", bad)), HasSubstr("quad.obj: mesh holds no triangle"));
  EXPECT_EQ(loadMesh(dir.write("QUAD.DAE", ColladaQuad().text())).triangles.size(), 2U);
  EXPECT_THAT(errorOf(dir.write("BAD.DAE", bad)), HasSubstr("no <input>"));
}

// Finding 13: fuzz_mesh, given PLY files, found within 200 runs a 300-byte PLY file (a face line
// with a stray token, then a second header) on which assimp 5.2 aborts in its triangulation
// (ai_assert numOut != pMesh->mNumFaces), in the Release CLI too. PLY files are refused.
TEST(MeshLimits, PlyFilesAreRefused) {
  testing::TempDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0\n"
      "3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const auto p = dir.write("crash.PLY", ply);
  EXPECT_EQ(errorOf(p), p.string() +
                            ": unsupported mesh format '.PLY' (placecover reads .stl, .obj and "
                            ".dae files; assimp 5.2 aborts on malformed PLY files: convert it to "
                            "STL or OBJ)");
}

// pugixml parses any depth, but the check and assimp's reader recurse: 200 000 nested <node>s
// (2.6 MB) overflowed the stack of a first version of the pugixml check (SIGSEGV). More than 100
// levels are refused, as tinyxml2 refused them.
TEST(MeshLimits, DeeplyNestedColladaIsRefused) {
  testing::TempDir dir;
  const auto nested = [](int depth) {
    ColladaQuad quad;
    std::string text = quad.text();
    std::string nodes;
    for (int i = 0; i < depth; ++i) nodes += "<node>";
    for (int i = 0; i < depth; ++i) nodes += "</node>";
    text.insert(text.find("<library_visual_scenes>"),
                "<library_nodes>\n" + nodes + "</library_nodes>");
    return text;
  };
  EXPECT_EQ(loadMesh(dir.write("ok.dae", nested(90))).triangles.size(), 2U);
  EXPECT_THAT(errorOf(dir.write("deep.dae", nested(200000))),
              HasSubstr("deep.dae: Collada <node> at line 11: elements nested deeper than 100 "
                        "levels"));
}

}  // namespace
}  // namespace placecover::geometry
