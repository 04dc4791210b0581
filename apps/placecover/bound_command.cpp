// `placecover bound SCENARIO.yaml [--seed N] [--coverage F] [--time-limit S] [--effort E]
// [--out DIR]`.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "messages.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/io/bound.hpp"
#include "placecover/io/solution_json.hpp"
#include "thread_limit.hpp"

namespace placecover::app {

namespace {
struct BoundOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> coverage;
  double time_limit = 60.0;
  int threads = 0;
  bool no_cache = false;
  std::string effort = "default";
  std::string out;
};

void printCover(const char* what, const pipeline::CoverBound& b, std::size_t coverable) {
  if (!b.feasible) {
    std::printf("%s: infeasible, only %zu points are coverable\n", what, coverable);
    return;
  }
  const auto& c = b.cover;
  if (c.status == placement::SetCoverStatus::kOptimal) {
    std::printf("%s: optimum %zu placements (greedy %d), %.2f s\n", what, c.chosen.size(),
                c.greedy_count, c.runtime_s);
  } else {
    std::printf("%s: best %zu placements, lower bound %d (gap %d; %s), greedy %d, %.2f s\n", what,
                c.chosen.size(), c.lower_bound, static_cast<int>(c.chosen.size()) - c.lower_bound,
                placement::toString(c.status), c.greedy_count, c.runtime_s);
  }
}
}  // namespace

void addBoundCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<BoundOptions>();
  auto* cmd = app.add_subcommand(
      "bound", "fewest placements that cover the verified relation (COIN-OR CBC set cover)");
  cmd->add_option("SCENARIO", opts->scenario, "scenario YAML")->required();
  cmd->add_option("--seed", opts->seed, "random seed (default: the scenario's)")->check(kSeedCheck);
  cmd->add_option("--coverage", opts->coverage,
                  "also solve for this fraction of all target points, in (0, 1]")
      ->check(kCoverageCheck);
  cmd->add_option("--time-limit", opts->time_limit, "CBC time limit per solve (s)")
      ->check(kTimeLimitCheck);
  cmd->add_option("--threads", opts->threads, "worker threads (0: all cores)")
      ->check(kThreadsCheck);
  cmd->add_option("--effort", opts->effort,
                  "default: the relation mode best plans on; exhaustive: IK with many restarts for "
                  "every pair the reach bound allows (a reference, slow)")
      ->check(CLI::IsMember({"default", "exhaustive"}));
  cmd->add_flag("--no-cache", opts->no_cache, "neither read nor write the relation cache");
  cmd->add_option("--out", opts->out, "write OUT/bound.json");
  cmd->callback([opts, &exit_code] {
    const auto limit = limitThreads(opts->threads);
    pipeline::BoundSettings bs;
    bs.coverage = opts->coverage;
    bs.time_limit_s = opts->time_limit;
    bs.use_cache = !opts->no_cache;
    bs.effort = opts->effort == "exhaustive" ? placement::VerifyEffort::kExhaustive
                                             : placement::VerifyEffort::kDefault;
    pipeline::checkBoundSettings(bs);
    io::Scenario scenario = io::loadScenario(opts->scenario);
    const auto file = std::filesystem::path(opts->out) / "bound.json";
    if (!opts->out.empty()) checkReplaceable(file);  // before the work, not after it
    const std::uint64_t seed = opts->seed.value_or(scenario.config.seed);
    const io::PreparedScenario prepared =
        io::prepareScenario(std::move(scenario), seed, statusLine);
    const pipeline::BoundResult r =
        pipeline::computeBound(prepared, prepared.config, bs, statusLine);
    std::printf(
        "verified relation: %zu poses x %zu points, %zu coverable (%.1f %%), %zu of %zu "
        "bound pairs coverable, %.2f s%s\n",
        r.candidate_poses, r.target_points, r.coverable_points,
        r.target_points == 0 ? 0.0 : 100.0 * r.coverable_points / r.target_points,
        r.pairs_coverable, r.bound_pairs, r.relation_s, r.from_cache ? " (cached)" : "");
    printCover("every coverable point", r.full, r.coverable_points);
    if (r.partial) {
      char what[64];
      std::snprintf(what, sizeof(what), "%.1f %% of the target points",
                    100.0 * r.partial->coverage);
      printCover(what, *r.partial, r.coverable_points);
    }
    if (!opts->out.empty()) {
      io::writeJson(file, io::boundToJson(prepared, r));
      std::printf("wrote %s\n", file.string().c_str());
    }
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
