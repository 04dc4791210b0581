#pragma once
/// @file
/// The files of an evaluation (pipeline::evaluate): runs.csv, summary.json, fig7.csv, fig8.csv.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "placecover/io/scenario.hpp"
#include "placecover/pipeline/evaluation.hpp"

namespace placecover::io {

/// One CSV row per run, with a header line.
std::string runsCsv(const std::vector<pipeline::RunMetrics>& runs);

/// fig7.csv: partial_solutions, coverage_mean, coverage_std.
std::string fig7Csv(const pipeline::Evaluation& evaluation);

/// fig8.csv: runtime_s, coverage of every partial solution of every run.
std::string fig8Csv(const pipeline::Evaluation& evaluation);

/// summary.json: format "placecover-evaluation", mean/std of every metric, Fig. 7 and Fig. 8
/// data, the coverage target, "interrupted" (the evaluation was stopped by a signal, its runs
/// are those finished before), and @p first_solution (the relative path of one run's
/// solution.json).
nlohmann::json summaryToJson(const Scenario& scenario, const pipeline::Evaluation& evaluation,
                             const std::string& first_solution);

}  // namespace placecover::io
