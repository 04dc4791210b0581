#include "placecover/pipeline/settings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/reachability/direction_set.hpp"

namespace placecover::pipeline {

namespace {
constexpr double kUint64Max = 18446744073709551615.0;

// The settings no single strategy owns (a strategy's own rows are in its file, strategies.def:
// PLACECOVER_SETTINGS). Adding a setting: its member in config.hpp plus one row here.
constexpr SettingRow kRows[] = {
    number("seed", "", PLACECOVER_FIELD(seed), std::uint64_t{1}, closed(0, kUint64Max),
           "run seed: target points and every random choice"),
    number("task.coverage_radius", "m", PLACECOVER_FIELD(task.coverage_radius), 0.1,
           aboveUpTo(0, limits::kMaxTaskLength, true),
           "delta: a point is covered when the tool focus is closer"),
    number("task.normal_tolerance", "rad", PLACECOVER_FIELD(task.normal_tolerance), 0.35,
           aboveUpTo(0, std::numbers::pi), "tool axis vs. the inward surface normal"),
    number("task.standoff", "m", PLACECOVER_FIELD(task.standoff), 0.0,
           closed(0, limits::kMaxTaskLength, true),
           "tool focus = tool origin + standoff * tool axis"),
    number("task.clearance", "m", PLACECOVER_FIELD(task.clearance), kBestModeClearance,
           closed(0, limits::kMaxClearance, true),
           "distance the robot outside the end effector keeps from the environment")
        .perMode(0.0, ModeRule::kSetsUnlessGiven),
    number("task.tool_clearance", "m", PLACECOVER_FIELD(task.tool_clearance), 0.0,
           closed(0, limits::kMaxClearance, true),
           "distance the end effector keeps from the environment"),
    names("task.clearance_exempt_links", PLACECOVER_FIELD(task.clearance_exempt_links),
          "the end effector: links exempt from clearance (unset: the tool link's rigid body)"),
    choice("task.process", PLACECOVER_FIELD(process.kind), "points", "points|raster",
           "points (the tool stops at guards) | raster (it works along parallel passes)"),
    number("task.overlap", "", PLACECOVER_FIELD(process.overlap), 0.2, closed(0, 0.9),
           "raster: fraction of the width neighbouring passes share (spacing = width (1 - "
           "overlap))"),
    number("task.process_speed", "m/s", PLACECOVER_FIELD(process.speed), 0.1,
           aboveUpTo(0, limits::kMaxTaskLength, true),
           "raster: tool speed along the surface (process time = length / speed)"),
    number("task.process_width", "m", PLACECOVER_FIELD(process.width), 0.0,
           closed(0, limits::kMaxTaskLength, true),
           "tool footprint across a pass (0: robot config tool.width, else 2 coverage_radius)"),
    names("task.raster_direction", PLACECOVER_FIELD(process.direction),
          "raster: line direction [x, y, z] (unset or [auto]: the patch's principal axis)"),
    number("task.max_joint_step", "rad|m", PLACECOVER_FIELD(process.max_joint_step), 0.2,
           aboveUpTo(0, std::numbers::pi),
           "raster: largest joint change between two followed line samples"),
    choice("algorithm.mode", PLACECOVER_FIELD(algorithm.mode), "best", "paper|best",
           "paper (the published method bit for bit) | best")
        .perMode("paper"),
    number("algorithm.target_points", "", PLACECOVER_FIELD(algorithm.target_points), 1200,
           closed(1, limits::kMaxTargetPoints, true), "|T|: points sampled on the target surfaces"),
    number("algorithm.lambda", "", PLACECOVER_FIELD(algorithm.lambda), 0.05, fromBelow(0, 1),
           "reachability-map quality threshold"),
    flag("algorithm.orientation_aware", PLACECOVER_FIELD(algorithm.orientation_aware), false,
         "the map relation queries with the tool facing the surface"),
    choice("algorithm.guards", PLACECOVER_FIELD(algorithm.guards), "random", "guards",
           "guard sampler")
        .perMode("random"),
    choice("algorithm.relation", PLACECOVER_FIELD(algorithm.relation), "verified", "relation",
           "reachability relation of the placement choice (paper: map_oriented with "
           "orientation_aware)")
        .perMode("map"),
    choice("algorithm.selector", PLACECOVER_FIELD(algorithm.selector), "lazy", "selector",
           "placement selector")
        .perMode("greedy"),
    choice("algorithm.improve", PLACECOVER_FIELD(algorithm.improve), "ilp", "improve",
           "step after the selector")
        .perMode("none"),
    choice("algorithm.edges", PLACECOVER_FIELD(algorithm.edges), "birrt_lazy", "edges",
           "edge planning strategy")
        .perMode("birrt_eager"),
    choice("algorithm.tour", PLACECOVER_FIELD(algorithm.tour), "exact_2opt", "tour", "tour solver")
        .perMode("mst"),
    choice("algorithm.shortcut_cost", PLACECOVER_FIELD(algorithm.shortcut_cost), "tool",
           "joint|tool", "edge shortcuts shorten the joint or the tool path (path_cost length)")
        .perMode("joint"),
    choice("algorithm.path_cost", PLACECOVER_FIELD(algorithm.path_cost), "length", "length|time",
           "tours (and shortcuts) minimise the tool path length or the execution time")
        .perMode("length"),
    choice("algorithm.continuous_joints", PLACECOVER_FIELD(algorithm.continuous_joints), "wrap",
           "wrap|bounded",
           "continuous joints wrap across +-pi (SO(2), the short way) or stay in [-pi, pi]")
        .perMode("bounded")
        .verifies(),
    flag("algorithm.prune_guards", PLACECOVER_FIELD(algorithm.prune_guards), true,
         "drop redundant guards before planning edges")
        .perMode(false),
    number("algorithm.edge_check_step", "rad|m", PLACECOVER_FIELD(algorithm.edge_check_step), 0.01,
           closed(limits::kMinCheckStep, limits::kMaxCheckStep, true),
           "dense re-validation step of edge paths"),
    number("algorithm.blend_deviation", "rad|m", PLACECOVER_FIELD(algorithm.blend_deviation), 0.5,
           closed(0, 1), "largest blend deviation per joint of the timed trajectories (0: stops)")
        .perMode(0.05, ModeRule::kSetsUnlessGiven),
    choice("algorithm.guard_pass", PLACECOVER_FIELD(algorithm.guard_pass), "blend", "stop|blend",
           "the timed trajectories stop at every guard, or blend where coverage is kept")
        .perMode("stop"),
    number("algorithm.sample_check", "s", PLACECOVER_FIELD(algorithm.sample_check), 0.001,
           closed(0, 1),
           "step at which every timed trajectory is checked by the validator (0: off)")
        .perMode(0.0),
    flag("algorithm.sample_repair", PLACECOVER_FIELD(algorithm.sample_repair), true,
         "invalid checked samples are repaired: blend shrunk, detour on a straight segment")
        .perMode(false),
    number("algorithm.max_placements", "", PLACECOVER_FIELD(algorithm.max_placements), 0,
           closed(0, static_cast<double>(limits::kMaxCandidatePoses), true),
           "stop after this many placements (0: no limit)"),
    number("algorithm.coverage_target", "", PLACECOVER_FIELD(algorithm.coverage_target), 1.0,
           aboveUpTo(0, 1), "stop at this fraction of the points"),
    flag("algorithm.prune_redundant", PLACECOVER_FIELD(algorithm.prune_redundant), true,
         "drop partial solutions the others make redundant")
        .perMode(false),
    number("reachability.resolution", "m", PLACECOVER_FIELD(map.resolution), 0.05,
           closed(limits::kMinResolution, limits::kMaxResolution, true),
           "voxel edge of a built map"),
    number("reachability.samples", "", PLACECOVER_FIELD(map.samples), std::uint64_t{1000000},
           closed(1, static_cast<double>(limits::kMaxSamples), true),
           "joint-space samples of a built map"),
    number("reachability.directions", "", PLACECOVER_FIELD(map.directions), 48,
           closed(reachability::kMinDirections, reachability::kMaxDirections, true),
           "tool directions per voxel of a built map"),
    number("reachability.seed", "", PLACECOVER_FIELD(map.seed), std::uint64_t{0},
           closed(0, kUint64Max), "seed of a built map"),
};

std::string number(double v) {
  if (v == kUint64Max) return "18446744073709551615";
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " | ") + n;
  return out;
}

// Assigns the default @p v to the member @p ref (the same alternative index).
void assign(const SettingRef& ref, const SettingValue& v) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *p = std::string(std::get<std::string_view>(v));
        } else if constexpr (std::is_same_v<T, NameList>) {
          p->reset();
        } else {
          *p = std::get<T>(v);
        }
      },
      ref);
}

