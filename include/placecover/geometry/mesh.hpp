#pragma once
/// @file
/// Triangle meshes and loading them from files (assimp: STL, OBJ and Collada DAE).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

namespace placecover::geometry {

/// An indexed triangle mesh in some frame (metres).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< vertex positions (m)
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices, counter-clockwise seen from outside

  /// Number of triangles.
  std::size_t size() const { return triangles.size(); }
  /// True when there is no triangle.
  bool empty() const { return triangles.empty(); }
  /// Total surface area (m^2).
  double area() const;
  /// Applies @p X to every vertex.
  void transform(const Eigen::Isometry3d& X);
  /// Appends @p other (indices shifted).
  void append(const TriangleMesh& other);
  /// Axis-aligned bounds (min, max); both zero for an empty mesh.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
};

/// Loads every mesh of a file into one triangle mesh, in the file's frame, scaled per axis by
/// @p scale. Collada (DAE) files keep their authored basis (`<up_axis>` is ignored, as MoveIt and
/// RViz do: URDF mesh data is meant in the link frame) and are converted to metres by their
/// `<unit meter="...">`. A scale with a negative product (a mirror) flips every triangle's winding
/// so that normals stay outward.
/// @throws ParseError naming the file if it is missing, unreadable, of another format than
///         .stl, .obj or .dae (any case; PLY is refused, see docs/limits.md), or holds no triangle.
TriangleMesh loadMesh(const std::filesystem::path& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// An axis-aligned box mesh with the given full extents, centred at the origin (12 triangles).
TriangleMesh makeBox(const Eigen::Vector3d& size);

}  // namespace placecover::geometry
