#pragma once
/// @file
/// Statistics of repeated seeded runs of the planner (the paper's Table III, Figs. 7 and 8):
/// the metrics of one run and their mean / standard deviation. The files they go into (runs.csv,
/// summary.json) are io's (io/evaluation.hpp).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "placecover/placement/combined_planner.hpp"

namespace placecover::pipeline {

/// The metrics of one run.
struct RunMetrics {
  std::uint64_t seed = 0;
  double partial_solutions = 0;
  double guards = 0;
  double path_length_m = 0;
  double coverage = 0;  ///< 0..1
  double covered_points = 0;
  double runtime_total_s = 0;
  double runtime_reachability_s = 0;
  double runtime_guard_sampling_s = 0;
  double runtime_trajectory_planning_s = 0;
  double runtime_tsp_s = 0;
  double runtime_verification_s = 0;  ///< verified relation's pair checks (mode best)
  /// Partial solutions until the coverage reached the evaluation's coverage target (e.g. the
  /// paper's 96.7 %); the run's count when it never did.
  double placements_at_coverage = 0;
  double edges_planned = 0;      ///< BiRRT edges planned, all partial solutions
  double edges_all_pairs = 0;    ///< edges an all-pairs guard graph would plan
  double pairs_checked = 0;      ///< verified pose x point pairs (mode best)
  bool has_bound = false;        ///< the fields below are set (evaluate --bound)
  double bound_placements = 0;   ///< fewest placements found by CBC for every coverable point
  double bound_lower = 0;        ///< CBC's lower bound for that (== bound_placements if optimal)
  double bound_at_coverage = 0;  ///< fewest placements found for the coverage target
  double bound_gap = 0;          ///< partial_solutions - bound_lower
  double bound_coverable_points = 0;
  std::vector<double> coverage_after;  ///< coverage after partial solution k (k = 1, 2, ...)
  std::vector<double> elapsed_after;   ///< planner time (s) after partial solution k
};

/// Metrics of @p sol; @p coverage_target (fraction of the target points) sets
/// placements_at_coverage.
RunMetrics runMetrics(const placement::Solution& sol, std::uint64_t seed,
                      double coverage_target = 0.967);

/// Names and accessors of the scalar metrics, in CSV / table order.
const std::vector<std::pair<std::string, double RunMetrics::*>>& metricFields();
/// The bound metrics (present when every run has_bound).
const std::vector<std::pair<std::string, double RunMetrics::*>>& boundFields();
/// metricFields(), plus boundFields() when every run of @p runs has a bound.
std::vector<std::pair<std::string, double RunMetrics::*>> fieldsOf(
    const std::vector<RunMetrics>& runs);

/// Mean and (sample) standard deviation.
struct MeanStd {
  double mean = 0;
  double std = 0;
};
MeanStd meanStd(const std::vector<double>& values);

}  // namespace placecover::pipeline
