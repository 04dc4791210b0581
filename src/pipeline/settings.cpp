#include "placecover/pipeline/settings.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "placecover/core/limits.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/reachability/direction_set.hpp"

namespace placecover::pipeline {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Rows in the order of settingsOf(); the members are bound there.
constexpr SettingInfo num(std::string_view section, std::string_view key, std::string_view unit,
                          std::string_view doc, double min, double max, bool min_open = false,
                          bool max_open = false) {
  return {section, key, unit, doc, min, max, min_open, max_open, "", false};
}
// A count or step whose range is an input limit (docs/limits.md).
constexpr SettingInfo limited(std::string_view section, std::string_view key, std::string_view unit,
                              std::string_view doc, double min, double max) {
  return {section, key, unit, doc, min, max, false, false, "", true};
}
constexpr SettingInfo flag(std::string_view section, std::string_view key, std::string_view doc) {
  return {section, key, "", doc, -kInf, kInf, false, false, "", false};
}
constexpr SettingInfo names(std::string_view section, std::string_view key, std::string_view doc) {
  return {section, key, "", doc, -kInf, kInf, false, false, "", false};
}
// A row the verified relation depends on (SettingInfo::verification).
constexpr SettingInfo verification(SettingInfo row) {
  row.verification = true;
  return row;
}
constexpr SettingInfo name(std::string_view key, std::string_view doc, std::string_view choices) {
  return {"algorithm", key, "", doc, -kInf, kInf, false, false, choices, false};
}

const SettingInfo kRows[] = {
    num("", "seed", "", "run seed: target points and every random choice", 0, kInf),
    num("task", "coverage_radius", "m", "delta: a point is covered when the tool focus is closer",
        0, kInf, true),
    num("task", "normal_tolerance", "rad", "tool axis vs. the inward surface normal", 0,
        std::numbers::pi, true),
    num("task", "standoff", "m", "tool focus = tool origin + standoff * tool axis", 0, kInf),
    limited("task", "clearance", "m",
            "distance the robot outside the end effector keeps from the environment (mode best "
            "0.01, paper 0)",
            0, limits::kMaxClearance),
    limited("task", "tool_clearance", "m", "distance the end effector keeps from the environment",
            0, limits::kMaxClearance),
    names("task", "clearance_exempt_links",
          "the end effector: links exempt from clearance (unset: the tool link's rigid body)"),
    name("mode", "paper (the published method bit for bit) | best", "paper|best"),
    limited("algorithm", "target_points", "", "|T|: points sampled on the target surfaces", 1,
            limits::kMaxTargetPoints),
    num("algorithm", "lambda", "", "reachability-map quality threshold", 0, 1, false, true),
    flag("algorithm", "orientation_aware",
         "the map relation queries with the tool facing the surface"),
    name("guards", "guard sampler", "guards"),
    limited("algorithm", "n_guards", "", "guard candidates per sampled point", 1,
            limits::kMaxGuardsPerPoint),
    limited("algorithm", "f_max", "", "consecutive guard failures before stopping", 1,
            limits::kMaxGuardFailures),
    name("relation", "reachability relation of the placement choice", "relation"),
    name("selector", "placement selector", "selector"),
    name("improve", "step after the selector", "improve"),
    name("edges", "edge planning strategy", "edges"),
    name("tour", "tour solver", "tour"),
    name("shortcut_cost", "edge shortcuts shorten the joint or the tool path", "joint|tool"),
    flag("algorithm", "prune_guards", "drop redundant guards before planning edges"),
    num("algorithm", "edge_time_limit", "s", "BiRRT time per edge", 0, kInf, true),
    num("algorithm", "simplification_steps", "", "OMPL shortcutting effort (0: OMPL's default)", 0,
        kInf),
    num("algorithm", "edge_max_samples", "", "BiRRT samples per edge (0: time only)", 0, kInf),
    limited("algorithm", "edge_check_step", "rad|m", "dense re-validation step of edge paths",
            limits::kMinCheckStep, kInf),
    num("algorithm", "max_placements", "", "stop after this many placements (0: no limit)", 0,
        kInf),
    num("algorithm", "coverage_target", "", "stop at this fraction of the points", 0, 1, true),
    verification(num("algorithm", "reach_dilation", "",
                     "voxels added to the map's reach bound (verified)", 0, 8)),
    verification(num("algorithm", "verify_ik_attempts", "",
                     "IK attempts per verified pose x point pair", 1, 1000)),
    flag("algorithm", "prune_redundant", "drop partial solutions the others make redundant"),
    num("algorithm", "ilp_time_limit", "s", "CBC time limit of the set-cover step", 0, kInf, true),
    limited("reachability", "resolution", "m", "voxel edge of a built map", limits::kMinResolution,
            kInf),
    limited("reachability", "samples", "", "joint-space samples of a built map", 1,
            static_cast<double>(limits::kMaxSamples)),
    limited("reachability", "directions", "", "tool directions per voxel of a built map",
            reachability::kMinDirections, reachability::kMaxDirections),
    num("reachability", "seed", "", "seed of a built map", 0, kInf),
};

std::string number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}
}  // namespace

