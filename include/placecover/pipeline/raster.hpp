#pragma once
/// @file
/// The raster step of `task.process: raster` (issue 25, parts 2-4): after the plan, each partial
/// solution's share of the target surface cut into raster lines, followed, ordered and joined
/// (coverage/raster.hpp) into PartialSolution::raster. Mode points never runs it.

#include <optional>
#include <string>

#include "placecover/coverage/coverage_planner.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/problem.hpp"

namespace placecover::pipeline {

/// The raster line direction of @p process (`task.raster_direction`): unset or [auto] is auto
/// (nullopt); three finite numbers, not all zero, the direction. @p problem gets what is wrong
/// with another value ("" when the value is fine).
std::optional<Eigen::Vector3d> rasterDirection(const ProcessConfig& process,
                                               std::string* problem = nullptr);

/// The footprint width (m) of the swept figures and of the raster: task.process_width, else the
/// robot config's tool.width, else 2 x coverage_radius.
double footprintWidth(const robot::RobotModel& robot, const PlannerConfig& config);

/// Plans the rasters of every partial solution of @p solution (task.process raster; nothing
/// otherwise). Each target point belongs to the first partial solution covering it, each cell of
/// the prepared surface to the owner of its nearest target point; a partial solution's region is
/// its cells. The lines are spaced width (1 - overlap), sampled every width / 10, followed from
/// the partial's base pose with task.max_joint_step and algorithm.edge_check_step, ordered
/// (nearest neighbour + 2-opt over segment ends) and joined by @p planners.edges; partial
/// solutions are planned in parallel, each from its own seeds (the same at any thread count).
/// @throws InvalidArgument when the problem has no target surface
void rasterSolution(placement::Solution& solution, const PreparedProblem& prepared,
                    const PlannerConfig& config, const coverage::CoveragePlanners& planners);

}  // namespace placecover::pipeline
