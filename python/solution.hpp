#pragma once
/// @file
/// The plan's result in the Python module `placecover`: Solution, PartialSolution and Timing
/// (solution.cpp), shared with plan() (plan.cpp). docs/python.md is the user's reference.

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/config.hpp"
#include "placecover/pipeline/problem.hpp"
#include "placecover/placement/combined_planner.hpp"

namespace placecover::python {

/// A plan's result with what it was planned on (for to_json()).
struct SolutionData {
  placement::Solution sol;
  pipeline::PlannerConfig config;
  std::shared_ptr<const io::PreparedScenario> scenario;      ///< pc.plan(Scenario)
  std::shared_ptr<const pipeline::PreparedProblem> problem;  ///< pc.plan(Problem)

  const pipeline::PreparedProblem& prepared() const {
    return scenario ? static_cast<const pipeline::PreparedProblem&>(*scenario) : *problem;
  }
};

/// One partial solution of a SolutionData.
struct PartialRef {
  std::shared_ptr<const SolutionData> data;
  std::size_t index = 0;
  const placement::PartialSolution& get() const { return data->sol.partials[index]; }
};

/// solution.json of @p d: a Scenario's plan as the CLI writes it, a Problem's with `problem`
/// instead of `scenario` and `inputs`.
nlohmann::json solutionJson(const SolutionData& d);

/// Binds Solution, PartialSolution and Timing.
void bindSolution(py::module_& m);

}  // namespace placecover::python
