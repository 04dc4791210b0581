#pragma once
/// @file
/// Area coverage of a target surface by the tool's footprint (issue 25, part 5): the surface cut
/// into small triangles (cells), each counted as covered when a footprint disc of the tool width
/// reaches its centre. Points mode stamps one disc at every guard's focus; a swept pass (a dense
/// sequence of focus positions along a process segment) counts once per cell however many of
/// its positions reach it, so overlap means "reached by two passes or more".

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "placecover/geometry/mesh.hpp"
#include "placecover/geometry/point_index.hpp"

namespace placecover::coverage {

/// A target surface cut into cells: triangle t of the surface is split into n_t^2 similar
/// triangles (n_t = subdivisions[t]) on the barycentric grid P(i, j) = a + i/n (b - a) +
/// j/n (c - a); for i = 0..n-1, j = 0..n-1-i the cell (i, j), (i+1, j), (i, j+1) comes first,
/// then, when j < n-1-i, the cell (i+1, j), (i+1, j+1), (i, j+1). Cells of triangle t follow
/// those of t - 1 (docs/solution-format.md, `coverage_map`).
struct SurfaceCells {
  std::vector<Eigen::Vector3d> centre;  ///< centroid (m, the surface's frame)
  std::vector<Eigen::Vector3d> normal;  ///< unit normal of the cell's triangle (winding)
  std::vector<double> area;             ///< m^2
  std::vector<int> subdivisions;        ///< n_t per surface triangle
  double total_area = 0.0;              ///< m^2
  double max_edge = 0.0;                ///< m: the cell edge asked for (grown to fit the budget)
  std::shared_ptr<const geometry::PointIndex> index;  ///< over the centres
  std::size_t size() const { return centre.size(); }
};

/// Cuts @p surface into cells whose edges are at most @p max_edge (m, > 0) long; when that would
/// give more than @p max_cells cells, the edge grows until it fits (so a large surface costs
/// bounded memory). Degenerate triangles (zero area) get one cell of zero area.
/// @throws InvalidArgument for max_edge <= 0, non-finite or max_cells == 0
SurfaceCells surfaceCells(const geometry::TriangleMesh& surface, double max_edge,
                          std::size_t max_cells = 200000);

/// The tool's footprint.
struct FootprintSettings {
  double width = 0.2;  ///< m, > 0: diameter of the footprint disc on the surface
  /// m, >= 0: a cell is reached only when the focus is within this distance of the cell's plane
  /// (on either side; the standoff puts the focus off the surface), so a pass does not cover
  /// the back of a thin part or a surface it only passes over.
  double max_normal_offset = 0.1;
};

/// One pass of the tool: focus positions (m, world). A guard of points mode is a pass of one.
using FootprintPass = std::vector<Eigen::Vector3d>;

/// Covered area of a surface.
struct SweptCoverage {
  double total_area_m2 = 0.0;
  double covered_area_m2 = 0.0;     ///< cells reached by at least one pass
  double overlap_area_m2 = 0.0;     ///< cells reached by two passes or more
  std::vector<std::uint16_t> hits;  ///< per cell: passes reaching it (saturates at 65535)

  /// Covered fraction of the area (0 for an empty surface).
  double fraction() const { return total_area_m2 > 0.0 ? covered_area_m2 / total_area_m2 : 0.0; }
  /// Fraction of the area reached twice or more.
  double overlap() const { return total_area_m2 > 0.0 ? overlap_area_m2 / total_area_m2 : 0.0; }
  double uncoveredArea() const { return total_area_m2 - covered_area_m2; }
};

/// Which cells of @p cells the footprints of @p passes reach: a cell is reached by a focus
/// position p when the centre's distance to p in the cell's tangent plane is at most width / 2
/// and its distance along the normal at most max_normal_offset. A pass's positions should be at
/// most width / 10 apart for the swept strip to be resolved.
/// @throws InvalidArgument for width <= 0 or max_normal_offset < 0 (or not finite)
SweptCoverage sweptCoverage(const SurfaceCells& cells, const std::vector<FootprintPass>& passes,
                            const FootprintSettings& settings);

/// The covered and overlap areas of @p cells for the per-cell pass counts @p hits (one per cell;
/// e.g. the sum of the hits of several sweptCoverage calls over disjoint sets of passes).
/// @throws InvalidArgument when @p hits has not one entry per cell
SweptCoverage coverageOfHits(const SurfaceCells& cells, std::vector<std::uint16_t> hits);

}  // namespace placecover::coverage
