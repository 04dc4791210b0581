#include "placecover/pipeline/config.hpp"

#include <algorithm>

#include "placecover/core/error.hpp"
#include "placecover/pipeline/raster.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::pipeline {

PlannerConfig::PlannerConfig() { setDefaults(*this, "best"); }

namespace {
// The value of every setting is in its range or list.
ConfigProblem checkValues(PlannerConfig& c) {
  for (const SettingRow* r : allSettings()) {
    const std::string what = checkValue(*r, r->ref(c));
    if (!what.empty()) return {std::string(r->path), what};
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
  if (paper && al.continuous_joints != "bounded") {
    return {"algorithm.continuous_joints",
            "mode paper plans continuous joints inside [-pi, pi] (bounded)"};
  }
  if (paper && al.shortcut_cost != "joint") {
    return {"algorithm.shortcut_cost", "mode paper shortcuts by joint-space length (joint)"};
  }
  if (paper && al.path_cost != "length") {
    return {"algorithm.path_cost", "mode paper tours by tool path length (length)"};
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
  PlannerConfig copy = config;  // the rows bind mutable members
  ConfigProblem p = checkValues(copy);
  if (p.key.empty()) p = checkRules(config.algorithm);
  if (p.key.empty()) {
    std::string what;
    rasterDirection(config.process, &what);
    if (!what.empty()) p = {"task.raster_direction", what};
  }
  return p;
}

void validateConfig(const PlannerConfig& config) {
  const ConfigProblem p = checkConfig(config);
  if (!p.key.empty()) throw InvalidArgument(p.key + ": " + p.what);
}

}  // namespace placecover::pipeline
