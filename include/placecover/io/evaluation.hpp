#pragma once
/// @file
/// Repeated seeded runs of the planner on one scenario and their statistics (the paper's
/// Table III, Figs. 7 and 8).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "placecover/io/scenario_run.hpp"
#include "placecover/pipeline/evaluation.hpp"

namespace placecover::io {

struct BoundResult;

using pipeline::boundFields;
using pipeline::fieldsOf;
using pipeline::meanStd;
using pipeline::MeanStd;
using pipeline::metricFields;
using pipeline::RunMetrics;
using pipeline::runMetrics;

/// Sets the bound fields of @p m from `placecover bound`'s result for the same seed.
void addBound(RunMetrics& m, const BoundResult& bound);

/// One CSV row per run, with a header line.
std::string runsCsv(const std::vector<RunMetrics>& runs);

/// summary.json: format "placecover-evaluation", mean/std of every metric, Fig. 7 (coverage after
/// k partial solutions, runs that stopped earlier keep their final coverage) and Fig. 8 data
/// (runtime, coverage after every partial solution of every run), and @p first_solution (the
/// relative path of one run's solution.json). @p interrupted: the evaluation was stopped by a
/// signal, @p runs are the runs finished before it ("interrupted": true).
nlohmann::json summaryToJson(const Scenario& scenario, const std::vector<RunMetrics>& runs,
                             const std::string& first_solution, double coverage_target = 0.967,
                             bool interrupted = false);

}  // namespace placecover::io
