#pragma once
/// @file
/// Uniform area-weighted sampling of points (with normals) on triangle meshes.

#include <vector>

#include "placecover/core/rng.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::geometry {

/// Points sampled on a surface, in the mesh frame.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;   ///< m
  std::vector<Eigen::Vector3d> normals;  ///< unit, from the triangle winding (right hand)
  std::vector<int> triangles;            ///< index of the triangle each point lies on
};

/// Draws @p count points uniformly by area over all triangles of @p mesh (degenerate triangles
/// get no point). @throws InvalidArgument when the mesh has zero area and count > 0.
SurfaceSamples sampleSurface(const TriangleMesh& mesh, std::size_t count, Rng& rng);

}  // namespace placecover::geometry
