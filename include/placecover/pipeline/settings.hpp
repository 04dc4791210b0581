#pragma once
/// @file
/// The table of every PlannerConfig setting: key, type, unit, default, range and meaning. Readers
/// (scenario YAML), writers (solution.json `config`), the Python bindings and `plan --list` all
/// go through it, so a new setting is one struct member plus one table row.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "placecover/pipeline/config.hpp"

namespace placecover::pipeline {

/// A list of names that may be unset (unset: a documented default rule).
using NameList = std::optional<std::vector<std::string>>;

/// Where a setting lives.
using SettingRef = std::variant<int*, std::uint64_t*, double*, bool*, std::string*, NameList*>;

/// One row of the table.
struct SettingInfo {
  std::string_view section;  ///< "task", "algorithm" or "reachability" ("" for the run seed)
  std::string_view key;      ///< name inside the section
  std::string_view unit;     ///< SI unit, or "" for counts, flags and names
  std::string_view doc;      ///< one line
  double min = -std::numeric_limits<double>::infinity();  ///< numeric range
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;     ///< min itself is not allowed
  bool max_open = false;     ///< max itself is not allowed
  std::string_view choices;  ///< strings: registry kind whose names are allowed, or "a|b|c"
  bool limit = false;        ///< the range is (partly) an input limit of docs/limits.md
  /// An algorithm setting the verified relation depends on (the rows of sections "", "task" and
  /// "reachability" all count; affectsRelation()).
  bool verification = false;
};

/// True when the verified relation depends on @p info: every row of sections "" (the seed),
/// "task" and "reachability", and the algorithm rows marked `verification`. The relation cache
/// key of pipeline/bound hashes exactly these rows.
bool affectsRelation(const SettingInfo& info);

/// A setting of one config object.
struct Setting {
  const SettingInfo* info;
  SettingRef ref;
  /// "algorithm.n_guards".
  std::string path() const;
};

/// Every setting of @p config, in table order (seed, task, algorithm, reachability = map).
std::vector<Setting> settingsOf(PlannerConfig& config);

/// The names @p info allows (empty: any value of its type).
std::vector<std::string> allowedNames(const SettingInfo& info);

/// Checks @p value against the range of @p info. @return "" or the problem ("must be > 0",
/// "must be in [1, 1000] (docs/limits.md)").
std::string checkRange(const SettingInfo& info, double value);

/// The setting's value as text ("0.05", "true", "lazy", "[hand_r, tcp_r]", "unset").
std::string valueText(const Setting& setting);

}  // namespace placecover::pipeline
