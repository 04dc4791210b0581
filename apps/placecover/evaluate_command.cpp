// `placecover evaluate SCENARIO.yaml --runs N [--seed S] [--threads N] [--out DIR]`.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "messages.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/evaluation.hpp"
#include "placecover/io/solution_json.hpp"
#include "signals.hpp"
#include "thread_limit.hpp"

namespace placecover::app {

namespace {
struct EvaluateOptions {
  std::string scenario;
  int runs = 10;
  std::optional<std::uint64_t> seed;
  int threads = 0;
  std::string out;
  std::string mode;
  double coverage = 0.967;
  bool bound = false;
};

std::string figureCsv(const nlohmann::json& summary) {
  std::string out = "partial_solutions,coverage_mean,coverage_std\n";
  const auto& f = summary["fig7"];
  char buf[96];
  for (std::size_t i = 0; i < f["k"].size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%d,%.6f,%.6f\n", f["k"][i].get<int>(),
                  f["mean"][i].get<double>(), f["std"][i].get<double>());
    out += buf;
  }
  return out;
}

std::string fig8Csv(const nlohmann::json& summary) {
  std::string out = "runtime_s,coverage\n";
  char buf[64];
  for (const auto& p : summary["fig8"]["points"]) {
    std::snprintf(buf, sizeof(buf), "%.6f,%.6f\n", p[0].get<double>(), p[1].get<double>());
    out += buf;
  }
  return out;
}

void printTable(const nlohmann::json& summary, const std::vector<io::RunMetrics>& runs) {
  std::printf("\n%-32s %14s %14s\n", "metric", "mean", "std");
  for (const auto& field : io::fieldsOf(runs)) {
    const auto& ms = summary["metrics"][field.first];
    std::printf("%-32s %14.4f %14.4f\n", field.first.c_str(), ms["mean"].get<double>(),
                ms["std"].get<double>());
  }
}
}  // namespace

void addEvaluateCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<EvaluateOptions>();
  auto* cmd = app.add_subcommand("evaluate", "run the planner N times with seeds S, S+1, ...");
  cmd->add_option("SCENARIO", opts->scenario, "scenario YAML")->required();
  cmd->add_option("--runs", opts->runs, "number of runs (>= 1)")->check(kRunsCheck);
  cmd->add_option("--seed", opts->seed, "first seed (default: the scenario's)")->check(kSeedCheck);
  cmd->add_option("--threads", opts->threads, "worker threads (0: all cores)")
      ->check(kThreadsCheck);
  cmd->add_option("--mode", opts->mode,
                  "paper | best: override algorithm.mode (and reset selector, relation and "
                  "pruning to that mode's defaults)")
      ->check(CLI::IsMember({"paper", "best"}));
  cmd->add_option("--coverage", opts->coverage,
                  "coverage target of placements_at_coverage and the bound, in (0, 1]")
      ->check(kCoverageCheck);
  cmd->add_flag("--bound", opts->bound,
                "also compute the set-cover optimum per run (placecover bound; cached)");
  cmd->add_option("--out", opts->out, "output folder (default: out/<scenario name>-eval)");
  cmd->callback([opts, &exit_code] {
    const auto limit = limitThreads(opts->threads);
    io::Scenario scenario = io::loadScenario(opts->scenario);
    if (!opts->mode.empty()) pipeline::applyMode(scenario.config, opts->mode, scenario.given);
    const std::filesystem::path out =
        opts->out.empty() ? "out/" + safeFolderName(scenario.name) + "-eval" : opts->out;
    for (const char* name : {"summary.json", "runs.csv", "fig7.csv", "fig8.csv"}) {
      checkReplaceable(out / name);  // before the work, not after it
    }
    checkReplaceable(out / "run_000" / "solution.json");
    const std::uint64_t first = opts->seed.value_or(scenario.config.seed);
    const auto planners = io::paperPlanners(scenario);
    const io::PreparedScenario base = io::prepareScenario(scenario, first);
    // From here on a signal keeps the runs done (before, there are none: the default action).
    std::optional<StopOnSignal> stop(std::in_place);
    placement::CombinedProgress progress;
    progress.should_stop = StopOnSignal::check();
    std::vector<io::RunMetrics> runs;
    for (int i = 0; i < opts->runs; ++i) {
      const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
      const io::PreparedScenario prepared = io::reseedScenario(base, seed);
      placement::Solution sol = io::runPlanner(prepared, planners, progress);
      if (StopOnSignal::requested()) sol.interrupted = true;
      if (i == 0) {
        io::writeJson(out / "run_000" / "solution.json", io::solutionToJson(prepared, sol));
      }
      if (sol.interrupted) break;  // an unfinished run is no sample of the statistics
      runs.push_back(io::runMetrics(sol, seed, opts->coverage));
      if (opts->bound) {
        io::BoundSettings bs;
        bs.coverage = opts->coverage;
        io::addBound(runs.back(), io::computeBound(prepared, bs));
      }
      std::string bound;
      if (opts->bound) {
        bound = ", optimum " + std::to_string(static_cast<int>(runs.back().bound_placements)) +
                " (lower bound " + std::to_string(static_cast<int>(runs.back().bound_lower)) + ")";
      }
      char line[192];
      std::snprintf(line, sizeof(line),
                    "run %d/%d (seed %llu): %zu partial solutions%s, coverage %.1f %%, %.1f s",
                    i + 1, opts->runs, static_cast<unsigned long long>(seed), sol.partials.size(),
                    bound.c_str(), 100.0 * sol.coverage(), sol.total_s);
      statusLine(line);
    }
    const bool interrupted = StopOnSignal::requested();
    const nlohmann::json summary =
        io::summaryToJson(scenario, runs, "run_000/solution.json", opts->coverage, interrupted);
    writeFileAtomic(out / "runs.csv", io::runsCsv(runs));
    writeFileAtomic(out / "fig7.csv", figureCsv(summary));
    writeFileAtomic(out / "fig8.csv", fig8Csv(summary));
    io::writeJson(out / "summary.json", summary);
    stop.reset();  // the runs are kept: a signal now ends the process at once
    printTable(summary, runs);
    std::printf("wrote %s/{summary.json,runs.csv,fig7.csv,fig8.csv,run_000/solution.json}\n",
                out.string().c_str());
    if (StopOnSignal::requested()) {
      std::fflush(stdout);
      statusLine("placecover: " + StopOnSignal::note() + ": kept " + std::to_string(runs.size()) +
                 " of " + std::to_string(opts->runs) + " runs in " +
                 (out / "summary.json").string());
      exit_code = StopOnSignal::exitCode();
      return;
    }
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
