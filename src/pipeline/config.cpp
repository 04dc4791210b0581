#include "placecover/pipeline/config.hpp"

#include <algorithm>

#include "placecover/core/error.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::pipeline {

void applyMode(PlannerConfig& c, const std::string& mode, bool keep_clearance) {
  AlgorithmConfig& al = c.algorithm;
  if (mode != "paper" && mode != "best") {
    throw InvalidArgument("mode: expected paper or best, got '" + mode + "'");
  }
  al.mode = mode;
  const bool paper = mode == "paper";
  al.guards = "random";
  al.selector = paper ? "greedy" : "lazy";
  al.relation = paper ? (al.orientation_aware ? "map_oriented" : "map") : "verified";
  al.prune_redundant = !paper;
  al.improve = paper ? "none" : "ilp";
  al.edges = paper ? "birrt_eager" : "birrt_lazy";
  al.tour = paper ? "mst" : "exact_2opt";
  al.shortcut_cost = paper ? "joint" : "tool";
  al.prune_guards = !paper;
  if (!keep_clearance) c.task.clearance = paper ? 0.0 : kBestModeClearance;
}

namespace {
std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " | ") + n;
  return out;
}

// The value of every setting is of its type and in its range or list.
ConfigProblem checkValues(PlannerConfig& c) {
  for (const Setting& s : settingsOf(c)) {
    std::string what;
    if (const auto* str = std::get_if<std::string*>(&s.ref)) {
      const auto names = allowedNames(*s.info);
      if (!names.empty() && std::find(names.begin(), names.end(), **str) == names.end()) {
        what = "unknown name '" + **str + "' (expected " + list(names) + ")";
      }
    } else if (const auto* d = std::get_if<double*>(&s.ref)) {
      what = checkRange(*s.info, **d);
    } else if (const auto* i = std::get_if<int*>(&s.ref)) {
      what = checkRange(*s.info, **i);
    }
    if (!what.empty()) return {s.path(), what};
  }
  return {};
}

// The rules between settings.
ConfigProblem checkRules(const AlgorithmConfig& al) {
  const bool paper = al.mode == "paper";
  if (al.orientation_aware && al.relation == "map") {
    return {"algorithm.relation", "contradicts orientation_aware"};
  }
  if (paper && (al.selector != "greedy" || al.relation == "verified")) {
    return {"algorithm.mode", "paper uses selector greedy with relation map or map_oriented"};
  }
  if (al.selector != "greedy" && al.relation != "verified") {
    return {"algorithm.selector", al.selector + " needs relation verified, got " + al.relation};
  }
  if (al.improve != "none" && al.relation != "verified") {
    return {"algorithm.improve", al.improve + " needs relation verified, got " + al.relation};
  }
  if (paper && al.shortcut_cost != "joint") {
    return {"algorithm.shortcut_cost", "mode paper shortcuts by joint-space length (joint)"};
  }
  if (paper &&
      (al.edges != "birrt_eager" || al.tour != "mst" || al.prune_guards || al.guards != "random")) {
    return {"algorithm.mode",
            "paper uses guards random, edges birrt_eager, tour mst and no guard "
            "pruning"};
  }
  if (paper && al.prune_redundant) {
    return {"algorithm.prune_redundant", "mode paper does not prune"};
  }
  return {};
}
}  // namespace

ConfigProblem checkConfig(const PlannerConfig& config) {
  PlannerConfig copy = config;  // settingsOf() binds mutable references
  ConfigProblem p = checkValues(copy);
  if (p.key.empty()) p = checkRules(config.algorithm);
  return p;
}

void validateConfig(const PlannerConfig& config) {
  const ConfigProblem p = checkConfig(config);
  if (!p.key.empty()) throw InvalidArgument(p.key + ": " + p.what);
}

}  // namespace placecover::pipeline
