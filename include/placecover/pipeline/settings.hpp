#pragma once
/// @file
/// The settings table: one row per PlannerConfig setting, each with its key, unit, the member it
/// binds, its default per mode, its range (or allowed names) and its meaning. The readers (scenario
/// YAML, JSON, Python dicts) all go through applySettings(); solution.json `config`, `plan
/// --list`, the table of docs/scenario-format.md and pc.settings() are written from the same rows.
/// A new setting is one member of PlannerConfig plus one row (docs/extending.md); a strategy
/// declares the rows only it reads in its own file (strategies.def: PLACECOVER_SETTINGS).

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

/// Where a setting lives in one config object.
using SettingRef = std::variant<int*, std::uint64_t*, double*, bool*, std::string*, NameList*>;

/// A default value; alternative i belongs to SettingRef's alternative i (NameList: unset).
using SettingValue =
    std::variant<int, std::uint64_t, double, bool, std::string_view, std::monostate>;

/// The member a row binds: a function from a config to the member.
template <typename T>
using Field = T* (*)(PlannerConfig&);
using SettingField = std::variant<Field<int>, Field<std::uint64_t>, Field<double>, Field<bool>,
                                  Field<std::string>, Field<NameList>>;

/// The member binding of a row: PLACECOVER_FIELD(algorithm.n_guards).
#define PLACECOVER_FIELD(member) \
  (+[](::placecover::pipeline::PlannerConfig& c_) { return &c_.member; })

/// Allowed values of a number. Every numeric row has a finite range (docs/limits.md).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is not allowed
  bool max_open = false;  ///< max itself is not allowed
  bool limit = false;     ///< the range is (partly) an input limit: errors cite docs/limits.md
};
constexpr Range closed(double lo, double hi, bool limit = false) {
  return {lo, hi, false, false, limit};
}
/// (lo, hi].
constexpr Range aboveUpTo(double lo, double hi, bool limit = false) {
  return {lo, hi, true, false, limit};
}
/// [lo, hi).
constexpr Range fromBelow(double lo, double hi) { return {lo, hi, false, true, false}; }

/// What a mode change (applyMode: algorithm.mode, `--mode`) does to a setting.
enum class ModeRule {
  kNone,            ///< nothing: the one default is that of both modes
  kSets,            ///< sets the mode's default (the method's choices)
  kSetsUnlessGiven  ///< sets the mode's default unless the user gave the key (task.clearance)
};

/// One row of the table.
struct SettingRow {
  std::string_view path;  ///< "algorithm.n_guards" (section.key) or "seed"
  std::string_view unit;  ///< SI unit, or "" for counts, flags and names
  SettingField field;     ///< the member
  SettingValue best;      ///< default of mode best (the default mode)
  SettingValue paper;     ///< default of mode paper
  ModeRule mode = ModeRule::kNone;
  Range range;               ///< numbers
  std::string_view choices;  ///< strings: registry kind whose names are allowed, or "a|b|c"
  std::string_view doc;      ///< one line
  /// An algorithm setting the verified relation depends on (rows of sections "" (the seed),
  /// "task" and "reachability" count anyway; affectsRelation()).
  bool verification = false;

  /// "task", "algorithm", "reachability", or "" (seed).
  std::string_view section() const;
  /// The name inside the section.
  std::string_view key() const;
  /// The member in @p config.
  SettingRef ref(PlannerConfig& config) const;
  /// A number (int, uint64 or double).
  bool numeric() const;
  /// Chainable: the mode paper default and the rule of a mode change.
  constexpr SettingRow perMode(SettingValue paper_default, ModeRule rule = ModeRule::kSets) const {
    SettingRow r = *this;
    r.paper = paper_default;
    r.mode = rule;
    return r;
  }
  /// Chainable: marks a row the verified relation depends on (its cache key hashes it).
  constexpr SettingRow verifies() const {
    SettingRow r = *this;
    r.verification = true;
    return r;
  }
};

/// True when the verified relation depends on @p row: every row of sections "" (the seed),
/// "task" and "reachability", and the rows marked `verification`. The relation cache key of
/// pipeline/bound hashes exactly these rows.
bool affectsRelation(const SettingRow& row);

namespace detail {
template <typename T>
struct DefaultOf {
  using type = T;
};
template <>
struct DefaultOf<std::string> {
  using type = std::string_view;
};
}  // namespace detail