// The value of a numeric member as a double.
std::optional<double> numericValue(const SettingRef& ref) {
  if (const auto* i = std::get_if<int*>(&ref)) return **i;
  if (const auto* u = std::get_if<std::uint64_t*>(&ref)) return static_cast<double>(**u);
  if (const auto* d = std::get_if<double*>(&ref)) return **d;
  return std::nullopt;
}
}  // namespace

std::string_view SettingRow::section() const {
  const std::size_t dot = path.find('.');
  return dot == std::string_view::npos ? std::string_view() : path.substr(0, dot);
}

std::string_view SettingRow::key() const {
  const std::size_t dot = path.find('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

SettingRef SettingRow::ref(PlannerConfig& config) const {
  return std::visit([&](auto f) -> SettingRef { return f(config); }, field);
}

bool affectsRelation(const SettingRow& row) {
  const std::string_view section = row.section();
  return row.verification || section.empty() || section == "task" || section == "reachability";
}

bool SettingRow::numeric() const { return field.index() <= 2; }

SettingRows coreSettings() { return rowsOf(kRows); }

const std::vector<const SettingRow*>& allSettings() {
  static const std::vector<const SettingRow*> kAll = [] {
    std::vector<const SettingRow*> all;
    for (const SettingRow& r : coreSettings()) all.push_back(&r);
    for (const StrategyInfo& s : strategies()) {
      for (const SettingRow& r : s.settings) {
        if (std::find(all.begin(), all.end(), &r) == all.end()) all.push_back(&r);
      }
    }
    return all;
  }();
  return kAll;
}

const SettingRow* findSetting(std::string_view path) {
  for (const SettingRow* r : allSettings()) {
    if (r->path == path) return r;
  }
  return nullptr;
}

std::string unknownSetting(std::string_view path) {
  std::string msg = "unknown setting '" + std::string(path) + "'";
  const std::size_t dot = path.rfind('.');
  const std::string_view last = dot == std::string_view::npos ? path : path.substr(dot + 1);
  for (const SettingRow* r : allSettings()) {
    if (r->key() == last) return msg + " (did you mean '" + std::string(r->path) + "'?)";
  }
  return msg;
}

std::vector<std::string> sectionKeys(std::string_view section) {
  std::vector<std::string> keys;
  for (const SettingRow* r : allSettings()) {
    if (r->section() == section) keys.emplace_back(r->key());
  }
  return keys;
}

std::vector<std::string> allowedNames(const SettingRow& row) {
  const std::string_view c = row.choices;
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

std::string checkRange(const SettingRow& row, double v) {
  const Range& r = row.range;
  const bool low = r.min_open ? !(v > r.min) : !(v >= r.min);
  const bool high = r.max_open ? !(v < r.max) : !(v <= r.max);
  if (!low && !high) return "";
  const std::string source = r.limit ? " (docs/limits.md)" : "";
  return "must be " + std::string(std::isinf(r.max) ? "" : "in ") + rangeText(row) + source;
}

std::string checkValue(const SettingRow& row, const SettingRef& ref) {
  if (const auto* str = std::get_if<std::string*>(&ref)) {
    const auto names = allowedNames(row);
    if (!names.empty() && std::find(names.begin(), names.end(), **str) == names.end()) {
      return "unknown name '" + **str + "' (expected " + joined(names) + ")";
    }
  } else if (const auto v = numericValue(ref)) {
    return checkRange(row, *v);
  }
  return "";
}

std::string rangeText(const SettingRow& row) {
  const auto names = allowedNames(row);
  if (!names.empty()) return joined(names);
  if (!row.numeric()) return "";
  const Range& r = row.range;
  if (std::isinf(r.max)) return std::string(r.min_open ? "> " : ">= ") + number(r.min);
  return std::string(r.min_open ? "(" : "[") + number(r.min) + ", " + number(r.max) +
         (r.max_open ? ")" : "]");
}

std::string valueText(const SettingRef& ref) {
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
      ref);
}

std::string valueText(const SettingValue& value) {
  return std::visit(
      [](auto v) -> std::string {
        using T = decltype(v);
        if constexpr (std::is_same_v<T, std::string_view>) {
          return std::string(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, double>) {
          return number(v);
        } else if constexpr (std::is_same_v<T, std::monostate>) {
          return "unset";
        } else {
          return std::to_string(v);
        }
      },
      value);
}

std::string shownValue(const SettingRef& ref) {
  if (const auto* d = std::get_if<double*>(&ref)) {
    // "-1.000000" for ordinary values, "1e-07" for tiny or huge ones.
    const double a = std::abs(**d);
    if (a == 0.0 || (a >= 1e-4 && a < 1e15)) return std::to_string(**d);
    std::ostringstream out;
    out << **d;
    return out.str();
  }
  return valueText(ref);
}

void setDefaults(PlannerConfig& config, std::string_view mode) {
  const bool paper = mode == "paper";
  for (const SettingRow* r : allSettings()) assign(r->ref(config), paper ? r->paper : r->best);
  if (paper && config.algorithm.orientation_aware) config.algorithm.relation = "map_oriented";
}

void applyMode(PlannerConfig& config, const std::string& mode, const GivenKeys& given) {
  if (mode != "paper" && mode != "best") {
    throw InvalidArgument("mode: expected paper or best, got '" + mode + "'");
  }
  const bool paper = mode == "paper";
  for (const SettingRow* r : allSettings()) {
    if (r->mode == ModeRule::kNone) continue;
    if (r->mode == ModeRule::kSetsUnlessGiven && given.count(r->path) > 0) continue;
    assign(r->ref(config), paper ? r->paper : r->best);
  }
  // The paper's relation is Algorithm 2 by position, or with the tool direction.
  if (paper && config.algorithm.orientation_aware) config.algorithm.relation = "map_oriented";
}

void applySettings(PlannerConfig& config, SettingReader& reader, GivenKeys& given,
                   const std::vector<const SettingRow*>& table) {
  const auto read = [&](const SettingRow& row) {
    const SettingRef ref = row.ref(config);
    reader.read(row, ref);
    std::string what = checkValue(row, ref);
    if (!what.empty() && row.numeric()) what += ", got " + shownValue(ref);
    if (!what.empty()) reader.fail(row.path, what);
    given.emplace(row.path);
  };
  const SettingRow* mode = findSetting("algorithm.mode");
  if (reader.has(*mode)) {
    if (const SettingRow* o = findSetting("algorithm.orientation_aware"); reader.has(*o)) read(*o);
    read(*mode);
    applyMode(config, config.algorithm.mode, given);
  }
  for (const SettingRow* r : table) {
    if (reader.has(*r)) read(*r);
  }
  const ConfigProblem p = checkConfig(config);
  if (!p.key.empty()) reader.fail(p.key, p.what);
}

std::string settingsMarkdown() {
  std::ostringstream out;
  const auto cell = [](std::string text) {
    std::string escaped;
    for (const char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
  };
  out << "| key | unit | default (best / paper) | allowed | meaning |\n";
  out << "|---|---|---|---|---|\n";
  const auto row = [&](const SettingRow& r, const std::string& owner) {
    const std::string b = valueText(r.best);
    const std::string p = valueText(r.paper);
    out << "| `" << r.path << "` | " << cell(std::string(r.unit)) << " | " << cell(b)
        << (p == b ? "" : " / " + cell(p)) << " | " << cell(rangeText(r)) << " | "
        << cell(std::string(r.doc)) << owner << " |\n";
  };
  for (const SettingRow& r : coreSettings()) row(r, "");
  for (const StrategyInfo& s : strategies()) {
    for (const SettingRow& r : s.settings) {
      // A row several strategies share is listed under the first.
      bool first = true;
      for (const StrategyInfo& t : strategies()) {
        if (&t == &s) break;
        for (const SettingRow& q : t.settings) first = first && &q != &r;
      }
      if (first) {
        std::string owners;
        for (const StrategyInfo& t : strategies()) {
          for (const SettingRow& q : t.settings) {
            if (&q == &r) {
              owners +=
                  (owners.empty() ? "" : ", ") + std::string(t.kind) + " " + std::string(t.name);
            }
          }
        }
        row(r, " (" + owners + ")");
      }
    }
  }
  return out.str();
}

}  // namespace placecover::pipeline
