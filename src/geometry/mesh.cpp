#include "placecover/geometry/mesh.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <sstream>
#include <string_view>
#include <utility>

#include "collada_check.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"

namespace placecover::geometry {

double TriangleMesh::area() const {
  double a = 0.0;
  for (const auto& t : triangles) {
    a += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  }
  return a;
}

void TriangleMesh::transform(const Eigen::Isometry3d& X) {
  for (auto& v : vertices) v = X * v;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + offset);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> TriangleMesh::bounds() const {
  if (vertices.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d lo = vertices.front();
  Eigen::Vector3d hi = lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

namespace {
void collectNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                 TriangleMesh& out) {
  const aiMatrix4x4 M = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = M * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                 offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collectNode(scene, node->mChildren[c], M, out);
}

// The formats placecover reads. assimp chooses its importer by the file's extension, and sniffs
// the content when no importer (or more than one) claims it: a Collada text named .txt or .xml,
// or a zipped Collada (.zae), then reached the Collada importer without the check below
// (finding 12 in docs/benchmarks.md). Each extension here names exactly one assimp importer.
// PLY is refused: assimp 5.2's PLY reader aborts (ai_assert) on malformed files, and the fuzzer
// found one within 200 runs (finding 13); there is no structural check for it as for Collada.
constexpr std::array<std::string_view, 3> kMeshFormats = {".stl", ".obj", ".dae"};

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void checkFormat(const std::filesystem::path& path, const std::string& ext) {
  if (std::find(kMeshFormats.begin(), kMeshFormats.end(), ext) != kMeshFormats.end()) return;
  std::string what = path.extension().empty()
                         ? std::string("a mesh file needs an extension")
                         : "unsupported mesh format '" + path.extension().string() + "'";
  what += " (placecover reads .stl, .obj and .dae files";
  if (ext == ".ply") what += "; assimp 5.2 aborts on malformed PLY files: convert it to STL or OBJ";
  throw ParseError(path.string(), limits::printable(what + ")"));
}

// Collada files are checked before assimp reads them (collada_check.hpp).
void checkColladaFile(const std::filesystem::path& path, const std::string& ext) {
  if (ext != ".dae") return;
  detail::checkCollada(limits::readInputFile(path, limits::kMaxMeshFileBytes, "mesh file"),
                       path.string());
}
}  // namespace

TriangleMesh loadMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ParseError(path.string(), "mesh file not found");
  limits::checkInputFile(path, limits::kMaxMeshFileBytes, "mesh file");
  if (!scale.allFinite() || (scale.array() == 0.0).any()) {
    std::ostringstream msg;
    msg << "mesh scale (" << scale.x() << ", " << scale.y() << ", " << scale.z()
        << ") must be finite and non-zero";
    throw ParseError(path.string(), msg.str());
  }
  const std::string ext = lowerExtension(path);
  checkFormat(path, ext);
  checkColladaFile(path, ext);
  Assimp::Importer importer;
  // Mesh data is meant in the frame it was authored in (a URDF link frame, a scenario part), as
  // MoveIt's geometric_shapes and RViz read it. assimp would turn every Collada scene into its own
  // y-up convention by rotating the root node (Z_UP: a plane at z = 0.5 would end at y = 0.5);
  // ignoring <up_axis> keeps the authored basis. The root node still carries the
  // <unit meter="..."> scale, so the vertices come out in metres.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_DropNormals);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw ParseError(path.string(), limits::printable(std::string("cannot read mesh: ") +
                                                      importer.GetErrorString()));
  }
  TriangleMesh mesh;
  collectNode(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.empty()) throw ParseError(path.string(), "mesh holds no triangle");
  for (auto& v : mesh.vertices) v = v.cwiseProduct(scale);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      std::ostringstream msg;
      const Eigen::Vector3d& v = mesh.vertices[i];
      msg << "vertex " << i << " (" << v.x() << ", " << v.y() << ", " << v.z()
          << ") is not finite (NaN or infinite coordinates, or out of range once scaled)";
      throw ParseError(path.string(), msg.str());
    }
  }
  // A mirroring scale (negative determinant) turns counter-clockwise triangles clockwise: flip
  // them back so the right-hand normals still point out of the surface.
  if (scale.prod() < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

TriangleMesh makeBox(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  }
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.triangles.emplace_back(f[0], f[1], f[2]);
  return m;
}

}  // namespace placecover::geometry