/// A number: int, std::uint64_t or double member with its range (the same default in both modes).
template <typename T>
constexpr SettingRow number(std::string_view path, std::string_view unit, Field<T> field,
                            typename detail::DefaultOf<T>::type value, Range range,
                            std::string_view doc) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  return {path, unit, field, value, value, ModeRule::kNone, range, "", doc};
}
/// A flag.
constexpr SettingRow flag(std::string_view path, Field<bool> field, bool value,
                          std::string_view doc) {
  return {path, "", field, value, value, ModeRule::kNone, {}, "", doc};
}
/// A name from @p choices (a registry kind, or "a|b|c").
constexpr SettingRow choice(std::string_view path, Field<std::string> field, std::string_view value,
                            std::string_view choices, std::string_view doc) {
  return {path, "", field, value, value, ModeRule::kNone, {}, choices, doc};
}
/// A list of names, unset by default.
constexpr SettingRow names(std::string_view path, Field<NameList> field, std::string_view doc) {
  return {path, "", field, std::monostate{}, std::monostate{}, ModeRule::kNone, {}, "", doc};
}

/// A contiguous run of rows (a table, or the rows a strategy declares).
struct SettingRows {
  const SettingRow* first = nullptr;
  std::size_t count = 0;
  const SettingRow* begin() const { return first; }
  const SettingRow* end() const { return first + count; }
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
};
template <std::size_t N>
constexpr SettingRows rowsOf(const SettingRow (&rows)[N]) {
  return {rows, N};
}

/// The rows of the settings table that no single strategy owns, in table order.
SettingRows coreSettings();

/// Every row: coreSettings(), then the rows each registered strategy declares (registry order,
/// each once).
const std::vector<const SettingRow*>& allSettings();

/// The row of @p path ("algorithm.n_guards"), or nullptr.
const SettingRow* findSetting(std::string_view path);

/// "unknown setting 'PATH'" plus " (did you mean 'algorithm.n_guards'?)" when a row has that key.
std::string unknownSetting(std::string_view path);

/// The keys of @p section ("task", ...) in row order.
std::vector<std::string> sectionKeys(std::string_view section);

/// The names @p row allows (empty: any value of its type).
std::vector<std::string> allowedNames(const SettingRow& row);

/// Checks @p value against the range of @p row. @return "" or the problem ("must be > 0",
/// "must be in [1, 1000] (docs/limits.md)").
std::string checkRange(const SettingRow& row, double value);

/// Checks the value @p ref of @p row: its range, or its allowed names. @return "" or the problem.
std::string checkValue(const SettingRow& row, const SettingRef& ref);

/// The range of @p row as text ("(0, 10]", "[1, 1000]", "mst | exact_2opt", "" for flags).
std::string rangeText(const SettingRow& row);

/// The value as text ("0.05", "true", "lazy", "[hand_r, tcp_r]", "unset").
std::string valueText(const SettingRef& ref);
/// A default as text, as valueText().
std::string valueText(const SettingValue& value);

/// The value as shown after ", got " in a range error ("-1.000000", "1e-07", "2147483647").
std::string shownValue(const SettingRef& ref);

/// Sets every row to its default of @p mode ("best" | "paper").
void setDefaults(PlannerConfig& config, std::string_view mode);

/// How applySettings() gets values: one implementation per format (YAML node, JSON object,
/// Python dict). Parsing a value of the row's type is the reader's; keys, modes, ranges, names
/// and rules are applySettings()'s.
class SettingReader {
 public:
  virtual ~SettingReader() = default;
  /// Whether @p row's key is given.
  virtual bool has(const SettingRow& row) const = 0;
  /// Parses the value of @p row into @p ref (a value of the wrong type fails here).
  virtual void read(const SettingRow& row, const SettingRef& ref) = 0;
  /// Reports problem @p what of key @p path (a row's, or the key a rule names). Never returns.
  [[noreturn]] virtual void fail(std::string_view path, const std::string& what) const = 0;
};

/// The one settings reader. A given algorithm.mode first sets that mode's defaults
/// (applyMode; a given algorithm.orientation_aware is read before, as it chooses the paper's
/// relation), then every given key is read, checked against its row's range or names, and
/// added to @p given; finally the rules between settings (checkConfig). Keys already in
/// @p given (from an earlier source, e.g. the scenario under a Python config) count as given
/// for the mode change.
/// @param table the rows (every row by default; a test may pass its own table)
void applySettings(PlannerConfig& config, SettingReader& reader, GivenKeys& given,
                   const std::vector<const SettingRow*>& table = allSettings());

/// The table of docs/scenario-format.md (GitHub markdown; `placecover plan --list --markdown`).
std::string settingsMarkdown();

}  // namespace placecover::pipeline
