// `placecover plan SCENARIO.yaml [--seed N] [--threads N] [--out DIR]`.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "messages.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/io/solution_json.hpp"
#include "placecover/pipeline/diagnose.hpp"
#include "plan_list.hpp"
#include "signals.hpp"
#include "thread_limit.hpp"

namespace placecover::app {

namespace {
struct PlanOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  int threads = 0;
  std::string out;
  std::string mode;
  bool bound = false;
  bool list = false;
};

void printSummary(const io::PreparedScenario& p, const placement::Solution& sol) {
  std::printf("\n%-22s %8s %8s %12s %10s\n", "partial solution", "points", "guards", "path [m]",
              "time [s]");
  for (std::size_t k = 0; k < sol.partials.size(); ++k) {
    const auto& part = sol.partials[k];
    std::printf("#%-21zu %8zu %8zu %12.2f %10.2f\n", k + 1, part.plan.covered.size(),
                part.plan.guards.size(), part.plan.path_length_m,
                part.plan.guard_seconds + part.plan.trajectory_seconds + part.plan.tsp_seconds);
  }
  std::printf("%-22s %8zu %8zu %12.2f %10.2f\n", "total", sol.covered.size(), sol.guardCount(),
              sol.pathLength(), sol.total_s);
  std::printf(
      "\ncoverage %.1f %% (%zu of %zu target points), %zu partial solutions, %zu of %zu "
      "candidate poses valid\n",
      100.0 * sol.coverage(), sol.covered.size(), sol.target_count, sol.partials.size(), p.G.size(),
      p.candidates_total);
  std::printf(
      "runtime [s]: reachability %.3f, verification %.3f, guard sampling %.3f, trajectory "
      "planning %.3f, TSP %.4f, map %.2f (%s)\n",
      sol.reachability_s, sol.selection.verification_s, sol.guard_sampling_s,
      sol.trajectory_planning_s, sol.tsp_s, p.map_seconds, pipeline::toString(p.map_origin));
  const auto& sel = sol.selection;
  if (sel.verified) {
    char cover[96];
    if (sel.pairs_coverable == 0) {
      std::snprintf(cover, sizeof(cover), "no coverable point");
    } else if (sel.ilp_placements < 0) {
      std::snprintf(cover, sizeof(cover), "greedy cover %d, no ILP", sel.greedy_placements);
    } else {
      std::snprintf(cover, sizeof(cover), "greedy cover %d, ILP %d (bound %d, %s)",
                    sel.greedy_placements, sel.ilp_placements, sel.ilp_lower_bound,
                    sel.ilp_status.empty() ? "-" : sel.ilp_status.c_str());
    }
    std::printf(
        "selection: relation %s, selector %s, improve %s; %zu of %zu bound pairs checked on %zu "
        "poses; %s, %d redundant dropped\n",
        sel.relation.c_str(), sel.selector.c_str(), sel.improve.c_str(), sel.pairs_checked,
        sel.bound_pairs, sel.poses_touched, cover, sel.pruned_placements);
  }
  if (sol.covered.empty() && !sol.interrupted) {
    std::printf("no target point covered: %s\n",
                pipeline::noCoverageReason(p, p.config, sol, io::solidTargets(p.scenario)).c_str());
  }
}
}  // namespace

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<PlanOptions>();
  auto* cmd = app.add_subcommand("plan", "plan base placements and coverage trajectories");
  cmd->add_option("SCENARIO", opts->scenario, "scenario YAML (required unless --list)");
  cmd->add_flag("--list", opts->list,
                "list the registered strategies and every setting, then exit");
  cmd->add_option("--seed", opts->seed, "random seed (default: the scenario's)")->check(kSeedCheck);
  cmd->add_option("--threads", opts->threads, "worker threads (0: all cores)")
      ->check(kThreadsCheck);
  cmd->add_option("--mode", opts->mode,
                  "paper | best: override algorithm.mode (and reset selector, relation and "
                  "pruning to that mode's defaults)")
      ->check(CLI::IsMember({"paper", "best"}));
  cmd->add_flag("--bound", opts->bound,
                "also compute the set-cover optimum of the verified relation (as `placecover "
                "bound`, cached) and store it in solution.json");
  cmd->add_option("--out", opts->out, "output folder (default: out/<scenario name>)");
  cmd->callback([opts, &exit_code] {
    if (opts->list) {
      std::fputs(planListing().c_str(), stdout);
      exit_code = kExitOk;
      return;
    }
    if (opts->scenario.empty()) throw CLI::RequiredError("SCENARIO");
    const auto limit = limitThreads(opts->threads);
    io::Scenario scenario = io::loadScenario(opts->scenario);
    if (!opts->mode.empty()) pipeline::applyMode(scenario.config, opts->mode, scenario.given);
    const std::string out = opts->out.empty() ? "out/" + safeFolderName(scenario.name) : opts->out;
    const auto file = std::filesystem::path(out) / "solution.json";
    checkReplaceable(file);  // before the work, not after it
    const std::uint64_t seed = opts->seed.value_or(scenario.config.seed);
    const io::PreparedScenario prepared =
        io::prepareScenario(std::move(scenario), seed, statusLine);
    // From here on a signal keeps the work done (before, there is none: the default action).
    std::optional<StopOnSignal> stop(std::in_place);
    statusLine(std::to_string(prepared.targets->size()) + " target points, " +
               std::to_string(prepared.G.size()) + " valid candidate poses");
    placement::CombinedProgress progress = [](const placement::Solution& s) {
      char line[96];
      std::snprintf(line, sizeof(line), "placement %zu: coverage %.1f %% after %.1f s",
                    s.partials.size(), 100.0 * s.coverage(), s.total_s);
      progressLine(line);
    };
    progress.should_stop = StopOnSignal::check();
    placement::Solution sol = pipeline::plan(prepared, prepared.config, progress);
    endProgress();
    if (StopOnSignal::requested()) sol.interrupted = true;
    nlohmann::json doc = io::solutionToJson(prepared, sol);
    std::optional<pipeline::BoundResult> bound;
    if (opts->bound && !sol.interrupted) {
      bound = pipeline::computeBound(prepared, prepared.config, {}, statusLine);
      doc["bound"] = io::boundSummaryJson(*bound);
    }
    io::writeJson(file, doc);
    stop.reset();  // the work is kept: a signal now ends the process at once
    printSummary(prepared, sol);
    if (bound) {
      const auto& c = bound->full.cover;
      std::printf("placements: %zu (%s %zu, lower bound %d, %zu coverable points)\n",
                  sol.partials.size(),
                  c.status == placement::SetCoverStatus::kOptimal ? "optimum" : "best known",
                  c.chosen.size(), c.lower_bound, bound->coverable_points);
    }
    std::printf("wrote %s\n", file.string().c_str());
    if (StopOnSignal::requested()) {
      std::fflush(stdout);
      char kept[96];
      std::snprintf(kept, sizeof(kept), "kept %zu partial solutions (coverage %.1f %%) in ",
                    sol.partials.size(), 100.0 * sol.coverage());
      statusLine("placecover: " + StopOnSignal::note() + ": " + kept + file.string());
      exit_code = StopOnSignal::exitCode();
      return;
    }
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
