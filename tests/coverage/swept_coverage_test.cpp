#include "placecover/coverage/swept_coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "placecover/core/error.hpp"

namespace placecover::coverage {
namespace {

// An lx x ly rectangle in the z = 0 plane, corner at the origin, normal +z.
geometry::TriangleMesh rectangle(double lx, double ly) {
  geometry::TriangleMesh m;
  m.vertices = {{0, 0, 0}, {lx, 0, 0}, {lx, ly, 0}, {0, ly, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A straight pass from a to b at height z, one focus position every step.
FootprintPass line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double step) {
  FootprintPass p;
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int i = 0; i <= n; ++i) p.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return p;
}

TEST(SurfaceCells, CellsTileEachTriangleAndKeepItsArea) {
  const auto cells = surfaceCells(rectangle(1.0, 0.5), 0.01);
  // Each triangle's longest edge (the diagonal, 1.118 m) gives n = 112: n^2 cells each.
  ASSERT_EQ(cells.subdivisions.size(), 2u);
  EXPECT_EQ(cells.subdivisions[0], 112);
  EXPECT_EQ(cells.size(), 2u * 112u * 112u);
  double sum = 0.0;
  for (double a : cells.area) sum += a;
  EXPECT_NEAR(sum, 0.5, 1e-9);
  EXPECT_NEAR(cells.total_area, 0.5, 1e-12);
  for (const auto& c : cells.centre) {
    EXPECT_GE(c.x(), 0.0);
    EXPECT_LE(c.x(), 1.0);
    EXPECT_GE(c.y(), 0.0);
    EXPECT_LE(c.y(), 0.5);
  }
  EXPECT_NEAR(cells.normal[0].z(), 1.0, 1e-12);
}

TEST(SurfaceCells, CellBudgetGrowsTheEdge) {
  const auto cells = surfaceCells(rectangle(10.0, 10.0), 0.001, 5000);
  EXPECT_LE(cells.size(), 5000u);
  EXPECT_GT(cells.size(), 1000u);
  EXPECT_NEAR(cells.total_area, 100.0, 1e-9);
}

TEST(SurfaceCells, RejectsABadEdge) {
  EXPECT_THROW(surfaceCells(rectangle(1, 1), 0.0), InvalidArgument);
  EXPECT_THROW(surfaceCells(rectangle(1, 1), std::nan("")), InvalidArgument);
}

// A raster on a rectangle: the swept metric equals the analytic area within 1 %.
TEST(SweptCoverage, OnePassMatchesTheStadiumArea) {
  const auto cells = surfaceCells(rectangle(1.0, 0.5), 0.005);
  FootprintSettings fs;
  fs.width = 0.2;
  fs.max_normal_offset = 0.05;
  // 0.2 .. 0.8 at y = 0.25, 2 cm above the surface: a 0.6 x 0.2 strip and two half discs.
  const auto s = sweptCoverage(cells, {line({0.2, 0.25, 0.02}, {0.8, 0.25, 0.02}, 0.01)}, fs);
  const double exact = 0.6 * 0.2 + std::numbers::pi * 0.1 * 0.1;
  EXPECT_NEAR(s.covered_area_m2, exact, 0.01 * exact);
  EXPECT_NEAR(s.fraction(), exact / 0.5, 0.01 * exact / 0.5);
  EXPECT_DOUBLE_EQ(s.overlap_area_m2, 0.0);  // one pass counts once per cell
  EXPECT_NEAR(s.uncoveredArea(), 0.5 - s.covered_area_m2, 1e-12);
}

TEST(SweptCoverage, RasterWithOverlapCoversTheRectangle) {
  const auto cells = surfaceCells(rectangle(1.0, 0.5), 0.005);
  FootprintSettings fs;
  fs.width = 0.2;
  fs.max_normal_offset = 0.05;
  // Lines every 0.16 m (overlap 0.2), extended past the ends: the whole rectangle, and the
  // strips overlap by 0.04 m at each of the 3 inner seams, clipped to the rectangle.
  std::vector<FootprintPass> passes;
  const double ys[] = {0.02, 0.18, 0.34, 0.50};
  for (double y : ys) passes.push_back(line({-0.1, y, 0.0}, {1.1, y, 0.0}, 0.01));
  const auto s = sweptCoverage(cells, passes, fs);
  EXPECT_NEAR(s.fraction(), 1.0, 1e-3);
  const double seams = 3 * 0.04 * 1.0;
  EXPECT_NEAR(s.overlap_area_m2, seams, 0.01 * 0.5);
}

TEST(SweptCoverage, StampsAreDiscsAndOverlapCountsTwoStamps) {
  const auto cells = surfaceCells(rectangle(1.0, 1.0), 0.005);
  FootprintSettings fs;
  fs.width = 0.2;
  const double disc = std::numbers::pi * 0.01;
  // Two discs 0.1 m apart: lens area 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2).
  const double r = 0.1, d = 0.1;
  const double lens = 2 * r * r * std::acos(d / (2 * r)) - d / 2 * std::sqrt(4 * r * r - d * d);
  const auto s = sweptCoverage(cells, {{{0.5, 0.5, 0.0}}, {{0.6, 0.5, 0.0}}}, fs);
  EXPECT_NEAR(s.covered_area_m2, 2 * disc - lens, 0.01 * (2 * disc - lens));
  EXPECT_NEAR(s.overlap_area_m2, lens, 0.02 * lens);
}

TEST(SweptCoverage, HitsOfDisjointPassSetsAddUpToTheWhole) {
  const auto cells = surfaceCells(rectangle(1.0, 1.0), 0.01);
  FootprintSettings fs;
  fs.width = 0.3;
  const std::vector<FootprintPass> a = {{{0.4, 0.5, 0.0}}, {{0.5, 0.5, 0.0}}};
  const std::vector<FootprintPass> b = {{{0.6, 0.5, 0.0}}};
  const auto sa = sweptCoverage(cells, a, fs);
  const auto sb = sweptCoverage(cells, b, fs);
  std::vector<std::uint16_t> sum(cells.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    sum[i] = static_cast<std::uint16_t>(sa.hits[i] + sb.hits[i]);
  }
  const auto whole = sweptCoverage(cells, {a[0], a[1], b[0]}, fs);
  const auto added = coverageOfHits(cells, sum);
  EXPECT_EQ(added.hits, whole.hits);
  EXPECT_DOUBLE_EQ(added.covered_area_m2, whole.covered_area_m2);
  EXPECT_DOUBLE_EQ(added.overlap_area_m2, whole.overlap_area_m2);
  EXPECT_THROW(coverageOfHits(cells, {}), InvalidArgument);
}

TEST(SweptCoverage, FocusFarOffThePlaneReachesNothing) {
  const auto cells = surfaceCells(rectangle(1.0, 1.0), 0.02);
  FootprintSettings fs;
  fs.width = 0.2;
  fs.max_normal_offset = 0.05;
  EXPECT_DOUBLE_EQ(sweptCoverage(cells, {{{0.5, 0.5, 0.2}}}, fs).covered_area_m2, 0.0);
  EXPECT_GT(sweptCoverage(cells, {{{0.5, 0.5, -0.04}}}, fs).covered_area_m2, 0.0);
}

TEST(SweptCoverage, RejectsBadSettings) {
  const auto cells = surfaceCells(rectangle(1, 1), 0.1);
  FootprintSettings fs;
  fs.width = 0.0;
  EXPECT_THROW(sweptCoverage(cells, {}, fs), InvalidArgument);
  fs.width = 0.1;
  fs.max_normal_offset = -1.0;
  EXPECT_THROW(sweptCoverage(cells, {}, fs), InvalidArgument);
}

}  // namespace
}  // namespace placecover::coverage