std::string Setting::path() const {
  return info->section.empty() ? std::string(info->key)
                               : std::string(info->section) + "." + std::string(info->key);
}

std::vector<Setting> settingsOf(PlannerConfig& c) {
  auto& t = c.task;
  auto& a = c.algorithm;
  auto& m = c.map;
  const SettingRef refs[] = {
      &c.seed,
      &t.coverage_radius,
      &t.normal_tolerance,
      &t.standoff,
      &t.clearance,
      &t.tool_clearance,
      &t.clearance_exempt_links,
      &a.mode,
      &a.target_points,
      &a.lambda,
      &a.orientation_aware,
      &a.guards,
      &a.n_guards,
      &a.f_max,
      &a.relation,
      &a.selector,
      &a.improve,
      &a.edges,
      &a.tour,
      &a.shortcut_cost,
      &a.prune_guards,
      &a.edge_time_limit,
      &a.simplification_steps,
      &a.edge_max_samples,
      &a.edge_check_step,
      &a.max_placements,
      &a.coverage_target,
      &a.reach_dilation,
      &a.verify_ik_attempts,
      &a.prune_redundant,
      &a.ilp_time_limit,
      &m.resolution,
      &m.samples,
      &m.directions,
      &m.seed,
  };
  static_assert(std::size(kRows) == std::size(refs));
  std::vector<Setting> out;
  out.reserve(std::size(kRows));
  for (std::size_t i = 0; i < std::size(kRows); ++i) out.push_back({&kRows[i], refs[i]});
  return out;
}

bool affectsRelation(const SettingInfo& info) {
  return info.section.empty() || info.section == "task" || info.section == "reachability" ||
         info.verification;
}

std::vector<std::string> allowedNames(const SettingInfo& info) {
  const std::string_view c = info.choices;
  if (c.empty()) return {};
  if (c.find('|') == std::string_view::npos) return strategyNames(c);
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= c.size()) {
    const std::size_t bar = std::min(c.find('|', start), c.size());
    names.emplace_back(c.substr(start, bar - start));
    start = bar + 1;
  }
  return names;
}

std::string checkRange(const SettingInfo& info, double v) {
  const bool low = info.min_open ? !(v > info.min) : !(v >= info.min);
  const bool high = info.max_open ? !(v < info.max) : !(v <= info.max);
  if (!low && !high) return "";
  const std::string source = info.limit ? " (docs/limits.md)" : "";
  if (std::isinf(info.max)) {
    return std::string("must be ") + (info.min_open ? "> " : ">= ") + number(info.min) + source;
  }
  if (std::isinf(info.min)) {
    return std::string("must be ") + (info.max_open ? "< " : "<= ") + number(info.max) + source;
  }
  return std::string("must be in ") + (info.min_open ? "(" : "[") + number(info.min) + ", " +
         number(info.max) + (info.max_open ? ")" : "]") + source;
}

std::string valueText(const Setting& s) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) {
          return *p;
        } else if constexpr (std::is_same_v<T, bool>) {
          return *p ? "true" : "false";
        } else if constexpr (std::is_same_v<T, double>) {
          return number(*p);
        } else if constexpr (std::is_same_v<T, NameList>) {
          if (!*p) return "unset";
          std::string out = "[";
          for (const std::string& n : **p) out += (out.size() > 1 ? ", " : "") + n;
          return out + "]";
        } else {
          return std::to_string(*p);
        }
      },
      s.ref);
}

}  // namespace placecover::pipeline
