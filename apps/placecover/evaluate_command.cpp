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

void printTable(const pipeline::Evaluation& evaluation) {
  std::printf("\n%-32s %14s %14s\n", "metric", "mean", "std");
  for (const auto& [name, ms] : evaluation.metrics) {
    std::printf("%-32s %14.4f %14.4f\n", name.c_str(), ms.mean, ms.std);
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
    const io::PreparedScenario base = io::prepareScenario(scenario, first);
    // From here on a signal keeps the runs done (before, there are none: the default action).
    std::optional<StopOnSignal> stop(std::in_place);
    pipeline::EvaluateSettings es;
    es.runs = opts->runs;
    es.first_seed = first;
    es.coverage_target = opts->coverage;
    es.bound = opts->bound;
    pipeline::EvaluateCallbacks callbacks;
    callbacks.should_stop = StopOnSignal::check();
    callbacks.on_run = [&](const pipeline::EvaluatedRun& run) {
      if (run.index == 0) {
        io::PreparedScenario first_run = base;
        static_cast<pipeline::PreparedProblem&>(first_run) = run.prepared;
        first_run.config = run.config;
        io::writeJson(out / "run_000" / "solution.json",
                      io::solutionToJson(first_run, run.solution));
      }
      if (!run.metrics) return;
      std::string bound;
      if (opts->bound) {
        bound = ", optimum " + std::to_string(static_cast<int>(run.metrics->bound_placements)) +
                " (lower bound " + std::to_string(static_cast<int>(run.metrics->bound_lower)) + ")";
      }
      char line[192];
      std::snprintf(line, sizeof(line),
                    "run %d/%d (seed %llu): %zu partial solutions%s, coverage %.1f %%, %.1f s",
                    run.index + 1, opts->runs, static_cast<unsigned long long>(run.config.seed),
                    run.solution.partials.size(), bound.c_str(), 100.0 * run.solution.coverage(),
                    run.solution.total_s);
      statusLine(line);
    };
    const pipeline::Evaluation evaluation =
        pipeline::evaluate(base, base.problem, base.config, es, callbacks);
    const nlohmann::json summary = io::summaryToJson(scenario, evaluation, "run_000/solution.json");
    writeFileAtomic(out / "runs.csv", io::runsCsv(evaluation.runs));
    writeFileAtomic(out / "fig7.csv", io::fig7Csv(evaluation));
    writeFileAtomic(out / "fig8.csv", io::fig8Csv(evaluation));
    io::writeJson(out / "summary.json", summary);
    stop.reset();  // the runs are kept: a signal now ends the process at once
    printTable(evaluation);
    std::printf("wrote %s/{summary.json,runs.csv,fig7.csv,fig8.csv,run_000/solution.json}\n",
                out.string().c_str());
    if (StopOnSignal::requested()) {
      std::fflush(stdout);
      statusLine("placecover: " + StopOnSignal::note() + ": kept " +
                 std::to_string(evaluation.runs.size()) + " of " + std::to_string(opts->runs) +
                 " runs in " + (out / "summary.json").string());
      exit_code = StopOnSignal::exitCode();
      return;
    }
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
