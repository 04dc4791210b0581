#pragma once
/// @file
/// Convex hulls (Qhull) and padded convex hulls: the outer bounds the collision layer uses to
/// keep a clearance with one contact check instead of a distance query.

#include <Eigen/Core>
#include <vector>

#include "placecover/geometry/mesh.hpp"

namespace placecover::geometry {

/// The convex hull of @p points as a closed triangle mesh, triangles counter-clockwise seen from
/// outside. Flat or collinear input (no volume) is joggled by Qhull (option QJ) into a hull of
/// tiny thickness.
/// @throws InvalidArgument for fewer than 4 points or a non-finite coordinate, Error when Qhull
/// fails (the message carries Qhull's).
TriangleMesh convexHull(const std::vector<Eigen::Vector3d>& points);

/// A convex polytope that contains every point within @p padding (m, >= 0) of the convex hull of
/// @p points: the planes of the hull, with facets merged whose centrums lie within a tenth of
/// the padding (Qhull C-n: a fine mesh has hundreds of planes, the merged hull about a hundred),
/// and (with @p bevels) the 20 edge and corner directions of the 26-DOP in the points' frame (a
/// box's padded form reaches about 1.1 x padding out at its edges and corners instead of sqrt(2)
/// and sqrt(3) x), are each moved out by @p padding (offsets recomputed from the points themselves,
/// so the merging cannot shrink it) and the polytope is the intersection of those half-spaces. Its
/// distance to every input point is >= padding, and so is the distance of its surface to the hull
/// of a mesh with those vertices; at an acute edge or corner it reaches further out than padding
/// (conservative). Triangles counter-clockwise seen from outside.
/// @throws InvalidArgument for a negative or non-finite padding and as convexHull
TriangleMesh paddedConvexHull(const std::vector<Eigen::Vector3d>& points, double padding,
                              bool bevels = true);

}  // namespace placecover::geometry
