#pragma once
/// @file
/// Repeated seeded runs of the planner and their statistics (the paper's Table III, Figs. 7 and
/// 8): evaluate() runs the seed loop (with the bound per run on request), the metrics of one run,
/// their mean / standard deviation and the figures' data. The files they go into (runs.csv,
/// summary.json, fig7.csv, fig8.csv) are io's (io/evaluation.hpp).

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "placecover/pipeline/bound.hpp"
#include "placecover/pipeline/problem.hpp"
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
  bool has_mission = false;            ///< a mission was planned (the fields below are set)
  double mission_setup_time_s = 0;     ///< Mission::setup_time_s
  double mission_travel_time_s = 0;    ///< Mission::base_travel_time_s
  double mission_arm_time_s = 0;       ///< Mission::arm_time_s
  double mission_total_time_s = 0;     ///< Mission::total_time_s
  double mission_legs_planned = 0;     ///< Mission::pairs_planned (base legs the lazy tour planned)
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
/// The mission metrics (present when every run has_mission).
const std::vector<std::pair<std::string, double RunMetrics::*>>& missionFields();
/// metricFields(), plus boundFields() when every run of @p runs has a bound, plus
/// missionFields() when every run has a mission.
std::vector<std::pair<std::string, double RunMetrics::*>> fieldsOf(
    const std::vector<RunMetrics>& runs);

/// Mean and (sample) standard deviation.
struct MeanStd {
  double mean = 0;
  double std = 0;
};
MeanStd meanStd(const std::vector<double>& values);

/// Sets the bound fields of @p m from computeBound's result for the same seed.
void addBound(RunMetrics& m, const BoundResult& bound);

/// Fig. 7: mean and std of the coverage after k = 1, 2, ... partial solutions (a run that
/// stopped earlier keeps its final coverage).
struct CoverageCurve {
  std::vector<int> k;
  std::vector<double> mean;
  std::vector<double> std;
};

/// An evaluation: its runs and their statistics.
struct Evaluation {
  std::vector<RunMetrics> runs;  ///< the finished runs, in seed order
  bool interrupted = false;      ///< stopped before every run was done
  double coverage_target = 0.967;
  /// Mean and std of every metric of fieldsOf(runs), in that order.
  std::vector<std::pair<std::string, MeanStd>> metrics;
  CoverageCurve fig7;
  /// Fig. 8: (planner time s, coverage) after every partial solution of every run.
  std::vector<std::pair<double, double>> fig8;
};

/// The statistics of @p runs (metrics, fig7, fig8).
Evaluation summarize(std::vector<RunMetrics> runs, double coverage_target = 0.967,
                     bool interrupted = false);

/// Settings of evaluate().
struct EvaluateSettings {
  int runs = 10;  ///< seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;
  double coverage_target = 0.967;  ///< of placements_at_coverage and the bound (0, 1]
  bool bound = false;              ///< also computeBound per run (cached)
};

/// One finished (or interrupted) run, as evaluate() reports it.
struct EvaluatedRun {
  int index = 0;
  const PreparedProblem& prepared;  ///< the problem of the run's seed
  const PlannerConfig& config;      ///< with the run's seed
  const placement::Solution& solution;
  const RunMetrics* metrics = nullptr;  ///< null for an interrupted run (no sample)
};

/// Callbacks of evaluate().
struct EvaluateCallbacks {
  /// After each run (also an interrupted one, which is the last).
  std::function<void(const EvaluatedRun&)> on_run;
  /// Polled by the planner (thread-safe): true stops the run in progress (marked interrupted,
  /// not a sample) and the evaluation.
  std::function<bool()> should_stop;
};

/// Runs the planner settings.runs times on @p problem, prepared as @p prepared (for any seed:
/// only the targets are drawn anew per seed), with @p config for the seeds first_seed,
/// first_seed + 1, ...; the bound per run when settings.bound; then summarize().
/// @throws InvalidArgument for runs < 1 or a coverage target outside (0, 1]; as plan()
Evaluation evaluate(const PreparedProblem& prepared, const Problem& problem,
                    const PlannerConfig& config, const EvaluateSettings& settings,
                    const EvaluateCallbacks& callbacks = {});

}  // namespace placecover::pipeline
