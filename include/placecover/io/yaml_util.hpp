#pragma once
/// @file
/// Strict YAML reading helpers: every error names the file and the key path, unknown, duplicate
/// and complex keys and extra documents are rejected, numbers must be finite (docs/limits.md).

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "placecover/core/limits.hpp"

namespace placecover::io {

/// The range a number must lie in (docs/limits.md): [lo, hi], or (lo, hi] when @p lo_open.
struct NumberRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  const char* unit = "";  ///< "m", "rad", "kg" ("" for a plain factor)
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};

/// A coordinate (m): +-limits::kMaxCoordinate.
inline constexpr NumberRange kCoordinateRange{-limits::kMaxCoordinate, limits::kMaxCoordinate,
                                              false, "m"};
/// A length (m): (0, limits::kMaxLength].
inline constexpr NumberRange kLengthRange{0.0, limits::kMaxLength, true, "m"};
/// An angle (rad): +-limits::kMaxAngle.
inline constexpr NumberRange kAngleRange{-limits::kMaxAngle, limits::kMaxAngle, false, "rad"};

/// A YAML node with the file and key path it came from, for error messages.
class YamlNode {
 public:
  // YAML::Node has no move constructor (copying it only shares the underlying node), so it is
  // taken by const reference; the strings are taken by value and moved.
  YamlNode(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {}

  /// Loads a YAML file whose root must be a mapping, read with limits::readInputFile (a regular
  /// file of at most limits::kMaxTextFileBytes). @throws ParseError as loadText, or naming the
  /// file when it is missing, not a regular file or too large.
  static YamlNode loadFile(const std::filesystem::path& file);
  /// Parses YAML @p text (errors name @p file): UTF-8 (limits::checkUtf8), one document whose
  /// root is a mapping, every key a plain scalar given once, at most limits::kMaxYamlNodes nodes.
  /// @throws ParseError naming the file, the key path and the line.
  static YamlNode loadText(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  /// The child @p key; @throws ParseError when missing.
  YamlNode operator[](const std::string& key) const;
  /// Fails on keys not in @p allowed.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  /// allowOnly() for a list made at run time.
  void allowOnly(const std::vector<std::string>& allowed) const;
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  std::size_t size() const { return node_.size(); }
  YamlNode at(std::size_t i) const;
  /// Keys of a mapping, in file order.
  std::vector<std::string> keys() const;

  double asDouble() const;
  int asInt() const;
  std::uint64_t asUint64() const;
  bool asBool() const;
  std::string asString() const;
  std::vector<std::string> asStringList() const;
  Eigen::Vector3d asVector3() const;
  Eigen::Vector2d asVector2() const;
  /// asDouble() in @p r; @throws ParseError "must be in [LO, HI] (UNIT; docs/limits.md), got V".
  double asDoubleIn(const NumberRange& r) const;
  /// asVector3() with every component in @p r (a bad one is named by its index).
  Eigen::Vector3d asVector3In(const NumberRange& r) const;
  /// asVector2() with both components in @p r.
  Eigen::Vector2d asVector2In(const NumberRange& r) const;
  double getDoubleIn(const std::string& key, double fallback, const NumberRange& r) const;
  Eigen::Vector3d getVector3In(const std::string& key, const Eigen::Vector3d& fallback,
                               const NumberRange& r) const;
  double getDouble(const std::string& key, double fallback) const;
  int getInt(const std::string& key, int fallback) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;
  Eigen::Vector3d getVector3(const std::string& key, const Eigen::Vector3d& fallback) const;

  [[noreturn]] void fail(const std::string& what) const;
  /// Logs a warning "FILE: key 'PATH': WHAT" through the logging facade; reading goes on.
  void warn(const std::string& what) const;
  /// Warns when angle @p value_rad (read from this node, rad) exceeds 2 pi in magnitude, which
  /// looks like degrees given by mistake.
  void warnIfDegrees(double value_rad) const;
  /// getVector3(key, 0) for roll-pitch-yaw angles (rad) in kAngleRange, with warnIfDegrees on
  /// each component.
  Eigen::Vector3d getRpy(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// The directory of the file, to resolve relative paths.
  std::filesystem::path dir() const;
  const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace placecover::io
