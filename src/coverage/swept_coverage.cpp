#include "placecover/coverage/swept_coverage.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/geometry/point_index.hpp"

namespace placecover::coverage {

namespace {

double longestEdge(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
}

int subdivisionsFor(double edge, double max_edge) {
  const double n = std::ceil(edge / max_edge - 1e-9);
  return static_cast<int>(std::clamp(n, 1.0, 1e4));
}

}  // namespace

SurfaceCells surfaceCells(const geometry::TriangleMesh& surface, double max_edge,
                          std::size_t max_cells) {
  if (!(max_edge > 0.0) || !std::isfinite(max_edge) || max_cells == 0) {
    throw InvalidArgument("surfaceCells: expected max_edge > 0 and max_cells > 0, got " +
                          formatNumber(max_edge) + " and " + std::to_string(max_cells));
  }
  const auto corner = [&](std::size_t t, int k) -> const Eigen::Vector3d& {
    return surface.vertices[static_cast<std::size_t>(surface.triangles[t][k])];
  };
  // Grow the edge until the cell count fits (each pass at least halves an n_t > 1 roughly).
  double edge = max_edge;
  std::vector<int> n(surface.size(), 1);
  for (int round = 0; round < 64; ++round) {
    std::size_t count = 0;
    for (std::size_t t = 0; t < surface.size(); ++t) {
      n[t] = subdivisionsFor(longestEdge(corner(t, 0), corner(t, 1), corner(t, 2)), edge);
      count += static_cast<std::size_t>(n[t]) * static_cast<std::size_t>(n[t]);
    }
    if (count <= max_cells || count == surface.size()) break;
    edge *= std::sqrt(static_cast<double>(count) / static_cast<double>(max_cells)) * 1.01;
  }

  SurfaceCells cells;
  cells.subdivisions = n;
  cells.max_edge = edge;
  for (std::size_t t = 0; t < surface.size(); ++t) {
    const Eigen::Vector3d& a = corner(t, 0);
    const Eigen::Vector3d ab = corner(t, 1) - a;
    const Eigen::Vector3d ac = corner(t, 2) - a;
    const Eigen::Vector3d cross = ab.cross(ac);
    const double norm = cross.norm();
    const Eigen::Vector3d normal =
        norm > 0.0 ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::UnitZ();
    const int m = n[t];
    const double cell_area = 0.5 * norm / (static_cast<double>(m) * m);
    const auto P = [&](double i, double j) {
      return Eigen::Vector3d(a + (i / m) * ab + (j / m) * ac);
    };
    const auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                         const Eigen::Vector3d& r) {
      cells.centre.push_back((p + q + r) / 3.0);
      cells.normal.push_back(normal);
      cells.area.push_back(cell_area);
    };
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m - i; ++j) {
        add(P(i, j), P(i + 1, j), P(i, j + 1));
        if (j < m - 1 - i) add(P(i + 1, j), P(i + 1, j + 1), P(i, j + 1));
      }
    }
    cells.total_area += 0.5 * norm;
  }
  cells.index = std::make_shared<const geometry::PointIndex>(cells.centre);
  return cells;
}

SweptCoverage sweptCoverage(const SurfaceCells& cells, const std::vector<FootprintPass>& passes,
                            const FootprintSettings& settings) {
  if (!(settings.width > 0.0) || !std::isfinite(settings.width) ||
      !(settings.max_normal_offset >= 0.0) || !std::isfinite(settings.max_normal_offset)) {
    throw InvalidArgument("sweptCoverage: expected width > 0 and max_normal_offset >= 0, got " +
                          formatNumber(settings.width) + " and " +
                          formatNumber(settings.max_normal_offset));
  }
  SweptCoverage out;
  out.total_area_m2 = cells.total_area;
  out.hits.assign(cells.size(), 0);
  if (cells.size() == 0) return out;
  if (!cells.index || cells.index->size() != cells.size()) {
    throw InvalidArgument("sweptCoverage: expected cells made by surfaceCells");
  }
  const geometry::PointIndex& index = *cells.index;
  const double r = 0.5 * settings.width;
  const double h = settings.max_normal_offset;
  const double search = std::sqrt(r * r + h * h);
  // The pass that last reached each cell: a pass counts once per cell.
  std::vector<int> last(cells.size(), -1);
  std::vector<int> near;
  for (std::size_t k = 0; k < passes.size(); ++k) {
    for (const Eigen::Vector3d& p : passes[k]) {
      index.radiusSearch(p, search, near);
      for (int c : near) {
        const auto i = static_cast<std::size_t>(c);
        if (last[i] == static_cast<int>(k)) continue;
        const Eigen::Vector3d d = p - cells.centre[i];
        const double along = d.dot(cells.normal[i]);
        if (std::abs(along) > h || (d - along * cells.normal[i]).squaredNorm() > r * r) continue;
        last[i] = static_cast<int>(k);
        if (out.hits[i] < std::numeric_limits<std::uint16_t>::max()) ++out.hits[i];
      }
    }
  }
  return coverageOfHits(cells, std::move(out.hits));
}

SweptCoverage coverageOfHits(const SurfaceCells& cells, std::vector<std::uint16_t> hits) {
  if (hits.size() != cells.size()) {
    throw InvalidArgument("coverageOfHits: expected " + std::to_string(cells.size()) +
                          " hit counts, got " + std::to_string(hits.size()));
  }
  SweptCoverage out;
  out.total_area_m2 = cells.total_area;
  out.hits = std::move(hits);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (out.hits[i] >= 1) out.covered_area_m2 += cells.area[i];
    if (out.hits[i] >= 2) out.overlap_area_m2 += cells.area[i];
  }
  return out;
}

}  // namespace placecover::coverage
