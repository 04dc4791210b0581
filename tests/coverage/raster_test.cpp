// Raster process paths (issue 25, parts 2-4): slicing a rectangle, the swept area of the lines,
// Cartesian following on the humanoid beside a conveyor belt checked independently (every dense
// sample valid, standoff within 10 %, tool axis within the tolerance, bounded joint steps),
// ordering and the transitions of the edge solver.
#include "placecover/coverage/raster.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "../support/belt_context.hpp"
#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"
#include "placecover/coverage/birrt_edge_solver.hpp"
#include "placecover/coverage/swept_coverage.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/joint_space.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::coverage {
namespace {

// An lx x ly rectangle in the plane z = h with corner (x0, y0), normal +z.
geometry::TriangleMesh rectangle(double lx, double ly, double x0 = 0.0, double y0 = 0.0,
                                 double h = 0.0) {
  geometry::TriangleMesh m;
  m.vertices = {{x0, y0, h}, {x0 + lx, y0, h}, {x0 + lx, y0 + ly, h}, {x0, y0 + ly, h}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

std::vector<RasterLine> sliceAll(const geometry::TriangleMesh& m, const RasterFrame& f, double lo,
                                 double hi, double spacing, double step) {
  return sliceSurface(m, f, lo, hi, spacing, step, [](const Eigen::Vector3d&) { return true; });
}

TEST(RasterFrame, AutoTakesTheLongAxisAndAGivenDirectionIsProjected) {
  std::vector<Eigen::Vector3d> p, n;
  for (double x = 0; x <= 2.0; x += 0.1) {
    for (double y = 0; y <= 0.5; y += 0.1) {
      p.emplace_back(x, y, 0.0);
      n.emplace_back(0, 0, 1);
    }
  }
  const RasterFrame a = rasterFrame(p, n, std::nullopt);
  EXPECT_NEAR(std::abs(a.direction.x()), 1.0, 1e-9);
  EXPECT_NEAR(a.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(a.across.dot(a.direction), 0.0, 1e-12);
  const RasterFrame b = rasterFrame(p, n, Eigen::Vector3d(0.0, 1.0, 1.0));
  EXPECT_NEAR(b.direction.y(), 1.0, 1e-9);
  EXPECT_THROW(rasterFrame(p, n, Eigen::Vector3d(0, 0, 2)), InvalidArgument);
  EXPECT_THROW(rasterFrame({}, {}, std::nullopt), InvalidArgument);
}

TEST(SliceSurface, LinesAreSpacedCentredAndSpanTheRectangle) {
  const auto rect = rectangle(1.0, 0.5);
  RasterFrame f;  // lines along x, planes across y
  const auto lines = sliceAll(rect, f, 0.0, 0.5, 0.16, 0.02);
  // ceil(0.5 / 0.16) = 4 lines, centred: y = 0.01, 0.17, 0.33, 0.49.
  ASSERT_EQ(lines.size(), 4U);
  const double ys[] = {0.01, 0.17, 0.33, 0.49};
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(lines[j].index, static_cast<int>(j));
    ASSERT_GE(lines[j].p.size(), 50U);
    EXPECT_NEAR(lines[j].p.front().x(), 0.0, 1e-9);
    EXPECT_NEAR(lines[j].p.back().x(), 1.0, 1e-9);
    for (std::size_t i = 0; i < lines[j].p.size(); ++i) {
      EXPECT_NEAR(lines[j].p[i].y(), ys[j], 1e-9);
      EXPECT_NEAR(lines[j].n[i].z(), 1.0, 1e-12);
      if (i > 0) {
        EXPECT_LE((lines[j].p[i] - lines[j].p[i - 1]).norm(), 0.02 + 1e-9);
      }
    }
  }
  // A region test cuts lines: the middle fifth of x left out splits every line in two.
  const auto cut = sliceSurface(rect, f, 0.0, 0.5, 0.16, 0.02, [](const Eigen::Vector3d& p) {
    return p.x() < 0.4 || p.x() > 0.6;
  });
  EXPECT_EQ(cut.size(), 8U);
  // A surface facing away is not cut.
  RasterFrame down = f;
  down.normal = -f.normal;
  EXPECT_TRUE(sliceAll(rect, down, 0.0, 0.5, 0.16, 0.02).empty());
}

// A hand-made raster on a rectangle: the swept metric of the sliced lines equals the analytic
// covered and overlap areas within 1 %.
TEST(SliceSurface, SweptAreaOfTheRasterIsAnalytic) {
  const auto rect = rectangle(1.0, 0.5);
  const double width = 0.2;
  const double spacing = width * (1.0 - 0.2);
  const auto lines = sliceAll(rect, RasterFrame{}, 0.0, 0.5, spacing, width / 10.0);
  std::vector<FootprintPass> passes;
  double length = 0.0;
  for (const auto& l : lines) {
    passes.push_back(l.p);
    for (std::size_t i = 1; i < l.p.size(); ++i) length += (l.p[i] - l.p[i - 1]).norm();
  }
  FootprintSettings fs;
  fs.width = width;
  fs.max_normal_offset = 0.05;
  const auto s = sweptCoverage(surfaceCells(rect, 0.004), passes, fs);
  // Lines at 0.01, 0.17, 0.33, 0.49, each 0.2 wide: the whole rectangle, and 3 seams of
  // 0.04 x 1.0 reached twice.
  EXPECT_NEAR(s.covered_area_m2, 0.5, 0.01 * 0.5);
  EXPECT_NEAR(s.overlap_area_m2, 3 * 0.04 * 1.0, 0.01 * 0.12);
  EXPECT_NEAR(length, 4.0, 1e-9);  // ceil(area / spacing / length) lines of 1 m
}

TEST(OrderSegments, ParallelLinesBecomeABoustrophedon) {
  std::vector<ProcessSegment> segs(4);
  for (int j = 0; j < 4; ++j) {
    ProcessSegment& seg = segs[static_cast<std::size_t>(j)];
    seg.line = j;
    for (int i = 0; i <= 10; ++i) {
      seg.focus.emplace_back(0.1 * i, 0.2 * j, 0);
      seg.waypoints.push_back(Eigen::VectorXd::Constant(3, 0.1 * i));
      seg.tool_poses.push_back(Eigen::Isometry3d(Eigen::Translation3d(seg.focus.back())));
    }
  }
  // Shuffled, the middle ones reversed.
  std::swap(segs[0], segs[2]);
  segs[1].reverse();
  const auto order = orderSegments(segs, Eigen::Vector3d(-0.5, 0.0, 0.0));
  ASSERT_EQ(order.size(), 4U);
  double joins = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(order[k].line, static_cast<int>(k));
    if (k > 0) joins += (order[k].focus.front() - order[k - 1].focus.back()).norm();
  }
  EXPECT_NEAR(joins, 3 * 0.2, 1e-9);
  EXPECT_TRUE(orderSegments({}, Eigen::Vector3d::Zero()).empty());
}

// The conveyor scenario's belt A, the humanoid 0.8 m south of its axis facing it (as
// guard_sampler_test), 1 cm clearance; raster lines on a 0.4 x 0.2 m patch of the belt top.
struct BeltRaster {
  BeltRaster() : ctx(testing::beltContext(robot, 3)) {
    settings.width = 0.1;
    settings.overlap = 0.2;
    settings.max_joint_step = 0.2;
    settings.check_step = 0.01;
    surface = rectangle(0.4, 0.2, -0.2, -0.3, 0.801);
    lines = sliceAll(surface, RasterFrame{}, -0.3, -0.1, settings.spacing(), settings.step());
  }
  std::shared_ptr<const robot::RobotModel> robot;
  PlacementContext ctx;
  RasterSettings settings;
  geometry::TriangleMesh surface;
  std::vector<RasterLine> lines;
};

TEST(FollowLine, EveryDenseSampleIsValidAtTheStandoffOnTheNormal) {
  const BeltRaster scene;
  ASSERT_EQ(scene.lines.size(), 3U);
  const robot::RobotModel& model = *scene.robot;
  const constraints::StateValidator& validator = *scene.ctx.validator;
  constraints::ValidatorData vd(validator);
  robot::RobotData data(model);
  const robot::JointSpace space(model, false);
  double line_length = 0.0;
  double followed = 0.0;
  double unfollowed = 0.0;
  int splits = 0;
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    const RasterLine& line = scene.lines[i];
    for (std::size_t k = 1; k < line.p.size(); ++k)
      line_length += (line.p[k] - line.p[k - 1]).norm();
    const auto segs = followLine(scene.ctx, line, scene.settings, 100 + i, unfollowed, splits);
    for (const auto& seg : segs) {
      ASSERT_GE(seg.waypoints.size(), 2U);
      ASSERT_EQ(seg.tool_poses.size(), seg.waypoints.size());
      ASSERT_EQ(seg.focus.size(), seg.waypoints.size());
      double length = 0.0;
      for (std::size_t w = 0; w < seg.waypoints.size(); ++w) {
        const Eigen::VectorXd& q = seg.waypoints[w];
        // Independent: the tool frame from FK, measured against the plane of the belt top.
        robot::toolForwardKinematics(model, data, q);
        const Eigen::Isometry3d X_WT = scene.ctx.X_WB * data.X_BT;
        EXPECT_TRUE(X_WT.isApprox(seg.tool_poses[w], 1e-9));
        const Eigen::Vector3d axis = X_WT.linear() * model.tool().axis_T;
        const double height = X_WT.translation().z() - 0.801;
        EXPECT_NEAR(height, 0.05, 0.005) << "line " << i << " sample " << w;
        const double angle = std::acos(std::clamp(axis.dot(-Eigen::Vector3d::UnitZ()), -1.0, 1.0));
        EXPECT_LE(angle, scene.ctx.task.normal_tolerance + 1e-6);
        // The focus on the line (within the standoff's tilt) and on the surface (within 10 %).
        const Eigen::Vector3d f = X_WT.translation() + 0.05 * axis;
        EXPECT_NEAR(f.y(), line.p.front().y(), 0.05 * std::sin(angle) + 1e-3);
        EXPECT_NEAR(f.z(), 0.801, 0.005);
        if (w == 0) continue;
        length += (seg.focus[w] - seg.focus[w - 1]).norm();
        // Bounded joint steps, and every state between two samples valid (own dense check).
        const Eigen::VectorXd& prev = seg.waypoints[w - 1];
        const Eigen::VectorXd d = q - prev;
        EXPECT_LE(d.cwiseAbs().maxCoeff(), scene.settings.max_joint_step + 1e-12);
        const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / 0.005)));
        for (int s = 0; s <= n; ++s) {
          const Eigen::VectorXd x = prev + d * (static_cast<double>(s) / n);
          EXPECT_EQ(validator.check(vd, x, scene.ctx.X_WB), constraints::Validity::kValid);
        }
      }
      EXPECT_NEAR(seg.length_m, length, 1e-9);
      followed += seg.length_m;
    }
  }
  // Nothing is silently lost: what is not followed is counted.
  EXPECT_GT(followed, 0.5 * line_length);
  EXPECT_NEAR(followed + unfollowed, line_length, 0.05 * line_length);
}

