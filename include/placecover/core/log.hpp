#pragma once
/// @file
/// Logging facade: the rest of the code logs through these, never through spdlog directly.

#include <string>

namespace placecover::log {

/// Severity of a message.
enum class Level { kDebug, kInfo, kWarn, kError, kOff };

/// Sets the global threshold (default kWarn; messages go to stderr).
void setLevel(Level level);
/// Logs @p message at @p level.
void write(Level level, const std::string& message);
inline void debug(const std::string& m) { write(Level::kDebug, m); }
inline void info(const std::string& m) { write(Level::kInfo, m); }
inline void warn(const std::string& m) { write(Level::kWarn, m); }

}  // namespace placecover::log