TEST(ConnectSegments, TransitionsJoinTheSegmentsFromAndToTransport) {
  const BeltRaster scene;
  RasterPlan plan;
  double unfollowed = 0.0;
  int splits = 0;
  std::vector<ProcessSegment> segs;
  for (std::size_t i = 0; i < 3; ++i) {
    for (auto& s :
         followLine(scene.ctx, scene.lines[i], scene.settings, 7 + i, unfollowed, splits)) {
      segs.push_back(std::move(s));
    }
  }
  ASSERT_FALSE(segs.empty());
  const std::size_t n = segs.size();
  plan.segments = orderSegments(std::move(segs), Eigen::Vector3d::Zero());
  BiRrtEdgeSettings es;
  es.time_limit = 5.0;
  const BiRrtEdgeSolver edges(es);
  connectSegments(scene.ctx, edges, plan, false);
  ASSERT_EQ(plan.segments.size() + static_cast<std::size_t>(plan.unconnected), n);
  ASSERT_EQ(plan.transitions.size(), plan.segments.size() + 1);
  const Eigen::VectorXd& transport = scene.robot->transport();
  EXPECT_TRUE(plan.transitions.front().path.waypoints.front().isApprox(transport));
  EXPECT_TRUE(plan.transitions.back().path.waypoints.back().isApprox(transport));
  EXPECT_EQ(plan.transitions.front().from, -1);
  EXPECT_EQ(plan.transitions.back().to, -1);
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    EXPECT_TRUE(plan.transitions[k].path.ok);
    EXPECT_TRUE(
        plan.transitions[k].path.waypoints.back().isApprox(plan.segments[k].waypoints.front()));
    EXPECT_TRUE(
        plan.transitions[k + 1].path.waypoints.front().isApprox(plan.segments[k].waypoints.back()));
  }
  EXPECT_GT(plan.process_length_m, 0.0);
}

}  // namespace
}  // namespace placecover::coverage
